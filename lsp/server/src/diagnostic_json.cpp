#include "diagnostic_json.h"

namespace lightshop::lsp {

Json lsp_range(const DiagnosticTarget& target, const Span& span) {
  if (span.file == target.file)
    return {{"start", position_json(target.index.position(span.begin))},
            {"end", position_json(target.index.position(span.end))}};
  // Other files (the scene) are rarely pointed into: their index is made when needed.
  LineIndex index(target.sources.file(span.file).text());
  return {{"start", position_json(index.position(span.begin))},
          {"end", position_json(index.position(span.end))}};
}

Json lsp_location(const DiagnosticTarget& target, const Span& span) {
  return {{"uri", target.uri_of(span.file)}, {"range", lsp_range(target, span)}};
}

Json lsp_diagnostic(const DiagnosticTarget& target, const Diagnostic& d) {
  Json j;
  std::string message = d.message;
  if (d.span.file == target.file) {
    j["range"] = lsp_range(target, d.span);
  } else {
    const SourceFile& file = target.sources.file(d.span.file);
    LineColumn lc = file.position(d.span.begin);
    message = file.path() + ":" + std::to_string(lc.line) + ":" + std::to_string(lc.column) + ": " + message;
    j["range"] = lsp_range(target, Span{target.file, 0, 0});
  }
  j["severity"] = severity(d.severity);
  if (!d.code.empty()) j["code"] = d.code;
  j["source"] = "lightshop";
  Json related = Json::array();
  for (const DiagnosticNote& note : d.notes) {
    if (note.has_span)
      related.push_back({{"location", lsp_location(target, note.span)}, {"message", note.message}});
    else
      message += "\n" + note.message;
  }
  j["message"] = message;
  if (!related.empty()) j["relatedInformation"] = std::move(related);
  return j;
}

}  // namespace lightshop::lsp
