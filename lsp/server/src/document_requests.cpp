// The requests on an open document: hover, completion, signature help, definitions, references,
// rename, symbols, semantic tokens, folding, formatting, code actions, links, the pixel
// debugger's trace and its inlay hints.
#include <cstdio>
#include <functional>

#include "lightshop/compiler/compiler.h"
#include "lightshop/ide/ide.h"
#include "lightshop/lsp/json_rpc.h"
#include "lightshop/lsp/server.h"
#include "lightshop/lsp/uri.h"
#include "protocol_values.h"

namespace lightshop::lsp {
namespace {

Json markdown(const std::string& value) {
  return {{"kind", "markdown"}, {"value", value}};
}

int completion_kind(ide::CompletionKind kind) {
  switch (kind) {
    case ide::CompletionKind::Keyword:
      return 14;
    case ide::CompletionKind::Type:
      return 7;  // Class: the closest to a built-in type
    case ide::CompletionKind::Function:
      return 3;
    case ide::CompletionKind::Variable:
      return 6;
    case ide::CompletionKind::Constant:
      return 21;
    case ide::CompletionKind::Parameter:
      return 6;
    case ide::CompletionKind::Field:
      return 5;
    case ide::CompletionKind::Scene:
      return 20;  // EnumMember: a named id
  }
  return 1;
}

int symbol_kind(ide::OutlineKind kind) {
  switch (kind) {
    case ide::OutlineKind::Function:
      return 12;
    case ide::OutlineKind::Variable:
      return 13;
    case ide::OutlineKind::Constant:
      return 14;
    case ide::OutlineKind::Uniform:
      return 13;
    case ide::OutlineKind::Parameter:
      return 13;
    case ide::OutlineKind::Struct:
      return 23;
    case ide::OutlineKind::Field:
      return 8;
  }
  return 13;
}

}  // namespace

const Document& Server::document(const Json& params) {
  std::string uri = string_field(field(params, "textDocument"), "uri");
  const Document* d = documents_.find(uri);
  if (!d) throw RequestError{error_code::kInvalidParams, "the document `" + uri + "` is not open"};
  return *d;
}

Server::Target Server::target(const Json& params) {
  const Document& d = document(params);
  Position p = position_of(field(params, "position"));
  const Checked& checked = workspace_.check(d);
  return Target{&d, &checked, d.index().offset(p)};
}

Json Server::hover(const Json& params) {
  Target t = target(params);
  const compiler::SceneSymbols* scene = t.checked->scene ? &*t.checked->scene : nullptr;
  auto h = ide::hover(t.checked->analysis, t.checked->sources.file(t.checked->file), t.offset, scene);
  if (!h) return nullptr;
  // A uniform the scene sets: say to what (the scene's [uniforms] table overrides the default).
  if (std::optional<int> symbol = ide::symbol_at(t.checked->analysis, t.offset)) {
    const compiler::Symbol& s = t.checked->analysis.symbols[static_cast<size_t>(*symbol)];
    auto it = t.checked->scene_uniforms.find(s.name);
    if (s.kind == compiler::SymbolKind::Uniform && it != t.checked->scene_uniforms.end())
      h->markdown += "\n\nThe scene sets it to `" + it->second + "`.";
  }
  return {{"contents", markdown(h->markdown)}, {"range", range_json(*t.checked, h->range)}};
}

Json Server::completion(const Json& params) {
  Target t = target(params);
  const compiler::SceneSymbols* scene = t.checked->scene ? &*t.checked->scene : nullptr;
  ide::Completion c =
      ide::complete(t.checked->analysis, t.checked->sources.file(t.checked->file), t.offset, scene);
  Json items = Json::array();
  for (const ide::CompletionItem& item : c.items) {
    Json j = {{"label", item.label}, {"kind", completion_kind(item.kind)}, {"sortText", item.sort_text}};
    if (!item.detail.empty()) j["detail"] = item.detail;
    if (!item.documentation.empty()) j["documentation"] = markdown(item.documentation);
    items.push_back(std::move(j));
  }
  Json out = Json::object();
  out["isIncomplete"] = false;
  out["items"] = std::move(items);
  return out;
}

Json Server::signature_help(const Json& params) {
  Target t = target(params);
  auto help = ide::signature_help(t.checked->analysis, t.checked->sources.file(t.checked->file), t.offset);
  if (!help) return nullptr;
  Json signatures = Json::array();
  for (const ide::Signature& s : help->signatures) {
    Json parameters = Json::array();
    for (const ide::SignatureParameter& p : s.parameters) {
      uint32_t begin = utf16_length(std::string_view(s.label).substr(0, p.label_begin));
      uint32_t end =
          begin + utf16_length(std::string_view(s.label).substr(p.label_begin, p.label_end - p.label_begin));
      parameters.push_back({{"label", {begin, end}}});
    }
    Json j = {{"label", s.label}, {"parameters", std::move(parameters)}};
    if (!s.documentation.empty()) j["documentation"] = markdown(s.documentation);
    signatures.push_back(std::move(j));
  }
  return {{"signatures", std::move(signatures)},
          {"activeSignature", help->active_signature},
          {"activeParameter", help->active_parameter}};
}

Json Server::definition(const Json& params) {
  Target t = target(params);
  // On the scene directive's path: the scene file.
  if (const auto& where = t.checked->scene_location;
      where && where->from_directive && t.offset >= where->path_begin && t.offset <= where->path_end) {
    Json start = position_json({0, 0});
    return {{"uri", workspace_.uri_for(where->path.string())}, {"range", {{"start", start}, {"end", start}}}};
  }
  auto span = ide::definition(t.checked->analysis, t.offset);
  if (!span) return nullptr;
  return location_json(*t.checked, *span);
}

Json Server::references(const Json& params) {
  Target t = target(params);
  bool include = params.contains("context") && params["context"].is_object() &&
                 params["context"].value("includeDeclaration", false);
  Json out = Json::array();
  for (const Span& s : ide::references(t.checked->analysis, t.offset, include))
    out.push_back(location_json(*t.checked, s));
  return out;
}

Json Server::highlights(const Json& params) {
  Target t = target(params);
  Json out = Json::array();
  for (const Span& s : ide::highlights(t.checked->analysis, t.offset))
    if (s.file == t.checked->file) out.push_back({{"range", range_json(*t.checked, s)}, {"kind", 1}});
  return out;
}

Json Server::prepare_rename(const Json& params) {
  Target t = target(params);
  std::string why;
  auto r = ide::prepare_rename(t.checked->analysis, t.offset, &why);
  if (!r) throw RequestError{error_code::kRequestFailed, why};
  return {{"range", range_json(*t.checked, r->range)}, {"placeholder", r->name}};
}

Json Server::rename(const Json& params) {
  Target t = target(params);
  std::string new_name = string_field(params, "newName");
  ide::RenameResult r = ide::rename(t.checked->analysis, t.offset, new_name);
  if (!r.error.empty()) throw RequestError{error_code::kRequestFailed, r.error};
  Json changes = Json::object();
  for (const Span& s : r.edits) {
    Json loc = location_json(*t.checked, s);
    changes[loc["uri"].get<std::string>()].push_back({{"range", loc["range"]}, {"newText", new_name}});
  }
  return {{"changes", std::move(changes)}};
}

Json Server::document_symbols(const Json& params) {
  const Document& d = document(params);
  const Checked& checked = workspace_.check(d);
  std::function<Json(const ide::OutlineSymbol&)> convert = [&](const ide::OutlineSymbol& s) {
    Json children = Json::array();
    for (const ide::OutlineSymbol& c : s.children) children.push_back(convert(c));
    Json j = Json::object();
    j["name"] = s.name;
    j["kind"] = symbol_kind(s.kind);
    j["range"] = range_json(checked, s.range);
    j["selectionRange"] = range_json(checked, s.selection);
    j["children"] = std::move(children);
    if (!s.detail.empty()) j["detail"] = s.detail;
    return j;
  };
  Json out = Json::array();
  for (const ide::OutlineSymbol& s : ide::document_symbols(checked.analysis, checked.file))
    out.push_back(convert(s));
  return out;
}

Json Server::semantic_tokens(const Json& params) {
  const Document& d = document(params);
  const Checked& checked = workspace_.check(d);
  const std::string& text = checked.sources.file(checked.file).text();
  const LineIndex& index = d.index();
  std::vector<uint32_t> data;
  uint32_t last_line = 0, last_start = 0;
  auto push = [&](uint32_t begin, uint32_t end, const ide::SemanticToken& t) {
    if (end <= begin) return;
    Position p = index.position(begin);
    uint32_t length = utf16_length(std::string_view(text).substr(begin, end - begin));
    if (length == 0) return;
    data.push_back(p.line - last_line);
    data.push_back(p.line == last_line ? p.character - last_start : p.character);
    data.push_back(length);
    data.push_back(static_cast<uint32_t>(t.type));
    data.push_back(t.modifiers);
    last_line = p.line;
    last_start = p.character;
  };
  for (const ide::SemanticToken& t : ide::semantic_tokens(checked.analysis)) {
    // Multi-line tokens are sent a line at a time (not every client supports them whole).
    uint32_t begin = t.span.begin;
    for (uint32_t i = t.span.begin; i < t.span.end; ++i) {
      if (text[i] == '\n') {
        uint32_t end = i > begin && text[i - 1] == '\r' ? i - 1 : i;
        push(begin, end, t);
        begin = i + 1;
      }
    }
    push(begin, t.span.end, t);
  }
  Json out = Json::object();
  out["data"] = std::move(data);
  return out;
}

Json Server::folding(const Json& params) {
  const Document& d = document(params);
  const Checked& checked = workspace_.check(d);
  Json out = Json::array();
  for (const ide::FoldingRange& f :
       ide::folding_ranges(checked.analysis, checked.sources.file(checked.file))) {
    uint32_t start = d.index().position(f.begin).line;
    uint32_t end = d.index().position(f.end).line;
    if (end <= start) continue;
    Json j = {{"startLine", start}, {"endLine", end}};
    if (f.is_comment) j["kind"] = "comment";
    out.push_back(std::move(j));
  }
  return out;
}

Json Server::formatting(const Json& params) {
  const Document& d = document(params);
  const Checked& checked = workspace_.check(d);
  Json out = Json::array();
  for (const ide::TextEdit& e : ide::format(checked.sources.file(checked.file), checked.file))
    out.push_back({{"range", range_json(checked, e.range)}, {"newText", e.text}});
  return out;
}

Json Server::code_actions(const Json& params) {
  const Document& d = document(params);
  const Checked& checked = workspace_.check(d);
  const Json& range = field(params, "range");
  uint32_t begin = d.index().offset(position_of(field(range, "start")));
  uint32_t end = d.index().offset(position_of(field(range, "end")));
  Json out = Json::array();
  for (const ide::QuickFix& fix :
       ide::quick_fixes(checked.analysis, checked.sources.file(checked.file), checked.file, begin, end)) {
    Json edits = Json::array();
    for (const ide::TextEdit& e : fix.edits)
      edits.push_back({{"range", range_json(checked, e.range)}, {"newText", e.text}});
    Json diagnostic = {{"range", range_json(checked, fix.diagnostic_span)}, {"source", "lightshop"}};
    if (!fix.diagnostic_code.empty()) diagnostic["code"] = fix.diagnostic_code;
    out.push_back({{"title", fix.title},
                   {"kind", "quickfix"},
                   {"isPreferred", true},
                   {"diagnostics", Json::array({diagnostic})},
                   {"edit", {{"changes", {{d.uri(), std::move(edits)}}}}}});
  }
  return out;
}

Json Server::document_links(const Json& params) {
  const Document& d = document(params);
  const Checked& checked = workspace_.check(d);
  Json out = Json::array();
  const auto& where = checked.scene_location;
  if (where && where->from_directive && !checked.scene_missing) {
    Json link = Json::object();
    link["range"] = range_json(checked, Span{checked.file, where->path_begin, where->path_end});
    link["target"] = path_to_uri(where->path.string());
    link["tooltip"] = "the scene this shader is checked against";
    out.push_back(std::move(link));
  }
  return out;
}

namespace {

// A value of the pixel debugger's JSON record, short: `0.5`, `(1, 0.25, 0, 1)`, `ray(...)`.
std::string hint_value(const Json& v) {
  if (v.is_number_integer()) return std::to_string(v.get<int64_t>());
  if (v.is_number()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v.get<double>());
    return buf;
  }
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_string()) return v.get<std::string>();
  if (v.is_object())
    return "ray(" + hint_value(v.value("pos", Json())) + " → " + hint_value(v.value("dir", Json())) + ")";
  if (v.is_array()) {
    std::string s = "(";
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + hint_value(v[i]);
    return s + ")";
  }
  return "?";
}

int64_t integer_field(const Json& params, const char* name, std::optional<int64_t> fallback, int64_t lo,
                      int64_t hi) {
  if (!params.contains(name)) {
    if (fallback) return *fallback;
    throw RequestError{error_code::kInvalidParams, std::string("missing `") + name + "`"};
  }
  const Json& v = params.at(name);
  if (!v.is_number_integer() || v.get<int64_t>() < lo || v.get<int64_t>() > hi)
    throw RequestError{error_code::kInvalidParams, std::string("`") + name + "` must be an integer in " +
                                                       std::to_string(lo) + ".." + std::to_string(hi)};
  return v.get<int64_t>();
}

}  // namespace

// `lightshop/tracePixel` {textDocument, x, y, width?, height?}: runs the document's program for
// pixel (x, y) of a width × height output (from the lower-left; default 512 × 512) and keeps
// what each statement did as inlay hints at the end of its line, which `textDocument/inlayHint`
// then returns until the document changes. The result is the pixel, its colour and the hints (and
// `truncated` when the record reached the trace's limits).
Json Server::trace_pixel(const Json& params) {
  const Document& d = document(params);
  if (!options_.trace_pixel)
    throw RequestError{error_code::kRequestFailed,
                       "this server was built without the reference interpreter: it cannot trace"};
  TraceRequest q;
  q.width = static_cast<int>(integer_field(params, "width", 512, 1, 8192));
  q.height = static_cast<int>(integer_field(params, "height", 512, 1, 8192));
  q.x = static_cast<int>(integer_field(params, "x", std::nullopt, 0, q.width - 1));
  q.y = static_cast<int>(integer_field(params, "y", std::nullopt, 0, q.height - 1));
  const Checked& checked = workspace_.check(d);
  q.shader_path = uri_to_path(d.uri()).value_or(d.uri());
  q.text = d.text();
  q.scene_path = checked.scene_path;
  Json record;
  try {
    record = options_.trace_pixel(q);
  } catch (const std::runtime_error& e) {
    throw RequestError{error_code::kRequestFailed, e.what()};
  }
  // One hint per traced line, at its end: the statements' values in source order.
  std::map<uint32_t, std::string> by_line;
  for (const Json& e : record.value("entries", Json::array())) {
    if (!e.contains("line") || !e["line"].is_number_integer()) continue;
    const uint32_t line = static_cast<uint32_t>(e["line"].get<int64_t>() - 1);
    std::string text;
    const std::string kind = e.value("kind", "");
    const int64_t count = e.value("count", int64_t{0});
    if (kind == "loop") {
      text = "⟳ " + std::to_string(e.value("iterations", int64_t{0})) + " iterations";
    } else if (kind == "if") {
      text = std::to_string(e.value("taken", int64_t{0})) + " of " + std::to_string(count) + " true";
    } else {
      for (const Json& v : e.value("values", Json::array())) {
        if (!text.empty()) text += "  ";
        text += v.value("label", "") + " = " + hint_value(v.value("first", Json()));
        if (v.value("count", int64_t{1}) > 1 && v.value("last", Json()) != v.value("first", Json()))
          text += " … " + hint_value(v.value("last", Json()));
      }
      if (count > 1) text += "  ×" + std::to_string(count);
    }
    if (text.empty()) continue;
    std::string& line_text = by_line[line];
    line_text += (line_text.empty() ? "" : "  ") + text;
  }
  Json hints = Json::array();
  for (auto& [line, text] : by_line) {
    if (line >= d.index().line_count()) continue;
    if (text.size() > 160) text = text.substr(0, 157) + "...";
    hints.push_back({{"position", position_json(d.index().position(d.index().line_end(line)))},
                     {"label", text},
                     {"paddingLeft", true}});
  }
  traces_[d.uri()] = hints;
  Json result = {{"pixel", {q.x, q.y}}, {"result", record.value("result", Json::array())}, {"hints", hints}};
  // A record cut at the trace's limits (docs/debugging.md, "Limits of a trace") says so.
  if (record.contains("truncated")) result["truncated"] = record["truncated"];
  return result;
}

// The traced pixel's hints within the range asked for (none before a trace).
Json Server::inlay_hints(const Json& params) {
  const Document& d = document(params);
  auto it = traces_.find(d.uri());
  if (it == traces_.end()) return Json::array();
  const Json& range = field(params, "range");
  const Position start = position_of(field(range, "start")), end = position_of(field(range, "end"));
  Json out = Json::array();
  for (const Json& h : it->second) {
    const uint32_t line = h["position"]["line"].get<uint32_t>();
    if (line >= start.line && line <= end.line) out.push_back(h);
  }
  return out;
}

}  // namespace lightshop::lsp
