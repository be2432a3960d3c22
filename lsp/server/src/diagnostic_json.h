#pragma once
// The one conversion of a LightShop Diagnostic to an LSP Diagnostic, for every document the server
// publishes diagnostics for (a shader, a scene file).
#include <functional>
#include <string>

#include "lightshop/diagnostics/diagnostics.h"
#include "lightshop/lsp/line_index.h"
#include "protocol_values.h"

namespace lightshop::lsp {

// Where the diagnostics are shown: the document's file among `sources`, its index (as the editor
// holds it), and the URI of any other file a note points into.
struct DiagnosticTarget {
  const SourceManager& sources;
  FileId file;
  const LineIndex& index;
  std::function<std::string(FileId)> uri_of;
};

// The range of `span` (in the shown file or any other) and its location.
Json lsp_range(const DiagnosticTarget& target, const Span& span);
Json lsp_location(const DiagnosticTarget& target, const Span& span);

// Range, severity, code, source and message; a diagnostic in another file (the scene, for a
// shader) is shown at the document's top with its place in the message; notes with a place become
// relatedInformation (S0005's "first used here"), notes without one lines of the message.
Json lsp_diagnostic(const DiagnosticTarget& target, const Diagnostic& d);

}  // namespace lightshop::lsp
