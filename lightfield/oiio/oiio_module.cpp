// The OpenImageIO side of lightshop::lightfield::codec (image_codec.h): built as a module of its
// own and loaded by image_codec.cpp the first time a file other than a PNG is read or written,
// so that a process that never meets one does not load OpenImageIO at all.
#include "oiio_module.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

#include "lightshop/input/write_file.h"
#include "lightshop/lightfield/import.h"

namespace lightshop::lightfield::codec {
namespace {

OIIO::TypeDesc type_of(Sample s) {
  switch (s) {
    case Sample::u8:
      return OIIO::TypeDesc::UINT8;
    case Sample::u16:
      return OIIO::TypeDesc::UINT16;
    case Sample::half:
      return OIIO::TypeDesc::HALF;
    case Sample::f32:
      return OIIO::TypeDesc::FLOAT;
    case Sample::f64:
      return OIIO::TypeDesc::DOUBLE;
    case Sample::other:
      break;
  }
  return OIIO::TypeDesc::UNKNOWN;
}

Sample sample_of(OIIO::TypeDesc t) {
  if (t == OIIO::TypeDesc::UINT8) return Sample::u8;
  if (t == OIIO::TypeDesc::UINT16) return Sample::u16;
  if (t == OIIO::TypeDesc::HALF) return Sample::half;
  if (t == OIIO::TypeDesc::FLOAT) return Sample::f32;
  if (t == OIIO::TypeDesc::DOUBLE) return Sample::f64;
  return Sample::other;
}

Outcome read(const std::filesystem::path& path, const ChooseTarget& choose) {
  // The samples as the file holds them: OpenImageIO would otherwise premultiply straight-alpha
  // files (in their encoded values).
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path.string(), &config);
  if (!in) return {Status::open_failed, OIIO::geterror()};
  const OIIO::ImageSpec& spec = in->spec();
  Header h;
  h.width = spec.width;
  h.height = spec.height;
  h.depth = spec.depth;
  h.channels = spec.nchannels;
  h.sample = sample_of(spec.format);
  // The basetype decides float against integer files, whatever the aggregate.
  if (h.sample == Sample::other) {
    if (spec.format.basetype == OIIO::TypeDesc::FLOAT) h.sample = Sample::f32;
    if (spec.format.basetype == OIIO::TypeDesc::HALF) h.sample = Sample::half;
    if (spec.format.basetype == OIIO::TypeDesc::DOUBLE) h.sample = Sample::f64;
  }
  h.quilt_geometry = spec.get_string_attribute(kQuiltGeometryAttribute);
  const Target t = choose(h);
  if (t.channels > 0 && !in->read_image(0, 0, 0, t.channels,
                                        t.as_float ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8, t.pixels))
    return {Status::read_failed, in->geterror()};
  in->close();
  return {};
}

Outcome write(const std::filesystem::path& path, const WriteSpec& w, const void* data) {
  auto out = OIIO::ImageOutput::create(path.string());
  if (!out) return {Status::no_writer, OIIO::geterror()};
  OIIO::ImageSpec spec(w.width, w.height, w.channels, type_of(w.sample));
  if (w.alpha_channel >= 0) spec.alpha_channel = w.alpha_channel;
  for (const auto& [name, value] : w.attributes) spec.attribute(name, value);
  for (const auto& [name, value] : w.int_attributes) spec.attribute(name, value);
  // A JPEG is encoded in memory, then written here: libjpeg meeting a full disk ends the process
  // (with its own message, its partial file left behind). The other writers report the error
  // (and OpenImageIO 2.4's TIFF writer cannot write to memory).
  std::vector<unsigned char> encoded;
  OIIO::Filesystem::IOVecOutput memory(encoded);
  const bool in_memory =
      std::string_view(out->format_name()) == "jpeg" && out->supports("ioproxy") && out->set_ioproxy(&memory);
  bool ok = out->open(path.string(), spec) && out->write_image(type_of(w.pixels), data);
  std::string message = ok ? std::string() : out->geterror();
  ok = out->close() && ok;
  if (!ok) return {Status::write_failed, message.empty() ? out->geterror() : message};
  if (in_memory)
    if (std::string failure = input::write_bytes(
            path, std::string_view(reinterpret_cast<const char*>(encoded.data()), encoded.size()));
        !failure.empty())
      return {Status::write_failed, failure};
  return {};
}

const ModuleApi kApi = {kModuleVersion, &read, &write};

}  // namespace
}  // namespace lightshop::lightfield::codec

extern "C" __attribute__((visibility("default"))) const lightshop::lightfield::codec::ModuleApi*
lightshop_oiio_module() {
  return &lightshop::lightfield::codec::kApi;
}
