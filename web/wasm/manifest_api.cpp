// The manifest entry of the WebAssembly API (docs/web.md). The light-field library reports a bad
// manifest by throwing lightshop::lightfield::Error, so this file, the manifest parser and the
// scene parser (toml++ throws its parse errors) are the only code built with exception catching
// (web/wasm/CMakeLists.txt): elsewhere it would turn every call into a call through JavaScript.
#include <string>

#include "api.h"
#include "lightshop/lightfield/error.h"
#include "lightshop/lightfield/manifest.h"

namespace lf = lightshop::lightfield;
namespace modes = lightshop::modes;
using lightshop::web::give;
using nlohmann::json;

extern "C" {

// A light-field manifest (lightfield.toml, or an .lsf file's metadata block), parsed and checked
// by the light-field library: {ok, error, geometry, content, images, premultiplied}.
const char* ls_parse_manifest(const char* text, const char* name, int require_images) {
  json j;
  try {
    lf::Manifest m =
        lf::parse_manifest(text ? text : "", name ? name : "lightfield.toml", require_images != 0);
    const lf::Geometry& g = m.geometry;
    const lf::TwoPlane& tp = g.two_plane;
    const lf::SpherePlane& sp = g.sphere;
    j["ok"] = true;
    j["content"] = modes::name(m.content);
    j["images"] = m.images;
    j["premultiplied"] = m.premultiplied ? json(*m.premultiplied) : json(nullptr);
    j["geometry"] = {
        {"parameterization",
         g.parameterization == lf::Parameterization::sphere_plane ? "sphere-plane" : "two-plane"},
        {"cols", g.cols},
        {"rows", g.rows},
        {"uvMin", {tp.uv_min.x, tp.uv_min.y}},
        {"uvMax", {tp.uv_max.x, tp.uv_max.y}},
        {"uvZ", tp.uv_z},
        {"stMin", {tp.st_min.x, tp.st_min.y}},
        {"stMax", {tp.st_max.x, tp.st_max.y}},
        {"stZ", tp.st_z},
        {"sphere",
         {{"center", {sp.center.x, sp.center.y, sp.center.z}},
          {"radius", sp.radius},
          {"longitude", {sp.longitude.x, sp.longitude.y}},
          {"latitude", {sp.latitude.x, sp.latitude.y}},
          {"imageExtent", {sp.image_extent.x, sp.image_extent.y}}}}};
    json views = json::array();
    for (int r = 0; r < g.rows && m.content == lf::Content::color && !m.images.empty(); ++r)
      for (int c = 0; c < g.cols; ++c) views.push_back(lf::view_file_name(m, c, r));
    j["viewFiles"] = views;
  } catch (const lf::Error& e) {
    j = {{"ok", false}, {"error", e.what()}};
  }
  return give(j);
}

}  // extern "C"
