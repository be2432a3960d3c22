#pragma once
// Rendered images and image files; no GL (the CPU backend writes through this too).
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace lightshop::runtime {

// Linear premultiplied RGBA floats, rows top first.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<float> rgba;
  const float* pixel(int x, int y) const { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
};

// Sample depth of an image file (`lsrender --depth`). Integer depths hold sRGB-encoded colour with
// straight alpha; half and float hold linear premultiplied colour, as rendered. Default: 8 for
// PNG, JPEG and TIFF, half for EXR. PNG takes 8 or 16, TIFF any, EXR half or float, JPEG 8.
enum class ImageDepth { Default, U8, U16, Half, Float };
std::optional<ImageDepth> parse_image_depth(std::string_view text);  // "8" | "16" | "half" | "float"
std::string_view image_depth_name(ImageDepth depth);
// "" when files of `path`'s type hold `depth`, else a message saying which depths they hold.
std::string image_depth_error(const std::filesystem::path& path, ImageDepth depth);

// Writes PNG, JPEG (composited over black), TIFF or EXR, chosen by the extension, at `depth`,
// with string `attributes` (name, value) where the format keeps them (PNG, EXR). Atomic: a
// temporary file beside `path` is renamed onto it, so a failed or interrupted write leaves no
// partial file, and only where nothing or a regular file is (input::output_problem). Throws
// Error (R0201; 2 for a depth the type cannot hold).
void write_image(const Image& image, const std::filesystem::path& path, ImageDepth depth = ImageDepth::Default,
                 const std::vector<std::pair<std::string, std::string>>& attributes = {});
bool is_supported_image_path(const std::filesystem::path& path);
// "" unless `path` is a JPEG and `image` has pixels that are not opaque (alpha < 1), which a JPEG
// cannot hold: then the warning to print, naming the file and how many pixels lose their alpha.
std::string alpha_dropped_warning(const Image& image, const std::filesystem::path& path);

// Largest output side: a float readback of 8192² is 1 GiB, which is where a mistake is likelier
// than a wish.
inline constexpr int kMaxOutputSide = 8192;

}  // namespace lightshop::runtime
