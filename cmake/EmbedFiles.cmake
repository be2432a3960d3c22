# lightshop_embed_files(OUT_CPP NAMESPACE ns FILES a.glsl b.glsl)
# Generates a C++ source that defines `std::span<const EmbeddedFile> ns::embedded_files()`, each
# entry a file's base name and contents, so the binaries need no data files at run time.
function(lightshop_embed_files out_cpp)
  cmake_parse_arguments(ARG "" "NAMESPACE" "FILES" ${ARGN})
  add_custom_command(
    OUTPUT ${out_cpp}
    COMMAND ${CMAKE_COMMAND} -DOUT=${out_cpp} -DNAMESPACE=${ARG_NAMESPACE}
            "-DFILES=${ARG_FILES}" -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/EmbedFilesScript.cmake
    DEPENDS ${ARG_FILES} ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/EmbedFilesScript.cmake
    COMMENT "Embedding ${ARG_NAMESPACE} files"
    VERBATIM)
endfunction()
