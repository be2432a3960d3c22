#include "lightshop/stdlib/snippets.h"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <utility>

#include "lightshop/stdlib/embedded.h"

namespace lightshop::stdlib {
namespace {

constexpr std::string_view kHeaderPrefix = "//! ";

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// The snippet text with every `@<TYPE>_<NAME>@` of the mode table (modes/modes.def) replaced by
// the mode's integer: the GLSL library names the contract's constants, and the emitted GLSL holds
// the plain integers the driver folds. Other `@...@` placeholders are left for instantiate().
std::string mode_constants(std::string_view text) {
  static const std::vector<std::pair<std::string, std::string>> names = [] {
    std::vector<std::pair<std::string, std::string>> out;
    for (const modes::ModeInfo& m : modes::kAll) {
      std::string name = "@" + std::string(m.type) + "_" + std::string(m.name) + "@";
      for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      out.emplace_back(std::move(name), std::to_string(m.value));
    }
    return out;
  }();
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    bool replaced = false;
    if (text[i] == '@')
      for (const auto& [name, value] : names)
        if (text.substr(i, name.size()) == name) {
          out += value;
          i += name.size();
          replaced = true;
          break;
        }
    if (!replaced) out += text[i++];
  }
  return out;
}

Snippet parse(const EmbeddedFile& file) {
  Snippet snippet;
  std::string_view name = file.name;
  if (name.ends_with(".glsl")) name.remove_suffix(5);
  snippet.name = std::string(name);
  std::string_view rest = file.contents;
  while (rest.starts_with(kHeaderPrefix)) {
    size_t eol = rest.find('\n');
    std::string_view line =
        rest.substr(kHeaderPrefix.size(),
                    eol == std::string_view::npos ? std::string_view::npos : eol - kHeaderPrefix.size());
    rest = eol == std::string_view::npos ? std::string_view() : rest.substr(eol + 1);
    size_t colon = line.find(':');
    if (colon == std::string_view::npos) continue;
    std::string_view key = trim(line.substr(0, colon));
    std::string_view value = trim(line.substr(colon + 1));
    if (key == "requires") {
      std::istringstream words{std::string(value)};
      std::string word;
      while (words >> word) snippet.requires_.push_back(word);
    } else if (key == "per") {
      snippet.per_lightfield = value == "lightfield";
    }
  }
  snippet.body = mode_constants(rest);
  return snippet;
}

void replace_all(std::string& text, std::string_view from, std::string_view to) {
  for (size_t pos = text.find(from); pos != std::string::npos; pos = text.find(from, pos + to.size()))
    text.replace(pos, from.size(), to);
}

}  // namespace

const std::vector<Snippet>& snippets() {
  static const std::vector<Snippet> all = [] {
    std::vector<Snippet> result;
    for (const EmbeddedFile& file : embedded_files())
      if (file.name.ends_with(".glsl")) result.push_back(parse(file));
    std::sort(result.begin(), result.end(),
              [](const Snippet& a, const Snippet& b) { return a.name < b.name; });
    return result;
  }();
  return all;
}

const Snippet* find_snippet(std::string_view name) {
  for (const Snippet& snippet : snippets())
    if (snippet.name == name) return &snippet;
  return nullptr;
}

// The defines a `@LAYOUT@` line stands for (docs/glsl-interface.md, "Specialisation"); a
// `@RT_LAYOUT@` line, in the ray-table lookup, stands for the modes alone under LS_RT_ names, so
// that one id may be both sampled and looked up.
static std::string mode_defines(const LightFieldLayout& layout, const std::string& prefix) {
  std::string d =
      "#define " + prefix + "@ID@_SAMPLING " + std::to_string(modes::value(layout.sampling)) + "\n";
  d += "#define " + prefix + "@ID@_WRAP " + std::to_string(modes::value(layout.wrap)) + "\n";
  d += "#define " + prefix + "@ID@_IDENTITY " + (layout.identity ? "true" : "false") + "\n";
  return d;
}

static std::string layout_defines(const LightFieldLayout* layout) {
  if (!layout) return "";
  std::string d = mode_defines(*layout, "LS_LF_");
  if (layout->volume) d += "#define LS_LF_@ID@_VOLUME\n";
  if (layout->sphere) d += "#define LS_LF_@ID@_SPHERE\n";
  if (layout->decode != modes::Decode::none)
    d += "#define LS_LF_@ID@_DECODE " + std::to_string(modes::value(layout->decode)) + "\n";
  return d;
}

std::string instantiate(const Snippet& snippet, const SnippetParameters& parameters) {
  std::string text(snippet.body);
  replace_all(text, "@LAYOUT@\n", layout_defines(parameters.layout));
  replace_all(text, "@RT_LAYOUT@\n", parameters.layout ? mode_defines(*parameters.layout, "LS_RT_") : "");
  replace_all(text, "@ID@", std::to_string(parameters.lightfield_id));
  // Display rays (docs/glsl-interface.md, "Display rays"): without them the placeholders vanish
  // and the text is the camera snippet as it always was.
  std::string display;
  if (parameters.display_rays)
    for (const EmbeddedFile& file : embedded_files())
      if (file.name == "display_rays.part") display = std::string(file.contents);
  replace_all(text, "@DISPLAY@\n", display);
  replace_all(text, "@DISPLAY_FOCAL@", parameters.display_rays ? " - ls_display_shift(camera)" : "");
  replace_all(text, "@DISPLAY_POSITION@", parameters.display_rays ? " + ls_display_shift(camera)" : "");
  replace_all(text, "@NUM_CAMERAS@", std::to_string(parameters.num_cameras));
  return text;
}

}  // namespace lightshop::stdlib

namespace lightshop::stdlib {
std::string_view library_definition() {
  for (const EmbeddedFile& file : embedded_files())
    if (file.name == "library.def") return file.contents;
  return {};
}
}  // namespace lightshop::stdlib
