# Guards every file reader shares against hostile input: bounded reads of regular files only,
# and a bound on TOML nesting checked before a TOML parser sees the text. No dependencies.
add_library(lightshop_input STATIC src/read_file.cpp src/toml_bounds.cpp)
target_include_directories(lightshop_input PUBLIC include)
target_link_libraries(lightshop_input PRIVATE lightshop_warnings)
