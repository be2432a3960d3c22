#pragma once
// The pixel debugger's record: what each statement of a program did for one pixel. Statements
// that run many times (in loops, in functions called from loops) are condensed into one entry
// with their count and their first and last values.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "lightshop/diagnostics/source.h"
#include "lightshop/interp/interpreter.h"

namespace lightshop::interp {

struct TracedValue {
  std::string label;  // `col`, `ray.dir`, `LiSampleLF(cards, …)`, `condition`
  Value first;
  Value last;
  int64_t count = 0;
  bool differs = false;  // some later value differed from the first
};

enum class TraceKind { Declaration, Expression, If, Loop, Return, Call };

struct TraceEntry {
  Span span;    // the statement (loops: the header up to the body)
  TraceKind kind = TraceKind::Expression;
  int64_t count = 0;      // times the statement ran (loops: times entered)
  int64_t iterations = 0; // loops: body runs, over all entries
  int64_t taken = 0;      // if: times the condition was true
  std::vector<TracedValue> values;
};

class Tracer {
 public:
  // Entries in source order (by the statement's first byte).
  std::vector<TraceEntry> entries() const;
  Color result;
  int x = 0, y = 0;
  // When a loop limit ended the pixel's program: the loop's status (Machine::loop_status()) and
  // its header; 0 and an empty span otherwise.
  int loop_status = 0;
  Span stopped_at;

  // Used by the interpreter.
  TraceEntry& entry(const void* key, Span span, TraceKind kind);
  static void note(TraceEntry& entry, const std::string& label, const Value& value);

 private:
  std::map<const void*, TraceEntry> entries_;
};

// `refocus.lsl:9    col = (0.1, 0.2, 0.3, 1)   ×64 …` — the human form (docs/debugging.md).
std::string trace_text(const Tracer& tracer, const SourceManager& sources, bool color = false);
// The same as JSON, for editors: {"pixel": [x, y], "result": [...], "entries": [{"file", "line",
// "column", "endLine", "endColumn", "kind", "count", "iterations", "values": [{"label", "first",
// "last", "count"}]}]}. Values are JSON numbers, arrays of numbers or {"pos", "dir"} objects.
std::string trace_json(const Tracer& tracer, const SourceManager& sources);

}  // namespace lightshop::interp
