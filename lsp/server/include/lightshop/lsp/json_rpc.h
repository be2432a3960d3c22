#pragma once
// JSON-RPC 2.0 over the LSP base protocol: `Content-Length: N\r\n\r\n` then N bytes of JSON.
#include <cstddef>
#include <istream>
#include <mutex>
#include <ostream>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace lightshop::lsp {

// JSON-RPC and LSP error codes.
namespace error_code {
inline constexpr int kParseError = -32700;
inline constexpr int kInvalidRequest = -32600;
inline constexpr int kMethodNotFound = -32601;
inline constexpr int kInvalidParams = -32602;
inline constexpr int kInternalError = -32603;
inline constexpr int kServerNotInitialized = -32002;
inline constexpr int kRequestFailed = -32803;
inline constexpr int kRequestCancelled = -32800;
}  // namespace error_code

// Limits on what one message may be, so that a broken client cannot make the server allocate
// without bound: a header line longer than this is not a header.
inline constexpr size_t kMaxHeaderLine = 8 * 1024;
// Larger than any shader source by far (the compiler refuses files over a few MiB).
inline constexpr size_t kMaxContentLength = 256u * 1024 * 1024;

enum class ReadStatus {
  Message,      // `body` holds the content
  Malformed,    // the header was unusable; the reader has skipped it and can go on
  EndOfStream,  // the input ended (possibly in the middle of a message)
};

struct ReadResult {
  ReadStatus status = ReadStatus::EndOfStream;
  std::string body;
  std::string error;  // for Malformed
};

// Reads framed messages. After a malformed header block (a bad, missing or conflicting
// Content-Length, a line that is not a header) or a body longer than its Content-Length, the
// reader resynchronises: it skips bytes up to the next `Content-Length:` and goes on from there,
// so one broken message costs that message only.
class MessageReader {
 public:
  explicit MessageReader(std::istream& in) : in_(in) {}
  ReadResult read();

 private:
  bool next_line(std::string& line, bool& too_long);
  bool skip_to_header();  // false at end of input

  std::istream& in_;
  bool resync_ = false;     // skip to the next Content-Length before reading a header
  std::string pending_;     // the start of a header line found while skipping
  bool pending_is_line_ = false;  // pending_ is a whole line (found inside garbage)
};

// The base protocol's framing of one message.
std::string frame(std::string_view body);

// Serialises writes from several threads; each message is written and flushed whole.
class MessageWriter {
 public:
  explicit MessageWriter(std::ostream& out) : out_(out) {}
  void write(const nlohmann::json& message);

 private:
  std::ostream& out_;
  std::mutex mutex_;
};

// Parses one message body leniently: inside strings, an escaped lone UTF-16 surrogate (`"\ud800"`,
// which clients send for a half-deleted emoji) and a byte that is not UTF-8 are read as U+FFFD
// (one UTF-16 unit, as the surrogate was, so the document's positions stay in step with the
// client's). Anything else that is not JSON is discarded (is_discarded()).
nlohmann::json parse_message(std::string_view body);

nlohmann::json make_response(const nlohmann::json& id, nlohmann::json result);
nlohmann::json make_error(const nlohmann::json& id, int code, std::string message);
nlohmann::json make_notification(std::string method, nlohmann::json params);

}  // namespace lightshop::lsp
