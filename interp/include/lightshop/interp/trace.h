#pragma once
// The pixel debugger's record: what each statement of a program did for one pixel. Statements
// that run many times (in loops, in functions called from loops) are condensed into one entry
// with their count and their first and last values.
//
// The record is bounded whatever the program (docs/debugging.md, "Limits of a trace"), so that
// `lsrender --trace`, its JSON and the language server's trace all end promptly in bounded
// memory: a recorded value keeps at most kTraceValueScalars scalars (an array its first
// elements), the record at most kTraceRecordedValues values, and the traced run at most
// kTraceStepLimit steps. Past a bound the record says it is truncated.
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "lightshop/diagnostics/source.h"
#include "lightshop/interp/interpreter.h"

namespace lightshop::interp {

// Scalars one recorded value keeps: an array past it is recorded by its first elements (and
// compared by them), so that noting an assignment to one element of a large array costs no copy
// of the array.
inline constexpr int kTraceValueScalars = 32;
// Values (and entries) one record holds; the statements and labels first met past it are not
// recorded. It bounds the text, the JSON and the language server's answer alike (a value is at
// most about a kilobyte of JSON: a few MB in all).
inline constexpr int kTraceRecordedValues = 4096;
// Steps (expressions evaluated, statements run, a library function counted at its cost in
// library.def, an array copied at its number of elements) one traced pixel may take; past it the
// pixel's program is stopped and the record shows what ran until then. About a second of the
// interpreter's time: a pixel that needs more than this is far beyond what a GL frame runs.
#ifndef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
inline constexpr int64_t kTraceStepLimit = 10'000'000;
#else
// The fuzz build's (docs/fuzzing.md, "Limits in the fuzz build"): a hundred times fewer.
inline constexpr int64_t kTraceStepLimit = 100'000;
#endif

struct TracedValue {
  std::string label;  // `col`, `ray.dir`, `LiSampleLF(cards, …)`, `condition`
  Value first;
  Value last;
  int64_t count = 0;
  bool differs = false;    // some later value differed from the first
  bool truncated = false;  // first and last hold only the first elements of an array
};

enum class TraceKind { Declaration, Expression, If, Loop, Return, Call };

struct TraceEntry {
  Span span;  // the statement (loops: the header up to the body)
  TraceKind kind = TraceKind::Expression;
  int64_t count = 0;       // times the statement ran (loops: times entered)
  int64_t iterations = 0;  // loops: body runs, over all entries
  int64_t taken = 0;       // if: times the condition was true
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
  // Whether the record reached kTraceRecordedValues (statements or values left out), and whether
  // the run reached kTraceStepLimit (the pixel's program was stopped; `result` is then
  // transparent black, as for a loop limit).
  bool values_truncated = false;
  bool steps_truncated = false;
  bool truncated() const { return values_truncated || steps_truncated; }

  // Used by the interpreter. entry() is nullptr for a statement first met once the record is
  // full.
  TraceEntry* entry(const void* key, Span span, TraceKind kind);
  void note(TraceEntry& entry, std::string_view label, const Value& value);
  // Counts `n` steps of the traced run; false once past kTraceStepLimit.
  bool step(int64_t n = 1) {
    steps_ += n;
    return steps_ <= kTraceStepLimit;
  }

 private:
  std::map<const void*, TraceEntry> entries_;
  int64_t recorded_ = 0;  // entries and values held
  int64_t steps_ = 0;
};

// `refocus.lsl:9    col = (0.1, 0.2, 0.3, 1)   ×64 …` — the human form (docs/debugging.md).
std::string trace_text(const Tracer& tracer, const SourceManager& sources, bool color = false);
// The same as JSON, for editors: {"pixel": [x, y], "result": [...], "entries": [{"file", "line",
// "column", "endLine", "endColumn", "kind", "count", "iterations", "values": [{"label", "first",
// "last", "count"}]}]}. Values are JSON numbers, arrays of numbers or {"pos", "dir"} objects; a
// value recorded by its first elements has "truncated": true, and a truncated record has
// "truncated": {"values": bool, "steps": bool, "message"}.
std::string trace_json(const Tracer& tracer, const SourceManager& sources);

}  // namespace lightshop::interp
