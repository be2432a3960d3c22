#include "lightshop/scene/contents.h"

#include "lightshop/lightfield/contents.h"

namespace lightshop::scene {

ContentProbe light_field_contents() {
  return [](const LightFieldRef& ref) {
    std::string format =
        ref.format == ImportFormat::None ? std::string() : std::string(to_string(ref.format));
    std::optional<lightfield::Content> content = lightfield::probe_content(ref.path, format);
    if (!content) return compiler::LightFieldContent::Unknown;  // loading it will say why
    return *content == lightfield::Content::ray_table ? compiler::LightFieldContent::RayTable
                                                      : compiler::LightFieldContent::Color;
  };
}

}  // namespace lightshop::scene
