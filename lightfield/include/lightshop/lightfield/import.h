#pragma once
// Importers for the formats people already have, and the quilt exporter
// (docs/lightfield-format.md, "Importing").

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lightshop/lightfield/io.h"
#include "lightshop/lightfield/lightfield.h"
#include "lightshop/lightfield/manifest.h"

namespace lightshop::lightfield {

// `lsfield import rgbd` (docs/depth.md, "RGB-D in"): one photo and its depth map, reprojected into
// a light field of cols x rows views. The defaults are the documented ones.
struct RgbdOptions {
  std::filesystem::path depth;  // the depth map as its own image; empty: the photo is side by side
  int cols = 9, rows = 9;
  double baseline = 0.1;        // the camera rectangle's width and height (each axis with > 1 camera)
  double fov_degrees = 60;      // the photo's horizontal field of view
  std::optional<double> focus;  // the st plane's distance (zero parallax); none: where mid grey lies
  double near_depth = 0.75;     // the depth white (1) maps to
  double far_depth = 1.5;       // the depth black (0) maps to
  bool linear = false;          // grey linear in depth; by default linear in 1 / depth (disparity)
};

// `--depth-curve`'s names: "inverse" (false) or "linear" (true); any other is an Error (usage).
bool rgbd_depth_curve_linear(const std::string& name);

struct ImportOptions {
  int grid_cols = 0, grid_rows = 0;  // --grid CxR (quilt, grid)
  std::string pattern;               // grid: file-name pattern, {row} {col} {index}
  std::filesystem::path parameters;  // hci: parameters.cfg (default: SRC/parameters.cfg)
  double viewcone_degrees = 35;      // quilt: the display's view cone (kQuiltViewConeDegrees)
  RgbdOptions rgbd;                  // rgbd
  Progress progress;
  int threads = 0;
};

struct Imported {
  LightField lightfield;
  Manifest manifest;  // geometry plus the [source] notes of the import
  // What the import assumed and the user should know ("no parameters.cfg: the defaults are
  // used: …"), each "PATH: warning: …"; the tools print them on standard error.
  std::vector<std::string> warnings;
};

Imported import_stanford(const std::filesystem::path& src, const ImportOptions& = {});
Imported import_hci(const std::filesystem::path& src, const ImportOptions& = {});
Imported import_quilt(const std::filesystem::path& src, const ImportOptions& = {});
Imported import_grid(const std::filesystem::path& src, const ImportOptions& = {});
// A colour photo with a depth map (side by side in the Looking Glass RGB-D convention, colour
// left and depth right, near = white; or options.rgbd.depth), forward-warped into each view with
// a z-buffer; what the photo does not see is transparent with depth +infinity. Two-plane, with a
// depth per view.
Imported import_rgbd(const std::filesystem::path& src, const ImportOptions& = {});
// By format name: "stanford", "hci", "quilt", "grid" or "rgbd".
Imported import_any(const std::string& format, const std::filesystem::path& src, const ImportOptions& = {});

// Recognises a source folder by its file names: "stanford" (out_RR_CC_Y_X.*), "hci"
// (input_Cam###.*), or "" when neither is there. Quilts and grids need naming.
std::string detect_format(const std::filesystem::path& src);

// Looking Glass quilts (docs/lightfield-format.md, "Quilts"). A quilt's view count is its tile
// count, cols x rows: the name `_qs{cols}x{rows}a{aspect}` says nothing else, so a quilt never
// has spare tiles.

// The angle the cameras of a quilt span when nothing says otherwise, in degrees: the Looking
// Glass convention's default, used by `lsfield import quilt` and `lsrender --quilt`.
inline constexpr double kQuiltViewConeDegrees = 35;

// `out` with the convention's `_qs{cols}x{rows}a{aspect}` inserted before the extension (`.png`
// when it has none). A name that already holds a suffix is kept when it says the same layout and
// aspect; another layout is an Error (usage), since the name would lie about the tiles.
std::filesystem::path quilt_path(const std::filesystem::path& out, int cols, int rows, double aspect);

// Quilts LightShop writes carry their exact two-plane geometry in this image attribute (PNG text
// chunk, EXR header), so an exported or rendered quilt imports back to the same cameras; without
// it the importer derives the geometry from the view cone and the aspect.
inline constexpr const char* kQuiltGeometryAttribute = "LightShop:QuiltGeometry";
std::string format_quilt_geometry(const TwoPlane& geometry);
// Nullopt unless `text` is exactly what format_quilt_geometry writes, with finite numbers and
// non-empty ranges (min <= max) whose planes differ.
std::optional<TwoPlane> parse_quilt_geometry(std::string_view text);

// A Looking Glass quilt of the light field's middle row of cameras (view 0 bottom-left). Tiles
// `cols` x `rows`, which must hold exactly the row's views (0: the most nearly square such
// layout). Returns the path written (quilt_path of `out`).
std::filesystem::path export_quilt(const LightField& lf, const std::filesystem::path& out, int cols = 0,
                                   int rows = 0);

}  // namespace lightshop::lightfield
