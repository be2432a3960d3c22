// The validator of a build without glslang (-DLIGHTSHOP_GLSLANG_VALIDATION=OFF, the WebAssembly
// build of web/): the GLSL text is returned unvalidated and the GL driver that compiles it — the
// browser's WebGL compiler — is the validator; its log maps back to the program's lines with
// map_driver_log() (docs/web.md). SPIR-V needs glslang, so that target is refused.
#include "../validate.h"

namespace lightshop::compiler {

ValidationResult validate_glsl(const std::string& /*text*/, Target target) {
  ValidationResult result;
  if (target == Target::SpirV) {
    result.log = "this build has no glslang (LIGHTSHOP_GLSLANG_VALIDATION=OFF), so it cannot produce SPIR-V";
    return result;
  }
  result.ok = true;
  return result;
}

}  // namespace lightshop::compiler
