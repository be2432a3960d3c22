// Fuzz target: any bytes as the language server's standard input. The framing reader and the
// server handle them exactly as the stdio transport does (malformed blocks, JSON, requests);
// nothing may crash or trip a sanitizer, however broken the framing. An `initialize` request is
// sent first half the time so that document requests are reached too.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "lightshop/lsp/json_rpc.h"
#include "lightshop/lsp/server.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace lsp = lightshop::lsp;
  std::string input;
  if (size > 0 && (data[0] & 1))
    input = lsp::frame(R"({"jsonrpc":"2.0","id":0,"method":"initialize","params":{"capabilities":{}}})");
  input.append(reinterpret_cast<const char*>(data), size);
  std::istringstream in(input);
  lsp::ServerOptions options;
  options.debounce = std::chrono::milliseconds(0);
  options.scene_poll = std::chrono::milliseconds(0);
  lsp::Server server(
      [](const nlohmann::json& m) { (void)m.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace); },
      options);
  lsp::MessageReader reader(in);
  const auto now = lsp::Clock::now();
  for (int messages = 0; messages < 64; ++messages) {
    lsp::ReadResult r = reader.read();
    if (r.status == lsp::ReadStatus::EndOfStream) break;
    if (r.status == lsp::ReadStatus::Malformed) {
      server.malformed(r.error);
    } else {
      nlohmann::json parsed = nlohmann::json::parse(r.body, nullptr, false);
      if (parsed.is_discarded())
        server.handle_raw(r.body, now);
      else
        server.handle(parsed, now);
    }
    (void)server.flush(now);
    if (server.exit_requested()) break;
  }
  return 0;
}
