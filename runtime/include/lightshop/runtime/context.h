#pragma once
// GL contexts: EGL surfaceless (the default; no X, no /dev/dri needed), OSMesa (the fallback) and
// GLFW windows (`lsrender --watch`; needs an X server). Each loads its own entry-point table.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "lightshop/runtime/gl.h"
#include "lightshop/runtime/gpu.h"

namespace lightshop::runtime {

enum class Backend { Egl, OsMesa, Window };

std::optional<Backend> parse_backend(std::string_view name);  // "egl" | "osmesa" | "window"
std::string_view backend_name(Backend backend);

class Context {
 public:
  virtual ~Context() = default;
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  const Gl& gl() const { return gl_; }
  Backend backend() const { return backend_; }
  // The renderer: GL_RENDERER / GL_VERSION / GL_VENDOR, then the device it runs on,
  // "llvmpipe (LLVM 15.0.6, 256 bits) / 4.5 (Core Profile) Mesa 22.3.6 / Mesa; EGL surfaceless (Mesa)".
  std::string description() const;
  // The device alone: "EGL device 0 (software)", "EGL surfaceless (Mesa)", "OSMesa", "GLFW window".
  const std::string& device() const { return device_; }
  virtual void make_current() = 0;

  // Window contexts only: show the back buffer, poll events; false once the window was closed.
  virtual bool present() { return true; }
  virtual bool window_open() const { return false; }
  virtual void window_size(int& width, int& height) const { width = height = 0; }
  // Window contexts: the GLFWwindow (a user interface drawn over the frame needs it); else null.
  virtual void* native_window() const { return nullptr; }
  // Window contexts: the cursor (pixels from the lower-left of an output of `output_width` ×
  // `output_height` shown scaled in the window; z, w: left and right buttons) and the key bitset of
  // docs/glsl-interface.md ("Frame state"). Others leave both as they are.
  virtual void input(int output_width, int output_height, float mouse[4], uint32_t keys[8]) const {
    (void)output_width, (void)output_height, (void)mouse, (void)keys;
  }

 protected:
  explicit Context(Backend backend) : backend_(backend) {}
  void set_device(std::string device) { device_ = std::move(device); }
  // Loads the table through `get`; throws Error naming the missing entry point.
  void load(GetProcAddress get);
  // The context that was made current last, of every backend: EGL and OSMesa share Mesa's one
  // dispatch table, so a context made current after the other's must bind itself afresh.
  static const Context*& last_current();

 private:
  Backend backend_;
  Gl gl_;
  std::string device_;
};

// Wraps the host program's current GL context (embedding, docs/glsl-interface.md "Host engines"): LightShop
// loads its entry points through the host's getProcAddress and owns nothing else.
std::unique_ptr<Context> wrap_current_context(GetProcAddress get);

// Creates a GL 4.5 core context on `backend` and makes it current. Throws Error (R0001) saying
// which step failed. `width`/`height`/`title` are only used for windows. `gpu` picks the EGL
// device (runtime/gpu.h); without it, LIGHTSHOP_GPU does (R0110 when either names no device).
// The other backends ignore both: OSMesa is software, and a window is on the display's GPU.
std::unique_ptr<Context> create_context(Backend backend, int width = 512, int height = 512,
                                        const std::string& title = "LightShop",
                                        const std::optional<GpuChoice>& gpu = std::nullopt);
// A window filling monitor `monitor` (0 the primary, then as the system lists them) at its
// current video mode: a light-field display's panel, shown pixel for pixel. Throws Error (R0001)
// without an X server, or naming how many monitors there are when there is no such one.
std::unique_ptr<Context> create_fullscreen_context(int monitor, const std::string& title = "LightShop");

}  // namespace lightshop::runtime
