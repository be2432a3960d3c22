// Scene objects: their names in the outermost scope, and the camera and light-field ids given
// to library parameters tagged `camera` or `lightfield`.
#include <algorithm>

#include "../diagnostic_codes.h"
#include "checker_impl.h"

namespace lightshop::compiler {
namespace {

// The library function that reads light fields holding `use` (library.def `holds`).
std::string reader_of(const Library& library, LightFieldUse use) {
  for (const BuiltinOverload& o : library.overloads)
    if (o.holds == use) return o.name;
  return "?";
}

}  // namespace

void Checker::declare_scene_and_library() {
  // Library constants and scene objects live in the outermost scope.
  for (const BuiltinConstant& c : program_->library.constants) {
    SymbolInfo s;
    s.name = c.name;
    s.kind = SymbolKind::BuiltinConstant;
    s.type = c.type;
    s.read_only = true;
    s.has_value = true;
    s.value = c.value;
    scopes_.front().emplace(c.name, add_symbol(s));
  }
  if (options_.scene) {
    for (const SceneObject& o : options_.scene->objects) {
      if (scopes_.front().count(o.name)) continue;
      SymbolInfo s;
      s.name = o.name;
      s.kind = o.kind == SceneObjectKind::Camera ? SymbolKind::SceneCamera : SymbolKind::SceneLightField;
      s.type = program_->types.integer();
      s.read_only = true;
      s.has_value = true;
      s.value = o.id;
      s.scene_id = o.id;
      if (o.declared_at) s.declared_at = *o.declared_at;
      scopes_.front().emplace(o.name, add_symbol(s));
    }
  }
}

void Checker::finish_scene_counts() {
  CheckedProgram& p = *program_;
  if (options_.scene) {
    p.num_cameras = std::max(1, options_.scene->camera_count);
    p.num_lightfields = options_.scene->lightfield_count;
  } else {
    int max_camera = 0;
    for (int c : p.camera_ids) max_camera = std::max(max_camera, c + 1);
    p.num_cameras = std::max(1, max_camera);
    int max_lf = 0;
    for (int c : p.sample_lf_ids) max_lf = std::max(max_lf, c + 1);
    for (int c : p.warp_lf_ids) max_lf = std::max(max_lf, c + 1);
    p.num_lightfields = std::max(1, max_lf);
  }
}

void Checker::check_scene_argument(Expr* call, const BuiltinOverload& o, size_t i) {
  const BuiltinParam& p = o.params[i];
  if (p.tag == ParamTag::None) return;
  Expr* arg = call->operands[i];
  bool camera = p.tag == ParamTag::Camera;
  bool is_warp = o.holds == LightFieldUse::Rays;
  if (!arg->checked.has_value) {
    if (camera)
      program_->dynamic_camera = true;
    else if (is_warp)
      program_->dynamic_warp_lf = true;
    else
      program_->dynamic_sample_lf = true;
    if (o.holds == LightFieldUse::Depth) program_->dynamic_depth_lf = true;
    return;
  }
  int id = int(arg->checked.constant_value);
  const char* what = camera ? "camera" : "light field";
  // A scene name of the wrong kind is the likeliest slip: say so.
  if (arg->kind == ExprKind::Name && arg->checked.symbol >= 0) {
    const SymbolInfo& s = sym(arg->checked.symbol);
    bool is_camera = s.kind == SymbolKind::SceneCamera, is_lf = s.kind == SymbolKind::SceneLightField;
    if ((camera && is_lf) || (!camera && is_camera)) {
      Diagnostic* d = error(codes::kWrongSceneKind, arg->span,
                            q(s.name) + " is a " + (is_camera ? "camera" : "light field") + ", but " +
                                q(o.name) + " expects a " + what + " here");
      if (s.declared_at.end > 0) note(d, s.declared_at, "the scene declares it here");
      return;
    }
  }
  int count =
      options_.scene ? (camera ? options_.scene->camera_count : options_.scene->lightfield_count) : -1;
  if (id < 0 || (count >= 0 && id >= count)) {
    Diagnostic* d = error(
        codes::kNoSuchSceneObject, arg->span,
        std::string(what) + " id " + std::to_string(id) + " does not exist" +
            (count >= 0 ? "; the scene has " + std::to_string(count) + " " + what + (count == 1 ? "" : "s")
                        : ": ids start at 0"));
    if (options_.scene && count > 0) {
      std::string names;
      for (const SceneObject& so : options_.scene->objects)
        if ((so.kind == SceneObjectKind::Camera) == camera)
          names += (names.empty() ? "" : ", ") + q(so.name) + " = " + std::to_string(so.id);
      help(d, std::string("the scene's ") + what + "s: " + names);
    }
    return;
  }
  if (options_.scene && !camera) {
    for (const SceneObject& so : options_.scene->objects) {
      if (so.kind != SceneObjectKind::LightField || so.id != id) continue;
      if (is_warp && so.content == LightFieldContent::Color) {
        Diagnostic* d = error(codes::kWrongSceneKind, arg->span,
                              "light field " + q(so.name) + " holds colours, but " + q(o.name) +
                                  " needs a ray table (made by `lsfield warp`)");
        if (so.declared_at) note(d, *so.declared_at, "the scene declares it here");
        return;
      }
      if (!is_warp && so.content == LightFieldContent::RayTable) {
        Diagnostic* d = error(codes::kWrongSceneKind, arg->span,
                              "light field " + q(so.name) + " is a ray table; sample it with " +
                                  q(reader_of(program_->library, LightFieldUse::Rays)));
        if (so.declared_at) note(d, *so.declared_at, "the scene declares it here");
        return;
      }
    }
  }
  if (camera)
    program_->camera_ids.insert(id);
  else if (is_warp)
    program_->warp_lf_ids.insert(id);
  else
    program_->sample_lf_ids.insert(id);
  if (o.holds == LightFieldUse::Depth) program_->depth_lf_ids.insert(id);
}

}  // namespace lightshop::compiler
