// Prints a checked program as GLSL. Deterministic by construction: everything is emitted in
// source order or in sorted order (snippets by name, light fields by id), never in hash order.
//
// Parenthesisation rule: every binary, conditional and assignment expression that is an operand
// of another operator is wrapped in parentheses; nothing else is. The output therefore never
// depends on GLSL's precedence table matching ours.
//
// Every implicit conversion the checker allowed is made explicit (`float(i)`, `vec3(s)`), since
// GLSL ES 3.00 has none and exact types keep GLSL's own overload resolution out of the picture.
#include "glsl_writer.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <set>
#include <span>
#include <sstream>

#include "lightshop/stdlib/snippets.h"
#include "ray_hoisting.h"
#include "spirv_layout.h"

namespace lightshop::compiler {
namespace {

// GLSL keywords (all versions, including reserved ones) and built-in function names that a user
// name must not collide with.
const std::set<std::string, std::less<>>& reserved_words() {
  static const std::set<std::string, std::less<>> words = [] {
    const char* list[] = {
        "attribute", "const", "uniform", "varying", "buffer", "shared", "coherent", "volatile", "restrict", "readonly",
        "writeonly", "atomic_uint", "layout", "centroid", "flat", "smooth", "noperspective", "patch", "sample", "break",
        "continue", "do", "for", "while", "switch", "case", "default", "if", "else", "subroutine", "in", "out", "inout",
        "float", "double", "int", "void", "bool", "true", "false", "invariant", "precise", "discard", "return", "mat2",
        "mat3", "mat4", "dmat2", "dmat3", "dmat4", "mat2x2", "mat2x3", "mat2x4", "mat3x2", "mat3x3", "mat3x4", "mat4x2",
        "mat4x3", "mat4x4", "vec2", "vec3", "vec4", "ivec2", "ivec3", "ivec4", "bvec2", "bvec3", "bvec4", "dvec2", "dvec3",
        "dvec4", "uint", "uvec2", "uvec3", "uvec4", "lowp", "mediump", "highp", "precision", "struct", "common",
        "partition", "active", "asm", "class", "union", "enum", "typedef", "template", "this", "resource", "goto",
        "inline", "noinline", "public", "static", "extern", "external", "interface", "long", "short", "half", "fixed",
        "unsigned", "superp", "input", "output", "hvec2", "hvec3", "hvec4", "fvec2", "fvec3", "fvec4", "sampler3DRect",
        "filter", "sizeof", "cast", "namespace", "using", "main", "texture", "texture2D", "textureLod", "textureGrad",
        "texelFetch", "textureSize", "textureOffset", "textureProj", "dFdx", "dFdy", "fwidth", "sampler2D", "sampler3D",
        "samplerCube", "sampler2DArray", "isampler2D", "usampler2D", "image2D", "fma", "frexp", "ldexp", "modf",
        "floatBitsToInt", "intBitsToFloat", "packUnorm2x16", "unpackUnorm2x16", "packHalf2x16", "unpackHalf2x16",
        "bitCount", "findLSB", "findMSB", "barrier", "emit", "EmitVertex", "interpolateAtCentroid", "LtRay",
        "mix", "step", "any", "all", "not", "equal", "notEqual", "length", "distance", "dot", "cross", "normalize",
        // The rest of GLSL 4.50's and ES 3.00's built-in functions and opaque types: redefining
        // or overloading a built-in is an error in ES, so no user name may take one.
        "atomicAdd", "atomicAnd", "atomicCompSwap", "atomicCounter", "atomicCounterDecrement",
        "atomicCounterIncrement", "atomicExchange", "atomicMax", "atomicMin", "atomicOr", "atomicXor",
        "bitfieldExtract", "bitfieldInsert", "bitfieldReverse", "dFdxCoarse", "dFdxFine", "dFdyCoarse",
        "dFdyFine", "EmitStreamVertex", "EndPrimitive", "EndStreamPrimitive", "floatBitsToUint", "fwidthCoarse",
        "fwidthFine", "groupMemoryBarrier", "imageAtomicAdd", "imageAtomicAnd", "imageAtomicCompSwap",
        "imageAtomicExchange", "imageAtomicMax", "imageAtomicMin", "imageAtomicOr", "imageAtomicXor", "imageLoad",
        "imageSamples", "imageSize", "imageStore", "imulExtended", "interpolateAtOffset", "interpolateAtSample",
        "memoryBarrier", "memoryBarrierAtomicCounter", "memoryBarrierBuffer", "memoryBarrierImage",
        "memoryBarrierShared", "noise1", "noise2", "noise3", "noise4", "packDouble2x32", "packSnorm2x16",
        "packSnorm4x8", "packUnorm4x8", "texelFetchOffset", "textureGather", "textureGatherOffset",
        "textureGatherOffsets", "textureGradOffset", "textureLodOffset", "textureProjGrad", "textureProjGradOffset",
        "textureProjLod", "textureProjLodOffset", "textureProjOffset", "textureQueryLevels", "textureQueryLod",
        "textureSamples", "uaddCarry", "uintBitsToFloat", "umulExtended", "unpackDouble2x32", "unpackSnorm2x16",
        "unpackSnorm4x8", "unpackUnorm4x8", "usubBorrow", "texture1D", "texture3D", "textureCube", "shadow1D",
        "shadow2D", "texture2DLod", "texture2DProj", "texture2DProjLod", "textureCubeLod", "ftransform",
        "sampler1D", "sampler2DShadow", "samplerCubeShadow", "sampler2DArrayShadow", "sampler2DMS",
        "samplerBuffer", "sampler2DRect", "sampler1DArray", "isampler3D", "usampler3D", "isamplerCube",
        "isampler2DArray", "usampler2DArray", "samplerExternalOES", "image3D", "imageCube", "image2DArray",
        "iimage2D", "uimage2D", "subroutine", "demote", "terminateInvocation"};
    std::set<std::string, std::less<>> s;
    for (const char* w : list) s.insert(w);
    return s;
  }();
  return words;
}

class Writer {
 public:
  Writer(const Module& module, CheckedProgram& program, const SourceFile& file, Target target, bool lines)
      : module_(module), program_(program), file_(file), target_(target), lines_(lines) {}

  WriterOutput run() {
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

 private:
  // ---------------------------------------------------------------- naming
  static bool safe_name(const std::string& n) {
    if (n.rfind("gl_", 0) == 0 || n.rfind("ls", 0) == 0 || n.find("__") != std::string::npos) return false;
    if (!n.empty() && n.back() == '_') return false;
    return !reserved_words().count(n);
  }

  void name_symbols() {
    std::set<std::string> library_names;
    for (const BuiltinOverload& o : program_.library.overloads) library_names.insert(o.name);
    for (SymbolInfo& s : program_.symbols) {
      if (s.kind == SymbolKind::BuiltinConstant || s.kind == SymbolKind::SceneCamera || s.kind == SymbolKind::SceneLightField) continue;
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

  // ---------------------------------------------------------------- text helpers
  void line(const std::string& text) {
    for (int i = 0; i < indent_; ++i) out_ << "  ";
    out_ << text << "\n";
    ++output_line_;
    ++mapped_line_;
  }
  void raw(const std::string& text) {
    // Snippet bodies: count their lines so later `#line 0` directives stay right.
    out_ << text;
    if (!text.empty() && text.back() != '\n') out_ << "\n";
    int n = int(std::count(text.begin(), text.end(), '\n')) + ((!text.empty() && text.back() != '\n') ? 1 : 0);
    output_line_ += n;
    mapped_line_ += n;
  }

  // Points the driver's line numbers at the LightShop source (source string 1).
  void map_to_source(Span span) {
    if (!lines_) return;
    uint32_t l = file_.position(span.begin).line;
    if (in_source_ && mapped_line_ == int(l)) return;
    out_ << "#line " << l << " 1\n";
    ++output_line_;
    mapped_line_ = int(l);
    in_source_ = true;
  }
  // Back to generated code (source string 0, the real output line numbers).
  void map_to_generated() {
    if (!lines_ || !in_source_) return;
    out_ << "#line " << (output_line_ + 2) << " 0\n";
    ++output_line_;
    mapped_line_ = output_line_ + 1;
    in_source_ = false;
  }

  // ---------------------------------------------------------------- sections
  void header() {
    switch (target_) {
      case Target::Glsl330: line("#version 330 core"); break;
      case Target::GlslEs300:
        line("#version 300 es");
        line("precision highp float;");
        line("precision highp int;");
        line("precision highp sampler2DArray;");
        line("precision highp sampler3D;");
        break;
      case Target::Glsl450:
      case Target::SpirV: line("#version 450"); break;
    }
    line("// Generated by lsc " LIGHTSHOP_VERSION " from " + base_name(file_.path()) + ". Do not edit.");
    line("struct LtRay {");
    line("  vec3 pos;");
    line("  vec3 dir;");
    line("};");
  }

  static std::string base_name(const std::string& path) {
    size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
  }

  std::set<int> lightfield_ids(bool warp) const {
    std::set<int> ids = warp ? program_.warp_lf_ids : program_.sample_lf_ids;
    bool dynamic = warp ? program_.dynamic_warp_lf : program_.dynamic_sample_lf;
    if (dynamic)
      for (int i = 0; i < program_.num_lightfields; ++i) ids.insert(i);
    return ids;
  }

  // A snippet body may be divided into sections by `//! function: NAME` lines; the text before
  // the first section is always emitted, a section only when NAME is used: called by the
  // program, or named by another emitted part. So a program that calls only `LiOver` gets only
  // `ls_over`, and one that never calls `LiTime()` has no `ls_time`.
  struct Section {
    std::string name;  // empty: the preamble
    std::string text;
  };
  struct Part {
    std::string heading;
    std::vector<Section> sections;
  };

  static std::vector<Section> split_sections(std::string_view body) {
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
  static void add_section_names(std::string_view text, const std::set<std::string, std::less<>>& sections,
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

  void emit_snippets() {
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
      std::set<int> ids = name == "warp_lookup" ? lightfield_ids(true) : lightfield_ids(false);
      if (name != "warp_lookup" && name != "sample_lf") {
        // Helpers instantiated per light field serve every light field the program touches.
        std::set<int> both = lightfield_ids(true);
        for (int i : lightfield_ids(false)) both.insert(i);
        ids = both;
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
      for (int id : lightfield_ids(o.name == "LiWarpRayLookup")) needed.insert(o.glsl + std::to_string(id));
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

  void emit_dispatchers() {
    if (program_.dynamic_sample_lf) {
      line("vec4 ls_sample_lf_dyn(int id, LtRay ray) {");
      for (int i : lightfield_ids(false)) line("  if (id == " + std::to_string(i) + ") return ls_sample_lf_" + std::to_string(i) + "(ray);");
      line("  return vec4(0.0);");
      line("}");
    }
    if (program_.dynamic_warp_lf) {
      line("LtRay ls_warp_lookup_dyn(int id, LtRay ray) {");
      for (int i : lightfield_ids(true)) line("  if (id == " + std::to_string(i) + ") return ls_warp_lookup_" + std::to_string(i) + "(ray);");
      line("  return LtRay(vec3(0.0), vec3(0.0));");
      line("}");
    }
  }

  void emit_globals() {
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
          bool constant = d.init && d.init->checked.is_constant && (g.kind == GlobalKind::Constant || decl->is_const);
          std::string text = (constant ? "const " : "") + declaration(s.type, s.glsl_name);
          if (d.init) text += " = " + expr(d.init);
          line(text + ";");
        }
      }
    }
  }

  static std::string declaration(const Type* t, const std::string& name) {
    if (t->kind == TypeKind::Array) return t->element->glsl + " " + name + "[" + std::to_string(t->size) + "]";
    return t->glsl + " " + name;
  }

  void emit_function(int f) {
    const SymbolInfo& s = program_.symbols[size_t(f)];
    const FunctionDecl& d = *s.decl;
    map_to_source(d.span);
    std::string sig = s.type->glsl + " " + s.glsl_name + "(";
    for (size_t i = 0; i < d.params.size(); ++i) {
      if (i) sig += ", ";
      const Param& p = d.params[i];
      if (p.qualifier == ParamQualifier::Out) sig += "out ";
      else if (p.qualifier == ParamQualifier::InOut) sig += "inout ";
      std::string pname = p.symbol >= 0 ? program_.symbols[size_t(p.symbol)].glsl_name : "ls_unused" + std::to_string(i);
      sig += declaration(s.param_types[i], pname);
    }
    line(sig + ") {");
    ++indent_;
    for (const Stmt* st : d.body->body) stmt(st);
    --indent_;
    map_to_source(Span{d.body->span.file, d.body->span.end > 0 ? d.body->span.end - 1 : 0, d.body->span.end});
    line("}");
  }

  void footer() {
    map_to_generated();
    line("layout(location = 0) out vec4 ls_fragColor;");
    // Window coordinates of the output's lower-left corner: a host engine's viewport need not
    // start at the window's origin (docs/glsl-interface.md, "Host engines").
    line("uniform vec2 ls_viewport_origin;");
    if (loop_count_ > 0) line(std::string("layout(location = 1) out ") + (target_ == Target::GlslEs300 ? "highp " : "") + "int ls_loop_status_out;");
    line("void main() {");
    for (const std::string& copy : bool_uniforms_) line("  " + copy);
    line("  ls_fragColor = ls_main(gl_FragCoord.xy - ls_viewport_origin);");
    if (loop_count_ > 0) line("  ls_loop_status_out = ls_loop_status;");
    line("}");
  }

  // ---------------------------------------------------------------- statements
  void stmt(const Stmt* s) {
    if (!s) return;
    switch (s->kind) {
      case StmtKind::Error:
      case StmtKind::Empty: return;
      case StmtKind::Block:
        map_to_source(s->span);
        line("{");
        ++indent_;
        statements(s->body);
        --indent_;
        line("}");
        return;
      case StmtKind::Declaration:
        for (const Declarator& d : s->declarators) {
          if (d.symbol < 0) continue;
          const SymbolInfo& sym = program_.symbols[size_t(d.symbol)];
          map_to_source(d.name_span);
          bool constant = s->is_const && d.init && d.init->checked.is_constant;
          std::string text = (constant ? "const " : "") + declaration(sym.type, sym.glsl_name);
          if (d.init) text += " = " + expr(d.init);
          line(text + ";");
        }
        return;
      case StmtKind::Expression:
        map_to_source(s->span);
        line(expr(s->expr) + ";");
        return;
      case StmtKind::If: {
        // An `else if` chain is written as nested blocks, one arm a level, by a loop rather than
        // by recursion: a chain may have kMaxElseIfArms arms, deeper than the stack allows frames.
        int depth = 0;
        for (const Stmt* arm = s;; arm = arm->else_branch, ++depth, ++indent_) {
          map_to_source(arm->span);
          line("if (" + expr(arm->expr) + ") {");
          body(arm->then_branch);
          if (!arm->else_branch) break;
          line("} else {");
          if (arm->else_branch->kind == StmtKind::If) continue;
          body(arm->else_branch);
          break;
        }
        line("}");
        for (; depth > 0; --depth) {
          --indent_;
          line("}");
        }
        return;
      }
      case StmtKind::While:
      case StmtKind::DoWhile:
      case StmtKind::For: loop(s); return;
      case StmtKind::Break:
        map_to_source(s->span);
        line("break;");
        return;
      case StmtKind::Continue:
        map_to_source(s->span);
        line("ls_next" + std::to_string(loops_.back().id) + " = true;");
        return;
      case StmtKind::Return:
        map_to_source(s->span);
        line(s->expr ? "return " + expr(s->expr) + ";" : "return;");
        return;
    }
  }

  void body(const Stmt* s) {
    ++indent_;
    if (s && s->kind == StmtKind::Block) {
      statements(s->body);
    } else if (s) {
      const Stmt* one[] = {s};
      statements(one);
    }
    --indent_;
  }

  // A statement list. Inside a loop whose body has a `continue`, the statements after one that
  // may continue run only while the loop's continue flag is clear (see loop()).
  void statements(std::span<const Stmt* const> list) {
    int guards = 0;
    for (size_t i = 0; i < list.size(); ++i) {
      stmt(list[i]);
      if (i + 1 < list.size() && !loops_.empty() && loops_.back().has_continue && may_continue(list[i])) {
        line("if (!ls_next" + std::to_string(loops_.back().id) + ") {");
        ++indent_;
        ++guards;
      }
    }
    for (; guards > 0; --guards) {
      --indent_;
      line("}");
    }
  }

  // ---------------------------------------------------------------- loops
  // Every loop is defined the same on every driver (docs/language.md, "Loops and their limit").
  // llvmpipe ends every loop once the loops of one invocation together have made 65 535 passes
  // (one counter per shader, never reset; an ended loop is not reported), so the language has two
  // counters per pixel: one per loop statement (never reset), which ends the pixel's program at
  // the iteration past kLoopIterationLimit, and one for the passes of all loops, which ends it at
  // the pass past kLoopPassLimit, before any driver would. Either records the loop in
  // ls_loop_status, which main() writes to a second output the runtime reads after the frame;
  // once a status is recorded every loop ends at its next pass.
  //
  // A loop without loops inside makes kIterationsPerPass iterations per pass, its body emitted
  // that many times, so that it can reach the iteration limit within the pass limit. Loops with
  // loops inside are emitted once (their bodies would multiply). Each copy of the body is a block
  // of its own; `continue` becomes a flag that skips the rest of the copy (a GLSL `continue`
  // would skip the copies after it); `break` leaves the whole loop.
  static constexpr int kIterationsPerPass = 2;
  static_assert(kLoopIterationLimit / kIterationsPerPass < kLoopPassLimit, "a lone loop must reach the iteration limit");

  struct LoopScope {
    int id;
    bool has_continue;
  };

  static bool is_loop(const Stmt* s) {
    return s && (s->kind == StmtKind::While || s->kind == StmtKind::DoWhile || s->kind == StmtKind::For);
  }
  // Whether `s` or a statement inside it matches `pred`, looking into nested loops only when
  // `into_loops`.
  template <class Pred>
  static bool any_statement(const Stmt* s, bool into_loops, const Pred& pred) {
    if (!s) return false;
    if (pred(s)) return true;
    for (const Stmt* c : s->body)
      if ((into_loops || !is_loop(c)) && any_statement(c, into_loops, pred)) return true;
    for (const Stmt* c : {s->then_branch, s->else_branch})
      if ((into_loops || !is_loop(c)) && any_statement(c, into_loops, pred)) return true;
    return false;
  }
  static bool is_continue(const Stmt* s) { return s->kind == StmtKind::Continue; }
  static bool may_continue(const Stmt* s) { return !is_loop(s) && any_statement(s, false, is_continue); }
  static int count_loops(const Stmt* s) {
    if (!s) return 0;
    int n = is_loop(s) ? 1 : 0;
    for (const Stmt* c : s->body) n += count_loops(c);
    return n + count_loops(s->init) + count_loops(s->then_branch) + count_loops(s->else_branch);
  }

  void emit_loop_state() {
    for (int f : program_.function_order) loop_count_ += count_loops(program_.symbols[size_t(f)].decl->body);
    if (loop_count_ == 0) return;
    map_to_generated();
    line("int ls_loop_status = 0;");
    line("int ls_loop_passes = 0;");
    std::string counters;
    for (int i = 0; i < loop_count_; ++i) counters += (i ? ", ls_n" : "int ls_n") + std::to_string(i) + " = 0";
    line(counters + ";");
    line("void ls_loop_stop(int status) {");
    line("  if (ls_loop_status == 0) ls_loop_status = status;");
    line("}");
  }

  void loop(const Stmt* s) {
    const int id = int(loops_emitted_.size());
    loops_emitted_.push_back(s->span);
    const std::string n = std::to_string(id);
    const bool has_continue = any_statement(s->then_branch, false, is_continue);
    const bool innermost = !any_statement(s->then_branch, true, is_loop);
    map_to_source(s->span);
    line("{");
    ++indent_;
    if (loops_.empty()) hoist_rays(s);
    if (s->kind == StmtKind::For && s->init) stmt(s->init);
    map_to_source(s->span);
    if (has_continue) line("bool ls_next" + n + " = false;");
    line("while (true) {");
    ++indent_;
    // Counted before the condition: the driver counts the pass that ends the loop too.
    line("if (++ls_loop_passes > " + std::to_string(kLoopPassLimit) + " || ls_loop_status != 0) { ls_loop_stop(" +
         std::to_string(loop_status_code(id, LoopStop::Passes)) + "); break; }");
    for (int copy = 0; copy < (innermost ? kIterationsPerPass : 1); ++copy) {
      map_to_source(s->span);
      if (s->kind != StmtKind::DoWhile && s->expr) line("if (!" + paren(s->expr) + ") break;");
      line("if (++ls_n" + n + " > " + std::to_string(kLoopIterationLimit) + ") { ls_loop_stop(" +
           std::to_string(loop_status_code(id, LoopStop::Limit)) + "); break; }");
      if (has_continue) line("ls_next" + n + " = false;");
      loops_.push_back({id, has_continue});
      line("{");
      body(s->then_branch);
      line("}");
      loops_.pop_back();
      map_to_source(s->span);
      if (s->kind == StmtKind::For && s->step) line(expr(s->step) + ";");
      if (s->kind == StmtKind::DoWhile) line("if (!" + paren(s->expr) + ") break;");
    }
    --indent_;
    line("}");
    --indent_;
    line("}");
  }

  // An expression in parentheses, once.
  // The per-pixel halves of the loop's camera rays, computed once before it (ray_hoisting.h).
  void hoist_rays(const Stmt* s) {
    HoistedRays rays =
        find_hoistable_rays(program_, s, [&](const Expr* a, const Expr* b) { return expr(a) == expr(b); });
    std::vector<std::string> names;
    for (const Expr* call : rays.pairs) {
      names.push_back("ls_focal" + std::to_string(focal_count_++));
      line("vec3 " + names.back() + " = ls_camera_focal(" + expr(call->operands[0]) + ", " +
           expr(call->operands[1]) + ");");
    }
    for (const auto& [call, pair] : rays.pair_of) hoisted_focal_[call] = names[size_t(pair)];
  }

  // LiGetRay: whole, or its lens half after a hoisted focal point; a ray that goes straight into
  // LiSampleLF keeps a direction of any length (docs/glsl-interface.md, "Camera rays in loops").
  std::string get_ray(const Expr* e) {
    const bool unit = !sampled_rays_.count(e);
    const Expr* camera = e->operands[0];
    if (auto h = hoisted_focal_.find(e); h != hoisted_focal_.end())
      return "ls_lens_ray(" + expr(camera) + ", " + h->second + ", " + expr(e->operands[2]) + ", " +
             (unit ? "true" : "false") + ")";
    // Unhoisted, the camera is written twice: only a name that nothing can write, or a literal.
    const bool fixed_camera =
        camera->kind == ExprKind::IntLiteral ||
        (camera->kind == ExprKind::Name && camera->checked.symbol >= 0 &&
         program_.symbols[size_t(camera->checked.symbol)].kind != SymbolKind::Variable &&
         program_.symbols[size_t(camera->checked.symbol)].kind != SymbolKind::Parameter);
    if (unit || !fixed_camera) return "ls_get_ray(" + args(e->operands) + ")";
    return "ls_lens_ray(" + expr(camera) + ", ls_camera_focal(" + expr(camera) + ", " + expr(e->operands[1]) +
           "), " + expr(e->operands[2]) + ", false)";
  }

  std::string paren(const Expr* e) { return is_operator(e) && !e->checked.converted_to ? operand(e) : "(" + expr(e) + ")"; }

  // ---------------------------------------------------------------- expressions
  static std::string float_literal(std::string_view text) {
    std::string t(text);
    if (!t.empty() && (t.back() == 'f' || t.back() == 'F')) t.pop_back();
    if (t.find_first_of(".eE") == std::string::npos) t += ".0";
    return t;
  }

  static std::string number(double v, const Type* t) {
    if (t->kind == TypeKind::Bool) return v != 0 ? "true" : "false";
    if (t->kind == TypeKind::Int) return std::to_string((long long)v);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    std::string s = buf;
    if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
    return s;
  }

  static bool is_operator(const Expr* e) {
    return e->kind == ExprKind::Binary || e->kind == ExprKind::Ternary || e->kind == ExprKind::Assign;
  }

  // An operand: parenthesised when it is itself an operator expression (see the rule above).
  std::string operand(const Expr* e) {
    std::string s = expr(e);
    if (is_operator(e) && !e->checked.converted_to) return "(" + s + ")";
    return s;
  }

  std::string expr(const Expr* e) {
    const Type* to = e->checked.converted_to;
    // A converted constant scalar is written as a literal of the target type: `1.0`, not `float(1)`.
    if (to && to->is_scalar() && e->checked.has_value && e->checked.type && e->checked.type->is_scalar())
      return number(e->checked.constant_value, to);
    std::string s = raw_expr(e);
    if (to && to != e->checked.type) s = to->glsl + "(" + s + ")";
    return s;
  }

  std::string args(const ExprList& operands, size_t from = 0) {
    std::string s;
    for (size_t i = from; i < operands.size(); ++i) s += (i > from ? ", " : "") + expr(operands[i]);
    return s;
  }

  // The arguments of a `widen` built-in (library.def): a scalar where the overload takes one is
  // written as a vector of the result's type, `max(v, vec2(x))` for `max(v, x)`. GLSL defines the
  // two forms alike; llvmpipe crashed compiling some programs in the scalar form
  // (docs/debugging.md, "When the driver crashes").
  std::string widened_args(const ExprList& operands, const BuiltinOverload& o) {
    std::string s;
    for (size_t i = 0; i < operands.size(); ++i) {
      const std::string a = expr(operands[i]);
      s += (i > 0 ? ", " : "") + (o.params[i].type->is_scalar() ? o.result->glsl + "(" + a + ")" : a);
    }
    return s;
  }

  std::string raw_expr(const Expr* e) {
    switch (e->kind) {
      case ExprKind::Error: return "0";
      case ExprKind::IntLiteral: return std::to_string((long long)e->checked.constant_value);
      case ExprKind::FloatLiteral: return float_literal(e->text);
      case ExprKind::BoolLiteral: return std::string(e->text);
      case ExprKind::Name: {
        const SymbolInfo& s = program_.symbols[size_t(e->checked.symbol)];
        if (s.kind == SymbolKind::BuiltinConstant || s.kind == SymbolKind::SceneCamera || s.kind == SymbolKind::SceneLightField)
          return number(s.value, s.type);
        return s.glsl_name;
      }
      case ExprKind::Unary: return std::string(e->text) + operand_unary(e->operands[0]);
      case ExprKind::Binary: return operand(e->operands[0]) + " " + std::string(e->text) + " " + operand(e->operands[1]);
      case ExprKind::Assign: return expr(e->operands[0]) + " " + std::string(e->text) + " " + operand(e->operands[1]);
      case ExprKind::Ternary:
        return operand(e->operands[0]) + " ? " + operand(e->operands[1]) + " : " + operand(e->operands[2]);
      case ExprKind::PreIncrement: return std::string(e->text) + operand_unary(e->operands[0]);
      case ExprKind::PostIncrement: return operand_unary(e->operands[0]) + std::string(e->text);
      case ExprKind::ArrayLength: return std::to_string((long long)e->checked.constant_value);
      case ExprKind::Index: return operand_unary(e->operands[0]) + "[" + expr(e->operands[1]) + "]";
      case ExprKind::Member: {
        const Expr* base = e->operands[0];
        if (base->checked.type && base->checked.type->is_scalar()) {
          // GLSL before 4.20 has no scalar swizzles: `s.x` is `s`, `s.xx` is `vec2(s)`.
          std::string b = expr(base);
          if (e->text.size() == 1) return b;
          return e->checked.type->glsl + "(" + b + ")";
        }
        return operand_unary(base) + "." + std::string(e->text);
      }
      case ExprKind::Construct: {
        const Type* t = e->checked.type;
        std::string name = t->kind == TypeKind::Array ? t->element->glsl + "[" + std::to_string(t->size) + "]" : t->glsl;
        return name + "(" + args(e->operands) + ")";
      }
      case ExprKind::Call: return call(e);
    }
    return "0";
  }

  // Unary and postfix operands: anything but a primary gets parentheses.
  std::string operand_unary(const Expr* e) {
    std::string s = expr(e);
    if (e->checked.converted_to) return s;
    switch (e->kind) {
      case ExprKind::Name:
      case ExprKind::Call:
      case ExprKind::Construct:
      case ExprKind::Member:
      case ExprKind::Index:
      case ExprKind::IntLiteral:
      case ExprKind::FloatLiteral:
      case ExprKind::BoolLiteral: return s;
      default: return "(" + s + ")";
    }
  }

  std::string call(const Expr* e) {
    if (e->checked.symbol >= 0) return program_.symbols[size_t(e->checked.symbol)].glsl_name + "(" + args(e->operands) + ")";
    const BuiltinOverload& o = program_.library.overloads[size_t(e->checked.builtin)];
    used_builtins_.insert(o.name);
    if (o.name == "LiSampleLF" && e->operands.size() == 2) sampled_rays_.insert(e->operands[1]);
    if (o.name == "LiGetRay" && e->operands.size() == 3) return get_ray(e);
    switch (o.lowering) {
      case BuiltinLowering::Value: return o.glsl;
      case BuiltinLowering::PerLightField: {
        const Expr* id = e->operands[0];
        if (id->checked.has_value) {
          std::string rest = args(e->operands, 1);
          return o.glsl + std::to_string((long long)id->checked.constant_value) + "(" + rest + ")";
        }
        return o.glsl + "dyn(" + args(e->operands) + ")";
      }
      case BuiltinLowering::Call: break;
    }
    if (o.widen && o.result->is_vector()) return o.glsl + "(" + widened_args(e->operands, o) + ")";
    return o.glsl + "(" + args(e->operands) + ")";
  }

  // ---------------------------------------------------------------- reflection
  ProgramInterface reflect() {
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
    iface.uses_time = used_builtins_.count("LiTime") > 0;
    iface.uses_resolution = used_builtins_.count("LiResolution") > 0 || program_.snippets.count("camera") > 0;
    iface.uses_mouse = used_builtins_.count("LiMouse") > 0;
    iface.uses_keys = used_builtins_.count("LiKeyDown") > 0;
    iface.loops = loops_emitted_;
    return iface;
  }

  const Module& module_;
  CheckedProgram& program_;
  const SourceFile& file_;
  Target target_;
  bool lines_;
  std::ostringstream out_;
  int indent_ = 0;
  int output_line_ = 0;  // lines written so far
  int mapped_line_ = 1;  // the line number the driver assigns to the next line
  bool in_source_ = false;
  std::set<std::string> used_builtins_;
  std::vector<std::string> bool_uniforms_;  // SPIR-V: copies of LtBool uniforms, run first in main()
  int loop_count_ = 0;               // loop statements in the emitted functions
  std::vector<Span> loops_emitted_;  // by status index
  std::vector<LoopScope> loops_;     // the loops around the statement being emitted
  int focal_count_ = 0;              // hoisted focal points so far (ls_focalN)
  std::map<const Expr*, std::string> hoisted_focal_;  // LiGetRay call → its hoisted focal point
  std::set<const Expr*> sampled_rays_;                // rays that are LiSampleLF's argument
};

}  // namespace

WriterOutput write_glsl(const Module& module, CheckedProgram& program, const SourceFile& file, Target target,
                        bool line_directives) {
  return Writer(module, program, file, target, line_directives).run();
}

}  // namespace lightshop::compiler
