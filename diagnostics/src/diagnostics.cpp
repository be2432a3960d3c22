#include "lightshop/diagnostics/diagnostics.h"

#include <nlohmann/json.hpp>
#include <sstream>

namespace lightshop {

Diagnostic& DiagnosticList::add(Diagnostic diagnostic) {
  diagnostics_.push_back(std::move(diagnostic));
  return diagnostics_.back();
}

Diagnostic& DiagnosticList::error(std::string_view code, Span span, std::string message) {
  return add(Diagnostic{Severity::Error, std::string(code), span, std::move(message), {}});
}

size_t DiagnosticList::error_count() const {
  size_t n = 0;
  for (const Diagnostic& d : diagnostics_)
    if (d.severity == Severity::Error) ++n;
  return n;
}

void DiagnosticList::append(const DiagnosticList& other) {
  for (const Diagnostic& d : other.all()) diagnostics_.push_back(d);
}

namespace {

const char* severity_word(Severity s) {
  switch (s) {
    case Severity::Error:
      return "error";
    case Severity::Warning:
      return "warning";
  }
  return "error";
}

// Tabs in the source line are echoed as they are; the caret line copies them so the carets align.
// Columns count characters, so a multi-byte character takes one caret.
void render_snippet(std::ostringstream& out, const SourceFile& file, Span span) {
  LineColumn begin = file.position(span.begin);
  std::string_view line = file.line_text(begin.line);
  // Very long lines (generated text, long expressions) are echoed as a window around the span.
  constexpr size_t kMaxEchoedLine = 400;
  constexpr size_t kWindowBefore = 60, kWindowAfter = 100;
  auto is_continuation = [](char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; };
  uint32_t line_begin = file.offset(begin.line, 1);
  size_t at = std::min<size_t>(span.begin - line_begin, line.size());
  size_t from = 0, to = line.size();
  if (line.size() > kMaxEchoedLine) {
    from = at > kWindowBefore ? at - kWindowBefore : 0;
    to = std::min(line.size(), at + kWindowAfter);
    while (from > 0 && is_continuation(line[from])) --from;
    while (to < line.size() && is_continuation(line[to])) ++to;
  }
  std::string_view shown = line.substr(from, to - from);
  out << "  " << (from > 0 ? "..." : "");
  // Control bytes would garble the terminal; show them as `?` (one column each, so the carets
  // still line up).
  for (char c : shown) out << ((static_cast<unsigned char>(c) < 0x20 && c != '\t') || c == 0x7f ? '?' : c);
  out << (to < line.size() ? "..." : "") << "\n  " << (from > 0 ? "   " : "");
  for (size_t i = from; i < at; ++i)
    if (!is_continuation(line[i])) out << (line[i] == '\t' ? '\t' : ' ');
  // Carets under the whole span, clipped to the shown part of its first line.
  size_t end = std::min<size_t>(std::max<size_t>(span.end, span.begin) - line_begin, to);
  size_t width = 0;
  for (size_t i = at; i < end; ++i)
    if (!is_continuation(line[i])) ++width;
  out << std::string(std::max<size_t>(width, 1), '^') << "\n";
}

std::string location(const SourceManager& sources, Span span) {
  if (span.file >= sources.size()) return "<unknown>";
  const SourceFile& file = sources.file(span.file);
  LineColumn lc = file.position(span.begin);
  return file.path() + ":" + std::to_string(lc.line) + ":" + std::to_string(lc.column);
}

}  // namespace

std::string render_human(const std::vector<Diagnostic>& diagnostics, const SourceManager& sources,
                         size_t max_errors, bool color) {
  std::ostringstream out;
  const char* bold = color ? "\x1b[1m" : "";
  const char* red = color ? "\x1b[1;31m" : "";
  const char* cyan = color ? "\x1b[1;36m" : "";
  const char* reset = color ? "\x1b[0m" : "";
  size_t shown = 0;
  size_t errors = 0;
  for (const Diagnostic& d : diagnostics)
    if (d.severity == Severity::Error) ++errors;
  for (const Diagnostic& d : diagnostics) {
    if (max_errors != 0 && shown >= max_errors) break;
    ++shown;
    out << bold << location(sources, d.span) << ": " << reset << (d.severity == Severity::Error ? red : cyan)
        << severity_word(d.severity) << "[" << d.code << "]" << reset << bold << ": " << d.message << reset
        << "\n";
    if (d.span.file < sources.size()) render_snippet(out, sources.file(d.span.file), d.span);
    for (const DiagnosticNote& n : d.notes) {
      if (n.has_span) {
        out << bold << location(sources, n.span) << ": " << reset << cyan << "note" << reset << ": "
            << n.message << "\n";
        if (n.span.file < sources.size() && n.span.file != d.span.file) {
          // Notes in another file (a scene) show their line too, so the reader need not open it.
          render_snippet(out, sources.file(n.span.file), n.span);
        }
      } else {
        // A note about the diagnostic as a whole (a suggestion) carries its location, so every
        // line has the `FILE:LINE:COL:` form that editors parse.
        out << bold << location(sources, d.span) << ": " << reset << cyan << "note" << reset << ": "
            << n.message << "\n";
      }
    }
  }
  if (max_errors != 0 && diagnostics.size() > shown)
    out << "note: " << diagnostics.size() - shown << " more diagnostic(s) not shown (--max-errors "
        << max_errors << ")\n";
  if (errors > 0) out << errors << (errors == 1 ? " error" : " errors") << " generated\n";
  return out.str();
}

std::string render_json(const std::vector<Diagnostic>& diagnostics, const SourceManager& sources,
                        size_t max_errors) {
  nlohmann::json list = nlohmann::json::array();
  size_t shown = 0;
  for (const Diagnostic& d : diagnostics) {
    if (max_errors != 0 && shown >= max_errors) break;
    ++shown;
    nlohmann::json j;
    if (d.span.file < sources.size()) {
      const SourceFile& file = sources.file(d.span.file);
      LineColumn b = file.position(d.span.begin);
      LineColumn e = file.position(d.span.end);
      j["file"] = file.path();
      j["line"] = b.line;
      j["column"] = b.column;
      // An insertion point (a missing `;`) is given as the one character at it: an empty range is
      // invisible in most editors.
      if (d.span.end <= d.span.begin) e = LineColumn{b.line, b.column + 1};
      j["end_line"] = e.line;
      j["end_column"] = e.column;
    } else {
      j["file"] = "";
      j["line"] = j["column"] = j["end_line"] = j["end_column"] = 0;
    }
    j["severity"] = severity_word(d.severity);
    j["code"] = d.code;
    j["message"] = d.message;
    nlohmann::json notes = nlohmann::json::array();
    for (const DiagnosticNote& n : d.notes) {
      nlohmann::json nj;
      if (n.has_span && n.span.file < sources.size()) {
        const SourceFile& file = sources.file(n.span.file);
        LineColumn b = file.position(n.span.begin);
        nj["file"] = file.path();
        nj["line"] = b.line;
        nj["column"] = b.column;
      } else if (d.span.file < sources.size()) {
        const SourceFile& file = sources.file(d.span.file);
        LineColumn b = file.position(d.span.begin);
        nj["file"] = file.path();
        nj["line"] = b.line;
        nj["column"] = b.column;
      } else {
        nj["file"] = nullptr;
        nj["line"] = nullptr;
        nj["column"] = nullptr;
      }
      nj["message"] = n.message;
      notes.push_back(nj);
    }
    j["notes"] = notes;
    nlohmann::json fixes = nlohmann::json::array();
    for (const DiagnosticFix& f : d.fixes) {
      if (f.span.file >= sources.size()) continue;
      const SourceFile& file = sources.file(f.span.file);
      LineColumn b = file.position(f.span.begin);
      LineColumn e = file.position(f.span.end);
      fixes.push_back({{"file", file.path()},
                       {"line", b.line},
                       {"column", b.column},
                       {"end_line", e.line},
                       {"end_column", e.column},
                       {"replacement", f.replacement}});
    }
    if (!fixes.empty()) j["fixes"] = fixes;
    list.push_back(j);
  }
  nlohmann::json doc;
  doc["diagnostics"] = list;
  return doc.dump() + "\n";
}

}  // namespace lightshop
