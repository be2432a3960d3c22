// The namer: a symbol keeps its own name in GLSL unless that name is GLSL's, the library's or
// the generated code's (any name starting with `ls`), or could not be written (`__`, a trailing
// `_`); then it becomes `lsu_NAME`. Since every name starting with `ls` is renamed, a kept name
// never meets one made here.
#include "names.h"

#include <set>

namespace lightshop::compiler {
namespace {

// The GLSL words of write/glsl_words.def.
const std::set<std::string, std::less<>>& reserved_words() {
  static const std::set<std::string, std::less<>> words = {
#define LIGHTSHOP_GLSL_WORD(spelling) spelling,
#include "glsl_words.def"
#undef LIGHTSHOP_GLSL_WORD
  };
  return words;
}

bool safe_name(const std::string& n) {
  if (n.rfind("gl_", 0) == 0 || n.rfind("ls", 0) == 0 || n.find("__") != std::string::npos) return false;
  if (!n.empty() && n.back() == '_') return false;
  return !reserved_words().count(n);
}

}  // namespace

namespace {
std::string renamed(const std::string& name) {
  std::string n = name;
  for (size_t p = n.find("__"); p != std::string::npos; p = n.find("__", p)) n.replace(p, 2, "_x_");
  if (!n.empty() && n.back() == '_') n += "x";
  return "lsu_" + n;
}
}  // namespace

std::string glsl_field_name(std::string_view name) {
  std::string n(name);
  return safe_name(n) ? n : renamed(n);
}

GlslNames::GlslNames(const CheckedProgram& program) : names_(program.symbols.size()) {
  std::set<std::string> library_names;
  for (const BuiltinOverload& o : program.library.overloads) library_names.insert(o.name);
  for (size_t i = 0; i < program.symbols.size(); ++i) {
    const SymbolInfo& s = program.symbols[i];
    std::string& glsl_name = names_[i];
    if (s.kind == SymbolKind::BuiltinConstant || s.kind == SymbolKind::SceneCamera ||
        s.kind == SymbolKind::SceneLightField)
      continue;
    if (s.kind == SymbolKind::Function && s.name == "main" && s.decl == program.main) {
      glsl_name = "ls_main";
      continue;
    }
    if (safe_name(s.name) && !library_names.count(s.name)) {
      glsl_name = s.name;
    } else {
      glsl_name = renamed(s.name);
    }
  }
}

}  // namespace lightshop::compiler
