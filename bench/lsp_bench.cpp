// Language server latency on a generated 2,000-function document, in process (building and
// serialising the JSON included; the pipe and the debounce delay not):
//   change → diagnostics: one incremental edit, then the analysis and publishDiagnostics, with
//     the default one-body re-check and with `whole_file` (every change analyses the whole file)
//   compiler::analyze_edit against compiler::analyze on the same one-function edit
//   hover, completion, signature help: requests on the analysed document
// Prints medians and 90th percentiles in milliseconds.
//   lsp_bench [FUNCTIONS] [ROUNDS]
//
// With --client LSP_PATH it is an editor instead: it starts the server as a process with its
// default settings and speaks to it over pipes (Content-Length framing), as an editor does, and
// measures what a user feels: (1) one edit to an idle server → the diagnostics for that version;
// (2) a burst of 5 edits sent at once (a fast typist) → the diagnostics for the last of them,
// and how many analyses the server published for the burst. It runs the server twice: with its
// default settings, then with `--whole-file` (the whole file analysed after every change).
//   lsp_bench --client build/lsp/lightshop-lsp [FUNCTIONS] [ROUNDS]
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lightshop/compiler/analysis.h"
#include "lightshop/ide/ide.h"
#include "lightshop/lsp/server.h"

using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

std::string document(int functions) {
  std::string s = "uniform LtFloat gain = 1.0;\nuniform LtVec3 tint = LtVec3(1.0, 0.5, 0.5);\n\n";
  for (int i = 0; i < functions; ++i) {
    std::string n = std::to_string(i);
    s += "LtFloat f" + n +
         "(LtFloat x, LtVec2 p) {\n"
         "  LtFloat y = x * gain + p.x * " +
         n +
         ".0;\n"
         "  LtVec3 c = tint * y;\n"
         "  if (y > 0.5) {\n"
         "    y = clamp(y, 0.0, 1.0) + dot(c, c);\n"
         "  }\n"
         "  return y;\n"
         "}\n\n";
  }
  s += "LtColor main(LtVec2 currentPixel) {\n  LtFloat acc = 0.0;\n";
  for (int i = 0; i < functions; i += std::max(1, functions / 50))
    s += "  acc += f" + std::to_string(i) + "(acc, currentPixel);\n";
  s += "  LtRay ray = LiGetRay(0, currentPixel, LtVec2(0, 0));\n"
       "  return LiSampleLF(0, ray) * acc;\n}\n";
  return s;
}

struct Stats {
  double median, p90;
};

Stats stats(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return {v[v.size() / 2], v[std::min(v.size() - 1, v.size() * 9 / 10)]};
}

double ms(Clock::duration d) {
  return std::chrono::duration<double, std::milli>(d).count();
}

// The server as a child process on two pipes.
class Child {
 public:
  Child(const std::string& path, const char* option) {
    int in[2], out[2];
    if (pipe(in) != 0 || pipe(out) != 0) throw std::runtime_error("pipe failed");
    pid_ = fork();
    if (pid_ == 0) {
      dup2(in[0], 0);
      dup2(out[1], 1);
      close(in[1]);
      close(out[0]);
      execl(path.c_str(), path.c_str(), option, static_cast<char*>(nullptr));
      _exit(127);
    }
    close(in[0]);
    close(out[1]);
    to_ = in[1];
    from_ = out[0];
  }
  ~Child() {
    close(to_);
    close(from_);
    kill(pid_, SIGTERM);
    waitpid(pid_, nullptr, 0);
  }
  void send(const json& message) {
    std::string body = message.dump();
    std::string framed = "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
    for (size_t done = 0; done < framed.size();) {
      ssize_t n = write(to_, framed.data() + done, framed.size() - done);
      if (n <= 0) throw std::runtime_error("the server closed its input");
      done += static_cast<size_t>(n);
    }
  }
  // The next message (blocking, up to 60 s).
  json receive() {
    for (;;) {
      size_t header_end = buffer_.find("\r\n\r\n");
      if (header_end != std::string::npos) {
        size_t at = buffer_.find("Content-Length:");
        size_t length = std::stoul(buffer_.substr(at + 15, header_end - at - 15));
        if (buffer_.size() >= header_end + 4 + length) {
          json m = json::parse(buffer_.substr(header_end + 4, length));
          buffer_.erase(0, header_end + 4 + length);
          return m;
        }
      }
      pollfd p{from_, POLLIN, 0};
      if (poll(&p, 1, 60000) <= 0) throw std::runtime_error("the server sent nothing for 60 s");
      char chunk[65536];
      ssize_t n = read(from_, chunk, sizeof chunk);
      if (n <= 0) throw std::runtime_error("the server closed its output");
      buffer_.append(chunk, static_cast<size_t>(n));
    }
  }

 private:
  pid_t pid_ = -1;
  int to_ = -1, from_ = -1;
  std::string buffer_;
};

int run_client(const std::string& path, int functions, int rounds, const char* option) {
  std::string text = document(functions);
  Child server(path, option);
  server.send({{"jsonrpc", "2.0"},
               {"id", 1},
               {"method", "initialize"},
               {"params", {{"capabilities", json::object()}}}});
  while (!server.receive().contains("result")) {
  }
  server.send({{"jsonrpc", "2.0"}, {"method", "initialized"}, {"params", json::object()}});
  const std::string uri = "file:///bench/generated.lsl";
  int version = 1;
  // Waits for the diagnostics of `wanted`; counts the publications on the way.
  auto diagnostics_for = [&](int wanted, int& publications) {
    for (;;) {
      json m = server.receive();
      if (m.value("method", "") != "textDocument/publishDiagnostics") continue;
      ++publications;
      if (m["params"].value("version", -1) == wanted) return m["params"]["diagnostics"].size();
    }
  };
  auto t_open = Clock::now();
  server.send({{"jsonrpc", "2.0"},
               {"method", "textDocument/didOpen"},
               {"params",
                {{"textDocument",
                  {{"uri", uri}, {"languageId", "lightshop"}, {"version", version}, {"text", text}}}}}});
  int ignored = 0;
  diagnostics_for(version, ignored);
  double open_ms = ms(Clock::now() - t_open);
  uint32_t line = static_cast<uint32_t>(3 + (functions / 2) * 9 + 1);
  bool has_x = false;
  auto edit = [&] {
    json start = {{"line", line}, {"character", 22}};
    json end = has_x ? json{{"line", line}, {"character", 23}} : start;
    server.send({{"jsonrpc", "2.0"},
                 {"method", "textDocument/didChange"},
                 {"params",
                  {{"textDocument", {{"uri", uri}, {"version", ++version}}},
                   {"contentChanges", json::array({{{"range", {{"start", start}, {"end", end}}},
                                                    {"text", has_x ? "" : "x"}}})}}}});
    has_x = !has_x;
  };
  std::vector<double> single, burst;
  std::vector<double> burst_publications;
  size_t errors_seen = 0;
  for (int r = 0; r < rounds; ++r) {
    auto t0 = Clock::now();
    edit();
    int publications = 0;
    errors_seen += diagnostics_for(version, publications);
    single.push_back(ms(Clock::now() - t0));
  }
  for (int r = 0; r < rounds; ++r) {
    for (int k = 0; k < 4; ++k) edit();
    auto t0 = Clock::now();
    edit();
    int publications = 0;
    errors_seen += diagnostics_for(version, publications);
    burst.push_back(ms(Clock::now() - t0));
    burst_publications.push_back(publications);
  }
  server.send({{"jsonrpc", "2.0"}, {"id", 2}, {"method", "shutdown"}, {"params", nullptr}});
  server.send({{"jsonrpc", "2.0"}, {"method", "exit"}, {"params", nullptr}});
  Stats a = stats(single), b = stats(burst), p = stats(burst_publications);
  std::cout << "editor-like client, server process with " << (option ? option : "default settings") << ": "
            << functions << " functions, " << std::count(text.begin(), text.end(), '\n')
            << " lines; open → diagnostics " << open_ms << " ms\n";
  std::cout << "one edit, idle server → its diagnostics: median=" << a.median << " ms p90=" << a.p90
            << " ms\n";
  std::cout << "burst of 5 edits → diagnostics of the last: median=" << b.median << " ms p90=" << b.p90
            << " ms; analyses published per burst: median=" << p.median << "\n";
  if (errors_seen == 0) {
    std::cerr << "the edits produced no diagnostics: the benchmark did not measure what it says\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 2 && std::string(argv[1]) == "--client") {
    try {
      int functions = argc > 3 ? std::atoi(argv[3]) : 2000, rounds = argc > 4 ? std::atoi(argv[4]) : 21;
      int status = run_client(argv[2], functions, rounds, nullptr);
      return status != 0 ? status : run_client(argv[2], functions, rounds, "--whole-file");
    } catch (const std::exception& e) {
      std::cerr << "lsp_bench: " << e.what() << "\n";
      return 1;
    }
  }
  int functions = argc > 1 ? std::atoi(argv[1]) : 2000;
  int rounds = argc > 2 ? std::atoi(argv[2]) : 31;
  std::string text = document(functions);
  size_t lines = static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));

  // Each message is serialised, as the stdio transport would (without the write itself).
  size_t published_errors = 0;
  size_t bytes_sent = 0;
  lightshop::lsp::ServerOptions options;
  options.debounce = std::chrono::milliseconds(0);  // measure the work, not the wait
  lightshop::lsp::Server server(
      [&](const json& m) {
        bytes_sent += m.dump().size();
        if (m.value("method", "") == "textDocument/publishDiagnostics")
          published_errors += m["params"]["diagnostics"].size();
      },
      options);
  int id = 0;
  auto request = [&](const std::string& method, json params) {
    json message = json::object();
    message["jsonrpc"] = "2.0";
    message["id"] = ++id;
    message["method"] = method;
    message["params"] = std::move(params);
    server.handle(message);
  };
  request("initialize", {{"capabilities", json::object()}});
  server.handle({{"jsonrpc", "2.0"}, {"method", "initialized"}, {"params", json::object()}});
  const std::string uri = "file:///bench/generated.lsl";
  auto open_start = Clock::now();
  server.handle(
      {{"jsonrpc", "2.0"},
       {"method", "textDocument/didOpen"},
       {"params",
        {{"textDocument", {{"uri", uri}, {"languageId", "lightshop"}, {"version", 1}, {"text", text}}}}}});
  double open_ms = ms(Clock::now() - open_start);

  // The middle function's `gain` becomes `gainx` (an error) and back, alternately.
  uint32_t line = static_cast<uint32_t>(3 + (functions / 2) * 9 + 1);
  json doc = {{"uri", uri}};
  std::vector<double> change, hover, completion, signature;
  for (int r = 0; r < rounds; ++r) {
    json start = {{"line", line}, {"character", 22}};
    json change_params = {
        {"textDocument", {{"uri", uri}, {"version", r + 2}}},
        {"contentChanges",
         json::array({{{"range", {{"start", start}, {"end", start}}}, {"text", r % 2 == 0 ? "x" : ""}}})}};
    if (r % 2 == 1) {
      change_params["contentChanges"][0]["range"]["end"] = {{"line", line}, {"character", 23}};
    }
    auto t0 = Clock::now();
    server.handle({{"jsonrpc", "2.0"}, {"method", "textDocument/didChange"}, {"params", change_params}});
    change.push_back(ms(Clock::now() - t0));

    auto t1 = Clock::now();
    request("textDocument/hover", {{"textDocument", doc}, {"position", {{"line", line}, {"character", 18}}}});
    hover.push_back(ms(Clock::now() - t1));
    auto t2 = Clock::now();
    request("textDocument/completion",
            {{"textDocument", doc}, {"position", {{"line", line + 1}, {"character", 14}}}});
    completion.push_back(ms(Clock::now() - t2));
    auto t3 = Clock::now();
    request("textDocument/signatureHelp",
            {{"textDocument", doc}, {"position", {{"line", line + 3}, {"character", 21}}}});
    signature.push_back(ms(Clock::now() - t3));
  }
  // The same changes on a server that analyses the whole file after each (ServerOptions::whole_file).
  std::vector<double> change_whole_file;
  {
    lightshop::lsp::ServerOptions whole_file = options;
    whole_file.whole_file = true;
    lightshop::lsp::Server other([&](const json&) {}, whole_file);
    other.handle({{"jsonrpc", "2.0"},
                  {"id", 1},
                  {"method", "initialize"},
                  {"params", {{"capabilities", json::object()}}}});
    other.handle({{"jsonrpc", "2.0"}, {"method", "initialized"}, {"params", json::object()}});
    other.handle(
        {{"jsonrpc", "2.0"},
         {"method", "textDocument/didOpen"},
         {"params",
          {{"textDocument", {{"uri", uri}, {"languageId", "lightshop"}, {"version", 1}, {"text", text}}}}}});
    for (int r = 0; r < rounds; ++r) {
      json start = {{"line", line}, {"character", 22}};
      json end = r % 2 == 1 ? json{{"line", line}, {"character", 23}} : start;
      json change_params = {
          {"textDocument", {{"uri", uri}, {"version", r + 2}}},
          {"contentChanges",
           json::array({{{"range", {{"start", start}, {"end", end}}}, {"text", r % 2 == 0 ? "x" : ""}}})}};
      auto t0 = Clock::now();
      other.handle({{"jsonrpc", "2.0"}, {"method", "textDocument/didChange"}, {"params", change_params}});
      change_whole_file.push_back(ms(Clock::now() - t0));
    }
  }
  // The compiler's part alone: lexing, parsing, checking and the analysis tables, for the whole
  // file and for the same one-function edit (`gain` → `gainx` in the middle function).
  std::vector<double> analysis, analysis_edit, ide_outline, ide_tokens;
  {
    const size_t at = text.find("gain + p.x * " + std::to_string(functions / 2) + ".0");
    const std::string edited = text.substr(0, at + 4) + "x" + text.substr(at + 4);
    lightshop::compiler::CompileOptions compile_options;
    compile_options.check_only = true;
    compile_options.validate = false;
    lightshop::SourceManager before_sources;
    lightshop::FileId before_file = before_sources.add("generated.lsl", text);
    lightshop::compiler::Analysis before =
        lightshop::compiler::analyze(before_sources, before_file, compile_options);
    lightshop::SourceManager after_sources;
    lightshop::FileId after_file = after_sources.add("generated.lsl", edited);
    for (int r = 0; r < rounds; ++r) {
      std::string why;
      auto t = Clock::now();
      lightshop::compiler::TextEdit edit = lightshop::compiler::text_edit_between(text, edited);
      lightshop::compiler::Analysis a =
          lightshop::compiler::analyze_edit(after_sources, after_file, compile_options, before, edit, &why);
      analysis_edit.push_back(ms(Clock::now() - t));
      if (!why.empty()) {
        std::cerr << "lsp_bench: the edit was not re-checked alone (" << why << ")\n";
        return 1;
      }
    }
  }
  for (int r = 0; r < std::max(5, rounds / 3); ++r) {
    lightshop::SourceManager sources;
    lightshop::FileId file = sources.add("generated.lsl", text);
    lightshop::compiler::CompileOptions compile_options;
    compile_options.check_only = true;
    compile_options.validate = false;
    auto t = Clock::now();
    lightshop::compiler::Analysis a = lightshop::compiler::analyze(sources, file, compile_options);
    analysis.push_back(ms(Clock::now() - t));
    t = Clock::now();
    auto symbols = lightshop::ide::document_symbols(a, file);
    ide_outline.push_back(ms(Clock::now() - t));
    t = Clock::now();
    auto semantic = lightshop::ide::semantic_tokens(a);
    ide_tokens.push_back(ms(Clock::now() - t));
  }
  Stats a = stats(analysis);
  // Whole-document requests an editor makes after a change.
  std::vector<double> tokens, outline;
  for (int r = 0; r < std::max(5, rounds / 3); ++r) {
    auto t = Clock::now();
    request("textDocument/semanticTokens/full", {{"textDocument", doc}});
    tokens.push_back(ms(Clock::now() - t));
    t = Clock::now();
    request("textDocument/documentSymbol", {{"textDocument", doc}});
    outline.push_back(ms(Clock::now() - t));
  }
  Stats st = stats(tokens), os = stats(outline);
  Stats c = stats(change), h = stats(hover), k = stats(completion), s = stats(signature);
  std::cout << "document: " << functions << " functions, " << lines << " lines, " << text.size() << " bytes; "
            << rounds << " rounds; open (first analysis) " << open_ms << " ms\n";
  Stats cw = stats(change_whole_file), ae = stats(analysis_edit);
  std::cout << "change_to_diagnostics_ms (one function re-checked, the default) median=" << c.median
            << " p90=" << c.p90 << "\n";
  std::cout << "change_to_diagnostics_ms (whole file, whole_file) median=" << cw.median << " p90=" << cw.p90
            << "\n";
  std::cout << "compiler::analyze_edit (one function) median=" << ae.median << " p90=" << ae.p90 << "\n";
  std::cout << "compiler::analyze (whole file) median=" << a.median << " p90=" << a.p90 << "\n";
  std::cout << "hover_ms median=" << h.median << " p90=" << h.p90 << "\n";
  std::cout << "completion_ms median=" << k.median << " p90=" << k.p90 << "\n";
  std::cout << "signature_help_ms median=" << s.median << " p90=" << s.p90 << "\n";
  std::cout << "semantic_tokens_ms median=" << st.median << " p90=" << st.p90 << " (ide layer "
            << stats(ide_tokens).median << ")\n";
  std::cout << "document_symbols_ms median=" << os.median << " p90=" << os.p90 << " (ide layer "
            << stats(ide_outline).median << ")\n";
  if (published_errors == 0) {
    std::cerr << "the edits produced no diagnostics: the benchmark did not measure what it says\n";
    return 1;
  }
  return 0;
}
