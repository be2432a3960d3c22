// The calibration of a lenticular display (docs/quilts.md, "The calibration file"): parsed and
// validated in a file of its own with no GL and no file system, so that the page's WebAssembly
// module (web/wasm) builds it too and refuses a calibration with the words lsrender uses.
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>

#include "lightshop/runtime/display.h"
#include "lightshop/runtime/error.h"

namespace lightshop::runtime {
namespace {

[[noreturn]] void fail(const std::string& file, const std::string& message) {
  throw Error(codes::display, file, message);
}

// `{"value": N}` or N; nullopt when the key is absent.
std::optional<double> number(const nlohmann::json& j, const char* key, const std::string& file) {
  auto it = j.find(key);
  if (it == j.end()) return std::nullopt;
  const nlohmann::json* v = &*it;
  if (v->is_object()) {
    auto inner = v->find("value");
    if (inner == v->end()) fail(file, std::string("`") + key + "` is an object without `value`");
    v = &*inner;
  }
  if (!v->is_number()) fail(file, std::string("`") + key + "` is not a number (nor {\"value\": NUMBER})");
  const double d = v->get<double>();
  if (!std::isfinite(d)) fail(file, std::string("`") + key + "` is not finite");
  return d;
}

double required(const nlohmann::json& j, const char* key, const std::string& file) {
  std::optional<double> d = number(j, key, file);
  if (!d) fail(file, std::string("the calibration has no `") + key + "`");
  return *d;
}

bool flag(const nlohmann::json& j, const char* key, bool fallback, const std::string& file) {
  std::optional<double> d = number(j, key, file);
  if (!d) return fallback;
  if (*d != 0 && *d != 1) fail(file, std::string("`") + key + "` is " + std::to_string(*d) + ", not 0 or 1");
  return *d == 1;
}

int whole(double d, const char* key, int lo, int hi, const std::string& file) {
  if (d != std::floor(d) || d < lo || d > hi)
    fail(file, std::string("`") + key + "` is " + std::to_string(d) + ", not a whole number from " +
                   std::to_string(lo) + " to " + std::to_string(hi));
  return static_cast<int>(d);
}

std::string line_column(std::string_view text, std::size_t byte) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < std::min(byte, text.size()); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return std::to_string(line) + ":" + std::to_string(column);
}

}  // namespace

double DisplayCalibration::lens_pitch() const {
  return pitch * screen_width / dpi * std::cos(std::atan(1.0 / slope));
}
double DisplayCalibration::tilt() const {
  return static_cast<double>(screen_height) / (screen_width * slope) * (flip_x ? -1 : 1);
}
double DisplayCalibration::subpixel_step() const {
  return 1.0 / (3.0 * screen_width) * (flip_x ? -1 : 1);
}

DisplayUniforms display_uniforms(const DisplayCalibration& c) {
  DisplayUniforms u;
  u.lens = {static_cast<float>(c.lens_pitch()), static_cast<float>(c.tilt()), static_cast<float>(c.center),
            static_cast<float>(c.subpixel_step())};
  u.screen = {static_cast<float>(c.screen_width), static_cast<float>(c.screen_height)};
  u.inv_view = c.inv_view;
  u.cell_pattern = c.cell_pattern;
  u.cell_count = static_cast<int>(std::min(c.cells.size(), static_cast<std::size_t>(kMaxDisplayCells)));
  for (std::size_t i = 0; i < static_cast<std::size_t>(u.cell_count); ++i)
    for (std::size_t k = 0; k < 6; ++k)
      u.cells[i * 6 + k] =
          static_cast<float>(c.cells[i][k] / (k % 2 == 0 ? c.screen_width : c.screen_height));
  return u;
}

DisplayCalibration parse_display_calibration(std::string_view text, const std::string& file) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    // The library's own text names the token; the position is ours.
    const std::size_t byte = e.byte > 0 ? e.byte - 1 : 0;
    throw Error(codes::display, file + ":" + line_column(text, byte),
                "the calibration is not valid JSON (a Looking Glass visual.json is one object)");
  }
  if (!j.is_object()) fail(file, "the calibration is not a JSON object (a Looking Glass visual.json is one)");
  DisplayCalibration c;
  if (auto s = j.find("serial"); s != j.end() && s->is_string()) c.serial = s->get<std::string>();
  c.pitch = required(j, "pitch", file);
  c.slope = required(j, "slope", file);
  c.center = required(j, "center", file);
  c.dpi = required(j, "DPI", file);
  c.screen_width = whole(required(j, "screenW", file), "screenW", 1, kMaxDisplaySide, file);
  c.screen_height = whole(required(j, "screenH", file), "screenH", 1, kMaxDisplaySide, file);
  c.view_cone_degrees = number(j, "viewCone", file).value_or(40.0);
  c.inv_view = flag(j, "invView", true, file);
  c.flip_x = flag(j, "flipImageX", false, file);
  if (std::optional<double> mode = number(j, "CellPatternMode", file))
    c.cell_pattern = whole(*mode, "CellPatternMode", 0, 4, file);
  if (!(c.pitch > 0)) fail(file, "`pitch` must be above 0 (lenticules per inch)");
  if (!(c.dpi > 0)) fail(file, "`DPI` must be above 0");
  if (c.slope == 0) fail(file, "`slope` must not be 0 (the lenticules' slope)");
  if (!(c.view_cone_degrees > 0 && c.view_cone_degrees < 180))
    fail(file, "`viewCone` must be above 0 and below 180 degrees");
  // A lenticule narrower than a pixel shows no views: the numbers are not a panel's.
  if (!(c.screen_width / c.lens_pitch() >= 1))
    fail(file, "`pitch`, `DPI` and `slope` make a lenticule narrower than a pixel (" +
                   std::to_string(c.lens_pitch()) + " across " + std::to_string(c.screen_width) + " pixels)");
  if (auto cells = j.find("subpixelCells"); cells != j.end()) {
    if (!cells->is_array()) fail(file, "`subpixelCells` is not an array");
    if (cells->size() > static_cast<std::size_t>(kMaxDisplayCells))
      fail(file, "`subpixelCells` has " + std::to_string(cells->size()) + " cells, more than " +
                     std::to_string(kMaxDisplayCells));
    static constexpr const char* kKeys[6] = {"ROffsetX", "ROffsetY", "GOffsetX",
                                             "GOffsetY", "BOffsetX", "BOffsetY"};
    for (std::size_t i = 0; i < cells->size(); ++i) {
      const nlohmann::json& cell = (*cells)[i];
      const std::string where = "subpixelCells[" + std::to_string(i) + "]";
      if (!cell.is_object()) fail(file, "`" + where + "` is not an object");
      std::array<double, 6> offsets{};
      for (int k = 0; k < 6; ++k) {
        std::optional<double> d = number(cell, kKeys[k], file);
        if (!d) fail(file, "`" + where + "` has no `" + kKeys[k] + "`");
        offsets[static_cast<std::size_t>(k)] = *d;
      }
      c.cells.push_back(offsets);
    }
  }
  return c;
}

}  // namespace lightshop::runtime
