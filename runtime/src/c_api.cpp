// The paper's C calls (include/lightshop/runtime/lightshop.h) over the C++ runtime: a scene built
// call by call, one renderer on the host's context.
#include <algorithm>
#include <array>
#include <exception>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lightshop/runtime/accumulate.h"
#include "lightshop/runtime/context.h"
#include "lightshop/runtime/error.h"
#include "lightshop/runtime/lightshop.h"
#include "lightshop/runtime/renderer.h"
#include "loop_status.h"

namespace {

using namespace lightshop;

struct State {
  std::unique_ptr<runtime::Context> context;
  std::unique_ptr<runtime::Renderer> renderer;
  scene::Scene scene;
  bool scene_dirty = true;
  std::string error;
  // LiGetWarnings: the warnings of the last LiProgram or LiUniform, rendered.
  std::string warnings;
  // LiDepthWrite: whether to, and each camera's last inverse_view_projection (column-major).
  bool depth_write = false;
  std::map<int, std::array<float, 16>> inverse_view_projections;
};

State& state() {
  static State s;
  return s;
}

int fail(std::string message) {
  state().error = std::move(message);
  return -1;
}

// The warnings among `diagnostics` (and `more`), in the compiler's format, as LiGetWarnings
// returns them.
void keep_warnings(const lightshop::DiagnosticList& diagnostics,
                   const lightshop::DiagnosticList* more = nullptr) {
  std::vector<lightshop::Diagnostic> warnings;
  for (const lightshop::DiagnosticList* list : {&diagnostics, more})
    if (list)
      for (const lightshop::Diagnostic& d : list->all())
        if (d.severity == lightshop::Severity::Warning) warnings.push_back(d);
  state().warnings =
      warnings.empty() ? std::string() : lightshop::render_human(warnings, state().renderer->sources());
}

bool ready() {
  if (state().renderer) return true;
  state().error = "LiInit has not been called";
  return false;
}

// The host's view-projection (column-major) from its inverse, as LiAttributeCam was given it.
std::optional<std::array<float, 16>> host_view_projection(const std::array<float, 16>& inverse) {
  scene::Mat4 m{};  // row-major
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) m[row * 4 + col] = inverse[col * 4 + row];
  std::optional<scene::Mat4> vp = scene::inverse(m);
  if (!vp) return std::nullopt;
  std::array<float, 16> out{};
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) out[col * 4 + row] = static_cast<float>((*vp)[row * 4 + col]);
  return out;
}

}  // namespace

extern "C" {

int LiInit(LiGetProcAddress get_proc_address) {
  try {
    State& s = state();
    s.renderer.reset();
    s.context = runtime::wrap_current_context(reinterpret_cast<runtime::GetProcAddress>(get_proc_address));
    s.renderer = std::make_unique<runtime::Renderer>(*s.context);
    // LiDraw draws into the host's framebuffer: loops report through a storage buffer where the
    // context has them (OpenGL 4.3), else they are bounded but not reported.
    if (runtime::LoopStatusBuffer::supported(s.context->gl()))
      s.renderer->set_loop_status_output(compiler::LoopStatusOutput::StorageBuffer);
    s.scene = scene::Scene{};
    s.scene_dirty = true;
    s.warnings.clear();
    s.depth_write = false;
    s.inverse_view_projections.clear();
    return 0;
  } catch (const std::exception& e) {
    return fail(e.what());
  }
}

void LiShutdown(void) {
  State& s = state();
  s.renderer.reset();
  s.context.reset();
  s.scene = scene::Scene{};
  s.warnings.clear();
  s.depth_write = false;
  s.inverse_view_projections.clear();
}

int LiCamera(void) {
  if (!ready()) return -1;
  scene::Camera c;
  c.id = static_cast<int>(state().scene.cameras.size());
  state().scene.cameras.push_back(c);
  state().scene_dirty = true;
  return c.id;
}

int LiAttributeCam(int camera, const char* attribute, const float* v, int count) {
  if (!ready()) return -1;
  State& s = state();
  if (camera < 0 || camera >= static_cast<int>(s.scene.cameras.size()))
    return fail("no camera " + std::to_string(camera));
  if (!v || count < 1 || count > 16) return fail("camera attribute needs 1 to 16 values");
  const std::vector<double> values(v, v + count);
  std::string error =
      scene::set_camera_attribute(s.scene.cameras[camera], attribute ? attribute : "", values);
  if (!error.empty()) return fail(error);
  if (std::string_view(attribute) == "inverse_view_projection") {
    std::array<float, 16>& m = s.inverse_view_projections[camera];
    std::copy(v, v + 16, m.begin());
  }
  s.scene_dirty = true;
  return 0;
}

int LiLightField(const char* path) {
  if (!ready()) return -1;
  if (!path || !*path) return fail("LiLightField needs a path");
  scene::LightFieldRef lf;
  lf.id = static_cast<int>(state().scene.lightfields.size());
  lf.path_text = path;
  lf.path = std::filesystem::absolute(path);
  state().scene.lightfields.push_back(lf);
  state().scene_dirty = true;
  return lf.id;
}

int LiAttributeLF(int lightfield, const char* attribute, const float* v, int count) {
  if (!ready()) return -1;
  State& s = state();
  if (lightfield < 0 || lightfield >= static_cast<int>(s.scene.lightfields.size()))
    return fail("no light field " + std::to_string(lightfield));
  if (!v || count < 1 || count > 16) return fail("light-field attribute needs 1 to 16 values");
  const std::vector<double> values(v, v + count);
  std::string error =
      scene::set_lightfield_attribute(s.scene.lightfields[lightfield], attribute ? attribute : "", values);
  if (!error.empty()) return fail(error);
  s.scene_dirty = true;
  return 0;
}

int LiProgram(const char* source) {
  if (!ready()) return -1;
  State& s = state();
  try {
    // Everything set so far, drawn or not: a program loaded after a draw sees the attributes set
    // since, like the first one.
    s.renderer->set_scene(s.scene);
    s.scene_dirty = false;
    s.warnings.clear();
    lightshop::DiagnosticList diagnostics;
    if (!s.renderer->set_program_source("<program>", source ? source : "", diagnostics))
      return fail(lightshop::render_human(diagnostics.all(), s.renderer->sources()));
    // The compiler's warnings (W0001 …) and the binding's, as lsrender prints them.
    keep_warnings(diagnostics, &s.renderer->warnings());
    return 0;
  } catch (const std::exception& e) {
    return fail(e.what());
  }
}

int LiUniform(const char* name, const float* v, int count) {
  if (!ready()) return -1;
  state().warnings.clear();
  if (!name || !v || count < 1 || count > 16) return fail("LiUniform needs a name and 1 to 16 values");
  // Checked as `lsrender --set` checks: an LtInt set to 1.5 is refused, not truncated.
  lightshop::DiagnosticList diagnostics;
  if (!state().renderer->set_uniform_values(name, std::vector<double>(v, v + count), diagnostics))
    return fail(lightshop::render_human(diagnostics.all(), state().renderer->sources()));
  // A uniform the program never reads is set, with R0101's warning, as --set warns.
  keep_warnings(diagnostics);
  return 0;
}

int LiSetTime(float seconds) {
  if (!ready()) return -1;
  // LiTime() and the scene's tracks (docs/animation.md), as lsrender --time evaluates them.
  lightshop::DiagnosticList diagnostics;
  if (!state().renderer->set_time(seconds, diagnostics))
    return fail(lightshop::render_human(diagnostics.all(), state().renderer->sources()));
  return 0;
}

int LiSetFrame(int index, int count) {
  if (!ready()) return -1;
  if (std::string why = lightshop::runtime::frame_count_error(count); !why.empty())
    return fail(std::string("error[") + lightshop::runtime::codes::frame_count + "]: " + why);
  if (index < 0 || index >= count)
    return fail(std::string("error[") + lightshop::runtime::codes::frame_count +
                "]: the frame index must be between 0 and " + std::to_string(count - 1) + " (got " +
                std::to_string(index) + ")");
  state().renderer->frame().frame_index = index;
  state().renderer->frame().frame_count = count;
  return 0;
}

int LiDraw(int x, int y, int width, int height, float depth) {
  if (!ready()) return -1;
  State& s = state();
  try {
    // Attributes change every frame in a game. Cameras and transforms are uniforms; a changed
    // sampling or wrap, or a transform leaving the identity, links the program again.
    if (s.scene_dirty) {
      lightshop::DiagnosticList diagnostics;
      if (!s.renderer->update_scene(s.scene, diagnostics) ||
          !s.renderer->set_time(s.renderer->frame().time, diagnostics))
        return fail(lightshop::render_human(diagnostics.all(), s.renderer->sources()));
      s.scene_dirty = false;
    }
    std::optional<std::array<float, 16>> view_projection;
    if (s.depth_write) {
      const int camera = s.renderer->view_camera();
      auto inverse = s.inverse_view_projections.find(camera);
      if (inverse == s.inverse_view_projections.end())
        return fail("LiDepthWrite: camera " + std::to_string(camera) +
                    " has no inverse_view_projection, so the host's projection is unknown");
      view_projection = host_view_projection(inverse->second);
      if (!view_projection)
        return fail("LiDepthWrite: camera " + std::to_string(camera) +
                    "'s inverse_view_projection cannot be inverted");
    }
    lightshop::DiagnosticList diagnostics;
    if (!s.renderer->set_depth_output(view_projection, diagnostics))
      return fail(lightshop::render_human(diagnostics.all(), s.renderer->sources()));
    s.renderer->draw_into_current_framebuffer(x, y, width, height, depth);
    return 0;
  } catch (const std::exception& e) {
    return fail(e.what());
  }
}

int LiDepthWrite(int enable) {
  if (!ready()) return -1;
  state().depth_write = enable != 0;
  return 0;
}

const char* LiGetError(void) {
  return state().error.c_str();
}

const char* LiGetWarnings(void) {
  return state().warnings.c_str();
}

}  // extern "C"
