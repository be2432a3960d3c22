#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <system_error>
#include <unistd.h>

#include "lightshop/lightfield/color.h"
#include "lightshop/runtime/error.h"
#include "lightshop/runtime/image.h"

namespace lightshop::runtime {
namespace {

std::string extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

bool is_supported_image_path(const std::filesystem::path& path) {
  const std::string ext = extension(path);
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".exr" || ext == ".tif" || ext == ".tiff";
}

void write_image(const Image& image, const std::filesystem::path& path) {
  const std::string ext = extension(path);
  if (!is_supported_image_path(path))
    throw Error(codes::image_write, path.string() + ": unsupported image type `" + ext + "` (use .png, .jpg, .tif or .exr)", 2);
  const bool exr = ext == ".exr";
  const bool jpeg = ext == ".jpg" || ext == ".jpeg";
  const int channels = jpeg ? 3 : 4;
  const size_t pixels = static_cast<size_t>(image.width) * image.height;

  // The temporary keeps the extension, since OpenImageIO picks the writer by it.
  std::filesystem::path tmp = path;
  std::string tmp_name = ".";
  tmp_name.append(path.stem().string()).append(".tmp").append(std::to_string(getpid())).append(ext);
  tmp.replace_filename(tmp_name);

  auto out = OIIO::ImageOutput::create(tmp.string());
  if (!out) throw Error(codes::image_write, path.string() + ": no image writer for `" + ext + "`", 2);
  OIIO::ImageSpec spec(image.width, image.height, channels, exr ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::UINT8);
  if (channels == 4) spec.alpha_channel = 3;
  bool ok = false;
  if (exr) {
    // EXR holds linear, premultiplied ("associated") colour: the frame as it is.
    spec.attribute("oiio:ColorSpace", "linear");
    spec.attribute("compression", "zip");
    ok = out->open(tmp.string(), spec) && out->write_image(OIIO::TypeDesc::FLOAT, image.rgba.data());
  } else {
    // 8-bit files: sRGB-encoded, straight alpha (JPEG has no alpha: the colour over black).
    spec.attribute("oiio:ColorSpace", "sRGB");
    if (channels == 4) spec.attribute("oiio:UnassociatedAlpha", 1);
    std::vector<unsigned char> bytes(pixels * static_cast<size_t>(channels));
    for (size_t i = 0; i < pixels; ++i) {
      const float* p = &image.rgba[i * 4];
      lightfield::Rgba c{p[0], p[1], p[2], p[3]};
      if (jpeg) {
        for (int k = 0; k < 3; ++k) bytes[i * 3 + k] = lightfield::srgb8_from_linear(std::clamp(p[k], 0.0f, 1.0f));
      } else {
        lightfield::encode_straight_srgb8(c, &bytes[i * 4]);
      }
    }
    ok = out->open(tmp.string(), spec) && out->write_image(OIIO::TypeDesc::UINT8, bytes.data());
  }
  std::string message = ok ? std::string() : out->geterror();
  ok = out->close() && ok;
  if (!ok) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw Error(codes::image_write, path.string() + ": cannot write the image" + (message.empty() ? "" : ": " + message), 2);
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw Error(codes::image_write, path.string() + ": cannot write the image: " + ec.message(), 2);
  }
}

}  // namespace lightshop::runtime
