// The server's lifecycle: messages in, initialisation and shutdown, document notifications,
// debounced publication of diagnostics (document_requests.cpp answers the requests on a document).
#include "lightshop/lsp/server.h"

#include <algorithm>
#include <cstdio>

#include "diagnostic_json.h"
#include "lightshop/compiler/compiler.h"
#include "lightshop/ide/ide.h"
#include "lightshop/lsp/json_rpc.h"
#include "lightshop/lsp/uri.h"
#include "protocol_values.h"

namespace lightshop::lsp {
namespace {

bool is_toml(const std::string& uri) {
  return uri.size() >= 5 && uri.compare(uri.size() - 5, 5, ".toml") == 0;
}

}  // namespace

Server::Server(Send send, ServerOptions options)
    : send_(std::move(send)), options_(options), workspace_(documents_) {
  workspace_.set_whole_file(options_.whole_file);
}

void Server::handle_raw(std::string_view body, Clock::time_point now) {
  Json message = parse_message(body);
  if (message.is_discarded()) {
    send_(make_error(nullptr, error_code::kParseError, "the message is not valid JSON"));
    return;
  }
  handle(message, now);
}

void Server::malformed(const std::string& why) {
  send_(make_error(nullptr, error_code::kParseError, "unreadable message header: " + why));
}

void Server::handle(const Json& message, Clock::time_point now) {
  if (!message.is_object()) {
    send_(make_error(nullptr, error_code::kInvalidRequest,
                     message.is_array() ? "batches are not part of LSP" : "a message must be a JSON object"));
    return;
  }
  Json id = nullptr;
  bool has_id = message.contains("id");
  if (has_id) {
    id = message["id"];
    if (!id.is_string() && !id.is_number_integer()) {
      send_(make_error(nullptr, error_code::kInvalidRequest, "`id` must be an integer or a string"));
      return;
    }
  }
  if (!message.contains("jsonrpc") || message["jsonrpc"] != "2.0") {
    if (has_id)
      send_(make_error(id, error_code::kInvalidRequest, "`jsonrpc` must be \"2.0\""));
    else
      send_(make_error(nullptr, error_code::kInvalidRequest, "`jsonrpc` must be \"2.0\""));
    return;
  }
  if (!message.contains("method")) {
    // A response to a request of ours (the server sends none that need an answer): ignored.
    if (has_id && (message.contains("result") || message.contains("error"))) return;
    send_(make_error(id, error_code::kInvalidRequest, "a request needs a `method`"));
    return;
  }
  if (!message["method"].is_string()) {
    send_(make_error(id, error_code::kInvalidRequest, "`method` must be a string"));
    return;
  }
  std::string method = message["method"].get<std::string>();
  // `"params": null` is what some clients send for LSP's `params: void` (shutdown, exit).
  Json params =
      message.contains("params") && !message["params"].is_null() ? message["params"] : Json::object();
  if (!params.is_object() && !params.is_array()) {
    if (has_id) send_(make_error(id, error_code::kInvalidParams, "`params` must be an object"));
    return;
  }

  if (!has_id) {
    try {
      notification(method, params, now);
    } catch (const RequestError&) {
      // Notifications have no answer; a malformed one is dropped.
    } catch (const std::exception&) {
    }
    return;
  }

  if (method == "initialize") {
    if (initialized_) {
      send_(make_error(id, error_code::kInvalidRequest, "the server is already initialized"));
      return;
    }
    try {
      Json result = initialize(params);
      initialized_ = true;
      send_(make_response(id, std::move(result)));
    } catch (const RequestError& e) {
      send_(make_error(id, e.code, e.message));
    }
    return;
  }
  if (!initialized_) {
    send_(make_error(id, error_code::kServerNotInitialized, "the server is not initialized yet"));
    return;
  }
  if (shutdown_) {
    send_(make_error(id, error_code::kInvalidRequest, "the server is shutting down"));
    return;
  }
  try {
    send_(make_response(id, dispatch(method, params)));
  } catch (const RequestError& e) {
    send_(make_error(id, e.code, e.message));
  } catch (const Json::exception& e) {
    send_(make_error(id, error_code::kInvalidParams, e.what()));
  } catch (const std::exception& e) {
    send_(make_error(id, error_code::kInternalError, e.what()));
  }
}

Json Server::dispatch(const std::string& method, const Json& params) {
  if (method == "shutdown") {
    shutdown_ = true;
    return nullptr;
  }
  if (method == "textDocument/hover") return hover(params);
  if (method == "textDocument/completion") return completion(params);
  if (method == "completionItem/resolve") return params;
  if (method == "textDocument/signatureHelp") return signature_help(params);
  if (method == "textDocument/definition" || method == "textDocument/declaration") return definition(params);
  if (method == "textDocument/references") return references(params);
  if (method == "textDocument/documentHighlight") return highlights(params);
  if (method == "textDocument/prepareRename") return prepare_rename(params);
  if (method == "textDocument/rename") return rename(params);
  if (method == "textDocument/documentSymbol") return document_symbols(params);
  if (method == "textDocument/semanticTokens/full") return semantic_tokens(params);
  if (method == "textDocument/foldingRange") return folding(params);
  if (method == "textDocument/formatting") return formatting(params);
  if (method == "textDocument/codeAction") return code_actions(params);
  if (method == "textDocument/documentLink") return document_links(params);
  if (method == "textDocument/inlayHint") return inlay_hints(params);
  if (method == "lightshop/tracePixel") return trace_pixel(params);
  throw RequestError{error_code::kMethodNotFound, "unknown method `" + method + "`"};
}

void Server::notification(const std::string& method, const Json& params, Clock::time_point now) {
  if (method == "exit") {
    exit_requested_ = true;
    return;
  }
  if (!initialized_ || shutdown_) return;  // the protocol says to drop them
  if (method == "textDocument/didOpen") {
    const Json& doc = field(params, "textDocument");
    std::string uri = string_field(doc, "uri");
    std::string language = doc.contains("languageId") && doc["languageId"].is_string()
                               ? doc["languageId"].get<std::string>()
                               : "";
    int version =
        doc.contains("version") && doc["version"].is_number_integer() ? doc["version"].get<int>() : 0;
    documents_.open(uri, language, version, string_field(doc, "text"));
    workspace_.forget(uri);
    publish(uri);  // at once: the user just opened it
    if (is_toml(uri)) recheck_all(now);
  } else if (method == "textDocument/didChange") {
    const Json& doc = field(params, "textDocument");
    std::string uri = string_field(doc, "uri");
    int version =
        doc.contains("version") && doc["version"].is_number_integer() ? doc["version"].get<int>() : 0;
    std::vector<TextChange> changes;
    for (const Json& c : field(params, "contentChanges")) {
      TextChange change;
      change.text = string_field(c, "text");
      if (c.contains("range") && c["range"].is_object()) {
        change.range = Range{position_of(field(c["range"], "start")), position_of(field(c["range"], "end"))};
      }
      changes.push_back(std::move(change));
    }
    Document* d = documents_.change(uri, version, changes);
    if (!d) return;
    traces_.erase(uri);  // the values belonged to the text that was traced
    schedule(uri, now);
    if (is_toml(uri)) recheck_all(now);
  } else if (method == "textDocument/didClose") {
    std::string uri = string_field(field(params, "textDocument"), "uri");
    bool scene = is_toml(uri);
    documents_.close(uri);
    workspace_.forget(uri);
    pending_.erase(uri);
    traces_.erase(uri);
    send_(
        make_notification("textDocument/publishDiagnostics", {{"uri", uri}, {"diagnostics", Json::array()}}));
    if (scene) recheck_all(now);
  } else if (method == "textDocument/didSave" || method == "workspace/didChangeWatchedFiles") {
    // A scene file saved or changed on disk changes what every shader is checked against.
    workspace_.scenes_changed();
    recheck_all(now);
  }
  // Everything else ($/cancelRequest, $/setTrace, initialized, configuration) needs nothing:
  // requests are answered in order, each before the next is read.
}

void Server::recheck_all(Clock::time_point now) {
  for (const Document* d : documents_.all()) {
    const std::string& uri = d->uri();
    if (is_toml(uri)) continue;
    schedule(uri, now);
  }
}

void Server::schedule(const std::string& uri, Clock::time_point now) {
  if (options_.debounce && options_.debounce->count() <= 0) {
    publish(uri);
    return;
  }
  pending_[uri] = now + options_.debounce.value_or(std::chrono::milliseconds(0));
}

std::optional<Clock::time_point> Server::flush(Clock::time_point now) {
  std::optional<Clock::time_point> next;
  if (options_.scene_poll.count() > 0 && initialized_ && !shutdown_) {
    if (now >= next_scene_poll_) {
      next_scene_poll_ = now + options_.scene_poll;
      for (const Document* d : documents_.all()) {
        if (is_toml(d->uri()) || pending_.count(d->uri())) continue;
        if (workspace_.scene_is_stale(*d)) pending_[d->uri()] = now;
      }
    }
    next = next_scene_poll_;
  }
  for (auto it = pending_.begin(); it != pending_.end();) {
    if (it->second <= now) {
      std::string uri = it->first;
      it = pending_.erase(it);
      publish(uri);
    } else {
      if (!next || it->second < *next) next = it->second;
      ++it;
    }
  }
  return next;
}

void Server::publish(const std::string& uri) {
  try {
    publish_now(uri);
  } catch (const std::exception& e) {
    // A failure to check one document must not end the session: say so where the user looks.
    Json diagnostic = {{"range", {{"start", position_json({0, 0})}, {"end", position_json({0, 0})}}},
                       {"severity", 1},
                       {"source", "lightshop"},
                       {"message", std::string("internal error while checking this file: ") + e.what()}};
    Json params = Json::object();
    params["uri"] = uri;
    params["diagnostics"] = Json::array({diagnostic});
    send_(make_notification("textDocument/publishDiagnostics", std::move(params)));
  }
}

void Server::publish_now(const std::string& uri) {
  const Document* d = documents_.find(uri);
  if (!d) return;
  if (is_toml(uri)) {
    if (!is_scene_document(*d)) return;
    // A scene file's own errors, in the scene file.
    std::unique_ptr<SceneCheck> scene = workspace_.check_scene(*d);
    DiagnosticTarget target{scene->sources, 0, d->index(), [&](FileId) { return uri; }};
    Json diagnostics = Json::array();
    for (const Diagnostic& diag : scene->diagnostics.all())
      diagnostics.push_back(lsp_diagnostic(target, diag));
    send_(make_notification(
        "textDocument/publishDiagnostics",
        {{"uri", uri}, {"version", d->version()}, {"diagnostics", std::move(diagnostics)}}));
    return;
  }
  const Checked& checked = workspace_.check(*d);
  Json params = Json::object();
  params["uri"] = uri;
  params["version"] = d->version();
  params["diagnostics"] = diagnostics_json(checked, *d);
  send_(make_notification("textDocument/publishDiagnostics", std::move(params)));
}

DiagnosticTarget Server::target_of(const Checked& checked, const LineIndex& index, const std::string& uri) {
  return {checked.sources, checked.file, index, [this, &checked, uri](FileId file) {
            return file == checked.file ? uri : workspace_.uri_for(checked.sources.file(file).path());
          }};
}

Json Server::range_json(const Checked& checked, const Span& span) {
  return lsp_range(target_of(checked, checked.index, checked.uri), span);
}

Json Server::location_json(const Checked& checked, const Span& span) {
  return lsp_location(target_of(checked, checked.index, checked.uri), span);
}

Json Server::diagnostics_json(const Checked& checked, const Document& document) {
  Json out = Json::array();
  DiagnosticTarget target = target_of(checked, document.index(), document.uri());
  auto range_in_document = [&](const Span& span) { return lsp_range(target, span); };
  auto related_location = [&](const Span& span) { return lsp_location(target, span); };
  for (const Diagnostic& d : checked.analysis.diagnostics.all()) out.push_back(lsp_diagnostic(target, d));
  if (checked.scene_location) {
    const SceneLocation& where = *checked.scene_location;
    Span at{checked.file, where.directive_begin, where.directive_end};
    if (checked.scene_missing) {
      Json j{{"range", range_in_document(at)},
             {"severity", where.from_directive ? 1 : 2},
             {"source", "lightshop"},
             {"message", "cannot read the scene file `" + where.path.string() + "`"}};
      out.push_back(std::move(j));
    } else if (checked.scene_diagnostics.has_errors()) {
      Json related = Json::array();
      for (const Diagnostic& d : checked.scene_diagnostics.all())
        related.push_back({{"location", related_location(d.span)}, {"message", d.message}});
      out.push_back({{"range", range_in_document(at)},
                     {"severity", 2},
                     {"source", "lightshop"},
                     {"message",
                      "the scene file `" + where.path.string() + "` has errors; scene names are not checked"},
                     {"relatedInformation", std::move(related)}});
    }
  }
  return out;
}

Json Server::initialize(const Json& params) {
  (void)params;
  Json token_types = Json::array();
  for (const char* name : ide::kTokenTypeNames) token_types.push_back(name);
  Json token_modifiers = Json::array();
  for (const char* name : ide::kTokenModifierNames) token_modifiers.push_back(name);
  Json capabilities = {
      {"positionEncoding", "utf-16"},
      {"textDocumentSync", {{"openClose", true}, {"change", 2}, {"save", {{"includeText", false}}}}},
      {"hoverProvider", true},
      {"completionProvider", {{"triggerCharacters", {"."}}, {"resolveProvider", false}}},
      {"signatureHelpProvider", {{"triggerCharacters", {"(", ","}}, {"retriggerCharacters", {","}}}},
      {"definitionProvider", true},
      {"declarationProvider", true},
      {"referencesProvider", true},
      {"documentHighlightProvider", true},
      {"renameProvider", {{"prepareProvider", true}}},
      {"documentSymbolProvider", true},
      {"semanticTokensProvider",
       {{"legend", {{"tokenTypes", token_types}, {"tokenModifiers", token_modifiers}}},
        {"full", true},
        {"range", false}}},
      {"foldingRangeProvider", true},
      {"documentFormattingProvider", true},
      {"codeActionProvider", {{"codeActionKinds", {"quickfix"}}}},
      {"documentLinkProvider", {{"resolveProvider", false}}},
      {"inlayHintProvider", true},  // a traced pixel's values (`lightshop/tracePixel`)
  };
  return {{"capabilities", capabilities},
          {"serverInfo", {{"name", "lightshop-lsp"}, {"version", std::string(compiler::version())}}}};
}

}  // namespace lightshop::lsp
