#pragma once
// The language server: LSP 3.17 messages in, responses and notifications out. It turns positions
// into byte offsets, calls the `ide` layer, and turns the answers back into LSP JSON. Transport
// (stdio, framing, threads) is outside: `handle` takes one message, `send` is called for each one
// the server emits, and `flush` publishes the diagnostics that are due (the transport calls it
// when no message is waiting, so changes that arrive during an analysis are coalesced).
#include <chrono>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "lightshop/lsp/document_store.h"
#include "lightshop/lsp/workspace.h"

namespace lightshop::lsp {

struct DiagnosticTarget;  // diagnostic_json.h

using Clock = std::chrono::steady_clock;

// What `lightshop/tracePixel` asks the pixel debugger (docs/editors.md, "Tracing a pixel"): the
// document's current text, the scene it is checked against, the pixel and the output size.
struct TraceRequest {
  std::string shader_path;
  std::string text;
  std::optional<std::string> scene_path;
  int x = 0, y = 0, width = 512, height = 512;
};
// Runs it: the pixel debugger's JSON record (interp::trace_json), or throws std::runtime_error
// with the message to answer. The executable provides it where the interpreter is built in.
using PixelTracer = std::function<nlohmann::json(const TraceRequest&)>;

struct ServerOptions {
  // When a change's diagnostics are published. Unset (the default): at the first `flush`, which the
  // stdio transport calls as soon as it has no message waiting: an idle server analyses a change
  // at once, and the changes that arrive while an analysis runs are applied together before the
  // next one. N > 0: N ms after the last change of a burst (`--debounce-ms N`). 0: inside `handle`,
  // before it returns (deterministic; the transcript tests use it).
  std::optional<std::chrono::milliseconds> debounce;
  // How often `flush` looks whether a scene file changed on disk (for clients that do not send
  // didChangeWatchedFiles); 0 never looks.
  std::chrono::milliseconds scene_poll{1000};
  // Unset: `lightshop/tracePixel` is answered with an error saying the server cannot trace.
  PixelTracer trace_pixel;
  // Every change analyses the whole file (`--whole-file`), instead of re-checking only the
  // function body an edit lies inside (compiler::analyze_edit). For comparisons.
  bool whole_file = false;
};

class Server {
 public:
  using Send = std::function<void(const nlohmann::json&)>;
  Server(Send send, ServerOptions options = {});

  // One message body as read from the transport; invalid JSON is answered with a parse error.
  void handle_raw(std::string_view body, Clock::time_point now = Clock::now());
  void handle(const nlohmann::json& message, Clock::time_point now = Clock::now());
  // A message whose framing was unusable.
  void malformed(const std::string& why);
  // Publishes due diagnostics; returns when the next ones are due.
  std::optional<Clock::time_point> flush(Clock::time_point now);

  bool exit_requested() const { return exit_requested_; }
  // 0 after `shutdown` then `exit`, 1 for `exit` without `shutdown` (LSP's rule).
  int exit_code() const { return shutdown_ ? 0 : 1; }

 private:
  using Json = nlohmann::json;
  Json dispatch(const std::string& method, const Json& params);
  void notification(const std::string& method, const Json& params, Clock::time_point now);
  void publish(const std::string& uri);
  void publish_now(const std::string& uri);
  void schedule(const std::string& uri, Clock::time_point now);
  void recheck_all(Clock::time_point now);

  Json initialize(const Json& params);
  Json hover(const Json& params);
  Json completion(const Json& params);
  Json signature_help(const Json& params);
  Json definition(const Json& params);
  Json references(const Json& params);
  Json highlights(const Json& params);
  Json prepare_rename(const Json& params);
  Json rename(const Json& params);
  Json document_symbols(const Json& params);
  Json semantic_tokens(const Json& params);
  Json folding(const Json& params);
  Json formatting(const Json& params);
  Json code_actions(const Json& params);
  Json document_links(const Json& params);
  Json trace_pixel(const Json& params);
  Json inlay_hints(const Json& params);

  struct Target {
    const Document* document;
    const Checked* checked;
    uint32_t offset;
  };
  const Document& document(const Json& params);
  Target target(const Json& params);
  // The one conversion's view of a checked shader shown in a document (diagnostic_json.h).
  DiagnosticTarget target_of(const Checked& checked, const LineIndex& index, const std::string& uri);
  Json range_json(const Checked& checked, const Span& span);
  Json location_json(const Checked& checked, const Span& span);
  Json diagnostics_json(const Checked& checked, const Document& document);

  Send send_;
  ServerOptions options_;
  DocumentStore documents_;
  Workspace workspace_;
  std::map<std::string, Clock::time_point> pending_;  // uri -> when to publish
  std::map<std::string, Json> traces_;                // uri -> the inlay hints of its last traced pixel
  Clock::time_point next_scene_poll_{};
  bool initialized_ = false;
  bool shutdown_ = false;
  bool exit_requested_ = false;
};

// Runs the server on stdin/stdout until `exit` or the end of input; returns the exit code.
int run_stdio(ServerOptions options);

}  // namespace lightshop::lsp
