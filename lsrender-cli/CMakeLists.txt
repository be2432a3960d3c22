add_executable(lsrender main.cpp outputs.cpp)
target_link_libraries(lsrender PRIVATE lightshop_runtime lightshop_warnings)
