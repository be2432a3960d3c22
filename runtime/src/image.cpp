#include "lightshop/runtime/image.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <system_error>

#include "lightshop/input/temporaries.h"
#include "lightshop/input/write_file.h"
#include "lightshop/lightfield/color.h"
#include "lightshop/lightfield/image_codec.h"
#include "lightshop/runtime/error.h"

namespace lightshop::runtime {
namespace {

std::string extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

enum class FileType { Png, Jpeg, Tiff, Exr, Other };

FileType file_type(const std::filesystem::path& path) {
  const std::string ext = extension(path);
  if (ext == ".png") return FileType::Png;
  if (ext == ".jpg" || ext == ".jpeg") return FileType::Jpeg;
  if (ext == ".tif" || ext == ".tiff") return FileType::Tiff;
  if (ext == ".exr") return FileType::Exr;
  return FileType::Other;
}

ImageDepth resolve(FileType type, ImageDepth depth) {
  if (depth != ImageDepth::Default) return depth;
  return type == FileType::Exr ? ImageDepth::Half : ImageDepth::U8;
}

bool holds(FileType type, ImageDepth depth) {
  switch (type) {
    case FileType::Png:
      return depth == ImageDepth::U8 || depth == ImageDepth::U16;
    case FileType::Jpeg:
      return depth == ImageDepth::U8;
    case FileType::Tiff:
      return true;
    case FileType::Exr:
      return depth == ImageDepth::Half || depth == ImageDepth::Float;
    case FileType::Other:
      return false;
  }
  return false;
}

// Linear premultiplied → straight-alpha sRGB in [0, 1] (the integer depths' colour).
void straight_srgb(const float* p, float out[4]) {
  const float a = std::clamp(p[3], 0.0f, 1.0f);
  out[3] = a;
  for (int k = 0; k < 3; ++k)
    out[k] = a > 0 ? lightfield::linear_to_srgb(std::clamp(p[k] / a, 0.0f, 1.0f)) : 0.0f;
}

}  // namespace

std::optional<ImageDepth> parse_image_depth(std::string_view text) {
  if (text == "8") return ImageDepth::U8;
  if (text == "16") return ImageDepth::U16;
  if (text == "half") return ImageDepth::Half;
  if (text == "float") return ImageDepth::Float;
  return std::nullopt;
}

std::string_view image_depth_name(ImageDepth depth) {
  switch (depth) {
    case ImageDepth::U8:
      return "8";
    case ImageDepth::U16:
      return "16";
    case ImageDepth::Half:
      return "half";
    case ImageDepth::Float:
      return "float";
    case ImageDepth::Default:
      break;
  }
  return "default";
}

std::string image_depth_error(const std::filesystem::path& path, ImageDepth depth) {
  const FileType type = file_type(path);
  if (type == FileType::Other || holds(type, resolve(type, depth))) return "";
  const char* which = type == FileType::Png    ? "PNG holds 8 or 16"
                      : type == FileType::Jpeg ? "JPEG holds 8 only"
                                               : "EXR holds half or float";
  return "--depth " + std::string(image_depth_name(depth)) + " does not fit `" + path.filename().string() +
         "`: " + which + " (TIFF holds 8, 16, half or float)";
}

bool is_supported_image_path(const std::filesystem::path& path) {
  return file_type(path) != FileType::Other;
}

std::string alpha_dropped_warning(const Image& image, const std::filesystem::path& path) {
  if (file_type(path) != FileType::Jpeg) return "";
  const size_t pixels = static_cast<size_t>(image.width) * image.height;
  size_t translucent = 0;
  for (size_t i = 0; i < pixels; ++i) translucent += image.rgba[i * 4 + 3] < 1.0f;
  if (translucent == 0) return "";
  return path.string() + ": JPEG holds no alpha: " + std::to_string(translucent) + " of " + std::to_string(pixels) +
         " pixels are not opaque and are written over black (.png, .tif or .exr keep alpha)";
}

void write_image(const Image& image, const std::filesystem::path& path, ImageDepth requested,
                 const std::vector<std::pair<std::string, std::string>>& attributes) {
  const std::string ext = extension(path);
  const FileType type = file_type(path);
  if (type == FileType::Other)
    throw Error(codes::image_write,
                path.string() + ": unsupported image type `" + ext + "` (use .png, .jpg, .tif or .exr)", 2);
  if (std::string why = image_depth_error(path, requested); !why.empty())
    throw Error(codes::image_write, why, 2);
  // A folder, FIFO or device of that name would otherwise be found only at the final rename (or
  // be replaced by it), after the whole frame was rendered and encoded.
  if (std::string why = input::output_problem(path); !why.empty())
    throw Error(codes::image_write, path.string() + ": " + why, 2);
  const ImageDepth depth = resolve(type, requested);
  const bool jpeg = type == FileType::Jpeg;
  const int channels = jpeg ? 3 : 4;
  const size_t pixels = static_cast<size_t>(image.width) * image.height;

  const std::filesystem::path destination = input::output_destination(path);
  // Removed on every way out but the rename, a signal's included.
  input::Temporary temporary(input::temporary_sibling(destination), input::TemporaryKind::file);
  const std::filesystem::path& tmp = temporary.path();

  namespace codec = lightfield::codec;
  codec::WriteSpec spec;
  spec.width = image.width;
  spec.height = image.height;
  spec.channels = channels;
  spec.sample = depth == ImageDepth::U8     ? codec::Sample::u8
                : depth == ImageDepth::U16  ? codec::Sample::u16
                : depth == ImageDepth::Half ? codec::Sample::half
                                            : codec::Sample::f32;
  if (channels == 4) spec.alpha_channel = 3;
  spec.attributes = attributes;
  if (type == FileType::Exr) spec.attributes.emplace_back("compression", "zip");
  if (type == FileType::Tiff) {
    spec.attributes.emplace_back("compression", "zip");
    // OpenImageIO writes half TIFFs as float unless asked (older readers lack 16-bit floats).
    if (depth == ImageDepth::Half) spec.int_attributes.emplace_back("tiff:half", 1);
  }
  codec::Outcome done;
  if (depth == ImageDepth::Half || depth == ImageDepth::Float) {
    // Floating-point files hold linear, premultiplied ("associated") colour: the frame as it is,
    // values above 1 (and, in float, above half's 65504) included.
    spec.attributes.emplace_back("oiio:ColorSpace", "linear");
    spec.pixels = codec::Sample::f32;
    done = codec::write(tmp, spec, image.rgba.data());
  } else {
    // Integer files: sRGB-encoded, straight alpha, rounded to the depth (JPEG has no alpha: the
    // colour over black).
    spec.attributes.emplace_back("oiio:ColorSpace", "sRGB");
    if (channels == 4) spec.int_attributes.emplace_back("oiio:UnassociatedAlpha", 1);
    const bool eight = depth == ImageDepth::U8;
    std::vector<unsigned char> bytes(eight ? pixels * static_cast<size_t>(channels) : 0);
    std::vector<std::uint16_t> words(eight ? 0 : pixels * static_cast<size_t>(channels));
    for (size_t i = 0; i < pixels; ++i) {
      const float* p = &image.rgba[i * 4];
      if (eight) {
        // The 8-bit encoders are exact inverses of the decoders light fields are read with.
        if (jpeg) {
          for (int k = 0; k < 3; ++k)
            bytes[i * 3 + k] = lightfield::srgb8_from_linear(std::clamp(p[k], 0.0f, 1.0f));
        } else {
          lightfield::encode_straight_srgb8(lightfield::Rgba{p[0], p[1], p[2], p[3]}, &bytes[i * 4]);
        }
      } else {
        float c[4];
        straight_srgb(p, c);
        for (int k = 0; k < 4; ++k) words[i * 4 + k] = static_cast<std::uint16_t>(c[k] * 65535.0f + 0.5f);
      }
    }
    spec.pixels = eight ? codec::Sample::u8 : codec::Sample::u16;
    done = codec::write(tmp, spec, eight ? static_cast<const void*>(bytes.data()) : static_cast<const void*>(words.data()));
  }
  if (done.status == codec::Status::no_writer)
    throw Error(codes::image_write, path.string() + ": no image writer for `" + ext + "`", 2);
  if (done.status == codec::Status::no_module) throw Error(codes::image_write, path.string() + ": " + done.message, 2);
  if (done.status != codec::Status::ok)
    throw Error(codes::image_write,
                path.string() + ": cannot write the image" + (done.message.empty() ? "" : ": " + done.message), 2);
  std::error_code ec;
  std::filesystem::rename(tmp, destination, ec);
  if (ec) throw Error(codes::image_write, path.string() + ": cannot write the image: " + ec.message(), 2);
  temporary.release();
}

}  // namespace lightshop::runtime
