# The base every layer reports through: source files and positions, diagnostics, and their text
# and JSON renderings. Below the compiler and the scene library; depends on nothing of LightShop.
add_library(lightshop_diagnostics STATIC src/source.cpp src/diagnostics.cpp)
target_include_directories(lightshop_diagnostics PUBLIC include)
target_link_libraries(lightshop_diagnostics PRIVATE lightshop_warnings nlohmann_json::nlohmann_json)
