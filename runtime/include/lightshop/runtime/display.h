#pragma once
// Lenticular displays (docs/quilts.md, "The panel render"): a Looking Glass's calibration, as its
// tools write it (`visual.json`), and the panel image rendered from it ray by ray: every subpixel
// shows the ray of its own view, shaded by the program, with no quilt in between.
//
//   runtime::DisplayCalibration cal = runtime::load_display_calibration("visual.json");
//   renderer.set_display(runtime::DisplayRays{cal, cal.view_cone_degrees});  // before load_program
//   runtime::Image panel = runtime::render_panel(renderer, cal);            // screenW × screenH
#include <array>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "lightshop/runtime/image.h"

namespace lightshop::runtime {

class Renderer;
class Context;

// At most this many subpixel cells (the vendor's shader holds 60 floats, 6 a cell).
inline constexpr int kMaxDisplayCells = 10;
// The largest calibration file read (a visual.json is about 1 KiB).
inline constexpr std::size_t kMaxCalibrationBytes = 1u << 20;
// The largest panel side: the largest image lsrender writes.
inline constexpr int kMaxDisplaySide = kMaxOutputSide;

struct DisplayCalibration {
  std::string serial;             // "" when the file has none
  double pitch = 0;               // lenticules per inch
  double slope = 0;               // the lenticules' slope, pixels down per pixel across (not 0)
  double center = 0;              // the view at the panel's lower-left corner, in lenticules
  double view_cone_degrees = 40;  // viewCone
  bool inv_view = true;           // invView: views run right to left within a lenticule
  double dpi = 0;                 // pixels per inch
  int screen_width = 0, screen_height = 0;
  bool flip_x = false;   // flipImageX: the subpixel step and the tilt change sign
  int cell_pattern = 0;  // CellPatternMode 0–4
  // subpixelCells: per cell, the R, G and B offsets (x, y) in pixels.
  std::vector<std::array<double, 6>> cells;

  // What the vendor's shader derives from them, per panel width: the lenticules across the panel's
  // width along the lens (pitch · screenW / DPI · cos(atan(1 / slope))), the tilt
  // (screenH / (screenW · slope), negated by flipImageX) and the subpixel step (1 / (3 · screenW),
  // negated by flipImageX).
  double lens_pitch() const;
  double tilt() const;
  double subpixel_step() const;
};

// The display rays' uniforms of a calibration (stdlib/glsl/display_rays.part), as the vendor's
// shader derives them: what the runtime's renderer and the page's bind, from one definition.
struct DisplayUniforms {
  std::array<float, 4> lens{};    // ls_display_lens: lens_pitch(), tilt(), center, subpixel_step()
  std::array<float, 2> screen{};  // ls_display_screen: screenW, screenH
  bool inv_view = true;           // ls_display_mode.y
  int cell_pattern = 0;           // ls_display_mode.z
  int cell_count = 0;             // ls_display_mode.w
  // ls_display_cells: per cell, the R, G and B offsets over the panel's width and height.
  std::array<float, 6 * kMaxDisplayCells> cells{};
};
DisplayUniforms display_uniforms(const DisplayCalibration& calibration);

// Parses and validates a calibration: the JSON object Looking Glass tools write, each number as
// `{"value": N}` (a bare number is taken too). Throws Error (R0109, at FILE:LINE:COL for JSON
// syntax, else at FILE naming the key) for anything else. `file` names the text in messages.
DisplayCalibration parse_display_calibration(std::string_view text, const std::string& file);
// Reads a regular file of at most 1 MiB (R0202, exit status 2, otherwise) and parses it.
DisplayCalibration load_display_calibration(const std::filesystem::path& path);

// What a renderer needs to draw display rays.
struct DisplayRays {
  DisplayCalibration calibration;
  double view_cone_degrees = 40;  // the calibration's viewCone unless the command line says otherwise
  int subpixel = 0;               // the subpixel being drawn (render_panel sets it)
};

// Renders the panel: the program three times at screenW × screenH, once per subpixel, each
// pixel's ray that of its subpixel's view (CompileOptions::display_rays); the panel takes red
// from the first, green from the second, blue from the third, over black (alpha 1), as the
// panel shows it. The renderer must have been given set_display() before its program was loaded.
// A program that reads LiFrameIndex() is averaged over `frames` per subpixel (runtime/accumulate.h).
Image render_panel(Renderer& renderer, const DisplayCalibration& calibration, int frames = 1);

// Shows the panel in `window` (create_fullscreen_context on the display's monitor, the renderer's
// own context) until the window closes, Escape, or `stop()` says so: the three subpixel passes
// composed in the renderer's frame through colour masks, then copied to the window, pixel for pixel
// from the lower-left when the window is the panel's size (scaled to fit otherwise). Every frame
// is drawn afresh, LiTime() running on from the renderer's frame time. Returns the frames shown.
int show_panel(Renderer& renderer, Context& window, const DisplayCalibration& calibration,
               const std::function<bool()>& stop);

}  // namespace lightshop::runtime
