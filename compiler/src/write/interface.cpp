// The program interface a runtime binds: uniforms with their defaults and the scene objects,
// light fields and built-ins the written program uses.
#include "writer_impl.h"

namespace lightshop::compiler {

ProgramInterface Writer::reflect() {
  ProgramInterface iface;
  for (int i : program_.global_order) {
    const SymbolInfo& s = program_.symbols[size_t(i)];
    if (s.kind != SymbolKind::Uniform || s.type->is_error()) continue;
    UniformInfo u;
    u.name = s.name;
    u.glsl_name = s.glsl_name;
    u.type = s.type->name;
    u.components = s.type->components();
    u.is_integer = s.type->base() == TypeKind::Int;
    u.is_bool = s.type->base() == TypeKind::Bool;
    u.default_value = s.default_value;
    u.metadata = s.metadata;
    u.is_color = s.is_color;
    u.declared_at = s.declared_at;
    iface.uniforms.push_back(u);
  }
  if (program_.dynamic_camera)
    for (int i = 0; i < program_.num_cameras; ++i) iface.cameras_used.push_back(i);
  else
    iface.cameras_used.assign(program_.camera_ids.begin(), program_.camera_ids.end());
  std::set<int> lfs = lightfield_ids(false);
  for (int i : lightfield_ids(true)) lfs.insert(i);
  iface.lightfields_used.assign(lfs.begin(), lfs.end());
  iface.num_cameras = program_.num_cameras;
  for (int b : program_.used_builtins) {
    switch (program_.library.overloads[size_t(b)].uses) {
      case FrameInput::Time:
        iface.uses_time = true;
        break;
      case FrameInput::Resolution:
        iface.uses_resolution = true;
        break;
      case FrameInput::Mouse:
        iface.uses_mouse = true;
        break;
      case FrameInput::Keys:
        iface.uses_keys = true;
        break;
      case FrameInput::None:
        break;
    }
  }
  iface.loops = loops_emitted_;
  return iface;
}

}  // namespace lightshop::compiler
