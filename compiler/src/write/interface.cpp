// The program interface a runtime binds: uniforms with their defaults and the scene objects,
// light fields and built-ins the program uses. Made from the checked program and the namer
// alone: nothing here depends on printing.
#include "../glsl_writer.h"
#include "../loop_shape.h"

namespace lightshop::compiler {
namespace {

// Loop statements in the order the writer emits them: functions in emission order, each loop
// before the loops inside it.
void collect_loops(const Stmt* s, std::vector<Span>& loops) {
  if (!s) return;
  if (is_loop(s)) loops.push_back(s->span);
  for (const Stmt* c : s->body) collect_loops(c, loops);
  for (const Stmt* c : {s->init, s->then_branch, s->else_branch}) collect_loops(c, loops);
}

}  // namespace

ProgramInterface program_interface(const CheckedProgram& program, const GlslNames& names,
                                   const CompileOptions& options) {
  ProgramInterface iface;
  for (int i : program.global_order) {
    const SymbolInfo& s = program.symbols[size_t(i)];
    if (s.kind != SymbolKind::Uniform || s.type->is_error()) continue;
    UniformInfo u;
    u.name = s.name;
    u.glsl_name = names[i];
    u.type = s.type->name;
    u.components = s.type->components();
    u.is_integer = s.type->base() == TypeKind::Int;
    u.is_bool = s.type->base() == TypeKind::Bool;
    u.default_value = s.default_value;
    u.metadata = s.metadata;
    u.is_color = s.is_color;
    u.declared_at = s.declared_at;
    u.read = s.named;
    iface.uniforms.push_back(u);
  }
  if (program.dynamic_camera)
    for (int i = 0; i < program.num_cameras; ++i) iface.cameras_used.push_back(i);
  else
    iface.cameras_used.assign(program.camera_ids.begin(), program.camera_ids.end());
  std::set<int> lfs = lightfield_ids(program, false);
  for (int i : lightfield_ids(program, true)) lfs.insert(i);
  iface.lightfields_used.assign(lfs.begin(), lfs.end());
  std::set<int> depth = lightfield_ids(program, LightFieldUse::Depth);
  iface.lightfields_depth.assign(depth.begin(), depth.end());
  for (int id : lfs)
    if (auto layout = options.lightfield_layouts.find(id); layout != options.lightfield_layouts.end())
      iface.lightfield_layouts.emplace(id, layout->second);
  iface.num_cameras = program.num_cameras;
  for (int b : program.used_builtins) {
    switch (program.library.overloads[size_t(b)].uses) {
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
      case FrameInput::Frame:
        iface.uses_frame = true;
        break;
      case FrameInput::None:
        break;
    }
  }
  for (int f : program.function_order) collect_loops(program.symbols[size_t(f)].decl->body, iface.loops);
  iface.loop_status = options.loop_status;
  return iface;
}

}  // namespace lightshop::compiler
