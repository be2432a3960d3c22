# Guards every file reader shares against hostile input: bounded reads of regular files only,
# a bound on TOML nesting checked before a TOML parser sees the text, and the walk over a command
# line every executable shares, and the one rule every tool writes its outputs by. No dependencies.
add_library(lightshop_input STATIC src/command_line.cpp src/progress.cpp src/read_file.cpp src/temporaries.cpp
            src/toml_bounds.cpp src/write_file.cpp)
target_include_directories(lightshop_input PUBLIC include)
target_link_libraries(lightshop_input PRIVATE lightshop_warnings)
