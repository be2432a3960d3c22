#include "lightshop/lsp/json_rpc.h"

#include <cctype>
#include <charconv>

namespace lightshop::lsp {
namespace {

// Reads one header line without its line break. False at end of input.
bool read_line(std::istream& in, std::string& line, bool& too_long) {
  line.clear();
  too_long = false;
  int c;
  bool any = false;
  while ((c = in.get()) != std::char_traits<char>::eof()) {
    any = true;
    if (c == '\n') break;
    if (line.size() < kMaxHeaderLine) {
      line.push_back(static_cast<char>(c));
    } else {
      too_long = true;
    }
  }
  if (!any) return false;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

bool iequals_prefix(std::string_view line, std::string_view name) {
  if (line.size() < name.size()) return false;
  for (size_t i = 0; i < name.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(line[i])) != name[i]) return false;
  return true;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// A header line is `Name: value` with a token for a name (RFC 7230); anything else is garbage,
// such as the tail of a body that was longer than its Content-Length said.
bool is_header_line(std::string_view line) {
  size_t colon = line.find(':');
  if (colon == std::string_view::npos || colon == 0) return false;
  for (size_t i = 0; i < colon; ++i) {
    unsigned char c = static_cast<unsigned char>(line[i]);
    if (!(std::isalnum(c) || c == '-' || c == '_')) return false;
  }
  return true;
}

}  // namespace

bool MessageReader::next_line(std::string& line, bool& too_long) {
  if (pending_is_line_) {
    pending_is_line_ = false;
    too_long = false;
    line = std::move(pending_);
    pending_.clear();
    return true;
  }
  if (pending_.empty()) return read_line(in_, line, too_long);
  std::string rest;
  bool ok = read_line(in_, rest, too_long);
  line = std::move(pending_) + rest;
  pending_.clear();
  if (!ok) line.clear();
  return ok || !line.empty();
}

bool MessageReader::skip_to_header() {
  static constexpr std::string_view kName = "content-length:";
  size_t matched = 0;
  int c;
  while ((c = in_.get()) != std::char_traits<char>::eof()) {
    char lower = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (lower == kName[matched]) {
      if (++matched == kName.size()) {
        pending_ = "Content-Length:";
        resync_ = false;
        return true;
      }
    } else {
      matched = lower == kName[0] ? 1 : 0;
    }
  }
  return false;
}

ReadResult MessageReader::read() {
  ReadResult result;
  if (resync_ && !skip_to_header()) return result;  // EndOfStream
  std::string line;
  bool too_long = false;
  bool have_length = false;
  bool bad = false;
  size_t length = 0;
  bool saw_header = false;
  auto malformed = [&](std::string why) {
    if (!bad) result.error = std::move(why);
    bad = true;
  };
  for (;;) {
    if (!next_line(line, too_long)) return result;  // EndOfStream
    if (line.empty() && !too_long) {
      if (!saw_header) continue;  // stray blank lines between messages are harmless
      break;
    }
    saw_header = true;
    if (too_long) {
      malformed("header line too long");
      continue;
    }
    if (!is_header_line(line)) {
      // Garbage before a header (the rest of an over-long body, say): report it, and start the
      // next message at the Content-Length it hides, if any.
      std::string lower(line.size(), '\0');
      for (size_t i = 0; i < line.size(); ++i)
        lower[i] = static_cast<char>(std::tolower(static_cast<unsigned char>(line[i])));
      size_t at = lower.find("content-length:");
      result.error = "malformed header line";
      result.status = ReadStatus::Malformed;
      if (at != std::string::npos) {
        pending_ = line.substr(at);
        pending_is_line_ = true;
      } else {
        resync_ = true;
      }
      return result;
    }
    if (iequals_prefix(line, "content-length:")) {
      std::string_view value = trim(std::string_view(line).substr(15));
      size_t parsed = 0;
      auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), parsed);
      if (ec != std::errc() || end != value.data() + value.size() || value.empty()) {
        malformed("invalid Content-Length: " + std::string(value));
      } else if (parsed > kMaxContentLength) {
        malformed("Content-Length " + std::to_string(parsed) + " exceeds the limit");
      } else if (have_length && parsed != length) {
        malformed("two different Content-Length headers (" + std::to_string(length) + " and " +
                  std::to_string(parsed) + ")");
      } else {
        have_length = true;
        length = parsed;
      }
    }
    // Other headers (Content-Type) are accepted and ignored.
  }
  if (bad || !have_length) {
    if (!bad) result.error = "missing Content-Length header";
    result.status = ReadStatus::Malformed;
    // The body's length is unknown or untrustworthy: skip to the next message's header.
    resync_ = true;
    return result;
  }
  result.body.resize(length);
  in_.read(result.body.data(), static_cast<std::streamsize>(length));
  if (static_cast<size_t>(in_.gcount()) != length) {
    result.body.clear();
    return result;  // EndOfStream in the middle of a body
  }
  result.status = ReadStatus::Message;
  return result;
}

namespace {

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// The code unit of a `\uXXXX` escape at body[at] (the backslash), or -1.
int escaped_unit(std::string_view body, size_t at) {
  if (at + 6 > body.size() || body[at] != '\\' || body[at + 1] != 'u') return -1;
  int unit = 0;
  for (size_t k = 2; k < 6; ++k) {
    const int d = hex_digit(body[at + k]);
    if (d < 0) return -1;
    unit = unit * 16 + d;
  }
  return unit;
}

// The length of the well-formed UTF-8 sequence at body[at], or 0 (RFC 3629: no overlong forms,
// no surrogates, nothing past U+10FFFF).
size_t utf8_length(std::string_view body, size_t at) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(body[at + k]); };
  const unsigned char c = byte(0);
  size_t n;
  unsigned char lo = 0x80, hi = 0xBF;
  if (c < 0x80) return 1;
  if (c >= 0xC2 && c <= 0xDF) n = 2;
  else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    if (c == 0xE0) lo = 0xA0;
    if (c == 0xED) hi = 0x9F;
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    if (c == 0xF0) lo = 0x90;
    if (c == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (at + n > body.size()) return 0;
  if (byte(1) < lo || byte(1) > hi) return 0;
  for (size_t k = 2; k < n; ++k)
    if (byte(k) < 0x80 || byte(k) > 0xBF) return 0;
  return n;
}

// The body with what parse_message() reads as U+FFFD replaced by its escape; the body itself
// when there is none (the common case costs one scan).
std::string_view repaired(std::string_view body, std::string& storage) {
  bool changed = false;
  bool in_string = false;
  size_t copied = 0;  // body[0, copied) is in storage already
  auto replace = [&](size_t at, size_t length) {
    if (!changed) storage.reserve(body.size() + 16);
    changed = true;
    storage.append(body.substr(copied, at - copied));
    storage.append("\\ufffd");
    copied = at + length;
  };
  for (size_t i = 0; i < body.size();) {
    const char c = body[i];
    if (!in_string) {
      if (c == '"') in_string = true;
      ++i;
      continue;
    }
    if (c == '"') {
      in_string = false;
      ++i;
    } else if (c == '\\') {
      const int unit = escaped_unit(body, i);
      if (unit < 0) {
        i += i + 1 < body.size() ? 2 : 1;  // another escape (or a malformed one: the parser says)
      } else if (unit >= 0xD800 && unit <= 0xDBFF) {
        const int low = escaped_unit(body, i + 6);
        if (low >= 0xDC00 && low <= 0xDFFF) {
          i += 12;
        } else {
          replace(i, 6);
          i += 6;
        }
      } else if (unit >= 0xDC00 && unit <= 0xDFFF) {
        replace(i, 6);
        i += 6;
      } else {
        i += 6;
      }
    } else if (static_cast<unsigned char>(c) >= 0x80) {
      const size_t n = utf8_length(body, i);
      if (n == 0) {
        replace(i, 1);
        ++i;
      } else {
        i += n;
      }
    } else {
      ++i;
    }
  }
  if (!changed) return body;
  storage.append(body.substr(copied));
  return storage;
}

}  // namespace

nlohmann::json parse_message(std::string_view body) {
  std::string storage;
  return nlohmann::json::parse(repaired(body, storage), nullptr, /*allow_exceptions=*/false);
}

std::string frame(std::string_view body) {
  std::string out = "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n";
  out.append(body);
  return out;
}

void MessageWriter::write(const nlohmann::json& message) {
  // Invalid UTF-8 in a document must not make serialisation throw: replace it.
  std::string body = message.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::lock_guard<std::mutex> lock(mutex_);
  out_ << frame(body);
  out_.flush();
}

// (Built by assignment: nlohmann's initializer lists copy their elements, and a result can be
// megabytes of semantic tokens.)
nlohmann::json make_response(const nlohmann::json& id, nlohmann::json result) {
  nlohmann::json m = nlohmann::json::object();
  m["jsonrpc"] = "2.0";
  m["id"] = id;
  m["result"] = std::move(result);
  return m;
}

nlohmann::json make_error(const nlohmann::json& id, int code, std::string message) {
  return {{"jsonrpc", "2.0"},
          {"id", id},
          {"error", {{"code", code}, {"message", std::move(message)}}}};
}

nlohmann::json make_notification(std::string method, nlohmann::json params) {
  nlohmann::json m = nlohmann::json::object();
  m["jsonrpc"] = "2.0";
  m["method"] = std::move(method);
  m["params"] = std::move(params);
  return m;
}

}  // namespace lightshop::lsp
