// The only file that includes osmesa.h: it pulls in GL/gl.h, which cannot share a translation unit
// with glcorearb.h (gl.h of this folder). context_osmesa.cpp talks to OSMesa through these.
#include "osmesa_api.h"

#include <GL/osmesa.h>

namespace lightshop::runtime::osmesa {

void* create_core_context() {
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            0,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            4,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            5,
                            0};
  return OSMesaCreateContextAttribs(attributes, nullptr);
}

void destroy_context(void* context) {
  OSMesaDestroyContext(static_cast<OSMesaContext>(context));
}

bool make_current(void* context, void* rgba_buffer, int width, int height) {
  return OSMesaMakeCurrent(static_cast<OSMesaContext>(context), rgba_buffer, GL_UNSIGNED_BYTE, width, height);
}

void (*get_proc_address(const char* name))() {
  return OSMesaGetProcAddress(name);
}

}  // namespace lightshop::runtime::osmesa
