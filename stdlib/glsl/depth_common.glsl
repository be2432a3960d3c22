//! requires:
// What LiSampleDepth returns where a ray meets nothing: LI_NO_DEPTH of library.def (GLSL has no
// infinity every driver keeps, so the library's is a large finite value; docs/language.md, "Depth").
const float ls_no_depth = 1.0e30;
