// The GLSL writer's driver, its namer and the sections of a program: header, library snippets,
// dispatchers, globals, functions (write/writer_impl.h says how the writer is divided).
#include "write/writer_impl.h"

namespace lightshop::compiler {
namespace {

// GLSL keywords (all versions, including reserved ones) and built-in function names that a user
// name must not collide with.
const std::set<std::string, std::less<>>& reserved_words() {
  static const std::set<std::string, std::less<>> words = [] {
    const char* list[] = {
        "attribute", "const", "uniform", "varying", "buffer", "shared", "coherent", "volatile", "restrict",
        "readonly", "writeonly", "atomic_uint", "layout", "centroid", "flat", "smooth", "noperspective",
        "patch", "sample", "break", "continue", "do", "for", "while", "switch", "case", "default", "if",
        "else", "subroutine", "in", "out", "inout", "float", "double", "int", "void", "bool", "true", "false",
        "invariant", "precise", "discard", "return", "mat2", "mat3", "mat4", "dmat2", "dmat3", "dmat4",
        "mat2x2", "mat2x3", "mat2x4", "mat3x2", "mat3x3", "mat3x4", "mat4x2", "mat4x3", "mat4x4", "vec2",
        "vec3", "vec4", "ivec2", "ivec3", "ivec4", "bvec2", "bvec3", "bvec4", "dvec2", "dvec3", "dvec4",
        "uint", "uvec2", "uvec3", "uvec4", "lowp", "mediump", "highp", "precision", "struct", "common",
        "partition", "active", "asm", "class", "union", "enum", "typedef", "template", "this", "resource",
        "goto", "inline", "noinline", "public", "static", "extern", "external", "interface", "long", "short",
        "half", "fixed", "unsigned", "superp", "input", "output", "hvec2", "hvec3", "hvec4", "fvec2", "fvec3",
        "fvec4", "sampler3DRect", "filter", "sizeof", "cast", "namespace", "using", "main", "texture",
        "texture2D", "textureLod", "textureGrad", "texelFetch", "textureSize", "textureOffset", "textureProj",
        "dFdx", "dFdy", "fwidth", "sampler2D", "sampler3D", "samplerCube", "sampler2DArray", "isampler2D",
        "usampler2D", "image2D", "fma", "frexp", "ldexp", "modf", "floatBitsToInt", "intBitsToFloat",
        "packUnorm2x16", "unpackUnorm2x16", "packHalf2x16", "unpackHalf2x16", "bitCount", "findLSB",
        "findMSB", "barrier", "emit", "EmitVertex", "interpolateAtCentroid", "LtRay", "mix", "step", "any",
        "all", "not", "equal", "notEqual", "length", "distance", "dot", "cross", "normalize",
        // The rest of GLSL 4.50's and ES 3.00's built-in functions and opaque types: redefining
        // or overloading a built-in is an error in ES, so no user name may take one.
        "atomicAdd", "atomicAnd", "atomicCompSwap", "atomicCounter", "atomicCounterDecrement",
        "atomicCounterIncrement", "atomicExchange", "atomicMax", "atomicMin", "atomicOr", "atomicXor",
        "bitfieldExtract", "bitfieldInsert", "bitfieldReverse", "dFdxCoarse", "dFdxFine", "dFdyCoarse",
        "dFdyFine", "EmitStreamVertex", "EndPrimitive", "EndStreamPrimitive", "floatBitsToUint",
        "fwidthCoarse", "fwidthFine", "groupMemoryBarrier", "imageAtomicAdd", "imageAtomicAnd",
        "imageAtomicCompSwap", "imageAtomicExchange", "imageAtomicMax", "imageAtomicMin", "imageAtomicOr",
        "imageAtomicXor", "imageLoad", "imageSamples", "imageSize", "imageStore", "imulExtended",
        "interpolateAtOffset", "interpolateAtSample", "memoryBarrier", "memoryBarrierAtomicCounter",
        "memoryBarrierBuffer", "memoryBarrierImage", "memoryBarrierShared", "noise1", "noise2", "noise3",
        "noise4", "packDouble2x32", "packSnorm2x16", "packSnorm4x8", "packUnorm4x8", "texelFetchOffset",
        "textureGather", "textureGatherOffset", "textureGatherOffsets", "textureGradOffset",
        "textureLodOffset", "textureProjGrad", "textureProjGradOffset", "textureProjLod",
        "textureProjLodOffset", "textureProjOffset", "textureQueryLevels", "textureQueryLod",
        "textureSamples", "uaddCarry", "uintBitsToFloat", "umulExtended", "unpackDouble2x32",
        "unpackSnorm2x16", "unpackSnorm4x8", "unpackUnorm4x8", "usubBorrow", "texture1D", "texture3D",
        "textureCube", "shadow1D", "shadow2D", "texture2DLod", "texture2DProj", "texture2DProjLod",
        "textureCubeLod", "ftransform", "sampler1D", "sampler2DShadow", "samplerCubeShadow",
        "sampler2DArrayShadow", "sampler2DMS", "samplerBuffer", "sampler2DRect", "sampler1DArray",
        "isampler3D", "usampler3D", "isamplerCube", "isampler2DArray", "usampler2DArray",
        "samplerExternalOES", "image3D", "imageCube", "image2DArray", "iimage2D", "uimage2D", "subroutine",
        "demote", "terminateInvocation"};
    std::set<std::string, std::less<>> s;
    for (const char* w : list) s.insert(w);
    return s;
  }();
  return words;
}

}  // namespace

WriterOutput Writer::run() {
  name_symbols();
  header();
  emit_snippets();
  emit_dispatchers();
  emit_globals();
  emit_loop_state();
  for (int f : program_.function_order) emit_function(f);
  footer();
  WriterOutput out;
  out.text = out_.str();
  out.interface = reflect();
  if (target_ == Target::SpirV) {
    ExplicitLayout layout = assign_explicit_layout(out.text);
    out.text = std::move(layout.text);
    out.interface.spirv_locations = std::move(layout.locations);
    out.interface.spirv_bindings = std::move(layout.bindings);
  }
  return out;
}

bool Writer::safe_name(const std::string& n) {
  if (n.rfind("gl_", 0) == 0 || n.rfind("ls", 0) == 0 || n.find("__") != std::string::npos) return false;
  if (!n.empty() && n.back() == '_') return false;
  return !reserved_words().count(n);
}

void Writer::name_symbols() {
  std::set<std::string> library_names;
  for (const BuiltinOverload& o : program_.library.overloads) library_names.insert(o.name);
  for (SymbolInfo& s : program_.symbols) {
    if (s.kind == SymbolKind::BuiltinConstant || s.kind == SymbolKind::SceneCamera ||
        s.kind == SymbolKind::SceneLightField)
      continue;
    if (s.kind == SymbolKind::Function && s.name == "main" && s.decl == program_.main) {
      s.glsl_name = "ls_main";
      continue;
    }
    if (safe_name(s.name) && !library_names.count(s.name)) {
      s.glsl_name = s.name;
    } else {
      std::string n = s.name;
      for (size_t p = n.find("__"); p != std::string::npos; p = n.find("__", p)) n.replace(p, 2, "_x_");
      if (!n.empty() && n.back() == '_') n += "x";
      s.glsl_name = "lsu_" + n;
    }
  }
}

void Writer::line(const std::string& text) {
  for (int i = 0; i < indent_; ++i) out_ << "  ";
  out_ << text << "\n";
  ++output_line_;
  ++mapped_line_;
}

void Writer::raw(const std::string& text) {
  // Snippet bodies: count their lines so later `#line 0` directives stay right.
  out_ << text;
  if (!text.empty() && text.back() != '\n') out_ << "\n";
  int n = int(std::count(text.begin(), text.end(), '\n')) + ((!text.empty() && text.back() != '\n') ? 1 : 0);
  output_line_ += n;
  mapped_line_ += n;
}

// Points the driver's line numbers at the LightShop source (source string 1).
void Writer::map_to_source(Span span) {
  if (!lines_) return;
  uint32_t l = file_.position(span.begin).line;
  if (in_source_ && mapped_line_ == int(l)) return;
  out_ << "#line " << l << " 1\n";
  ++output_line_;
  mapped_line_ = int(l);
  in_source_ = true;
}

// Back to generated code (source string 0, the real output line numbers).
void Writer::map_to_generated() {
  if (!lines_ || !in_source_) return;
  out_ << "#line " << (output_line_ + 2) << " 0\n";
  ++output_line_;
  mapped_line_ = output_line_ + 1;
  in_source_ = false;
}

void Writer::header() {
  switch (target_) {
    case Target::Glsl330:
      line("#version 330 core");
      break;
    case Target::GlslEs300:
      line("#version 300 es");
      line("precision highp float;");
      line("precision highp int;");
      line("precision highp sampler2DArray;");
      line("precision highp sampler3D;");
      break;
    case Target::Glsl450:
    case Target::SpirV:
      line("#version 450");
      break;
  }
  line("// Generated by lsc " LIGHTSHOP_VERSION " from " + base_name(file_.path()) + ". Do not edit.");
  line("struct LtRay {");
  line("  vec3 pos;");
  line("  vec3 dir;");
  line("};");
}

std::string Writer::base_name(const std::string& path) {
  size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::set<int> Writer::lightfield_ids(bool warp) const {
  std::set<int> ids = warp ? program_.warp_lf_ids : program_.sample_lf_ids;
  bool dynamic = warp ? program_.dynamic_warp_lf : program_.dynamic_sample_lf;
  if (dynamic)
    for (int i = 0; i < program_.num_lightfields; ++i) ids.insert(i);
  return ids;
}

std::vector<Writer::Section> Writer::split_sections(std::string_view body) {
  std::vector<Section> out(1);
  constexpr std::string_view marker = "//! function:";
  while (!body.empty()) {
    size_t eol = body.find('\n');
    std::string_view l = body.substr(0, eol);
    body = eol == std::string_view::npos ? std::string_view() : body.substr(eol + 1);
    if (l.starts_with(marker)) {
      std::string_view name = l.substr(marker.size());
      name.remove_prefix(std::min(name.find_first_not_of(" \t"), name.size()));
      name = name.substr(0, name.find_last_not_of(" \t\r") + 1);
      out.push_back(Section{std::string(name), ""});
      continue;
    }
    out.back().text.append(l).push_back('\n');
  }
  return out;
}

// Adds to `needed` each identifier of `text` that names a section (`sections`): the only
// names the fixed point below asks about, so the rest are not copied.
void Writer::add_section_names(std::string_view text, const std::set<std::string, std::less<>>& sections,
                               std::set<std::string, std::less<>>& needed) {
  size_t i = 0;
  while (i < text.size()) {
    char c = text[i];
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      size_t b = i;
      while (i < text.size() && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '_')) ++i;
      std::string_view name = text.substr(b, i - b);
      if (sections.count(name) && !needed.count(name)) needed.emplace(name);
    } else {
      ++i;
    }
  }
}

void Writer::emit_snippets() {
  // Dependencies first, then the snippet; names sorted for a stable order.
  std::vector<std::string> order;
  std::set<std::string> visiting, done;
  std::function<void(const std::string&)> visit = [&](const std::string& name) {
    if (done.count(name) || visiting.count(name)) return;
    visiting.insert(name);
    if (const stdlib::Snippet* s = stdlib::find_snippet(name)) {
      std::vector<std::string> req = s->requires_;
      std::sort(req.begin(), req.end());
      for (const std::string& r : req) visit(r);
    }
    visiting.erase(name);
    done.insert(name);
    order.push_back(name);
  };
  for (const std::string& name : program_.snippets) visit(name);

  std::vector<Part> parts;
  for (const std::string& name : order) {
    const stdlib::Snippet* s = stdlib::find_snippet(name);
    if (!s) {
      parts.push_back(Part{"// missing library snippet: " + name, {}});
      continue;
    }
    stdlib::SnippetParameters parameters;
    parameters.num_cameras = program_.num_cameras;
    if (!s->per_lightfield) {
      parts.push_back(Part{"// library: " + name, split_sections(stdlib::instantiate(*s, parameters))});
      continue;
    }
    // The snippet of a function that reads one kind of light field serves the light fields of
    // that kind; helpers instantiated per light field serve every light field the program touches.
    std::set<int> ids;
    if (auto holds = program_.library.snippet_holds.find(name);
        holds != program_.library.snippet_holds.end()) {
      ids = lightfield_ids(holds->second == LightFieldUse::Rays);
    } else {
      ids = lightfield_ids(true);
      for (int i : lightfield_ids(false)) ids.insert(i);
    }
    for (int id : ids) {
      parameters.lightfield_id = id;
      parts.push_back(Part{"// library: " + name + " for light field " + std::to_string(id),
                           split_sections(stdlib::instantiate(*s, parameters))});
    }
  }

  // What the program calls, then everything the emitted text names, to a fixed point.
  std::set<std::string, std::less<>> sections, needed;
  for (const Part& part : parts)
    for (const Section& sec : part.sections)
      if (!sec.name.empty()) sections.insert(sec.name);
  for (int b : program_.used_builtins) {
    const BuiltinOverload& o = program_.library.overloads[size_t(b)];
    if (o.lowering != BuiltinLowering::PerLightField) {
      needed.insert(o.glsl);
      continue;
    }
    for (int id : lightfield_ids(o.holds == LightFieldUse::Rays)) needed.insert(o.glsl + std::to_string(id));
  }
  std::vector<std::vector<bool>> emitted(parts.size());
  for (size_t p = 0; p < parts.size(); ++p) emitted[p].assign(parts[p].sections.size(), false);
  bool changed = true;
  while (changed) {
    changed = false;
    for (size_t p = 0; p < parts.size(); ++p)
      for (size_t k = 0; k < parts[p].sections.size(); ++k) {
        const Section& sec = parts[p].sections[k];
        if (emitted[p][k] || !(sec.name.empty() || needed.count(sec.name))) continue;
        emitted[p][k] = true;
        add_section_names(sec.text, sections, needed);
        changed = true;
      }
  }
  for (size_t p = 0; p < parts.size(); ++p) {
    line(parts[p].heading);
    for (size_t k = 0; k < parts[p].sections.size(); ++k)
      if (emitted[p][k]) raw(parts[p].sections[k].text);
  }
}

void Writer::emit_dispatchers() {
  if (program_.dynamic_sample_lf) {
    line("vec4 ls_sample_lf_dyn(int id, LtRay ray) {");
    for (int i : lightfield_ids(false))
      line("  if (id == " + std::to_string(i) + ") return ls_sample_lf_" + std::to_string(i) + "(ray);");
    line("  return vec4(0.0);");
    line("}");
  }
  if (program_.dynamic_warp_lf) {
    line("LtRay ls_warp_lookup_dyn(int id, LtRay ray) {");
    for (int i : lightfield_ids(true))
      line("  if (id == " + std::to_string(i) + ") return ls_warp_lookup_" + std::to_string(i) + "(ray);");
    line("  return LtRay(vec3(0.0), vec3(0.0));");
    line("}");
  }
}

void Writer::emit_globals() {
  // Walk the module's global declarations in source order.
  for (const TopLevel& item : module_.items) {
    if (item.kind != TopLevel::Global) continue;
    const GlobalDecl& g = *item.global;
    const Stmt* decl = g.declaration;
    if (!decl) continue;
    for (const Declarator& d : decl->declarators) {
      if (d.symbol < 0) continue;
      const SymbolInfo& s = program_.symbols[size_t(d.symbol)];
      map_to_source(d.name_span);
      if (g.kind == GlobalKind::Uniform) {
        const Type* element = s.type->kind == TypeKind::Array ? s.type->element : s.type;
        if (target_ == Target::SpirV && element->scalar == TypeKind::Bool) {
          // SPIR-V has no externally visible booleans: the host sets an int (0 or 1) under a
          // library name, and main() copies it into the program's bool before anything runs.
          std::string glsl_int = element->is_vector() ? "ivec" + std::to_string(element->size) : "int";
          std::string carrier = "ls_bool_" + s.glsl_name;
          std::string suffix =
              s.type->kind == TypeKind::Array ? "[" + std::to_string(s.type->size) + "]" : "";
          line("uniform " + glsl_int + " " + carrier + suffix + ";");
          line(declaration(s.type, s.glsl_name) + ";");
          std::string convert = element->glsl + "(" + carrier;
          bool_uniforms_.push_back(s.type->kind == TypeKind::Array
                                       ? "for (int i = 0; i < " + std::to_string(s.type->size) + "; ++i) " +
                                             s.glsl_name + "[i] = " + convert + "[i]);"
                                       : s.glsl_name + " = " + convert + ");");
          continue;
        }
        // Defaults are set by the runtime (ES 3.00 has no uniform initialisers).
        line("uniform " + declaration(s.type, s.glsl_name) + ";");
      } else {
        bool constant =
            d.init && d.init->checked.is_constant && (g.kind == GlobalKind::Constant || decl->is_const);
        std::string text = (constant ? "const " : "") + declaration(s.type, s.glsl_name);
        if (d.init) text += " = " + expr(d.init);
        line(text + ";");
      }
    }
  }
}

std::string Writer::declaration(const Type* t, const std::string& name) {
  if (t->kind == TypeKind::Array) return t->element->glsl + " " + name + "[" + std::to_string(t->size) + "]";
  return t->glsl + " " + name;
}

void Writer::emit_function(int f) {
  const SymbolInfo& s = program_.symbols[size_t(f)];
  const FunctionDecl& d = *s.decl;
  map_to_source(d.span);
  std::string sig = s.type->glsl + " " + s.glsl_name + "(";
  for (size_t i = 0; i < d.params.size(); ++i) {
    if (i) sig += ", ";
    const Param& p = d.params[i];
    if (p.qualifier == ParamQualifier::Out)
      sig += "out ";
    else if (p.qualifier == ParamQualifier::InOut)
      sig += "inout ";
    std::string pname =
        p.symbol >= 0 ? program_.symbols[size_t(p.symbol)].glsl_name : "ls_unused" + std::to_string(i);
    sig += declaration(s.param_types[i], pname);
  }
  line(sig + ") {");
  ++indent_;
  for (const Stmt* st : d.body->body) stmt(st);
  --indent_;
  map_to_source(Span{d.body->span.file, d.body->span.end > 0 ? d.body->span.end - 1 : 0, d.body->span.end});
  line("}");
}

void Writer::footer() {
  map_to_generated();
  line("layout(location = 0) out vec4 ls_fragColor;");
  // Window coordinates of the output's lower-left corner: a host engine's viewport need not
  // start at the window's origin (docs/glsl-interface.md, "Host engines").
  line("uniform vec2 ls_viewport_origin;");
  if (loop_count_ > 0)
    line(std::string("layout(location = 1) out ") + (target_ == Target::GlslEs300 ? "highp " : "") +
         "int ls_loop_status_out;");
  line("void main() {");
  for (const std::string& copy : bool_uniforms_) line("  " + copy);
  line("  ls_fragColor = ls_main(gl_FragCoord.xy - ls_viewport_origin);");
  if (loop_count_ > 0) line("  ls_loop_status_out = ls_loop_status;");
  line("}");
}

WriterOutput write_glsl(const Module& module, CheckedProgram& program, const SourceFile& file, Target target,
                        bool line_directives) {
  return Writer(module, program, file, target, line_directives).run();
}

}  // namespace lightshop::compiler
