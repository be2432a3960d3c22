# The host-program example (examples/host) under a private Xvfb: occlusion both ways, by pixels.
if(TARGET lightshop_host AND TARGET lsfield)
  find_program(XVFB Xvfb)
  if(XVFB)
    add_test(NAME host.occlusion COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh $<TARGET_FILE:lightshop_host> $<TARGET_FILE:lsfield>)
  endif()
endif()
