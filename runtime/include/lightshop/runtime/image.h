#pragma once
// Rendered images and image files; no GL (the CPU backend writes through this too).
#include <filesystem>
#include <vector>

namespace lightshop::runtime {

// Linear premultiplied RGBA floats, rows top first.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<float> rgba;
  const float* pixel(int x, int y) const { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
};

// Writes PNG/JPEG/TIFF (8-bit sRGB, straight alpha; JPEG composited over black) or EXR (half,
// linear premultiplied), chosen by the extension. Atomic: a temporary file beside `path` is
// renamed onto it, so a failed or interrupted write leaves no partial file. Throws Error (R0201).
void write_image(const Image& image, const std::filesystem::path& path);
bool is_supported_image_path(const std::filesystem::path& path);

// Largest output side: a float readback of 8192² is 1 GiB, which is where a mistake is likelier
// than a wish.
inline constexpr int kMaxOutputSide = 8192;

}  // namespace lightshop::runtime
