// OSMesa: Mesa's off-screen renderer, the fallback where EGL is unavailable. It needs a colour
// buffer to make a context current; rendering itself goes to FBOs, so a 1×1 buffer suffices.
#include <cstdint>

#include "lightshop/runtime/context.h"
#include "lightshop/runtime/error.h"
#include "osmesa_api.h"

namespace lightshop::runtime {
namespace {

class OsMesaContext final : public Context {
 public:
  OsMesaContext() : Context(Backend::OsMesa) {
    set_device("OSMesa");
    context_ = osmesa::create_core_context();
    if (!context_) throw Error(codes::context, "osmesa: OSMesaCreateContextAttribs(OpenGL 4.5 core) failed");
    make_current();
    load([](const char* name) -> GlProc { return osmesa::get_proc_address(name); });
  }
  ~OsMesaContext() override {
    if (last_current() == this) last_current() = nullptr;
    if (context_) osmesa::destroy_context(context_);
  }
  void make_current() override {
    // OSMesa skips binding a context it believes current, even when an EGL context was made
    // current (and released) since: unbinding first makes it bind its dispatch again.
    if (last_current() != this) osmesa::make_current(nullptr, nullptr, 0, 0);
    if (!osmesa::make_current(context_, buffer_, 1, 1))
      throw Error(codes::context, "osmesa: OSMesaMakeCurrent failed");
    last_current() = this;
  }

 private:
  void* context_ = nullptr;
  std::uint32_t buffer_[1] = {0};
};

}  // namespace

std::unique_ptr<Context> create_osmesa_context() {
  return std::make_unique<OsMesaContext>();
}

}  // namespace lightshop::runtime
