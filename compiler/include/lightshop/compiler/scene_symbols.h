#pragma once
// What the compiler needs to know of a scene: the names and ids of its cameras and light fields.
// The scene library (scene/) builds this from a scene file; the compiler never reads files.
#include <optional>
#include <string>
#include <vector>

#include "lightshop/diagnostics/source.h"

namespace lightshop::compiler {

enum class SceneObjectKind { Camera, LightField };

// What a light field holds decides which library functions may sample it.
enum class LightFieldContent { Unknown, Color, RayTable };

struct SceneObject {
  std::string name;
  SceneObjectKind kind = SceneObjectKind::Camera;
  int id = 0;  // index among objects of its kind, in file order
  LightFieldContent content = LightFieldContent::Unknown;
  std::optional<Span> declared_at;  // where the scene file names it
};

struct SceneSymbols {
  std::vector<SceneObject> objects;
  int camera_count = 0;
  int lightfield_count = 0;
  const SceneObject* find(const std::string& name) const {
    for (const SceneObject& o : objects)
      if (o.name == name) return &o;
    return nullptr;
  }
};

}  // namespace lightshop::compiler
