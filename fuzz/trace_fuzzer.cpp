// Fuzz target: the language server's custom request `lightshop/tracePixel`, with the reference
// interpreter plugged in as the executable plugs it. The first four bytes choose the request (the
// pixel, the output's size, and now and then a pixel outside it or parameters of the wrong type),
// the rest is the document's text: opened, traced, its inlay hints asked for, then (for half the
// inputs, by the fourth byte's high bit) changed and traced again, then closed. Nothing may crash,
// trip a sanitizer or run without bound (the trace's limits, docs/debugging.md); every request is
// answered.
//
// One server serves every input, as one editor session serves many edits: each input opens the
// document, and closes it at the end, which drops everything the server held for it (its
// analysis, its traced values), so an input's outcome does not depend on the ones before it.
#include <cstddef>
#include <cstdint>
#include <string>

#include "lightshop/lsp/json_rpc.h"
#include "lightshop/lsp/pixel_tracer.h"
#include "lightshop/lsp/server.h"

namespace {

namespace lsp = lightshop::lsp;
using nlohmann::json;

int answered = 0;

lsp::Server& server() {
  static lsp::Server* s = [] {
    lsp::ServerOptions options;
    options.debounce = std::chrono::milliseconds(0);
    options.scene_poll = std::chrono::milliseconds(0);
    options.trace_pixel = lsp::interpreter_pixel_tracer();
    auto* made = new lsp::Server(
        [](const json& m) {
          if (m.contains("id") && !m["id"].is_null()) ++answered;
          (void)m.dump(-1, ' ', false, json::error_handler_t::replace);
        },
        options);
    made->handle({{"jsonrpc", "2.0"},
                  {"id", 0},
                  {"method", "initialize"},
                  {"params", {{"capabilities", json::object()}}}});
    made->handle({{"jsonrpc", "2.0"}, {"method", "initialized"}, {"params", json::object()}});
    return made;
  }();
  return *s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 4) return 0;
  lsp::Server& s = server();
  const int width = 1 + data[2] % 16, height = 1 + data[3] % 16;
  // Mostly a pixel inside the output; 1 in 8 anywhere in 0..255 (the request's own bounds).
  const bool anywhere = (data[0] & 7) == 7;
  const int x = anywhere ? data[0] : data[0] % width, y = anywhere ? data[1] : data[1] % height;
  const std::string text(reinterpret_cast<const char*>(data + 4), size - 4);

  answered = 0;
  const auto now = lsp::Clock::now();
  const std::string uri = "file:///nonexistent/lightshop-fuzz/trace.lsl";
  json document = {{"uri", uri}, {"languageId", "lightshop"}, {"version", 1}, {"text", text}};
  s.handle({{"jsonrpc", "2.0"}, {"method", "textDocument/didOpen"}, {"params", {{"textDocument", document}}}},
           now);
  json params = {{"textDocument", {{"uri", uri}}}, {"x", x}, {"y", y}, {"width", width}, {"height", height}};
  if ((data[1] & 15) == 15) params["x"] = "not a number";
  s.handle({{"jsonrpc", "2.0"}, {"id", 1}, {"method", "lightshop/tracePixel"}, {"params", params}}, now);
  json range = {{"start", {{"line", 0}, {"character", 0}}}, {"end", {{"line", 100000}, {"character", 0}}}};
  json hints = {{"textDocument", {{"uri", uri}}}, {"range", range}};
  s.handle({{"jsonrpc", "2.0"}, {"id", 2}, {"method", "textDocument/inlayHint"}, {"params", hints}}, now);
  // For half the inputs (the fourth byte's high bit), an edit (the text's first half) drops the
  // hints and the trace runs again on the new text: each check costs as much as the first, and the
  // edit's path is the same for every input that takes it.
  const bool edit = (data[3] & 0x80) != 0;
  if (edit) {
    json change = {{"textDocument", {{"uri", uri}, {"version", 2}}},
                   {"contentChanges", json::array({json{{"text", text.substr(0, text.size() / 2)}}})}};
    s.handle({{"jsonrpc", "2.0"}, {"method", "textDocument/didChange"}, {"params", change}}, now);
    s.handle({{"jsonrpc", "2.0"}, {"id", 3}, {"method", "lightshop/tracePixel"}, {"params", params}}, now);
  }
  (void)s.flush(now);
  s.handle({{"jsonrpc", "2.0"},
            {"method", "textDocument/didClose"},
            {"params", {{"textDocument", {{"uri", uri}}}}}},
           now);
  if (answered != (edit ? 3 : 2)) __builtin_trap();  // every request is answered
  return 0;
}
