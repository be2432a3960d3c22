#include "metadata.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "../diagnostic_codes.h"
#include "lightshop/compiler/vocabulary.h"

namespace lightshop::compiler {

const std::vector<MetadataKey>& metadata_keys() {
  static const std::vector<MetadataKey> keys = {
      {"float", "min", "The smallest value a control offers (per component for vectors)."},
      {"float", "max", "The largest value a control offers (per component for vectors)."},
      {"float", "step", "How much one step of a drag or slider changes the value (positive)."},
      {"string", "label", "The name a control shows instead of the uniform's."},
      {"string", "help", "A sentence a control shows on hover."},
      {"string", "widget", "The control: \"slider\", \"number\" or \"color\" (default: chosen by the type)."},
  };
  return keys;
}

const std::vector<std::pair<std::string_view, std::string_view>>& metadata_widgets() {
  static const std::vector<std::pair<std::string_view, std::string_view>> widgets = {
      {"slider", "a slider from `min` to `max` (both needed); LtFloat, LtInt and their vectors"},
      {"number", "a number field changed by dragging or typing; LtFloat, LtInt and their vectors"},
      {"color", "a colour picker; LtVec3 (RGB) or LtVec4 (RGBA, premultiplied as LtColor)"},
  };
  return widgets;
}

namespace {

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The metadata key closest to a misspelt one ("mni" -> "min"), or "" when none is close: the
// language's one "did you mean" over the key names.
std::string closest_key(std::string_view word) {
  std::vector<std::string> names;
  for (const MetadataKey& k : metadata_keys()) names.emplace_back(k.name);
  return closest_match(word, names);
}

bool is_float_type(std::string_view t) {
  return t == "float" || t == "LtFloat";
}
bool is_int_type(std::string_view t) {
  return t == "int" || t == "LtInt";
}

}  // namespace

bool is_color_uniform(const Type& type, std::string_view spelling, const UniformMetadata& metadata) {
  if (metadata.widget == "color") return true;
  return metadata.widget.empty() && spelling == "LtColor" && type.is_vector() &&
         type.scalar == TypeKind::Float;
}

UniformMetadata check_metadata(const Metadata& metadata, const Type& type, std::string_view name,
                               const std::vector<double>& default_value, DiagnosticList& diagnostics) {
  UniformMetadata out;
  const std::string uniform = "`" + std::string(name) + "`";
  const bool numeric = (type.is_numeric_scalar() || (type.is_vector() && type.scalar != TypeKind::Bool));
  const bool integer = type.base() == TypeKind::Int && !type.is_matrix();
  std::vector<const MetadataEntry*> seen;
  Span min_at{}, max_at{}, widget_at{};
  for (const MetadataEntry& e : metadata.entries) {
    auto key = std::find_if(metadata_keys().begin(), metadata_keys().end(),
                            [&](const MetadataKey& k) { return k.name == e.name; });
    if (key == metadata_keys().end()) {
      std::string known;
      for (const MetadataKey& k : metadata_keys()) known += (known.empty() ? "" : ", ") + std::string(k.name);
      std::string best = closest_key(e.name);
      Diagnostic& d = diagnostics.error(
          codes::kInvalidMetadata, e.name_span,
          "unknown metadata `" + std::string(e.name) + "`" +
              (best.empty() ? std::string() : "; did you mean `" + best + "`?") + " (known: " + known + ")");
      if (!best.empty()) d.fixes.push_back(DiagnosticFix{e.name_span, best});
      continue;
    }
    auto previous =
        std::find_if(seen.begin(), seen.end(), [&](const MetadataEntry* p) { return p->name == e.name; });
    if (previous != seen.end()) {
      Diagnostic& d = diagnostics.error(codes::kInvalidMetadata, e.name_span,
                                        "metadata `" + std::string(e.name) + "` is given twice");
      d.notes.push_back({(*previous)->name_span, true, "first given here"});
      continue;
    }
    seen.push_back(&e);
    const bool is_number_key = key->type == "float";
    if (is_number_key) {
      if (!is_float_type(e.type) && !is_int_type(e.type)) {
        diagnostics.error(codes::kInvalidMetadata, e.type_span,
                          "`" + std::string(e.name) + "` is a number: write `float " + std::string(e.name) +
                              "` (or `int` for an LtInt uniform)");
        continue;
      }
      if (e.value_kind != MetadataEntry::Value::Number) {
        diagnostics.error(codes::kInvalidMetadata, e.value_span,
                          "`" + std::string(e.name) + "` must be a number");
        continue;
      }
      if (is_int_type(e.type) && !e.is_integer) {
        diagnostics.error(
            codes::kInvalidMetadata, e.value_span,
            "`int " + std::string(e.name) + "` must be an integer, found " + number_text(e.number));
        continue;
      }
      if (!numeric) {
        diagnostics.error(codes::kInvalidMetadata, e.name_span,
                          "`" + std::string(e.name) + "` applies to numbers and vectors of numbers, and " +
                              uniform + " is " + type.name);
        continue;
      }
      if (integer && e.number != std::floor(e.number)) {
        diagnostics.error(codes::kInvalidMetadata, e.value_span,
                          uniform + " is " + type.name + ", so `" + std::string(e.name) +
                              "` must be a whole number, found " + number_text(e.number));
        continue;
      }
      if (e.name == "min") {
        out.min = e.number;
        min_at = e.value_span;
      } else if (e.name == "max") {
        out.max = e.number;
        max_at = e.value_span;
      } else {
        if (e.number <= 0) {
          diagnostics.error(codes::kInvalidMetadata, e.value_span,
                            "`step` must be positive, found " + number_text(e.number));
          continue;
        }
        out.step = e.number;
      }
      continue;
    }
    // Strings.
    if (e.type != "string") {
      diagnostics.error(
          codes::kInvalidMetadata, e.type_span,
          "`" + std::string(e.name) + "` is a string: write `string " + std::string(e.name) + " = \"...\"`");
      continue;
    }
    if (e.value_kind != MetadataEntry::Value::String) {
      diagnostics.error(codes::kInvalidMetadata, e.value_span,
                        "`" + std::string(e.name) + "` must be a string in `\"...\"`");
      continue;
    }
    if (e.name == "label")
      out.label = e.text;
    else if (e.name == "help")
      out.help = e.text;
    else {
      auto w = std::find_if(metadata_widgets().begin(), metadata_widgets().end(),
                            [&](const auto& p) { return p.first == e.text; });
      if (w == metadata_widgets().end()) {
        std::string known;
        for (const auto& p : metadata_widgets())
          known += (known.empty() ? "\"" : ", \"") + std::string(p.first) + "\"";
        diagnostics.error(codes::kInvalidMetadata, e.value_span,
                          "unknown widget \"" + e.text + "\" (known: " + known + ")");
        continue;
      }
      if (e.text == "color" && !(type.is_vector() && type.scalar == TypeKind::Float && type.size >= 3)) {
        diagnostics.error(codes::kInvalidMetadata, e.value_span,
                          "a colour is an LtVec3 or an LtVec4, and " + uniform + " is " + type.name);
        continue;
      }
      if ((e.text == "slider" || e.text == "number") && !numeric) {
        diagnostics.error(codes::kInvalidMetadata, e.value_span,
                          "a " + e.text + " shows numbers, and " + uniform + " is " + type.name);
        continue;
      }
      out.widget = e.text;
      widget_at = e.value_span;
    }
  }
  if (out.min && out.max && *out.min > *out.max) {
    Diagnostic& d = diagnostics.error(
        codes::kInvalidMetadata, max_at,
        "`max` (" + number_text(*out.max) + ") is less than `min` (" + number_text(*out.min) + ")");
    d.notes.push_back({min_at, true, "`min` given here"});
    out.min.reset();  // neither bound means anything now (and the default is not judged by them)
    out.max.reset();
  }
  if (out.widget == "slider" && !(out.min && out.max)) {
    diagnostics.error(codes::kInvalidMetadata, widget_at, "a slider needs both `min` and `max`");
    out.widget.clear();
  }
  if (numeric && !default_value.empty() && (out.min || out.max)) {
    for (double v : default_value) {
      if ((out.min && v < *out.min) || (out.max && v > *out.max)) {
        const bool below = out.min && v < *out.min;
        diagnostics.add(Diagnostic{Severity::Warning,
                                   std::string(codes::kDefaultOutsideRange),
                                   metadata.span,
                                   "the default of " + uniform + " (" + number_text(v) + ") is " +
                                       (below ? "below its `min` (" + number_text(*out.min) + ")"
                                              : "above its `max` (" + number_text(*out.max) + ")"),
                                   {}});
        break;
      }
    }
  }
  return out;
}

}  // namespace lightshop::compiler
