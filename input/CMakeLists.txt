# Guards every file reader shares against hostile input: bounded reads of regular files only,
# a bound on TOML nesting checked before a TOML parser sees the text, and the walk over a command
# line every executable shares. No dependencies.
add_library(lightshop_input STATIC src/command_line.cpp src/read_file.cpp src/toml_bounds.cpp)
target_include_directories(lightshop_input PUBLIC include)
target_link_libraries(lightshop_input PRIVATE lightshop_warnings)
