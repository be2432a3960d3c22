#include "lightshop/interp/trace.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "lightshop/compiler/compiler.h"
#include "values.h"

namespace lightshop::interp {

namespace {

std::string number(float f) {
  if (std::isnan(f)) return "NaN";
  if (std::isinf(f)) return f > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", static_cast<double>(f));
  return buf;
}

std::string lane_text(const Value& v, int k) {
  switch (v.type->base()) {
    case TypeKind::Int:
      return std::to_string(v.lanes[k].i);
    case TypeKind::Bool:
      return v.lanes[k].i ? "true" : "false";
    default:
      return number(v.lanes[k].f);
  }
}

std::string lanes_text(const Value& v, int from, int n) {
  std::string s = "(";
  for (int k = 0; k < n; ++k)
    s += (k ? ", " : "") +
         (v.type->kind == TypeKind::Ray ? number(v.lanes[from + k].f) : lane_text(v, from + k));
  return s + ")";
}

nlohmann::json value_json(const Value& v) {
  auto lane = [&](int k) -> nlohmann::json {
    switch (v.type->base()) {
      case TypeKind::Int:
        return v.lanes[k].i;
      case TypeKind::Bool:
        return v.lanes[k].i != 0;
      default: {
        const float f = v.lanes[k].f;
        if (std::isfinite(f)) return static_cast<double>(f);
        return std::isnan(f) ? "NaN" : (f > 0 ? "inf" : "-inf");
      }
    }
  };
  if (v.type->kind == TypeKind::Array) {
    nlohmann::json a = nlohmann::json::array();
    for (const Value& e : v.elements) a.push_back(value_json(e));
    return a;
  }
  if (v.type->kind == TypeKind::Struct) {
    nlohmann::json o = nlohmann::json::object();
    for (size_t i = 0; i < v.elements.size() && i < v.type->fields.size(); ++i)
      o[v.type->fields[i].name] = value_json(v.elements[i]);
    return o;
  }
  if (v.type->kind == TypeKind::Ray) {
    auto vec = [&](int from) {
      nlohmann::json a = nlohmann::json::array();
      for (int k = 0; k < 3; ++k) {
        const float f = v.lanes[from + k].f;
        a.push_back(std::isfinite(f) ? nlohmann::json(static_cast<double>(f)) : nlohmann::json(number(f)));
      }
      return a;
    };
    return {{"pos", vec(0)}, {"dir", vec(3)}};
  }
  if (v.type->is_scalar()) return lane(0);
  nlohmann::json a = nlohmann::json::array();
  for (int k = 0; k < v.type->components(); ++k) a.push_back(lane(k));
  return a;
}

const char* kind_name(TraceKind k) {
  switch (k) {
    case TraceKind::Declaration:
      return "declaration";
    case TraceKind::Expression:
      return "expression";
    case TraceKind::If:
      return "if";
    case TraceKind::Loop:
      return "loop";
    case TraceKind::Return:
      return "return";
    case TraceKind::Call:
      return "call";
  }
  return "expression";
}

// The statement's first line as written, trimmed (and cut at 60 characters).
std::string source_excerpt(const SourceManager& sources, Span span) {
  const SourceFile& f = sources.file(span.file);
  std::string_view line = f.line_text(f.position(span.begin).line);
  const uint32_t column = f.position(span.begin).column;
  std::string text(line.substr(std::min<size_t>(line.size(), column - 1)));
  const size_t limit = span.end > span.begin ? span.end - span.begin : text.size();
  if (text.size() > limit) text.resize(limit);
  while (!text.empty() && (text.back() == ' ' || text.back() == '{')) text.pop_back();
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

}  // namespace

std::string format_value(const Value& v) {
  if (!v.type) return "?";
  if (v.type->kind == TypeKind::Ray)
    return "ray(pos " + lanes_text(v, 0, 3) + ", dir " + lanes_text(v, 3, 3) + ")";
  if (v.type->kind == TypeKind::Struct) {
    std::string s = v.type->name + "(";
    for (size_t i = 0; i < v.elements.size(); ++i) s += (i ? ", " : "") + format_value(v.elements[i]);
    // A recorded struct may hold only its first fields (kTraceValueScalars).
    if (v.elements.size() < v.type->fields.size()) s += ", …";
    return s + ")";
  }
  if (v.type->kind == TypeKind::Array) {
    std::string s = "[";
    for (size_t i = 0; i < v.elements.size(); ++i) {
      if (i == 8) {
        s += ", …";
        break;
      }
      s += (i ? ", " : "") + format_value(v.elements[i]);
    }
    // A recorded array may hold only its first elements (kTraceValueScalars).
    if (v.elements.size() <= 8 && v.elements.size() < static_cast<size_t>(v.type->size)) s += ", …";
    return s + "]";
  }
  if (v.type->is_scalar()) return lane_text(v, 0);
  if (v.type->is_matrix()) {
    const int n = v.type->size;
    std::string s = "mat(";
    for (int c = 0; c < n; ++c) s += (c ? ", " : "") + lanes_text(v, c * n, n);
    return s + ")";
  }
  return lanes_text(v, 0, v.type->components());
}

namespace {

// `value` as recorded: at most `budget` scalars, an array by its first elements. Sets
// `truncated` when something was left out.
Value bounded_copy(const Value& value, int& budget, bool& truncated) {
  if (!holds_elements(value.type)) {
    budget -= std::max(1, lane_count(value.type));
    return value;
  }
  Value out;
  out.type = value.type;
  for (const Value& e : value.elements) {
    if (budget <= 0) {
      truncated = true;
      break;
    }
    out.elements.push_back(bounded_copy(e, budget, truncated));
  }
  return out;
}

// Whether `value`'s recorded part equals `recorded` (which bounded_copy made from a value of its
// type); assign_recorded copies that part over `recorded`, element by element (no allocation).
bool same_recorded(const Value& recorded, const Value& value) {
  if (!holds_elements(value.type)) return lanes_equal(recorded, value);
  for (size_t i = 0; i < recorded.elements.size() && i < value.elements.size(); ++i)
    if (!same_recorded(recorded.elements[i], value.elements[i])) return false;
  return true;
}

void assign_recorded(Value& recorded, const Value& value) {
  if (!holds_elements(value.type)) {
    recorded = value;
    return;
  }
  for (size_t i = 0; i < recorded.elements.size() && i < value.elements.size(); ++i)
    assign_recorded(recorded.elements[i], value.elements[i]);
}

// Labels are source text (an assignment's target as written): cut like the excerpts.
std::string bounded_label(std::string_view label) {
  if (label.size() <= 60) return std::string(label);
  return std::string(label.substr(0, 57)) + "...";
}

}  // namespace

TraceEntry* Tracer::entry(const void* key, Span span, TraceKind kind) {
  auto it = entries_.find(key);
  if (it != entries_.end()) return &it->second;
  if (recorded_ >= kTraceRecordedValues) {
    values_truncated = true;
    return nullptr;
  }
  ++recorded_;
  TraceEntry& e = entries_[key];
  e.span = span;
  e.kind = kind;
  return &e;
}

void Tracer::note(TraceEntry& entry, std::string_view raw_label, const Value& value) {
  const std::string label = bounded_label(raw_label);
  for (TracedValue& v : entry.values) {
    if (v.label != label) continue;
    if (!v.differs && !same_recorded(v.first, value)) v.differs = true;
    assign_recorded(v.last, value);
    ++v.count;
    return;
  }
  if (recorded_ >= kTraceRecordedValues) {
    values_truncated = true;
    return;
  }
  ++recorded_;
  int budget = kTraceValueScalars;
  bool truncated = false;
  Value first = bounded_copy(value, budget, truncated);
  entry.values.push_back(TracedValue{label, first, first, 1, false, truncated});
}

static std::string truncation_message(const Tracer& tracer) {
  std::string m;
  if (tracer.steps_truncated)
    m = "the pixel's program was stopped after " + std::to_string(kTraceStepLimit) +
        " steps (the trace's limit); the record shows what ran until then";
  if (tracer.values_truncated)
    m += std::string(m.empty() ? "" : "; ") + "the record holds its first " +
         std::to_string(kTraceRecordedValues) + " statements and values, the later ones are left out";
  return m;
}

std::vector<TraceEntry> Tracer::entries() const {
  std::vector<TraceEntry> out;
  out.reserve(entries_.size());
  for (const auto& [key, e] : entries_) out.push_back(e);
  std::sort(out.begin(), out.end(), [](const TraceEntry& a, const TraceEntry& b) {
    if (a.span.file != b.span.file) return a.span.file < b.span.file;
    return a.span.begin < b.span.begin;
  });
  return out;
}

std::string trace_text(const Tracer& tracer, const SourceManager& sources, bool color) {
  const char* dim = color ? "\x1b[2m" : "";
  const char* bold = color ? "\x1b[1m" : "";
  const char* cyan = color ? "\x1b[36m" : "";
  const char* reset = color ? "\x1b[0m" : "";
  std::ostringstream out;
  out << bold << "pixel (" << tracer.x << ", " << tracer.y << ")" << reset
      << " from the lower-left; the program sees currentPixel = ("
      << number(static_cast<float>(tracer.x) + 0.5f) << ", " << number(static_cast<float>(tracer.y) + 0.5f)
      << ")\n";
  std::vector<TraceEntry> entries = tracer.entries();
  // Indentation follows the source: statements inside loops and branches are indented by their
  // column.
  for (const TraceEntry& e : entries) {
    const SourceFile& f = sources.file(e.span.file);
    const LineColumn at = f.position(e.span.begin);
    std::string where = f.path();
    const size_t slash = where.find_last_of('/');
    if (slash != std::string::npos) where = where.substr(slash + 1);
    where += ":" + std::to_string(at.line);
    out << dim << where << reset << std::string(where.size() < 16 ? 16 - where.size() : 1, ' ')
        << std::string(at.column > 1 ? at.column - 1 : 0, ' ') << source_excerpt(sources, e.span);
    if (e.kind == TraceKind::Loop) {
      out << cyan << "   ⟳ " << e.iterations << (e.iterations == 1 ? " iteration" : " iterations");
      if (e.count > 1) out << " over " << e.count << " entries";
      out << reset;
    } else if (e.kind == TraceKind::If) {
      out << cyan << "   " << e.taken << " of " << e.count << " true" << reset;
    } else if (e.count > 1) {
      out << cyan << "   ×" << e.count << reset;
    }
    out << "\n";
    const std::string pad(16 + (at.column > 1 ? at.column - 1 : 0) + 4, ' ');
    for (const TracedValue& v : e.values) {
      if (e.kind == TraceKind::If || (e.kind == TraceKind::Loop && v.label == "condition")) continue;
      out << pad << bold << v.label << reset << " = " << format_value(v.first);
      if (v.count > 1) {
        if (v.differs)
          out << dim << "  …  last " << reset << format_value(v.last);
        else
          out << dim << "  (every time)" << reset;
      }
      out << "\n";
    }
  }
  if (tracer.loop_status != 0) {
    const SourceFile& f = sources.file(tracer.stopped_at.file);
    const LineColumn at = f.position(tracer.stopped_at.begin);
    out << bold << "stopped" << reset << " at " << f.path() << ":" << at.line << ":" << at.column
        << ": error[R0006]: "
        << compiler::loop_stop_message(compiler::decode_loop_status(tracer.loop_status).second)
        << "; the pixel's program ended there\n";
  }
  if (tracer.truncated())
    out << bold << "trace truncated" << reset << ": " << truncation_message(tracer)
        << " (docs/debugging.md)\n";
  const Color& c = tracer.result;
  out << bold << "result" << reset << " = (" << number(c.r) << ", " << number(c.g) << ", " << number(c.b)
      << ", " << number(c.a) << ")  linear, premultiplied\n";
  return out.str();
}

std::string trace_json(const Tracer& tracer, const SourceManager& sources) {
  nlohmann::json j;
  j["pixel"] = {tracer.x, tracer.y};
  j["result"] = {tracer.result.r, tracer.result.g, tracer.result.b, tracer.result.a};
  nlohmann::json entries = nlohmann::json::array();
  for (const TraceEntry& e : tracer.entries()) {
    const SourceFile& f = sources.file(e.span.file);
    const LineColumn b = f.position(e.span.begin), end = f.position(e.span.end);
    nlohmann::json values = nlohmann::json::array();
    for (const TracedValue& v : e.values) {
      nlohmann::json value = {{"label", v.label},
                              {"first", value_json(v.first)},
                              {"last", value_json(v.last)},
                              {"count", v.count}};
      if (v.truncated) value["truncated"] = true;
      values.push_back(std::move(value));
    }
    nlohmann::json entry = {{"file", f.path()},    {"line", b.line},          {"column", b.column},
                            {"endLine", end.line}, {"endColumn", end.column}, {"kind", kind_name(e.kind)},
                            {"count", e.count},    {"values", values}};
    if (e.kind == TraceKind::Loop) entry["iterations"] = e.iterations;
    if (e.kind == TraceKind::If) entry["taken"] = e.taken;
    entries.push_back(entry);
  }
  j["entries"] = entries;
  if (tracer.loop_status != 0) {
    const SourceFile& f = sources.file(tracer.stopped_at.file);
    const LineColumn at = f.position(tracer.stopped_at.begin);
    j["stopped"] = {
        {"file", f.path()},
        {"line", at.line},
        {"column", at.column},
        {"code", "R0006"},
        {"message", compiler::loop_stop_message(compiler::decode_loop_status(tracer.loop_status).second)}};
  }
  if (tracer.truncated())
    j["truncated"] = {{"values", tracer.values_truncated},
                      {"steps", tracer.steps_truncated},
                      {"message", "trace truncated: " + truncation_message(tracer)}};
  return j.dump(2) + "\n";
}

}  // namespace lightshop::interp
