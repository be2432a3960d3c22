# `lightshop/tracePixel` by the reference interpreter (runtime::trace_pixel), for builds with the
# runtime; added after it. The server library stays free of the runtime.
add_library(lightshop_lsp_tracer STATIC src/pixel_tracer.cpp)
target_include_directories(lightshop_lsp_tracer PUBLIC include)
target_link_libraries(lightshop_lsp_tracer PUBLIC lightshop_lsp_server PRIVATE lightshop_runtime lightshop_warnings)
target_link_libraries(lightshop-lsp PRIVATE lightshop_lsp_tracer)
target_compile_definitions(lightshop-lsp PRIVATE LIGHTSHOP_LSP_HAVE_TRACER=1)
