// EGL headless contexts (docs/platform.md): an enumerated device (EGL_EXT_platform_device) or
// Mesa's surfaceless platform (no window system and no /dev/dri needed); rendering goes to FBOs.
// Which device: runtime/gpu.h.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <map>

#include "lightshop/runtime/context.h"
#include "lightshop/runtime/error.h"
#include "lightshop/runtime/gpu.h"

namespace lightshop::runtime {
namespace {

constexpr EGLint kMaxDevices = 64;

std::string hex(EGLint v) {
  static const char* digits = "0123456789ABCDEF";
  std::string s;
  for (int shift = 12; shift >= 0; shift -= 4) s += digits[(v >> shift) & 0xF];
  return s;
}

bool has_extension(const char* list, std::string_view name) {
  if (!list) return false;
  std::string_view all(list);
  for (size_t at = 0; (at = all.find(name, at)) != std::string_view::npos; at += name.size()) {
    bool starts = at == 0 || all[at - 1] == ' ';
    bool ends = at + name.size() == all.size() || all[at + name.size()] == ' ';
    if (starts && ends) return true;
  }
  return false;
}

// Contexts per display: every context (and every probe of list_gpus) on one device shares its
// display, and eglTerminate ends it for all of them, so only the last one terminates it. Never
// destroyed: a context held in a static (a test's, a Python session's) ends after other statics.
std::map<EGLDisplay, int>& display_users() {
  static auto* users = new std::map<EGLDisplay, int>;
  return *users;
}

// EGL's devices, in its order; empty when the client cannot enumerate them.
std::vector<EGLDeviceEXT> egl_devices() {
  if (!has_extension(eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS), "EGL_EXT_device_enumeration")) return {};
  auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  if (!query_devices) return {};
  std::vector<EGLDeviceEXT> devices(kMaxDevices);
  EGLint count = 0;
  if (!query_devices(kMaxDevices, devices.data(), &count) || count < 0) return {};
  devices.resize(static_cast<size_t>(count));
  return devices;
}

const char* device_string(EGLDeviceEXT device, EGLint name) {
  auto query = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
  return query ? query(device, name) : nullptr;
}

GpuDevice describe_device(EGLDeviceEXT device, int index) {
  GpuDevice d;
  d.index = index;
  const char* extensions = device_string(device, EGL_EXTENSIONS);
  d.hardware = !has_extension(extensions, "EGL_MESA_device_software");
  if (has_extension(extensions, "EGL_EXT_device_drm"))
    if (const char* file = device_string(device, EGL_DRM_DEVICE_FILE_EXT)) d.drm_file = file;
  return d;
}

class EglContext final : public Context {
 public:
  // `device`: an enumerated device, or null for Mesa's surfaceless platform. `what` names it in
  // description() and in errors.
  EglContext(EGLDeviceEXT device, const std::string& what) : Context(Backend::Egl) {
    set_device(what);
    auto fail = [&](const std::string& step) {
      throw Error(codes::context, "egl: " + step + " failed on " + what + " (EGL error 0x" +
                                      hex(eglGetError()) + "); try --backend osmesa");
    };
    auto get_platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_platform_display) fail("eglGetProcAddress(eglGetPlatformDisplayEXT)");
    display_ = device ? get_platform_display(EGL_PLATFORM_DEVICE_EXT, device, nullptr)
                      : get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY)
      fail(device ? "eglGetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT)"
                  : "eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA)");
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display_, &major, &minor)) fail("eglInitialize");
    initialized_ = true;
    ++display_users()[display_];
    if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI(EGL_OPENGL_API)");
    // No surface is ever made: a pbuffer config where the display has one, else any config.
    const EGLint pbuffer_config[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                     EGL_NONE};
    const EGLint any_config[] = {EGL_SURFACE_TYPE, 0, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!eglChooseConfig(display_, pbuffer_config, &config, 1, &count) || count < 1)
      if (!eglChooseConfig(display_, any_config, &config, 1, &count) || count < 1) fail("eglChooseConfig");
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
    if (initialized_ && --display_users()[display_] == 0) {
      display_users().erase(display_);
      eglTerminate(display_);
    }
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
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  bool initialized_ = false;
};

std::string device_name(const GpuDevice& d) {
  return "EGL device " + std::to_string(d.index) + " (" + std::string(gpu_kind(d)) +
         (d.drm_file.empty() ? "" : ", " + d.drm_file) + ")";
}

const char* surfaceless_name = "EGL surfaceless (Mesa)";

std::string string_of(const Gl& gl, GLenum name) {
  const GLubyte* s = gl.GetString(name);
  return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
}

}  // namespace

std::vector<GpuDevice> list_gpus() {
  std::vector<EGLDeviceEXT> devices = egl_devices();
  std::vector<GpuDevice> out;
  for (size_t i = 0; i < devices.size(); ++i) {
    GpuDevice d = describe_device(devices[i], static_cast<int>(i));
    try {
      EglContext context(devices[i], device_name(d));
      d.renderer = string_of(context.gl(), GL_RENDERER);
      d.vendor = string_of(context.gl(), GL_VENDOR);
      d.usable = true;
    } catch (const Error& e) {
      d.problem = e.message();
    }
    out.push_back(std::move(d));
  }
  return out;
}

std::unique_ptr<Context> create_egl_context(const GpuChoice& choice) {
  std::vector<EGLDeviceEXT> devices = egl_devices();
  if (choice.index) {
    const int n = static_cast<int>(devices.size());
    if (*choice.index >= n) {
      std::string have =
          n == 0   ? "EGL lists no devices here (it lacks EGL_EXT_device_enumeration)"
          : n == 1 ? std::string("this machine has 1 device, index 0")
                   : "this machine has " + std::to_string(n) + " devices, 0 to " + std::to_string(n - 1);
      throw Error(codes::gpu,
                  choice.origin + " " + std::to_string(*choice.index) + ": there is no EGL device " +
                      std::to_string(*choice.index) + "; " + have + "; `lsrender --list-gpus` lists them",
                  2);
    }
    const size_t i = static_cast<size_t>(*choice.index);
    return std::make_unique<EglContext>(devices[i], device_name(describe_device(devices[i], *choice.index)));
  }
  // Automatic: the first hardware device that gives a context, else Mesa's surfaceless platform.
  for (size_t i = 0; i < devices.size(); ++i) {
    GpuDevice d = describe_device(devices[i], static_cast<int>(i));
    if (!d.hardware) continue;
    try {
      return std::make_unique<EglContext>(devices[i], device_name(d));
    } catch (const Error&) {
      // Not this one (no 4.5 core profile, no permission on its file): the next, or software.
    }
  }
  return std::make_unique<EglContext>(nullptr, surfaceless_name);
}

}  // namespace lightshop::runtime
