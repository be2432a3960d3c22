#pragma once
// The language's vocabulary, for every tool: keywords, type names, the names a user may choose,
// signatures as they are shown, and "did you mean". Everything here is derived from one table,
// compiler/src/vocabulary.def.
#include <string>
#include <string_view>
#include <vector>

namespace lightshop::compiler {

// LightShop's keywords (completion offers these).
const std::vector<std::string>& keywords();
// GLSL keywords LightShop does not have but reserves (the lexer reads them as keywords).
const std::vector<std::string>& reserved_keywords();
// LightShop's type names, `LtBool` .. `LtVoid`.
const std::vector<std::string>& type_names();
// Every word the lexer reads as a type: the LightShop names, their GLSL spellings (`vec3`) and
// the GLSL types that are not part of LightShop (`uint`), which the checker rejects by name.
const std::vector<std::string>& lexer_type_names();
// GLSL types that are not part of LightShop.
const std::vector<std::string>& unsupported_type_names();
// The fields of `LtRay`, and the swizzle letter sets (`xyzw`, `rgba`, `stpq`).
const std::vector<std::string>& ray_members();
const std::vector<std::string>& swizzle_sets();

// A name prefix reserved for the library or GLSL; `capital`: only when an upper-case letter follows.
struct ReservedPrefix {
  std::string_view text;
  bool capital = false;
};
const std::vector<ReservedPrefix>& reserved_prefixes();

// Why `name` cannot name a variable, parameter, function or scene object, or "" when it can:
// it must be an identifier, not a keyword or type name, and not start with a prefix the library
// or GLSL owns (`Li`/`Lt` before a capital, `LI_`, `gl_`). Library functions and constants are
// names in scope, checked where the scope is known.
std::string user_name_problem(std::string_view name);
bool is_valid_user_name(std::string_view name);

// One parameter of a shown signature: qualifier ("", "out", "inout", "const"), type, name.
struct SignatureParam {
  std::string qualifier;
  std::string type;
  std::string name;
};
// "LtColor f(out LtFloat x, LtColor c)": the one way a signature is printed.
std::string format_signature(std::string_view result, std::string_view name,
                             const std::vector<SignatureParam>& params);

// "did you mean": the closest candidate to a misspelt name, or "" when none is close.
std::string closest_match(std::string_view name, const std::vector<std::string>& candidates);

// The options a tool's --help text lists (`--size`, `-o`), each once, in order: the one list a
// tool's "did you mean" for an unknown option is chosen from, so it never falls out of date.
std::vector<std::string> options_in_usage(std::string_view usage);
// "; did you mean `--size`?" for an unknown option close to one `usage` lists (`--sise`), else "".
std::string option_suggestion(std::string_view option, std::string_view usage);

}  // namespace lightshop::compiler
