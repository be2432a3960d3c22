// The vocabulary's lists, expanded from vocabulary.def.
#include "lightshop/compiler/vocabulary.h"

#include <iterator>
#include <unordered_map>

namespace lightshop::compiler {

const std::vector<std::string>& keywords() {
  static const std::vector<std::string> words = {
#define LIGHTSHOP_KEYWORD(spelling) spelling,
#include "vocabulary.def"
  };
  return words;
}

const std::vector<std::string>& reserved_keywords() {
  static const std::vector<std::string> words = {
#define LIGHTSHOP_RESERVED_KEYWORD(spelling) spelling,
#include "vocabulary.def"
  };
  return words;
}

const std::vector<std::string>& type_names() {
  static const std::vector<std::string> words = {
#define LIGHTSHOP_TYPE(spelling) spelling,
#include "vocabulary.def"
  };
  return words;
}

const std::vector<std::string>& lexer_type_names() {
  static const std::vector<std::string> words = {
#define LIGHTSHOP_TYPE(spelling) spelling,
#define LIGHTSHOP_GLSL_TYPE(spelling) spelling,
#define LIGHTSHOP_UNSUPPORTED_TYPE(spelling) spelling,
#include "vocabulary.def"
  };
  return words;
}

const std::vector<std::string>& unsupported_type_names() {
  static const std::vector<std::string> words = {
#define LIGHTSHOP_UNSUPPORTED_TYPE(spelling) spelling,
#include "vocabulary.def"
  };
  return words;
}

const std::vector<std::string>& ray_members() {
  static const std::vector<std::string> words = {
#define LIGHTSHOP_RAY_MEMBER(name) name,
#include "vocabulary.def"
  };
  return words;
}

const std::vector<std::string>& swizzle_sets() {
  static const std::vector<std::string> words = {
#define LIGHTSHOP_SWIZZLE_SET(letters) letters,
#include "vocabulary.def"
  };
  return words;
}

const std::vector<ReservedPrefix>& reserved_prefixes() {
  static const std::vector<ReservedPrefix> prefixes = {
#define LIGHTSHOP_RESERVED_PREFIX(prefix, capital) {prefix, capital},
#include "vocabulary.def"
  };
  return prefixes;
}

namespace {

bool is_word_start(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool is_word_char(char c) {
  return is_word_start(c) || (c >= '0' && c <= '9');
}

}  // namespace

std::string user_name_problem(std::string_view name) {
  const std::string q = "`" + std::string(name) + "`";
  if (name.empty() || !is_word_start(name[0]))
    return q + " is not a name: a name starts with a letter or `_`";
  for (char c : name)
    if (!is_word_char(c)) return q + " is not a name: a name has only letters, digits and `_`";
  // Keywords before type names (a word that is both is reported as a keyword); one hash lookup,
  // as the checker asks this of every name it declares.
  static const std::unordered_map<std::string_view, bool> is_keyword = [] {
    std::unordered_map<std::string_view, bool> words;
    for (const std::string& k : keywords()) words.emplace(k, true);
    for (const std::string& k : reserved_keywords()) words.emplace(k, true);
    for (const std::string& k : lexer_type_names()) words.emplace(k, false);
    return words;
  }();
  if (auto word = is_keyword.find(name); word != is_keyword.end())
    return q + (word->second ? " is a keyword" : " is a type name");
  const std::vector<ReservedPrefix>& prefixes = reserved_prefixes();
  static const std::string reserved_prefix_rule = [&prefixes] {
    std::string rule = "names beginning with ";
    size_t n = prefixes.size();
    for (size_t i = 0; i < n; ++i)
      rule += std::string(i == 0       ? ""
                          : i + 1 == n ? " or "
                                       : ", ") +
              "`" + std::string(prefixes[i].text) + "`";
    return rule + " are reserved for the library";
  }();
  for (const ReservedPrefix& p : prefixes) {
    if (name.size() <= p.text.size() || name.substr(0, p.text.size()) != p.text) continue;
    char next = name[p.text.size()];
    if (!p.capital || (next >= 'A' && next <= 'Z')) return reserved_prefix_rule;
  }
  return "";
}

bool is_valid_user_name(std::string_view name) {
  return user_name_problem(name).empty();
}

std::string format_signature(std::string_view result, std::string_view name,
                             const std::vector<SignatureParam>& params) {
  std::string s = std::string(result) + " " + std::string(name) + "(";
  for (size_t i = 0; i < params.size(); ++i) {
    if (i) s += ", ";
    if (!params[i].qualifier.empty()) s += params[i].qualifier + " ";
    s += params[i].type;
    if (!params[i].name.empty()) s += " " + params[i].name;
  }
  return s + ")";
}

}  // namespace lightshop::compiler
