#pragma once
// Design metadata on uniforms (`[[ float min = 0, string label = "Focus" ]]`): the checker's part.
#include <string_view>
#include <vector>

#include "../ast.h"
#include "../types.h"
#include "lightshop/compiler/compiler.h"

namespace lightshop::compiler {

// Checks `metadata` written on uniform `name` of type `type` (spelt `spelling`) with the constant
// default `default_value` (empty when none) and returns what it means. Problems are E0319
// (unknown names, wrong types, contradictions) and W0002 (the default outside min/max).
UniformMetadata check_metadata(const Metadata& metadata, const Type& type, std::string_view name,
                               const std::vector<double>& default_value, DiagnosticList& diagnostics);

// Whether a uniform shows as a colour: declared LtColor, or `string widget = "color"`.
bool is_color_uniform(const Type& type, std::string_view spelling, const UniformMetadata& metadata);

}  // namespace lightshop::compiler
