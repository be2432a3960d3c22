#include "probe.h"

#include <fstream>
#include <sstream>
#include <vector>

#include "lightshop/lightfield/io.h"

#define STB_IMAGE_WRITE_STATIC
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wshadow"
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop

namespace lightshop::live::ui {

namespace fs = std::filesystem;

bool Probe::take_request() {
  if (folder_.empty()) return false;
  fs::path request = folder_ / "request";
  std::error_code ec;
  if (!fs::is_regular_file(request, ec)) return false;
  std::ifstream in(request);
  std::string token;
  std::getline(in, token);
  in.close();
  fs::remove(request, ec);
  token_ = token;
  return true;
}

void Probe::answer(const runtime::Gl& gl, int width, int height, nlohmann::json state) {
  std::vector<unsigned char> pixels(static_cast<size_t>(width) * height * 3);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, pixels.data());
  lightfield::write_atomically(folder_ / "window.png", [&](const fs::path& tmp) {
    stbi_flip_vertically_on_write(1);  // GL rows are bottom first
    if (!stbi_write_png(tmp.c_str(), width, height, 3, pixels.data(), width * 3))
      throw std::runtime_error(tmp.string() + ": cannot write");
  });
  state["token"] = token_;
  lightfield::write_atomically(folder_ / "state.json", [&](const fs::path& tmp) {
    std::ofstream out(tmp);
    out << state.dump(1) << "\n";
    if (!out) throw std::runtime_error(tmp.string() + ": cannot write");
  });
}

}  // namespace lightshop::live::ui
