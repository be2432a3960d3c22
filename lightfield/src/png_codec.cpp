#include "png_codec.h"

#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <vector>

#include "lightshop/lightfield/import.h"

namespace lightshop::lightfield::codec {
namespace {

// libpng reports errors by longjmp: every function below that calls into it sets the jump point
// with only trivially destructible locals alive, and the handle's destructor frees everything.
struct Handle {
  png_structp png = nullptr;
  png_infop info = nullptr;
  std::FILE* file = nullptr;
  bool writing = false;
  char message[256] = {};
  ~Handle() {
    if (writing)
      png_destroy_write_struct(&png, info ? &info : nullptr);
    else
      png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
    if (file) std::fclose(file);
  }
};

void on_error(png_structp png, png_const_charp text) {
  auto* h = static_cast<Handle*>(png_get_error_ptr(png));
  std::snprintf(h->message, sizeof h->message, "%s", text ? text : "libpng error");
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}

bool read_info(Handle& h) {
  if (setjmp(png_jmpbuf(h.png))) return false;
  png_init_io(h.png, h.file);
  png_read_info(h.png, h.info);
  return true;
}

bool read_rows(Handle& h, png_bytepp rows) {
  if (setjmp(png_jmpbuf(h.png))) return false;
  png_set_interlace_handling(h.png);
  png_read_update_info(h.png, h.info);
  png_read_image(h.png, rows);
  return true;
}

struct Text {
  png_textp items = nullptr;
  int count = 0;
};

bool write_all(Handle& h, int width, int height, int color_type, int bit_depth, Text text, png_bytepp rows) {
  if (setjmp(png_jmpbuf(h.png))) return false;
  png_init_io(h.png, h.file);
  // OpenImageIO's deflate settings (libpng alone would pick Z_FILTERED for filtered rows).
  png_set_compression_level(h.png, 6);
  png_set_compression_strategy(h.png, Z_DEFAULT_STRATEGY);
  png_set_IHDR(h.png, h.info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), bit_depth,
               color_type, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // OpenImageIO's PNG writer, chunk for chunk: sRGB with its gAMA and cHRM, a zero oFFs, the
  // string attributes as tEXt.
  png_set_sRGB_gAMA_and_cHRM(h.png, h.info, PNG_sRGB_INTENT_ABSOLUTE);
  png_set_oFFs(h.png, h.info, 0, 0, PNG_OFFSET_PIXEL);
  if (text.count > 0) png_set_text(h.png, h.info, text.items, text.count);
  png_write_info(h.png, h.info);
  png_write_image(h.png, rows);
  png_write_end(h.png, nullptr);
  return true;
}

bool iequals(const std::string& a, const char* b) {
  const size_t n = std::strlen(b);
  if (a.size() != n) return false;
  for (size_t i = 0; i < n; ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

// Attributes OpenImageIO's PNG writer renames, skips or turns into chunks other than tEXt.
bool special_attribute(const std::string& name) {
  for (const char* s : {"planarconfig", "compression", "ResolutionUnit", "XResolution", "YResolution",
                        "Artist", "name", "DocumentName", "description", "ImageDescription", "DateTime",
                        "ICCProfile", "Software", "oiio:Gamma", "PixelAspectRatio"})
    if (iequals(name, s)) return true;
  return name.starts_with("png:") || name.starts_with("oiio:");
}

}  // namespace

std::optional<Outcome> read_png(const std::filesystem::path& path, const ChooseTarget& choose) {
  Handle h;
  h.file = std::fopen(path.c_str(), "rb");
  if (!h.file) return std::nullopt;  // OpenImageIO says why
  unsigned char signature[8] = {};
  if (std::fread(signature, 1, 8, h.file) != 8 || png_sig_cmp(signature, 0, 8) != 0) return std::nullopt;
  h.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &h, on_error, on_warning);
  if (!h.png) return std::nullopt;
  h.info = png_create_info_struct(h.png);
  if (!h.info) return std::nullopt;
  png_set_sig_bytes(h.png, 8);
  if (!read_info(h)) return Outcome{Status::open_failed, h.message};
  const int bit_depth = png_get_bit_depth(h.png, h.info), color_type = png_get_color_type(h.png, h.info);
  int channels = 0;
  if (color_type == PNG_COLOR_TYPE_GRAY) channels = 1;
  if (color_type == PNG_COLOR_TYPE_GRAY_ALPHA) channels = 2;
  if (color_type == PNG_COLOR_TYPE_RGB) channels = 3;
  if (color_type == PNG_COLOR_TYPE_RGB_ALPHA) channels = 4;
  // Palettes, transparency chunks and other depths are expanded or converted by the reader.
  if (bit_depth != 8 || channels == 0 || png_get_valid(h.png, h.info, PNG_INFO_tRNS)) return std::nullopt;
  Header header;
  header.width = static_cast<int>(png_get_image_width(h.png, h.info));
  header.height = static_cast<int>(png_get_image_height(h.png, h.info));
  header.channels = channels;
  header.sample = Sample::u8;
  png_textp text = nullptr;
  int text_count = 0;
  png_get_text(h.png, h.info, &text, &text_count);
  for (int i = 0; i < text_count; ++i)
    if (text[i].key && std::strcmp(text[i].key, kQuiltGeometryAttribute) == 0 && text[i].text)
      header.quilt_geometry.assign(text[i].text,
                                   text[i].text_length ? text[i].text_length : text[i].itxt_length);
  const Target t = choose(header);
  if (t.channels <= 0) return Outcome{};
  if (t.as_float) return std::nullopt;  // OpenImageIO's own u8-to-float conversion
  const size_t w = static_cast<size_t>(header.width);
  std::vector<png_bytep> rows(static_cast<size_t>(header.height));
  std::vector<std::uint8_t> whole;
  auto* out = static_cast<std::uint8_t*>(t.pixels);
  if (t.channels == channels) {
    for (size_t y = 0; y < rows.size(); ++y) rows[y] = out + y * w * static_cast<size_t>(channels);
  } else {
    whole.resize(rows.size() * w * static_cast<size_t>(channels));
    for (size_t y = 0; y < rows.size(); ++y) rows[y] = whole.data() + y * w * static_cast<size_t>(channels);
  }
  if (!read_rows(h, rows.data())) return Outcome{Status::read_failed, h.message};
  if (t.channels != channels) {
    const size_t n = w * rows.size(), keep = static_cast<size_t>(std::min(t.channels, channels));
    std::memset(out, 0, n * static_cast<size_t>(t.channels));
    for (size_t i = 0; i < n; ++i)
      std::memcpy(out + i * static_cast<size_t>(t.channels), whole.data() + i * static_cast<size_t>(channels),
                  keep);
  }
  return Outcome{};
}

std::optional<Outcome> write_png(const std::filesystem::path& path, const WriteSpec& spec, const void* data) {
  const bool sixteen = spec.sample == Sample::u16;
  if ((spec.sample != Sample::u8 && !sixteen) || spec.pixels != spec.sample || spec.channels < 1 ||
      spec.channels > 4)
    return std::nullopt;
  bool srgb = false, unassociated = false;
  std::vector<std::pair<std::string, std::string>> text;
  for (const auto& [name, value] : spec.attributes) {
    if (name == "oiio:ColorSpace") {
      srgb = value == "sRGB";
      if (!srgb) return std::nullopt;
    } else if (special_attribute(name)) {
      return std::nullopt;
    }
    // A name set twice keeps its first place, as in an ImageSpec.
    auto same =
        std::find_if(text.begin(), text.end(), [&name = name](const auto& p) { return p.first == name; });
    if (same != text.end())
      same->second = value;
    else
      text.emplace_back(name, value);
  }
  for (const auto& [name, value] : spec.int_attributes) {
    if (name != "oiio:UnassociatedAlpha") return std::nullopt;
    unassociated = value != 0;
  }
  const bool has_alpha = spec.channels == 2 || spec.channels == 4;
  // OpenImageIO would premultiply associated alpha on the way out.
  if (!srgb || (has_alpha && (!unassociated || spec.alpha_channel != spec.channels - 1))) return std::nullopt;
  const int color_type = spec.channels == 1   ? PNG_COLOR_TYPE_GRAY
                         : spec.channels == 2 ? PNG_COLOR_TYPE_GRAY_ALPHA
                         : spec.channels == 3 ? PNG_COLOR_TYPE_RGB
                                              : PNG_COLOR_TYPE_RGB_ALPHA;
  std::vector<png_text> items(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    items[i].compression = PNG_TEXT_COMPRESSION_NONE;
    items[i].key = text[i].first.data();
    items[i].text = text[i].second.data();
    items[i].text_length = text[i].second.size();
  }
  // PNG stores 16-bit samples big-endian.
  const size_t row_bytes =
      static_cast<size_t>(spec.width) * static_cast<size_t>(spec.channels) * (sixteen ? 2 : 1);
  std::vector<std::uint8_t> swapped;
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  if (sixteen) {
    swapped.resize(row_bytes * static_cast<size_t>(spec.height));
    for (size_t i = 0; i < swapped.size(); i += 2) {
      swapped[i] = bytes[i + 1];
      swapped[i + 1] = bytes[i];
    }
    bytes = swapped.data();
  }
  std::vector<png_bytep> rows(static_cast<size_t>(spec.height));
  for (size_t y = 0; y < rows.size(); ++y) rows[y] = const_cast<png_bytep>(bytes + y * row_bytes);

  Handle h;
  h.writing = true;
  h.file = std::fopen(path.c_str(), "wb");
  if (!h.file)
    return Outcome{Status::write_failed, std::string("cannot open for writing: ") + std::strerror(errno)};
  h.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &h, on_error, on_warning);
  if (!h.png) return Outcome{Status::write_failed, "out of memory"};
  h.info = png_create_info_struct(h.png);
  if (!h.info) return Outcome{Status::write_failed, "out of memory"};
  if (!write_all(h, spec.width, spec.height, color_type, sixteen ? 16 : 8,
                 Text{items.data(), static_cast<int>(items.size())}, rows.data()))
    return Outcome{Status::write_failed, h.message};
  std::FILE* f = h.file;
  h.file = nullptr;
  if (std::fclose(f) != 0)
    return Outcome{Status::write_failed, std::string("cannot write: ") + std::strerror(errno)};
  return Outcome{};
}

}  // namespace lightshop::lightfield::codec
