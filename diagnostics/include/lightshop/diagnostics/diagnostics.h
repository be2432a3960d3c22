#pragma once
// Diagnostics: one structure for every phase (lexing, parsing, checking, lowering, scene files),
// rendered for terminals (with the source line and carets), as JSON, and by the language server.
#include <string>
#include <string_view>
#include <vector>

#include "lightshop/diagnostics/source.h"

namespace lightshop {

enum class Severity { Error, Warning };

struct DiagnosticNote {
  Span span;
  bool has_span = true;
  std::string message;
};

// A change that fixes the diagnostic, as data (editors apply it; nothing parses it back out of a
// message): replace the text of `span` with `replacement`, e.g. a misspelt name with the one meant.
struct DiagnosticFix {
  Span span;
  std::string replacement;
};

struct Diagnostic {
  Severity severity = Severity::Error;
  std::string code;  // e.g. "E0201"; see diagnostic_codes.h and docs/diagnostics.md
  Span span;
  std::string message;
  std::vector<DiagnosticNote> notes;
  std::vector<DiagnosticFix> fixes;  // each with a note that says it in words
};

class DiagnosticList {
 public:
  // Adds a diagnostic; returns a reference so that notes can be attached.
  Diagnostic& add(Diagnostic diagnostic);
  Diagnostic& error(std::string_view code, Span span, std::string message);
  const std::vector<Diagnostic>& all() const { return diagnostics_; }
  size_t error_count() const;
  bool has_errors() const { return error_count() > 0; }
  void clear() { diagnostics_.clear(); }
  void append(const DiagnosticList& other);

 private:
  std::vector<Diagnostic> diagnostics_;
};

// `FILE:LINE:COL: error[CODE]: message`, the source line, a caret line under the whole span, then
// notes. `max_errors` (0 = no limit) truncates the list with a final line saying how many were left.
std::string render_human(const std::vector<Diagnostic>& diagnostics, const SourceManager& sources,
                         size_t max_errors = 0, bool color = false);
// {"diagnostics":[{"file","line","column","end_line","end_column","severity","code","message","notes":[...]}]},
// with "fixes":[{"file","line","column","end_line","end_column","replacement"}] where there are any.
std::string render_json(const std::vector<Diagnostic>& diagnostics, const SourceManager& sources,
                        size_t max_errors = 0);

}  // namespace lightshop
