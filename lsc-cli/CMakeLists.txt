add_executable(lsc main.cpp)
target_link_libraries(lsc PRIVATE lightshop_compiler lightshop_import_files lightshop_scene lightshop_input lightshop_warnings)
# With the light-field library, scene light fields are checked for what they hold (E0401), as
# lsrender checks them; a compiler-only build leaves that to lsrender.
if(LIGHTSHOP_WITH_RUNTIME)
  target_link_libraries(lsc PRIVATE lightshop_scene_contents)
  target_compile_definitions(lsc PRIVATE LIGHTSHOP_HAVE_LIGHT_FIELD_CONTENTS=1)
endif()
