# The compiler library: lexer, parser, checker, GLSL writer, diagnostics. No GL, no file system.
file(GLOB LIGHTSHOP_COMPILER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/check/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/parse/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/write/*.cpp)
# OFF (the WebAssembly build, web/): no glslang; generated GLSL is validated by the GL driver that
# compiles it, and SPIR-V is unavailable (src/without_glslang/validate.cpp).
option(LIGHTSHOP_GLSLANG_VALIDATION "Validate generated GLSL with glslang in-process" ON)
if(NOT LIGHTSHOP_GLSLANG_VALIDATION)
  list(REMOVE_ITEM LIGHTSHOP_COMPILER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/validate.cpp)
  list(APPEND LIGHTSHOP_COMPILER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/without_glslang/validate.cpp)
endif()
# The language's vocabulary (vocabulary.h: keywords, type names, the names a user may choose,
# "did you mean") as a library of its own, with the public headers' plain types (scene_symbols.h,
# compiler.h's UniformInfo): what the scene library needs of the compiler, without glslang.
set(LIGHTSHOP_VOCABULARY_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/vocabulary.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/did_you_mean.cpp)
list(REMOVE_ITEM LIGHTSHOP_COMPILER_SOURCES ${LIGHTSHOP_VOCABULARY_SOURCES})
add_library(lightshop_vocabulary STATIC ${LIGHTSHOP_VOCABULARY_SOURCES})
target_include_directories(lightshop_vocabulary PUBLIC include PRIVATE src)
# The plain types in compiler.h name the standard library's snippet types, so its headers come too.
target_link_libraries(lightshop_vocabulary PUBLIC lightshop_diagnostics lightshop_stdlib PRIVATE lightshop_warnings)

add_library(lightshop_compiler STATIC ${LIGHTSHOP_COMPILER_SOURCES})
target_include_directories(lightshop_compiler PUBLIC include PRIVATE src)
target_compile_definitions(lightshop_compiler PRIVATE LIGHTSHOP_VERSION="${LIGHTSHOP_VERSION_STRING}")
target_link_libraries(lightshop_compiler
  PUBLIC lightshop_stdlib lightshop_diagnostics lightshop_vocabulary
  PRIVATE lightshop_warnings nlohmann_json::nlohmann_json)
if(LIGHTSHOP_GLSLANG_VALIDATION)
  target_link_libraries(lightshop_compiler
    PRIVATE glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits)
endif()

# The checked tree's node and symbol types, for the reference interpreter (checked_tree.h). Read
# only: the tree is the compiler's, and only the compiler builds or changes it.
add_library(lightshop_compiler_tree INTERFACE)
target_include_directories(lightshop_compiler_tree INTERFACE src)
target_link_libraries(lightshop_compiler_tree INTERFACE lightshop_compiler)
add_subdirectory(files)
