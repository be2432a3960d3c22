#pragma once
// The standard library's signatures, read from stdlib/library.def (embedded) and expanded into
// concrete overloads over the interned types.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "types.h"

namespace lightshop::compiler {

enum class ParamTag { None, Camera, LightField };
enum class BuiltinLowering { Call, Value, PerLightField, CameraRay };
// What the light field a per-light-field function reads must hold (library.def `holds`).
enum class LightFieldUse { None, Color, Rays, Depth };
// The frame input a function reads (library.def `uses`), reported in the program interface.
enum class FrameInput { None, Time, Resolution, Mouse, Keys, Frame };

struct BuiltinParam {
  const Type* type = nullptr;
  std::string name;
  ParamTag tag = ParamTag::None;
};

struct BuiltinOverload {
  std::string name;
  const Type* result = nullptr;
  std::vector<BuiltinParam> params;
  std::string glsl;     // GLSL function (or value, or prefix for PerLightField)
  std::string snippet;  // stdlib/glsl snippet it needs, or empty for GLSL built-ins
  BuiltinLowering lowering = BuiltinLowering::Call;
  std::string doc;
  bool is_library = false;  // an Li function (not a GLSL math built-in)
  bool foldable = true;     // GLSL compilers evaluate it on constants (library.def `fold=no`)
  bool widen = false;       // scalar arguments are written as vectors of the result's size (library.def `widen`)
  LightFieldUse holds = LightFieldUse::None;  // library.def `holds`
  FrameInput uses = FrameInput::None;         // library.def `uses`
  int64_t cost = 0;                           // weight in the complexity estimate (library.def `cost`)
  std::string signature() const;  // "LtRay LiGetRay(LtInt camera, LtVec2 pixel, LtVec2 lensSample)"
};

struct BuiltinConstant {
  std::string name;
  const Type* type = nullptr;
  double value = 0;
  std::string doc;
};

struct Library {
  std::vector<BuiltinOverload> overloads;  // in table order
  std::vector<BuiltinConstant> constants;
  bool has_function(std::string_view name) const;
  // The overloads of `name` (indices into `overloads`, in table order), or nullptr.
  const std::vector<int>* find(std::string_view name) const;
  std::vector<std::string> names;  // distinct function names, in table order
  std::map<std::string, std::vector<int>, std::less<>> by_name;
  // The snippet of the per-light-field function that reads light fields holding `use`: it is
  // instantiated for those light fields only (other per-light-field snippets serve them all).
  std::map<std::string, LightFieldUse, std::less<>> snippet_holds;
  // The weight of one light-field lookup, as the complexity note states it.
  int64_t lookup_cost = 0;
};

// The embedded table, parsed on first use and shared by every compilation after (its overloads
// name only the types every TypeTable shares). Never changed once built.
const Library& standard_library();

}  // namespace lightshop::compiler
