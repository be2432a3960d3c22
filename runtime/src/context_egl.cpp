// EGL surfaceless (docs/platform.md): no window system and no /dev/dri; rendering goes to FBOs.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include "lightshop/runtime/context.h"
#include "lightshop/runtime/error.h"

namespace lightshop::runtime {
namespace {

class EglContext final : public Context {
 public:
  EglContext() : Context(Backend::Egl) {
    auto fail = [](const std::string& what) {
      throw Error(codes::context,
                  "egl: " + what + " failed (EGL error 0x" + hex(eglGetError()) + "); try --backend osmesa");
    };
    auto get_platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_platform_display) fail("eglGetProcAddress(eglGetPlatformDisplayEXT)");
    display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY) fail("eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA)");
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display_, &major, &minor)) fail("eglInitialize");
    initialized_ = true;
    ++live_contexts();
    if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI(EGL_OPENGL_API)");
    const EGLint config_attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                        EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!eglChooseConfig(display_, config_attributes, &config, 1, &count) || count < 1)
      fail("eglChooseConfig");
    const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                         4,
                                         EGL_CONTEXT_MINOR_VERSION,
                                         5,
                                         EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                         EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                         EGL_NONE};
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attributes);
    if (context_ == EGL_NO_CONTEXT) fail("eglCreateContext(OpenGL 4.5 core)");
    make_current();
    load([](const char* name) -> GlProc { return eglGetProcAddress(name); });
  }

  ~EglContext() override {
    if (context_ != EGL_NO_CONTEXT) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      if (last_current() == this) last_current() = nullptr;
      eglDestroyContext(display_, context_);
    }
    // Every context of the process shares the one surfaceless display, and eglTerminate ends it
    // for all of them: only the last one (several renderers in a Python session) terminates it.
    if (initialized_ && --live_contexts() == 0) eglTerminate(display_);
  }

  void make_current() override {
    // EGL skips a context it believes current, even when an OSMesa context has taken Mesa's
    // dispatch since: releasing first makes it bind again.
    if (last_current() != this) eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      throw Error(codes::context, "egl: eglMakeCurrent failed (EGL error 0x" + hex(eglGetError()) + ")");
    last_current() = this;
  }

 private:
  static std::string hex(EGLint v) {
    static const char* digits = "0123456789ABCDEF";
    std::string s;
    for (int shift = 12; shift >= 0; shift -= 4) s += digits[(v >> shift) & 0xF];
    return s;
  }

  static int& live_contexts() {
    static int count = 0;
    return count;
  }

  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  bool initialized_ = false;
};

}  // namespace

std::unique_ptr<Context> create_egl_context() {
  return std::make_unique<EglContext>();
}

}  // namespace lightshop::runtime
