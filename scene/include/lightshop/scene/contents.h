#pragma once
// What each light field of a scene holds, as the light-field library decides it
// (lightfield::probe_content): the one ContentProbe of lsc, the language server, the runtime and
// the Python module. It lives in `lightshop_scene_contents`, built with the light-field library
// (LIGHTSHOP_WITH_RUNTIME); a build without it checks scenes with every content Unknown.
#include "lightshop/scene/scene.h"

namespace lightshop::scene {

ContentProbe light_field_contents();

}  // namespace lightshop::scene
