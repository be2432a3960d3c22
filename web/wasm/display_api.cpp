// The panel render's entry of the WebAssembly API (docs/web.md, "Panel render"): a Looking Glass
// calibration (visual.json) parsed and validated by the runtime's own parser
// (runtime/src/display_calibration.cpp, which needs no GL), and the uniforms the display rays of
// a program compiled with `display_rays` read, derived by the runtime's display_uniforms. The
// parser reports a bad calibration by throwing runtime::Error (R0109), so this file is built with
// exception catching, as manifest_api.cpp is (web/wasm/CMakeLists.txt).
#include <string>

#include "api_write.h"
#include "lightshop/runtime/display.h"
#include "lightshop/runtime/error.h"

namespace runtime = lightshop::runtime;
namespace shape = lightshop::shape;
using lightshop::web::give;

namespace {

// What lsrender prints for a refused calibration: `LOCATION: error[CODE]: MESSAGE`.
shape::DisplayCalibrationResult refusal(const std::string& code, const std::string& location,
                                        const std::string& message) {
  shape::DisplayCalibrationResult r;
  r.ok = false;
  r.code = code;
  r.error = location + ": error[" + code + "]: " + message;
  r.location = location;
  r.message = message;
  return r;
}

}  // namespace

extern "C" {

// {ok, calibration} or {ok: false, code, error, location, message} (api_shape.def's
// DisplayCalibrationResult): the calibration `text` of a file called `name`, over
// kMaxCalibrationBytes refused as lsrender refuses the file (R0202).
const char* ls_display_calibration(const char* text, const char* name) {
  const std::string file = name && *name ? name : "visual.json";
  const std::string body = text ? text : "";
  if (body.size() > runtime::kMaxCalibrationBytes)
    return give<&ls_display_calibration>(
        refusal(runtime::codes::io, file,
                "is too large (" + std::to_string(body.size()) + " bytes; the limit is " +
                    std::to_string(runtime::kMaxCalibrationBytes >> 20) + " MiB)"));
  try {
    const runtime::DisplayCalibration c = runtime::parse_display_calibration(body, file);
    const runtime::DisplayUniforms u = runtime::display_uniforms(c);
    shape::DisplayCalibrationResult r;
    r.ok = true;
    shape::DisplayCalibration& out = r.calibration.emplace();
    out.serial = c.serial;
    out.screenW = c.screen_width;
    out.screenH = c.screen_height;
    out.viewCone = c.view_cone_degrees;
    out.lens = {u.lens[0], u.lens[1], u.lens[2], u.lens[3]};
    out.invView = u.inv_view;
    out.cellPattern = u.cell_pattern;
    out.cellCount = u.cell_count;
    out.cells.assign(u.cells.begin(), u.cells.end());
    return give<&ls_display_calibration>(r);
  } catch (const runtime::Error& e) {
    return give<&ls_display_calibration>(
        refusal(e.code(), e.location().empty() ? file : e.location(), e.message()));
  }
}

}  // extern "C"
