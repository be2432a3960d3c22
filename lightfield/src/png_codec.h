#pragma once
// PNG through libpng directly, for the files whose samples libpng hands over as they are stored
// (8-bit grey, grey+alpha, RGB and RGBA without a tRNS chunk; 8- and 16-bit straight-alpha sRGB
// output), byte for byte what OpenImageIO reads and writes (tests/lightfield/codec_test.cpp
// compares them). Anything else is left to OpenImageIO: nullopt.
#include <optional>

#include "lightshop/lightfield/image_codec.h"

namespace lightshop::lightfield::codec {

std::optional<Outcome> read_png(const std::filesystem::path& path, const ChooseTarget& choose);
std::optional<Outcome> write_png(const std::filesystem::path& path, const WriteSpec& spec, const void* data);

}  // namespace lightshop::lightfield::codec
