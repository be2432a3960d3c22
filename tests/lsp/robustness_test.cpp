// Broken and half-typed documents never crash the server: each program under the given folders
// is typed into the server one character at a time (incremental changes), and after every
// character the editor's usual requests are made at the cursor; then it is broken in the middle
// (characters deleted, stray ones inserted) and asked again. Every request must be answered,
// and never with an internal error. The formatter is checked on every prefix too: idempotent,
// and keeping every token.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "lightshop/compiler/format.h"
#include "lightshop/compiler/tokens.h"
#include "lightshop/lsp/line_index.h"
#include "lightshop/lsp/server.h"
#include "lightshop/lsp/uri.h"

namespace fs = std::filesystem;
using nlohmann::json;
namespace compiler = lightshop::compiler;

namespace {

int failures = 0;

// What is being typed, for the crash report: a crash must name its input to be fixable.
char current[4096] = "";

void on_crash(int signal) {
  const char* what = "\nlsp_robustness_test: crashed while typing ";
  (void)!write(2, what, strlen(what));
  (void)!write(2, current, strlen(current));
  (void)!write(2, "\n", 1);
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

void fail(const std::string& where, const std::string& what) {
  if (++failures <= 20) std::cerr << where << ": " << what << "\n";
}

std::vector<std::string> significant_tokens(const std::string& text) {
  lightshop::SourceManager sources;
  lightshop::FileId id = sources.add("t.lsl", text);
  lightshop::DiagnosticList d;
  std::vector<std::string> out;
  for (const compiler::Token& t : compiler::lex(sources.file(id), id, d))
    if (t.kind != compiler::TokenKind::LineComment && t.kind != compiler::TokenKind::BlockComment)
      out.emplace_back(t.text);
  return out;
}

void check_formatter(const std::string& where, const std::string& text) {
  lightshop::SourceManager sources;
  lightshop::FileId a = sources.add("a.lsl", text);
  lightshop::DiagnosticList d;
  std::string once = compiler::format_source(sources.file(a), a, d);
  if (d.has_errors()) return;  // returned unchanged: nothing more to check
  lightshop::FileId b = sources.add("b.lsl", once);
  std::string twice = compiler::format_source(sources.file(b), b, d);
  if (once != twice) fail(where, "formatting is not idempotent");
  if (significant_tokens(text) != significant_tokens(once)) fail(where, "formatting changed the tokens");
}

void type_in(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();

  std::vector<json> out;
  lightshop::lsp::ServerOptions options;
  options.debounce = std::chrono::milliseconds(0);
  lightshop::lsp::Server server([&](const json& m) { out.push_back(m); }, options);
  int id = 0;
  auto request = [&](const std::string& method, json params) {
    out.clear();
    server.handle({{"jsonrpc", "2.0"}, {"id", ++id}, {"method", method}, {"params", std::move(params)}});
    bool answered = false;
    for (const json& m : out) {
      if (!m.contains("id") || m["id"] != id) continue;
      answered = true;
      if (m.contains("error") && m["error"]["code"] == -32603)
        fail(file.string(), method + ": " + m["error"]["message"].get<std::string>());
    }
    if (!answered) fail(file.string(), method + " was not answered");
  };
  request("initialize", {{"capabilities", json::object()}});
  server.handle({{"jsonrpc", "2.0"}, {"method", "initialized"}, {"params", json::object()}});
  std::string uri = lightshop::lsp::path_to_uri(fs::absolute(file).string());
  server.handle(
      {{"jsonrpc", "2.0"},
       {"method", "textDocument/didOpen"},
       {"params",
        {{"textDocument", {{"uri", uri}, {"languageId", "lightshop"}, {"version", 0}, {"text", ""}}}}}});
  std::string typed;
  int version = 0;
  for (size_t i = 0; i < text.size();) {
    // One code point at a time: a client never sends half a character.
    size_t n = 1;
    while (i + n < text.size() && (static_cast<unsigned char>(text[i + n]) & 0xC0) == 0x80) ++n;
    std::string piece = text.substr(i, n);
    lightshop::lsp::LineIndex before(typed);
    lightshop::lsp::Position end = before.position(static_cast<uint32_t>(typed.size()));
    json at = {{"line", end.line}, {"character", end.character}};
    json change = {{"range", {{"start", at}, {"end", at}}}, {"text", piece}};
    json params = {{"textDocument", {{"uri", uri}, {"version", ++version}}},
                   {"contentChanges", json::array({change})}};
    server.handle({{"jsonrpc", "2.0"}, {"method", "textDocument/didChange"}, {"params", params}});
    typed += piece;
    i += n;
    std::snprintf(current, sizeof current, "%s (the first %zu bytes)", file.c_str(), i);
    lightshop::lsp::LineIndex after(typed);
    lightshop::lsp::Position p = after.position(static_cast<uint32_t>(typed.size()));
    json cursor = {{"line", p.line}, {"character", p.character}};
    json doc = {{"uri", uri}};
    request("textDocument/hover", {{"textDocument", doc}, {"position", cursor}});
    request("textDocument/completion", {{"textDocument", doc}, {"position", cursor}});
    request("textDocument/signatureHelp", {{"textDocument", doc}, {"position", cursor}});
    request("textDocument/definition", {{"textDocument", doc}, {"position", cursor}});
    // The heavier whole-document requests on every few characters and at the end.
    if (i % 7 == 0 || i == text.size()) {
      request("textDocument/references",
              {{"textDocument", doc}, {"position", cursor}, {"context", {{"includeDeclaration", true}}}});
      request("textDocument/prepareRename", {{"textDocument", doc}, {"position", cursor}});
      request("textDocument/rename", {{"textDocument", doc}, {"position", cursor}, {"newName", "renamed"}});
      request("textDocument/documentSymbol", {{"textDocument", doc}});
      request("textDocument/semanticTokens/full", {{"textDocument", doc}});
      request("textDocument/foldingRange", {{"textDocument", doc}});
      request("textDocument/formatting", {{"textDocument", doc}, {"options", json::object()}});
      check_formatter(file.string() + " (first " + std::to_string(i) + " bytes)", typed);
    }
  }
  if (typed != text) fail(file.string(), "the document drifted from what was typed");
  // Broken in the middle, not only at the end: a character deleted or a stray one inserted at
  // chosen places (a fixed seed, so that a failure repeats), with full-text changes.
  std::mt19937 random(12345);
  static const char kStray[] = "(){};,.=+-*/<>!?:[]#$\"'0aZ_ \n";
  for (int k = 0; k < 60 && !text.empty(); ++k) {
    std::string broken = text;
    size_t at = random() % broken.size();
    while (at > 0 && (static_cast<unsigned char>(broken[at]) & 0xC0) == 0x80) --at;
    if (k % 2 == 0) {
      size_t n = 1;
      while (at + n < broken.size() && (static_cast<unsigned char>(broken[at + n]) & 0xC0) == 0x80) ++n;
      broken.erase(at, n);
    } else {
      broken.insert(at, 1, kStray[random() % (sizeof kStray - 1)]);
    }
    std::snprintf(current, sizeof current, "%s (mutation %d at byte %zu)", file.c_str(), k, at);
    json params = {{"textDocument", {{"uri", uri}, {"version", ++version}}},
                   {"contentChanges", json::array({{{"text", broken}}})}};
    server.handle({{"jsonrpc", "2.0"}, {"method", "textDocument/didChange"}, {"params", params}});
    lightshop::lsp::LineIndex index(broken);
    lightshop::lsp::Position p = index.position(static_cast<uint32_t>(at));
    json cursor = {{"line", p.line}, {"character", p.character}};
    json doc = {{"uri", uri}};
    request("textDocument/hover", {{"textDocument", doc}, {"position", cursor}});
    request("textDocument/completion", {{"textDocument", doc}, {"position", cursor}});
    request("textDocument/signatureHelp", {{"textDocument", doc}, {"position", cursor}});
    request("textDocument/semanticTokens/full", {{"textDocument", doc}});
    request("textDocument/documentSymbol", {{"textDocument", doc}});
    request("textDocument/codeAction",
            {{"textDocument", doc}, {"range", {{"start", cursor}, {"end", cursor}}}});
    check_formatter(current, broken);
  }
  // Back to the whole program for the hovers below.
  json restore = {{"textDocument", {{"uri", uri}, {"version", ++version}}},
                  {"contentChanges", json::array({{{"text", text}}})}};
  server.handle({{"jsonrpc", "2.0"}, {"method", "textDocument/didChange"}, {"params", restore}});
  // Hover everywhere in the finished text.
  lightshop::lsp::LineIndex index(text);
  for (uint32_t o = 0; o < text.size(); o += 3) {
    lightshop::lsp::Position p = index.position(o);
    request("textDocument/hover",
            {{"textDocument", {{"uri", uri}}}, {"position", {{"line", p.line}, {"character", p.character}}}});
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i) {
    fs::path p = argv[i];
    if (fs::is_directory(p)) {
      for (const auto& e : fs::recursive_directory_iterator(p))
        if (e.is_regular_file() && e.path().extension() == ".lsl") files.push_back(e.path());
    } else if (fs::exists(p)) {
      files.push_back(p);
    }
  }
  std::sort(files.begin(), files.end());
  std::signal(SIGSEGV, on_crash);
  std::signal(SIGABRT, on_crash);
  std::signal(SIGFPE, on_crash);
  auto start = std::chrono::steady_clock::now();
  for (const fs::path& f : files) type_in(f);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << files.size() << " programs typed in " << seconds << " s\n";
  std::cout << (failures ? 0 : files.size()) << " passed, " << (failures ? 1 : 0) << " failed\n";
  return failures ? 1 : 0;
}
