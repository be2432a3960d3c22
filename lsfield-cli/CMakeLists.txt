find_package(CLI11 CONFIG REQUIRED)
add_executable(lsfield main.cpp)
target_compile_definitions(lsfield PRIVATE LIGHTSHOP_VERSION="${LIGHTSHOP_VERSION_STRING}")
target_link_libraries(lsfield PRIVATE lightshop_lightfield lightshop_input lightshop_vocabulary lightshop_warnings CLI11::CLI11
                      nlohmann_json::nlohmann_json)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(lsfield PRIVATE -Wno-restrict)  # GCC bug 105329, see lightfield/
endif()
