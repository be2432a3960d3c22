// The namer: a symbol keeps its own name in GLSL unless that name is GLSL's, the library's or
// the generated code's (any name starting with `ls`), or could not be written (`__`, a trailing
// `_`); then it becomes `lsu_NAME`. Since every name starting with `ls` is renamed, a kept name
// never meets one made here.
#include "names.h"

#include <set>

namespace lightshop::compiler {
namespace {

// GLSL keywords (all versions, including reserved ones) and built-in function names that a user
// name must not collide with.
const std::set<std::string, std::less<>>& reserved_words() {
  static const std::set<std::string, std::less<>> words = [] {
    const char* list[] = {
        "attribute", "const", "uniform", "varying", "buffer", "shared", "coherent", "volatile", "restrict",
        "readonly", "writeonly", "atomic_uint", "layout", "centroid", "flat", "smooth", "noperspective",
        "patch", "sample", "break", "continue", "do", "for", "while", "switch", "case", "default", "if",
        "else", "subroutine", "in", "out", "inout", "float", "double", "int", "void", "bool", "true", "false",
        "invariant", "precise", "discard", "return", "mat2", "mat3", "mat4", "dmat2", "dmat3", "dmat4",
        "mat2x2", "mat2x3", "mat2x4", "mat3x2", "mat3x3", "mat3x4", "mat4x2", "mat4x3", "mat4x4", "vec2",
        "vec3", "vec4", "ivec2", "ivec3", "ivec4", "bvec2", "bvec3", "bvec4", "dvec2", "dvec3", "dvec4",
        "uint", "uvec2", "uvec3", "uvec4", "lowp", "mediump", "highp", "precision", "struct", "common",
        "partition", "active", "asm", "class", "union", "enum", "typedef", "template", "this", "resource",
        "goto", "inline", "noinline", "public", "static", "extern", "external", "interface", "long", "short",
        "half", "fixed", "unsigned", "superp", "input", "output", "hvec2", "hvec3", "hvec4", "fvec2", "fvec3",
        "fvec4", "sampler3DRect", "filter", "sizeof", "cast", "namespace", "using", "main", "texture",
        "texture2D", "textureLod", "textureGrad", "texelFetch", "textureSize", "textureOffset", "textureProj",
        "dFdx", "dFdy", "fwidth", "sampler2D", "sampler3D", "samplerCube", "sampler2DArray", "isampler2D",
        "usampler2D", "image2D", "fma", "frexp", "ldexp", "modf", "floatBitsToInt", "intBitsToFloat",
        "packUnorm2x16", "unpackUnorm2x16", "packHalf2x16", "unpackHalf2x16", "bitCount", "findLSB",
        "findMSB", "barrier", "emit", "EmitVertex", "interpolateAtCentroid", "LtRay", "mix", "step", "any",
        "all", "not", "equal", "notEqual", "length", "distance", "dot", "cross", "normalize",
        // The rest of GLSL 4.50's and ES 3.00's built-in functions and opaque types: redefining
        // or overloading a built-in is an error in ES, so no user name may take one.
        "atomicAdd", "atomicAnd", "atomicCompSwap", "atomicCounter", "atomicCounterDecrement",
        "atomicCounterIncrement", "atomicExchange", "atomicMax", "atomicMin", "atomicOr", "atomicXor",
        "bitfieldExtract", "bitfieldInsert", "bitfieldReverse", "dFdxCoarse", "dFdxFine", "dFdyCoarse",
        "dFdyFine", "EmitStreamVertex", "EndPrimitive", "EndStreamPrimitive", "floatBitsToUint",
        "fwidthCoarse", "fwidthFine", "groupMemoryBarrier", "imageAtomicAdd", "imageAtomicAnd",
        "imageAtomicCompSwap", "imageAtomicExchange", "imageAtomicMax", "imageAtomicMin", "imageAtomicOr",
        "imageAtomicXor", "imageLoad", "imageSamples", "imageSize", "imageStore", "imulExtended",
        "interpolateAtOffset", "interpolateAtSample", "memoryBarrier", "memoryBarrierAtomicCounter",
        "memoryBarrierBuffer", "memoryBarrierImage", "memoryBarrierShared", "noise1", "noise2", "noise3",
        "noise4", "packDouble2x32", "packSnorm2x16", "packSnorm4x8", "packUnorm4x8", "texelFetchOffset",
        "textureGather", "textureGatherOffset", "textureGatherOffsets", "textureGradOffset",
        "textureLodOffset", "textureProjGrad", "textureProjGradOffset", "textureProjLod",
        "textureProjLodOffset", "textureProjOffset", "textureQueryLevels", "textureQueryLod",
        "textureSamples", "uaddCarry", "uintBitsToFloat", "umulExtended", "unpackDouble2x32",
        "unpackSnorm2x16", "unpackSnorm4x8", "unpackUnorm4x8", "usubBorrow", "texture1D", "texture3D",
        "textureCube", "shadow1D", "shadow2D", "texture2DLod", "texture2DProj", "texture2DProjLod",
        "textureCubeLod", "ftransform", "sampler1D", "sampler2DShadow", "samplerCubeShadow",
        "sampler2DArrayShadow", "sampler2DMS", "samplerBuffer", "sampler2DRect", "sampler1DArray",
        "isampler3D", "usampler3D", "isamplerCube", "isampler2DArray", "usampler2DArray",
        "samplerExternalOES", "image3D", "imageCube", "image2DArray", "iimage2D", "uimage2D", "subroutine",
        "demote", "terminateInvocation"};
    std::set<std::string, std::less<>> s;
    for (const char* w : list) s.insert(w);
    return s;
  }();
  return words;
}

bool safe_name(const std::string& n) {
  if (n.rfind("gl_", 0) == 0 || n.rfind("ls", 0) == 0 || n.find("__") != std::string::npos) return false;
  if (!n.empty() && n.back() == '_') return false;
  return !reserved_words().count(n);
}

}  // namespace

GlslNames::GlslNames(const CheckedProgram& program) : names_(program.symbols.size()) {
  std::set<std::string> library_names;
  for (const BuiltinOverload& o : program.library.overloads) library_names.insert(o.name);
  for (size_t i = 0; i < program.symbols.size(); ++i) {
    const SymbolInfo& s = program.symbols[i];
    std::string& glsl_name = names_[i];
    if (s.kind == SymbolKind::BuiltinConstant || s.kind == SymbolKind::SceneCamera ||
        s.kind == SymbolKind::SceneLightField)
      continue;
    if (s.kind == SymbolKind::Function && s.name == "main" && s.decl == program.main) {
      glsl_name = "ls_main";
      continue;
    }
    if (safe_name(s.name) && !library_names.count(s.name)) {
      glsl_name = s.name;
    } else {
      std::string n = s.name;
      for (size_t p = n.find("__"); p != std::string::npos; p = n.find("__", p)) n.replace(p, 2, "_x_");
      if (!n.empty() && n.back() == '_') n += "x";
      glsl_name = "lsu_" + n;
    }
  }
}

}  // namespace lightshop::compiler
