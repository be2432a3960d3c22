#include "lightshop/live/parameters.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "lightshop/scene/scene.h"

namespace lightshop::live {

Control control_for(const compiler::UniformInfo& u) {
  const compiler::UniformMetadata& m = u.metadata;
  if (u.is_bool && u.components == 1) return Control::Checkbox;
  if ((u.is_color || m.widget == "color") && (u.components == 3 || u.components == 4) && !u.is_bool)
    return Control::Color;
  if (u.components == 1) return m.min && m.max && m.widget != "number" ? Control::Slider : Control::Drag;
  return u.components <= 4 ? Control::Vector : Control::Matrix;
}

Parameter Parameters::make(const compiler::UniformInfo& u) {
  Parameter p;
  p.info = u;
  p.control = control_for(u);
  p.label = u.metadata.label.empty() ? u.name : u.metadata.label;
  if (u.metadata.min) p.min = *u.metadata.min;
  if (u.metadata.max) p.max = *u.metadata.max;
  p.has_range = u.metadata.min && u.metadata.max;
  if (!p.has_range && p.control == Control::Color) p.min = 0, p.max = 1;
  p.step = u.metadata.step.value_or(u.is_integer ? 1.0 : 0.0);
  return p;
}

Parameter* Parameters::find(const std::string& name) {
  for (Parameter& p : list_)
    if (p.info.name == name) return &p;
  return nullptr;
}

void Parameters::set(Parameter& p, std::vector<double> value) {
  value.resize(static_cast<size_t>(p.info.components), 0.0);
  for (double& v : value) {
    if (!std::isfinite(v)) v = 0;
    if (p.info.metadata.min) v = std::max(v, *p.info.metadata.min);
    if (p.info.metadata.max) v = std::min(v, *p.info.metadata.max);
    if (p.info.is_bool) v = v != 0 ? 1 : 0;
    if (p.info.is_integer) v = std::clamp(std::round(v), -2147483648.0, 2147483647.0);
  }
  if (value != p.value) p.changed = true;
  p.value = std::move(value);
}

namespace {

std::string number(double v, bool integer) {
  if (integer) {
    std::ostringstream out;
    out << static_cast<long long>(v);
    return out.str();
  }
  char buffer[64];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  std::string text(buffer, ec == std::errc() ? end : buffer);
  // TOML and `--set` read `1.0` as the float it is.
  if (text.find_first_of(".eE") == std::string::npos && text.find("inf") == std::string::npos) text += ".0";
  return text;
}

std::string trim(std::string_view s) {
  size_t b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r\n");
  return b == std::string_view::npos ? std::string() : std::string(s.substr(b, e - b + 1));
}

// Brackets opened minus closed on a line, outside strings and comments.
int bracket_depth(std::string_view line) {
  int depth = 0;
  char quote = 0;
  for (size_t i = 0; i < line.size(); ++i) {
    char c = line[i];
    if (quote) {
      if (c == '\\' && quote == '"')
        ++i;
      else if (c == quote)
        quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#') {
      break;
    } else if (c == '[') {
      ++depth;
    } else if (c == ']') {
      --depth;
    }
  }
  return depth;
}

// The key of a `key = value` line ("" when the line is none).
std::string line_key(std::string_view line) {
  std::string t = trim(line);
  if (t.empty() || t[0] == '#' || t[0] == '[') return "";
  size_t eq = t.find('=');
  if (eq == std::string::npos) return "";
  std::string key = trim(std::string_view(t).substr(0, eq));
  if (key.size() >= 2 && (key[0] == '"' || key[0] == '\'') && key.back() == key[0])
    key = key.substr(1, key.size() - 2);
  return key;
}

bool is_uniforms_header(std::string_view line) {
  std::string t = trim(line);
  if (size_t hash = t.find('#'); hash != std::string::npos) t = trim(std::string_view(t).substr(0, hash));
  return t == "[uniforms]";
}

bool is_table_header(std::string_view line) {
  std::string t = trim(line);
  return !t.empty() && t[0] == '[';
}

}  // namespace

std::string format_value(const compiler::UniformInfo& u, const std::vector<double>& value) {
  auto one = [&](double v) {
    return u.is_bool ? std::string(v != 0 ? "true" : "false") : number(v, u.is_integer);
  };
  if (value.size() == 1) return one(value[0]);
  std::string text = "[";
  for (size_t i = 0; i < value.size(); ++i) text += (i ? ", " : "") + one(value[i]);
  return text + "]";
}

std::string format_value(const Parameter& p) {
  return format_value(p.info, p.value);
}

std::optional<std::string> with_uniforms(const std::string& scene_text, const std::filesystem::path& path,
                                         const std::vector<UniformText>& values, std::string& why) {
  auto parse = [&](const std::string& text) {
    SourceManager sources;
    DiagnosticList diagnostics;
    FileId file = sources.add(path.string(), text);
    return scene::parse_scene(sources, file, path, diagnostics);
  };
  std::optional<scene::Scene> before = parse(scene_text);
  if (!before) {
    why = "the scene file has errors: fix them before saving parameters";
    return std::nullopt;
  }
  std::vector<std::string> lines;
  for (size_t begin = 0; begin < scene_text.size();) {
    size_t end = scene_text.find('\n', begin);
    end = end == std::string::npos ? scene_text.size() : end + 1;
    lines.push_back(scene_text.substr(begin, end - begin));
    begin = end;
  }
  if (!lines.empty() && !lines.back().ends_with('\n')) lines.back() += '\n';
  auto assignment = [](const UniformText& u) { return u.name + " = " + u.text + "\n"; };

  std::vector<bool> written(values.size(), false);
  size_t header = lines.size();
  for (size_t i = 0; i < lines.size(); ++i)
    if (is_uniforms_header(lines[i])) header = i;
  if (header == lines.size()) {
    if (!lines.empty() && trim(lines.back()) != "") lines.push_back("\n");
    lines.push_back("[uniforms]\n");
    header = lines.size() - 1;
  }
  size_t end = header + 1;
  for (size_t i = header + 1; i < lines.size();) {
    if (is_table_header(lines[i])) break;
    std::string key = line_key(lines[i]);
    // A value may continue over several lines (a multi-line array).
    size_t last = i;
    int depth = bracket_depth(lines[i]);
    while (depth > 0 && last + 1 < lines.size()) depth += bracket_depth(lines[++last]);
    auto match =
        std::find_if(values.begin(), values.end(), [&](const UniformText& u) { return u.name == key; });
    if (!key.empty() && match != values.end()) {
      size_t k = static_cast<size_t>(match - values.begin());
      // The trailing comment of a one-line value stays.
      std::string comment;
      if (last == i) {
        std::string_view l = lines[i];
        int d = 0;
        char quote = 0;
        for (size_t c = 0; c < l.size(); ++c) {
          if (quote) {
            if (l[c] == '\\' && quote == '"')
              ++c;
            else if (l[c] == quote)
              quote = 0;
          } else if (l[c] == '"' || l[c] == '\'') {
            quote = l[c];
          } else if (l[c] == '[') {
            ++d;
          } else if (l[c] == ']') {
            --d;
          } else if (l[c] == '#' && d == 0) {
            comment = "  " + trim(l.substr(c));
            break;
          }
        }
      }
      std::string indent = lines[i].substr(0, lines[i].find_first_not_of(" \t"));
      std::string replacement = indent + match->name + " = " + match->text + comment + "\n";
      lines.erase(lines.begin() + static_cast<long>(i), lines.begin() + static_cast<long>(last) + 1);
      lines.insert(lines.begin() + static_cast<long>(i), replacement);
      written[k] = true;
      last = i;
    }
    i = last + 1;
    if (trim(lines[last]) != "") end = i;
  }
  std::vector<std::string> added;
  for (size_t k = 0; k < values.size(); ++k)
    if (!written[k]) added.push_back(assignment(values[k]));
  lines.insert(lines.begin() + static_cast<long>(end), added.begin(), added.end());

  std::string result;
  for (const std::string& l : lines) result += l;
  std::optional<scene::Scene> after = parse(result);
  bool same = after.has_value();
  for (const UniformText& u : values) {
    const scene::UniformValue* v = same ? after->find_uniform(u.name) : nullptr;
    same = v && v->values == u.values;
  }
  if (!same) {
    why =
        "the scene file's [uniforms] are written in a form that cannot be edited in place (an inline table "
        "or dotted "
        "keys): write them as a `[uniforms]` table of `name = value` lines";
    return std::nullopt;
  }
  return result;
}

}  // namespace lightshop::live
