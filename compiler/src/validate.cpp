#include "validate.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <mutex>

namespace lightshop::compiler {
namespace {

void initialise_once() {
  static std::once_flag flag;
  std::call_once(flag, [] {
    glslang::InitializeProcess();
    std::atexit([] { glslang::FinalizeProcess(); });
  });
}

}  // namespace

ValidationResult validate_glsl(const std::string& text, Target target) {
  initialise_once();
  ValidationResult result;
  glslang::TShader shader(EShLangFragment);
  const char* strings[] = {text.c_str()};
  shader.setStrings(strings, 1);
  int version = 450;
  EProfile profile = ECoreProfile;
  if (target == Target::Glsl330) version = 330;
  if (target == Target::GlslEs300) {
    version = 300;
    profile = EEsProfile;
  }
  EShMessages messages = EShMsgDefault;
  if (target == Target::SpirV) {
    shader.setEnvInput(glslang::EShSourceGlsl, EShLangFragment, glslang::EShClientOpenGL, 100);
    shader.setEnvClient(glslang::EShClientOpenGL, glslang::EShTargetOpenGL_450);
    shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
    // No automatic mapping: the writer gives every uniform its location and every sampler its
    // binding (spirv_layout.h), as a host loading the SPIR-V must know them.
    messages = EShMessages(EShMsgSpvRules);
  }
  if (!shader.parse(GetDefaultResources(), version, profile, false, false, messages)) {
    result.log = shader.getInfoLog();
    return result;
  }
  // GLSL targets are validated as `glslangValidator` does without `-l`: the parse checks every
  // statement, type and call. Linking adds only the call-graph checks (recursion, calls without a
  // body), which the checker guarantees already (it rejects recursion and emits a body for every
  // function it calls), and glslang's call-graph checks take time quadratic in the number of
  // functions (10 000 small functions: several seconds). SPIR-V needs the linked stage.
  if (target != Target::SpirV) {
    result.ok = true;
    return result;
  }
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(messages)) {
    result.log = program.getInfoLog();
    return result;
  }
  {
    glslang::SpvOptions options;
    options.disableOptimizer = true;  // deterministic and fast; drivers optimise anyway
    glslang::GlslangToSpv(*program.getIntermediate(EShLangFragment), result.spirv, &options);
  }
  result.ok = true;
  return result;
}

}  // namespace lightshop::compiler
