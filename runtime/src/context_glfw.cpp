// GLFW windows for `lsrender --watch`. GLFW 3.3 has no headless platform: it needs an X server
// (xvfb-run in tests).
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <string>
#include <utility>

#include "lightshop/runtime/context.h"
#include "lightshop/runtime/error.h"

namespace lightshop::runtime {
namespace {

class GlfwContext final : public Context {
 public:
  // `monitor` >= 0: fullscreen on that monitor at its current mode (width and height unused).
  GlfwContext(int width, int height, const std::string& title, int monitor = -1) : Context(Backend::Window) {
    set_device("GLFW window");
    if (!glfwInit())
      throw Error(codes::context, "window: glfwInit failed (is there an X server? try xvfb-run -a)");
    GLFWmonitor* on = nullptr;
    if (monitor >= 0) {
      int count = 0;
      GLFWmonitor** monitors = glfwGetMonitors(&count);
      if (!monitors || monitor >= count) {
        glfwTerminate();
        throw Error(codes::context, "window: no monitor " + std::to_string(monitor) + " (there " +
                                        (count == 1 ? "is 1" : "are " + std::to_string(count)) + ", from 0)");
      }
      on = monitors[monitor];
      const GLFWvidmode* mode = glfwGetVideoMode(on);
      width = mode->width;
      height = mode->height;
      glfwWindowHint(GLFW_RED_BITS, mode->redBits);
      glfwWindowHint(GLFW_GREEN_BITS, mode->greenBits);
      glfwWindowHint(GLFW_BLUE_BITS, mode->blueBits);
      glfwWindowHint(GLFW_REFRESH_RATE, mode->refreshRate);
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_TRUE);
    window_ = glfwCreateWindow(width, height, title.c_str(), on, nullptr);
    if (!window_) {
      glfwTerminate();
      throw Error(codes::context, "window: glfwCreateWindow(OpenGL 4.5 core) failed");
    }
    make_current();
    glfwSwapInterval(1);
    load([](const char* name) -> GlProc { return glfwGetProcAddress(name); });
  }
  ~GlfwContext() override {
    if (window_) glfwDestroyWindow(window_);
    glfwTerminate();
  }
  void make_current() override { glfwMakeContextCurrent(window_); }
  bool present() override {
    glfwSwapBuffers(window_);
    glfwPollEvents();
    return !glfwWindowShouldClose(window_);
  }
  bool window_open() const override { return !glfwWindowShouldClose(window_); }
  void window_size(int& width, int& height) const override {
    glfwGetFramebufferSize(window_, &width, &height);
  }
  void* native_window() const override { return window_; }

  void input(int output_width, int output_height, float mouse[4], uint32_t keys[8]) const override {
    // The frame is shown scaled to fit, centred (Renderer::present_to_window): undo that.
    int ww = 0, wh = 0, fw = 0, fh = 0;
    glfwGetWindowSize(window_, &ww, &wh);
    glfwGetFramebufferSize(window_, &fw, &fh);
    double cx = 0, cy = 0;
    glfwGetCursorPos(window_, &cx, &cy);
    if (ww > 0 && wh > 0 && output_width > 0 && output_height > 0) {
      double px = cx * fw / ww, py = (wh - cy) * fh / wh;  // framebuffer pixels from the lower-left
      double scale =
          std::min(static_cast<double>(fw) / output_width, static_cast<double>(fh) / output_height);
      double ox = (fw - output_width * scale) / 2, oy = (fh - output_height * scale) / 2;
      mouse[0] = static_cast<float>((px - ox) / scale);
      mouse[1] = static_cast<float>((py - oy) / scale);
    }
    mouse[2] = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS ? 1.0f : 0.0f;
    mouse[3] = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS ? 1.0f : 0.0f;
    for (int i = 0; i < 8; ++i) keys[i] = 0;
    auto set = [&](int code) { keys[code / 32] |= 1u << (code % 32); };
    // Printable keys: GLFW's codes are ASCII (letters upper case), as LI_KEY_* are.
    for (int k = GLFW_KEY_SPACE; k <= GLFW_KEY_GRAVE_ACCENT; ++k)
      if (glfwGetKey(window_, k) == GLFW_PRESS) set(k);
    const std::pair<int, int> named[] = {{GLFW_KEY_ENTER, 13},         {GLFW_KEY_TAB, 9},
                                         {GLFW_KEY_ESCAPE, 27},        {GLFW_KEY_BACKSPACE, 8},
                                         {GLFW_KEY_LEFT, 128},         {GLFW_KEY_RIGHT, 129},
                                         {GLFW_KEY_UP, 130},           {GLFW_KEY_DOWN, 131},
                                         {GLFW_KEY_LEFT_SHIFT, 132},   {GLFW_KEY_RIGHT_SHIFT, 132},
                                         {GLFW_KEY_LEFT_CONTROL, 133}, {GLFW_KEY_RIGHT_CONTROL, 133},
                                         {GLFW_KEY_LEFT_ALT, 134},     {GLFW_KEY_RIGHT_ALT, 134}};
    for (auto [glfw, code] : named)
      if (glfwGetKey(window_, glfw) == GLFW_PRESS) set(code);
  }

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace

std::unique_ptr<Context> create_glfw_context(int width, int height, const std::string& title) {
  return std::make_unique<GlfwContext>(width, height, title);
}

}  // namespace lightshop::runtime

namespace lightshop::runtime {
std::unique_ptr<Context> create_fullscreen_context(int monitor, const std::string& title) {
  return std::make_unique<GlfwContext>(0, 0, title, monitor < 0 ? 0 : monitor);
}
}  // namespace lightshop::runtime
