// Transcript tests: each file in transcripts/ is a conversation with the server, requests in and
// the exact JSON expected out (Carbon's and clangd's style). Run with the files as arguments;
// LIGHTSHOP_UPDATE_TRANSCRIPTS=1 rewrites the `%% expect` blocks from what the server says.
//
// Format (lines starting with `%%` begin sections; lines before the first are comments):
//   %% noinit            do not send `initialize`/`initialized` first (they are sent otherwise)
//   %% file NAME         write NAME (relative to a fresh folder) with the section's text
//   %% open NAME         the same, then `didOpen` it; what the server sends follows in an expect
//   %% send             one message (raw text: invalid JSON may be sent on purpose)
//   %% expect           every message the server sent in answer, one JSON per line
//   %% expect-includes  the same count of messages, each containing (at least) what is written:
//                       objects match by the keys given, arrays by every element given matching
//                       one element present, and a string "~TEXT" any string containing TEXT
//                       (for text the compiler owns, such as library documentation)
// In file text, markers `/*^NAME*/` are removed and name their position. In a `send`,
// `$pos(NAME)` becomes that position and `$uri(NAME)` the file's URI. In output, the folder is
// written `$ROOT`.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "lightshop/lsp/line_index.h"
#include "lightshop/lsp/server.h"
#include "lightshop/lsp/uri.h"
#ifdef LIGHTSHOP_TRANSCRIPT_TRACER
#include "lightshop/lsp/pixel_tracer.h"
#endif

namespace fs = std::filesystem;
using lightshop::lsp::LineIndex;
using lightshop::lsp::Position;
using nlohmann::json;

namespace {

struct Section {
  std::string kind;
  std::string arg;
  std::string body;
  size_t body_line = 0;  // 1-based line of the first body line, for messages
};

std::vector<Section> parse(const std::string& text, std::string& preamble) {
  std::vector<Section> out;
  std::istringstream in(text);
  std::string line;
  size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.rfind("%% ", 0) == 0 || line == "%%") {
      std::string rest = line.size() > 3 ? line.substr(3) : "";
      Section s;
      size_t space = rest.find(' ');
      s.kind = rest.substr(0, space);
      if (space != std::string::npos) s.arg = rest.substr(space + 1);
      s.body_line = n + 1;
      out.push_back(std::move(s));
    } else if (out.empty()) {
      preamble += line + "\n";
    } else {
      out.back().body += line + "\n";
    }
  }
  return out;
}

// Removes `/*^NAME*/` markers, recording their positions.
std::string strip_markers(const std::string& text, std::map<std::string, Position>& markers,
                          std::vector<std::pair<std::string, uint32_t>>& offsets) {
  std::string out;
  for (size_t i = 0; i < text.size();) {
    if (text.compare(i, 3, "/*^") == 0) {
      size_t end = text.find("*/", i + 3);
      if (end != std::string::npos) {
        offsets.emplace_back(text.substr(i + 3, end - i - 3), static_cast<uint32_t>(out.size()));
        i = end + 2;
        continue;
      }
    }
    out.push_back(text[i++]);
  }
  LineIndex index(out);
  for (const auto& [name, offset] : offsets) markers[name] = index.position(offset);
  return out;
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  if (from.empty()) return s;
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

bool includes(const json& expected, const json& actual) {
  if (expected.is_object()) {
    if (!actual.is_object()) return false;
    for (auto it = expected.begin(); it != expected.end(); ++it)
      if (!actual.contains(it.key()) || !includes(it.value(), actual[it.key()])) return false;
    return true;
  }
  if (expected.is_array()) {
    if (!actual.is_array()) return false;
    for (const json& e : expected) {
      bool found = false;
      for (const json& a : actual)
        if (includes(e, a)) {
          found = true;
          break;
        }
      if (!found) return false;
    }
    return true;
  }
  if (expected.is_string() && actual.is_string()) {
    const std::string& e = expected.get_ref<const std::string&>();
    if (!e.empty() && e[0] == '~')
      return actual.get_ref<const std::string&>().find(e.substr(1)) != std::string::npos;
  }
  return expected == actual;
}

int run(const fs::path& path, bool update) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string preamble;
  std::vector<Section> sections = parse(buffer.str(), preamble);

  char root_template[] = "/tmp/lightshop-transcript-XXXXXX";
  if (!mkdtemp(root_template)) {
    std::cerr << "cannot make a temporary folder\n";
    return 1;
  }
  fs::path root = fs::path(root_template);
  std::string root_text = root.string();

  std::vector<json> sent;
  lightshop::lsp::ServerOptions options;
  options.debounce = std::chrono::milliseconds(0);
#ifdef LIGHTSHOP_TRANSCRIPT_TRACER
  options.trace_pixel = lightshop::lsp::interpreter_pixel_tracer();
#endif
  lightshop::lsp::Server server([&](const json& m) { sent.push_back(m); }, options);

  bool init = sections.empty() || sections.front().kind != "noinit";
  if (init) {
    server.handle(
        {{"jsonrpc", "2.0"},
         {"id", 0},
         {"method", "initialize"},
         {"params",
          {{"capabilities", json::object()}, {"rootUri", lightshop::lsp::path_to_uri(root_text)}}}});
    server.handle({{"jsonrpc", "2.0"}, {"method", "initialized"}, {"params", json::object()}});
    sent.clear();
  }

  std::map<std::string, Position> markers;
  int failures = 0;
  std::string rewritten = preamble;
  auto normalise = [&](const json& m) { return json::parse(replace_all(m.dump(), root_text, "$ROOT")); };
  for (size_t i = 0; i < sections.size(); ++i) {
    Section& s = sections[i];
    std::string header = "%% " + s.kind + (s.arg.empty() ? "" : " " + s.arg);
    if (s.kind == "noinit") {
      rewritten += header + "\n" + s.body;
    } else if (s.kind == "file" || s.kind == "open") {
      std::vector<std::pair<std::string, uint32_t>> offsets;
      std::string text = strip_markers(s.body, markers, offsets);
      fs::path file = root / s.arg;
      fs::create_directories(file.parent_path());
      std::ofstream(file, std::ios::binary) << text;
      if (s.kind == "open") {
        std::string language = file.extension() == ".toml" ? "toml" : "lightshop";
        server.handle({{"jsonrpc", "2.0"},
                       {"method", "textDocument/didOpen"},
                       {"params",
                        {{"textDocument",
                          {{"uri", lightshop::lsp::path_to_uri(file.string())},
                           {"languageId", language},
                           {"version", 1},
                           {"text", text}}}}}});
      }
      rewritten += header + "\n" + s.body;
    } else if (s.kind == "send") {
      std::string body = s.body;
      for (const auto& [name, pos] : markers)
        body = replace_all(body, "$pos(" + name + ")",
                           "{\"line\":" + std::to_string(pos.line) +
                               ",\"character\":" + std::to_string(pos.character) + "}");
      for (size_t at = body.find("$uri("); at != std::string::npos; at = body.find("$uri(")) {
        size_t end = body.find(')', at);
        std::string name = body.substr(at + 5, end - at - 5);
        body.replace(at, end - at + 1, lightshop::lsp::path_to_uri((root / name).string()));
      }
      while (!body.empty() && body.back() == '\n') body.pop_back();
      server.handle_raw(body);
      rewritten += header + "\n" + s.body;
    } else if (s.kind == "expect" || s.kind == "expect-includes") {
      std::vector<json> actual;
      for (const json& m : sent) actual.push_back(normalise(m));
      sent.clear();
      std::vector<json> expected;
      std::istringstream lines(s.body);
      std::string line;
      size_t n = s.body_line;
      bool bad = false;
      while (std::getline(lines, line)) {
        if (!line.empty() && line.find_first_not_of(' ') != std::string::npos) {
          json e = json::parse(line, nullptr, false);
          if (e.is_discarded()) {
            std::cerr << path.string() << ":" << n << ": invalid JSON in the expectation\n";
            bad = true;
          }
          expected.push_back(e);
        }
        ++n;
      }
      bool ok = !bad && expected.size() == actual.size();
      for (size_t k = 0; ok && k < expected.size(); ++k)
        ok = s.kind == "expect" ? expected[k] == actual[k] : includes(expected[k], actual[k]);
      if (!ok && !(update && s.kind == "expect")) {
        ++failures;
        std::cerr << path.string() << ":" << s.body_line - 1 << ": the server said\n";
        for (const json& a : actual) std::cerr << "  " << a.dump() << "\n";
        std::cerr << "expected\n" << s.body;
      }
      if (update && s.kind == "expect") {
        rewritten += header + "\n";
        for (const json& a : actual) rewritten += a.dump() + "\n";
      } else {
        rewritten += header + "\n" + s.body;
      }
    } else {
      std::cerr << path.string() << ":" << s.body_line - 1 << ": unknown section `" << s.kind << "`\n";
      ++failures;
      rewritten += header + "\n" + s.body;
    }
    // A conversation must account for every message: a send must be followed by an expect.
    bool produces = s.kind == "send" || s.kind == "open";
    bool next_expects = i + 1 < sections.size() && sections[i + 1].kind.rfind("expect", 0) == 0;
    if (produces && !next_expects && !sent.empty()) {
      std::cerr << path.string() << ":" << s.body_line - 1 << ": unexpected messages\n";
      for (const json& m : sent) std::cerr << "  " << normalise(m).dump() << "\n";
      if (!update) ++failures;
      sent.clear();
    }
  }
  if (update) std::ofstream(path, std::ios::binary) << rewritten;
  fs::remove_all(root);
  return failures;
}

}  // namespace

int main(int argc, char** argv) {
  const char* update_env = std::getenv("LIGHTSHOP_UPDATE_TRANSCRIPTS");
  bool update = update_env && std::string(update_env) == "1";
  int failed = 0;
  int passed = 0;
  for (int i = 1; i < argc; ++i) {
    int f = run(argv[i], update);
    if (f) {
      ++failed;
      std::cerr << "FAIL " << argv[i] << "\n";
    } else {
      ++passed;
    }
  }
  std::cout << passed << " passed, " << failed << " failed\n";
  return failed ? 1 : 0;
}
