#include "lightshop/scene/discovery.h"

#include <string_view>
#include <system_error>

namespace lightshop::scene {
namespace fs = std::filesystem;

std::optional<SceneLocation> find_scene(const std::string& shader_text,
                                        const std::optional<std::string>& shader_path) {
  // The directive: the first line, `// lightshop: scene=PATH`, spaces optional.
  std::string_view first(shader_text);
  first = first.substr(0, first.find('\n'));
  if (!first.empty() && first.back() == '\r') first.remove_suffix(1);
  std::string_view rest = first;
  auto skip = [&](std::string_view word) {
    while (!rest.empty() && (rest.front() == ' ' || rest.front() == '\t')) rest.remove_prefix(1);
    if (rest.substr(0, word.size()) != word) return false;
    rest.remove_prefix(word.size());
    return true;
  };
  std::error_code ec;
  fs::path folder = shader_path ? fs::path(*shader_path).parent_path() : fs::current_path(ec);
  if (skip("//") && skip("lightshop:") && skip("scene") && skip("=")) {
    while (!rest.empty() && (rest.front() == ' ' || rest.front() == '\t')) rest.remove_prefix(1);
    while (!rest.empty() && (rest.back() == ' ' || rest.back() == '\t')) rest.remove_suffix(1);
    if (!rest.empty()) {
      fs::path p(std::string{rest});
      if (p.is_relative()) p = folder / p;
      auto path_begin = static_cast<uint32_t>(rest.data() - shader_text.data());
      return SceneLocation{p.lexically_normal(),
                           true,
                           0,
                           static_cast<uint32_t>(first.size()),
                           path_begin,
                           path_begin + static_cast<uint32_t>(rest.size())};
    }
  }
  if (!shader_path) return std::nullopt;
  fs::path beside = folder / "scene.toml";
  if (fs::is_regular_file(beside, ec)) return SceneLocation{beside, false, 0, 0, 0, 0};
  return std::nullopt;
}

std::string describe(const SceneLocation& location) {
  return "using scene " + location.path.string() +
         (location.from_directive ? " (named on the shader's first line)" : " (beside the shader)");
}

}  // namespace lightshop::scene
