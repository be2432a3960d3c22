// Compiler throughput and the cost of lsc as a process. Prints figures; asserts nothing.
//
//   compiler_bench [LSC_PATH]
//
// 1. Parse + check + lower throughput (lines per second) on a generated 10 000-line program,
//    without and with the glslang validation that lsc always runs.
// 2. `lsc` as a process against `glslangValidator` as a process on lsc's own output (the paper's
//    Figure 2 program, with its scene), median of repeated runs, and their ratio.
// 3. Scaling: N small functions each called from `main` (N = 2 000, 10 000, 20 000): `lsc` against
//    `glslangValidator` on lsc's output (children's CPU time, median of 3), and `analyze()` alone.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "lightshop/compiler/analysis.h"
#include "lightshop/compiler/compiler.h"

namespace compiler = lightshop::compiler;
using Clock = std::chrono::steady_clock;

namespace {

std::string generated_program(int target_lines) {
  std::ostringstream s;
  s << "uniform LtFloat gain = 1.0;\n";
  int lines = 1, n = 0;
  while (lines < target_lines - 12) {
    s << "LtFloat f" << n << "(LtFloat x, LtVec3 v) {\n"
      << "  LtFloat acc = 0.0;\n"
      << "  for (LtInt i = 0; i < 4; i++) {\n"
      << "    acc += sin(x * LtFloat(i)) * dot(v, LtVec3(1, 2, 3));\n"
      << "    if (acc > 10.0) break;\n"
      << "  }\n"
      << "  LtVec4 c = LtVec4(v * acc, 1) * gain;\n"
      << "  return c.x + c.y * 0.5 + max(acc, 1);\n"
      << "}\n";
    lines += 9;
    ++n;
  }
  s << "LtColor main(LtVec2 currentPixel) {\n  LtFloat t = 0.0;\n";
  lines += 2;
  for (int i = 0; i < n; i += std::max(1, n / 8)) {
    s << "  t += f" << i << "(currentPixel.x, LtVec3(currentPixel, 1));\n";
    ++lines;
  }
  while (lines < target_lines - 2) {
    s << "  t = t * 0.5 + 1.0;\n";
    ++lines;
  }
  s << "  return LtVec4(t);\n}\n";
  return s.str();
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double time_process(const std::string& command) {
  auto start = Clock::now();
  int status = std::system((command + " >/dev/null 2>&1").c_str());
  double t = seconds_since(start);
  if (status != 0) std::fprintf(stderr, "warning: `%s` exited with %d\n", command.c_str(), status);
  return t;
}

// CPU seconds (user + system) of `command` as a child process.
double cpu_of_process(const std::string& command) {
  auto children = [] {
    rusage u{};
    getrusage(RUSAGE_CHILDREN, &u);
    return u.ru_utime.tv_sec + u.ru_stime.tv_sec + (u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e6;
  };
  double before = children();
  int status = std::system((command + " >/dev/null 2>&1").c_str());
  if (status != 0) std::fprintf(stderr, "warning: `%s` exited with %d\n", command.c_str(), status);
  return children() - before;
}

std::string many_functions(int n) {
  std::ostringstream s;
  for (int i = 0; i < n; ++i)
    s << "LtFloat f" << i << "(LtFloat x) {\n  return x * " << i << ".0 + 1.0;\n}\n";
  s << "LtColor main(LtVec2 currentPixel) {\n  LtFloat t = 0.0;\n";
  for (int i = 0; i < n; ++i) s << "  t += f" << i << "(currentPixel.x);\n";
  s << "  return LtVec4(t);\n}\n";
  return s.str();
}

// The median time of `rounds` analyze() runs over `text` (what the language server runs on every
// change), or -1 when an analysis finds no symbols.
double median_analysis_seconds(const std::string& name, const std::string& text, int rounds) {
  std::vector<double> times;
  for (int i = 0; i < rounds; ++i) {
    lightshop::SourceManager sources;
    lightshop::FileId id = sources.add(name, text);
    auto start = Clock::now();
    compiler::Analysis a = compiler::analyze(sources, id, compiler::CompileOptions{});
    times.push_back(seconds_since(start));
    if (a.symbols.empty()) return -1;
  }
  return median(times);
}

}  // namespace

int main(int argc, char** argv) {
  std::string lsc = argc > 1 ? argv[1] : "lsc";
  std::string source = generated_program(10000);
  int lines = int(std::count(source.begin(), source.end(), '\n'));
  std::printf("== compiler throughput: generated program of %d lines\n", lines);
  for (bool validate : {false, true}) {
    compiler::CompileOptions options;
    options.validate = validate;
    std::vector<double> times;
    for (int i = 0; i < 5; ++i) {
      lightshop::SourceManager sources;
      lightshop::FileId id = sources.add("generated.lsl", source);
      auto start = Clock::now();
      compiler::CompileResult r = compiler::compile(sources, id, options);
      times.push_back(seconds_since(start));
      if (!r.ok) {
        std::fprintf(stderr, "%s", lightshop::render_human(r.diagnostics.all(), sources, 5).c_str());
        return 1;
      }
    }
    double t = median(times);
    std::printf("%-36s median %8.2f ms   %10.0f lines/s\n",
                validate ? "parse+check+lower+glslang:" : "parse+check+lower:", t * 1e3, lines / t);
  }

  {
    // What the language server runs on every change.
    double t = median_analysis_seconds("generated.lsl", source, 5);
    if (t < 0) return 1;
    std::printf("%-36s median %8.2f ms   %10.0f lines/s\n", "analyze (for the language server):", t * 1e3,
                lines / t);
  }

  // lsc against glslangValidator, both as processes.
  const char* root = LIGHTSHOP_SOURCE_DIR;
  std::string input = std::string(root) + "/tests/compiler/paper/figure2.lsl";
  std::string scene = std::string(root) + "/tests/compiler/paper/toy_scene.toml";
  std::string out = "/tmp/compiler_bench_" + std::to_string(::getpid()) + ".frag";
  std::string lsc_cmd = lsc + " --scene " + scene + " " + input + " -o " + out;
  if (std::system((lsc_cmd + " >/dev/null 2>&1").c_str()) != 0) {
    std::fprintf(stderr, "cannot run %s\n", lsc_cmd.c_str());
    return 1;
  }
  std::string validator_cmd = "glslangValidator " + out;
  std::vector<double> a, b;
  for (int i = 0; i < 21; ++i) {
    a.push_back(time_process(lsc_cmd));
    b.push_back(time_process(validator_cmd));
  }
  std::remove(out.c_str());
  double ta = median(a), tb = median(b);
  std::printf("== processes (median of 21, interleaved), the paper's Figure 2 program\n");
  std::printf("lsc (parse, check, lower, glslang):  %7.2f ms\n", ta * 1e3);
  std::printf("glslangValidator on lsc's output:    %7.2f ms\n", tb * 1e3);
  std::printf("ratio lsc / glslangValidator:        %7.2f  (goal: <= 1.3)\n", ta / tb);

  std::printf("== scaling: N small functions, each called from main (CPU s, median of 3)\n");
  std::printf("%-8s %10s %18s %8s %14s\n", "N", "lsc", "glslangValidator", "ratio", "analyze() ms");
  for (int n : {2000, 10000, 20000}) {
    std::string text = many_functions(n);
    std::string lsl = "/tmp/compiler_bench_" + std::to_string(::getpid()) + "_many.lsl";
    {
      std::ofstream f(lsl);
      f << text;
    }
    std::string compile = lsc + " " + lsl + " -o " + out;
    std::vector<double> l, g;
    for (int i = 0; i < 3; ++i) {
      l.push_back(cpu_of_process(compile));
      g.push_back(cpu_of_process("glslangValidator -S frag " + out));
    }
    double analysis = median_analysis_seconds("many.lsl", text, 3);
    if (analysis < 0) return 1;
    std::remove(lsl.c_str());
    std::remove(out.c_str());
    std::printf("%-8d %10.2f %18.2f %8.2f %14.1f\n", n, median(l), median(g), median(l) / median(g),
                analysis * 1e3);
  }
  return 0;
}
