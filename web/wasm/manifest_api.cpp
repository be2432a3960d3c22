// The manifest entry of the WebAssembly API (docs/web.md). The light-field library reports a bad
// manifest by throwing lightshop::lightfield::Error, so this file, the manifest parser and the
// scene parser (toml++ throws its parse errors) are the only code built with exception catching
// (web/wasm/CMakeLists.txt): elsewhere it would turn every call into a call through JavaScript.
#include <string>

#include "api_write.h"
#include "lightshop/lightfield/error.h"
#include "lightshop/lightfield/manifest.h"

namespace lf = lightshop::lightfield;
namespace modes = lightshop::modes;
using lightshop::web::give;
namespace shape = lightshop::shape;

extern "C" {

// A light-field manifest (lightfield.toml, or an .lsf file's metadata block), parsed and checked
// by the light-field library (api_shape.def's Manifest).
const char* ls_parse_manifest(const char* text, const char* name, int require_images) {
  shape::Manifest j;
  try {
    lf::Manifest m =
        lf::parse_manifest(text ? text : "", name ? name : "lightfield.toml", require_images != 0);
    const lf::Geometry& g = m.geometry;
    const lf::TwoPlane& tp = g.two_plane;
    const lf::SpherePlane& sp = g.sphere;
    j.ok = true;
    j.content = m.content == lf::Content::ray_table ? shape::Content::ray_table : shape::Content::color;
    j.images = m.images;
    if (m.premultiplied) j.premultiplied = *m.premultiplied;
    j.geometry = {g.parameterization == lf::Parameterization::sphere_plane
                      ? shape::Parameterization::sphere_plane
                      : shape::Parameterization::two_plane,
                  g.cols,
                  g.rows,
                  {tp.uv_min.x, tp.uv_min.y},
                  {tp.uv_max.x, tp.uv_max.y},
                  tp.uv_z,
                  {tp.st_min.x, tp.st_min.y},
                  {tp.st_max.x, tp.st_max.y},
                  tp.st_z,
                  {{sp.center.x, sp.center.y, sp.center.z},
                   sp.radius,
                   {sp.longitude.x, sp.longitude.y},
                   {sp.latitude.x, sp.latitude.y},
                   {sp.image_extent.x, sp.image_extent.y}}};
    for (int r = 0; r < g.rows && m.content == lf::Content::color && !m.images.empty(); ++r)
      for (int c = 0; c < g.cols; ++c) j.viewFiles.push_back(lf::view_file_name(m, c, r));
  } catch (const lf::Error& e) {
    j = shape::Manifest{};
    j.error = e.what();
  }
  return give<&ls_parse_manifest>(j);
}

}  // extern "C"
