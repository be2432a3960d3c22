#include "lightshop/runtime/gl.h"

namespace lightshop::runtime {

std::string Gl::load(GetProcAddress get) {
#define LIGHTSHOP_GL_LOAD(type, fn)           \
  fn = reinterpret_cast<type>(get("gl" #fn)); \
  if (!fn) return "gl" #fn;
  LIGHTSHOP_GL_FUNCTIONS(LIGHTSHOP_GL_LOAD)
#undef LIGHTSHOP_GL_LOAD
#define LIGHTSHOP_GL_LOAD_OPTIONAL(type, fn) fn = reinterpret_cast<type>(get("gl" #fn));
  LIGHTSHOP_GL_OPTIONAL_FUNCTIONS(LIGHTSHOP_GL_LOAD_OPTIONAL)
#undef LIGHTSHOP_GL_LOAD_OPTIONAL
  return "";
}

const char* gl_error_name(GLenum error) {
  switch (error) {
    case GL_NO_ERROR:
      return "GL_NO_ERROR";
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    default:
      return "GL error";
  }
}

}  // namespace lightshop::runtime
