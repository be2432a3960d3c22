#include "lightshop/runtime/context.h"

#include "lightshop/runtime/error.h"

namespace lightshop::runtime {

const Context*& Context::last_current() {
  // Per thread, as GL's current context is: the live window draws its panels on one thread and
  // renders on another.
  static thread_local const Context* current = nullptr;
  return current;
}

// Defined in context_egl.cpp, context_osmesa.cpp and context_glfw.cpp, which keep each platform's
// headers (and osmesa.h's GL/gl.h) away from glcorearb.h.
std::unique_ptr<Context> create_egl_context(const GpuChoice& choice);
std::unique_ptr<Context> create_osmesa_context();
std::unique_ptr<Context> create_glfw_context(int width, int height, const std::string& title);

std::optional<Backend> parse_backend(std::string_view name) {
  if (name == "egl") return Backend::Egl;
  if (name == "osmesa") return Backend::OsMesa;
  if (name == "window" || name == "glfw") return Backend::Window;
  return std::nullopt;
}

std::string_view backend_name(Backend backend) {
  switch (backend) {
    case Backend::Egl:
      return "egl";
    case Backend::OsMesa:
      return "osmesa";
    default:
      return "window";
  }
}

void Context::load(GetProcAddress get) {
  std::string missing = gl_.load(get);
  if (!missing.empty())
    throw Error(codes::context,
                std::string(backend_name(backend_)) + ": the GL entry point " + missing + " is missing");
}

std::string Context::description() const {
  auto str = [&](GLenum name) {
    const GLubyte* s = gl_.GetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  return str(GL_RENDERER) + " / " + str(GL_VERSION) + " / " + str(GL_VENDOR) +
         (device_.empty() ? "" : "; " + device_);
}

namespace {
class HostContext final : public Context {
 public:
  explicit HostContext(GetProcAddress get) : Context(Backend::Window) {
    set_device("the host's context");
    load(get);
  }
  void make_current() override {}  // the host keeps its context current
};
}  // namespace

std::unique_ptr<Context> wrap_current_context(GetProcAddress get) {
  return std::make_unique<HostContext>(get);
}

std::unique_ptr<Context> create_context(Backend backend, int width, int height, const std::string& title,
                                        const std::optional<GpuChoice>& gpu) {
  switch (backend) {
    case Backend::Egl:
      return create_egl_context(gpu ? *gpu : gpu_from_environment());
    case Backend::OsMesa:
      return create_osmesa_context();
    default:
      return create_glfw_context(width, height, title);
  }
}

}  // namespace lightshop::runtime
