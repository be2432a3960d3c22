#include "spirv_layout.h"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <vector>

namespace lightshop::compiler {
namespace {

std::string trim(const std::string& s) {
  size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

bool is_opaque(const std::string& type) {
  return type.find("sampler") != std::string::npos || type.find("image") != std::string::npos;
}

// "name[4]" → 4, "name" → 1.
int array_size(const std::string& declarator) {
  size_t open = declarator.find('[');
  if (open == std::string::npos) return 1;
  return std::max(1, std::atoi(declarator.c_str() + open + 1));
}

std::string base_name(const std::string& declarator) {
  return trim(declarator.substr(0, declarator.find('[')));
}

class Layout {
 public:
  // Locations one value of `type` occupies (GLSL 4.50 §4.4.3: a matrix one per column, a
  // struct the sum of its members, an array its element's times its size).
  int locations_of(const std::string& type) const {
    if (auto s = structs_.find(type); s != structs_.end()) return s->second;
    if (starts_with(type, "mat") || starts_with(type, "dmat")) {
      size_t digit = type.find_first_of("234");
      return digit == std::string::npos ? 1 : type[digit] - '0';
    }
    return 1;
  }

  void add_struct(const std::string& name, const std::vector<std::string>& members) {
    int total = 0;
    for (const std::string& m : members) {
      std::string t = trim(m);
      if (t.empty() || t == "};") continue;
      if (t.back() == ';') t.pop_back();
      size_t space = t.find_first_of(" \t");
      if (space == std::string::npos) continue;
      std::string type = t.substr(0, space);
      std::stringstream declarators(t.substr(space + 1));
      std::string d;
      while (std::getline(declarators, d, ',')) total += locations_of(type) * array_size(d);
    }
    structs_[name] = total;
  }

  std::map<std::string, int> structs_;
};

struct Counters {
  int location = 0;
  int binding = 0;
};

struct Conditional {
  Counters start;
  Counters most;
};

}  // namespace

ExplicitLayout assign_explicit_layout(const std::string& glsl) {
  ExplicitLayout result;
  Layout layout;
  Counters next;
  std::vector<Conditional> conditionals;
  std::istringstream in(glsl);
  std::ostringstream out;
  std::string line;
  std::vector<std::string> struct_members;
  std::string struct_name;
  while (std::getline(in, line)) {
    std::string t = trim(line);
    if (!struct_name.empty()) {
      out << line << '\n';
      if (starts_with(t, "}")) {
        layout.add_struct(struct_name, struct_members);
        struct_name.clear();
        struct_members.clear();
      } else {
        struct_members.push_back(t);
      }
      continue;
    }
    // Alternatives of one conditional (a light field's 2D-array or volume texture) are never
    // compiled together: each starts from the counters at `#if` and the largest carries on.
    if (starts_with(t, "#if")) {
      conditionals.push_back(Conditional{next, next});
    } else if ((starts_with(t, "#el") || starts_with(t, "#endif")) && !conditionals.empty()) {
      Conditional& c = conditionals.back();
      c.most.location = std::max(c.most.location, next.location);
      c.most.binding = std::max(c.most.binding, next.binding);
      next = starts_with(t, "#endif") ? c.most : c.start;
      if (starts_with(t, "#endif")) conditionals.pop_back();
    } else if (starts_with(t, "struct ") && t.back() == '{') {
      struct_name = trim(t.substr(7, t.size() - 8));
    } else if (starts_with(t, "uniform ") && t.back() == ';') {
      std::string rest = trim(t.substr(8, t.size() - 9));
      size_t space = rest.find_first_of(" \t");
      if (space != std::string::npos) {
        std::string type = rest.substr(0, space);
        std::string declarator = trim(rest.substr(space + 1));
        std::string indent = line.substr(0, line.find_first_not_of(" \t"));
        std::string qualifier;
        if (is_opaque(type)) {
          result.bindings[base_name(declarator)] = next.binding;
          qualifier = "layout(binding = " + std::to_string(next.binding++) + ") ";
        } else {
          result.locations[base_name(declarator)] = next.location;
          qualifier = "layout(location = " + std::to_string(next.location) + ") ";
          next.location += layout.locations_of(type) * array_size(declarator);
        }
        out << indent << qualifier << t << '\n';
        continue;
      }
    }
    out << line << '\n';
  }
  result.text = out.str();
  if (!glsl.empty() && glsl.back() != '\n' && !result.text.empty()) result.text.pop_back();
  return result;
}

}  // namespace lightshop::compiler
