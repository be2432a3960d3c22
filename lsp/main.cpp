// lightshop-lsp: the LightShop language server, on stdin/stdout.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <string_view>

#include "lightshop/compiler/compiler.h"
#include "lightshop/lsp/server.h"
#ifdef LIGHTSHOP_LSP_HAVE_TRACER
#include "lightshop/lsp/pixel_tracer.h"
#endif

namespace {

constexpr std::string_view kUsage =
    "usage: lightshop-lsp [--stdio] [--debounce-ms N] [--whole-file]\n"
    "\n"
    "The LightShop language server: speaks the Language Server Protocol (3.17) on stdin and\n"
    "stdout. Editors start it themselves; see docs/editors.md for VS Code and Neovim.\n"
    "\n"
    "A shader is checked against the scene named on its first line by\n"
    "  // lightshop: scene=PATH\n"
    "(relative to the shader's folder), else against a scene.toml beside it.\n"
    "\n"
    "options:\n"
    "  --stdio           use stdin/stdout (the default and only transport)\n"
    "  --debounce-ms N   publish diagnostics N ms after the last change of a burst (default:\n"
    "                    as soon as no message is waiting; changes that arrive during an\n"
    "                    analysis are checked together)\n"
    "  --whole-file      analyse the whole file after every change (by default an edit inside\n"
    "                    one function body re-checks that body alone); for comparisons\n"
    "  -h, --help        show this help and exit\n"
    "  --version         show the version and exit\n";

}  // namespace

int main(int argc, char** argv) {
  lightshop::lsp::ServerOptions options;
  for (int i = 1; i < argc; ++i) {
    std::string_view arg = argv[i];
    if (arg == "-h" || arg == "--help") {
      std::cout << kUsage;
      return 0;
    }
    if (arg == "--version") {
      std::cout << "lightshop-lsp " << lightshop::compiler::version() << "\n";
      return 0;
    }
    if (arg == "--stdio") continue;
    if (arg == "--whole-file") {
      options.whole_file = true;
      continue;
    }
    std::string value;
    if (arg == "--debounce-ms" && i + 1 < argc) {
      value = argv[++i];
    } else if (arg.substr(0, 14) == "--debounce-ms=") {
      value = std::string(arg.substr(14));
    } else {
      std::cerr << "lightshop-lsp: unknown option '" << arg << "'\n" << kUsage;
      return 2;
    }
    char* end = nullptr;
    long ms = std::strtol(value.c_str(), &end, 10);
    if (value.empty() || *end != '\0' || ms < 0 || ms > 60000) {
      std::cerr << "lightshop-lsp: --debounce-ms needs a number of milliseconds (0 to 60000)\n";
      return 2;
    }
    options.debounce = std::chrono::milliseconds(ms);
  }
#ifdef LIGHTSHOP_LSP_HAVE_TRACER
  options.trace_pixel = lightshop::lsp::interpreter_pixel_tracer();
#endif
  int code = lightshop::lsp::run_stdio(options);
  std::cout.flush();
  std::fflush(stdout);
  // The stdin reader thread may still be blocked in a read: end without unwinding it.
  std::_Exit(code);
}
