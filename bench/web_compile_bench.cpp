// The native side of the playground's compile benchmark (bench/web_bench.mjs): the very function
// the page calls in WebAssembly (web/wasm/api.cpp's ls_compile: scene parse, compile to GLSL ES
// 3.00 without glslang, diagnostics and interface as JSON), compiled natively, timed the same way.
// usage: web_compile_bench PROGRAM.lsl SCENE.toml KINDS_JSON [RUNS]   → prints the median in ms.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "api.h"  // ls_compile as web/wasm/exports.def declares it (no layouts given, no display rays below)

static std::string read(const char* path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "web_compile_bench: cannot read %s\n", path);
    std::exit(2);
  }
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: web_compile_bench PROGRAM.lsl SCENE.toml KINDS_JSON [RUNS]\n");
    return 2;
  }
  const std::string source = read(argv[1]), scene = read(argv[2]);
  const int runs = argc > 4 ? std::max(1, std::atoi(argv[4])) : 200;
  std::string first = ls_compile(source.c_str(), scene.c_str(), argv[3], "{}", 0);
  if (first.find("\"ok\":true") == std::string::npos) {
    std::fprintf(stderr, "web_compile_bench: the program does not compile:\n%s\n", first.c_str());
    return 1;
  }
  std::vector<double> ms;
  for (int i = 0; i < runs; ++i) {
    auto t0 = std::chrono::steady_clock::now();
    ls_compile(source.c_str(), scene.c_str(), argv[3], "{}", 0);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  std::printf("native_compile_ms median=%.3f min=%.3f runs=%d\n", ms[ms.size() / 2], ms.front(), runs);
  return 0;
}
