#pragma once
// Between image_codec.cpp and the OpenImageIO module (lightfield/oiio/oiio_module.cpp): the
// table of functions the module hands back from its one exported symbol. Both sides are built
// from this tree with one compiler, so C++ types may cross.
#include "lightshop/lightfield/image_codec.h"

namespace lightshop::lightfield::codec {

inline constexpr int kModuleVersion = 1;
inline constexpr const char* kModuleSymbol = "lightshop_oiio_module";

struct ModuleApi {
  int version;
  Outcome (*read)(const std::filesystem::path& path, const ChooseTarget& choose);
  Outcome (*write)(const std::filesystem::path& path, const WriteSpec& spec, const void* data);
};

}  // namespace lightshop::lightfield::codec
