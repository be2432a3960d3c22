// The complexity budget's weights against what the GL driver spends (docs/language.md,
// "Complexity budget"; docs/performance.md, "Calibrating the complexity budget"). The budget
// counts units: one per expression node and statement, library calls at their `cost` in
// stdlib/library.def, user functions at their whole body. It is right when a unit costs the
// driver about the same whatever the program is made of. This benchmark measures that: for each
// family of programs (plain arithmetic, LiSampleLF calls, LiGetRay calls, calls to a user
// function) it compiles two sizes in fresh processes and prints the driver's peak memory
// and compile time per thousand units, the estimate's own units beside them.
//
// Each program runs in a child process (this program with `--child FILE`), which creates a GL
// context, compiles the program as lsrender does and draws one 1×1 frame (llvmpipe compiles to
// machine code at the first draw); the parent reads the child's peak resident memory from
// wait4() and subtracts that of a program that returns a constant colour.
//
// usage: budget_bench [--units N] [--rounds R] [--child-seconds S] [--loops]
//   --loops: only the loop shapes; --units: the larger size of each family, in estimated units (default 60
//   000; the smaller is half); --rounds: runs per size, the median kept (default 1); --child-seconds: a
//   program whose compile and frame take longer is ended and reported (default 120). Last, the compile time
//   of 8 to 16 loops in several shapes (one after another, in a function called n times, nested...), compiled
//   past the loop limit (E0501): it grows by a factor per loop in some shapes only.
// `budget_bench --child FILE [--past-limits]` is one child run (prints units and compile_ms);
// LIGHTSHOP_BENCH_DUMP=FILE writes the GLSL the driver gets, LIGHTSHOP_BENCH_GLSL=FILE draws that
// file instead (LP_NUM_THREADS=0 steadies the times).
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "lightshop/lightfield/synth.h"
#include "lightshop/runtime/context.h"
#include "lightshop/runtime/error.h"
#include "lightshop/runtime/renderer.h"

extern char** environ;

namespace fs = std::filesystem;
namespace lf = lightshop::lightfield;
namespace rt = lightshop::runtime;

namespace {

// One family: a program of `n` items.
struct Family {
  const char* name;
  const char* item;  // what one item is, for the table
  std::function<std::string(int n)> program;
};

std::string lens(int i) {
  return std::to_string((i % 97) / 97.0 - 0.5);
}

const std::vector<Family>& families() {
  static const std::vector<Family> all = {
      {"arithmetic", "x = x * 1.0001 + p.x * 0.5;",
       [](int n) {
         std::string s = "LtColor main(LtVec2 p) {\n  LtFloat x = p.y;\n";
         for (int i = 0; i < n; ++i) s += "  x = x * 1.0001 + p.x * " + lens(i) + ";\n";
         return s + "  return LtColor(x, 0.0, 0.0, 1.0);\n}\n";
       }},
      {"LiSampleLF", "c += LiSampleLF(0, LtRay(...));",
       [](int n) {
         std::string s = "LtColor main(LtVec2 p) {\n  LtColor c = LtColor(0.0);\n";
         for (int i = 0; i < n; ++i)
           s += "  c += LiSampleLF(0, LtRay(LtVec3(p.x * 0.01, p.y * 0.01, 2.0), LtVec3(" + lens(i) +
                ", 0.0, -1.0)));\n";
         return s + "  return c;\n}\n";
       }},
      {"LiGetRay", "x += LiGetRay(0, p, LtVec2(a, 0.0)).dir.x;",
       [](int n) {
         std::string s = "LtColor main(LtVec2 p) {\n  LtFloat x = 0.0;\n";
         for (int i = 0; i < n; ++i) s += "  x += LiGetRay(0, p, LtVec2(" + lens(i) + ", 0.0)).dir.x;\n";
         return s + "  return LtColor(x, 0.0, 0.0, 1.0);\n}\n";
       }},
      {"user call", "x = f(x); (f: 8 operations)",
       [](int n) {
         std::string s =
             "LtFloat f(LtFloat v) {\n  LtFloat a = v * 1.0001 + 0.25;\n  return a * a * 0.5 + v * 0.75;\n}\n"
             "LtColor main(LtVec2 p) {\n  LtFloat x = p.x;\n";
         for (int i = 0; i < n; ++i) s += "  x = f(x);\n";
         return s + "  return LtColor(x, 0.0, 0.0, 1.0);\n}\n";
       }},
  };
  return all;
}

// Loop shapes: `n` loops laid out in one way. llvmpipe's compile time grows by a factor for every
// loop added one after another outside other loops, and for every level of nesting, which no
// per-unit weight can model (docs/language.md, "Loops one after another and nested").
struct LoopLayout {
  const char* name;
  std::function<std::string(int n)> program;
};

std::string loop_program(const std::string& globals, const std::string& body) {
  return "uniform LtInt count = 3;\n" + globals + "LtColor main(LtVec2 p) {\n  LtFloat x = p.x;\n" + body +
         "  return LtColor(x, 0.0, 0.0, 1.0);\n}\n";
}

std::string one_loop(int i, const std::string& bound) {
  return "for (LtInt i = 0; i < " + bound + "; ++i) { x = x * 1.0001 + " + lens(i) + "; }";
}

const std::vector<LoopLayout>& loop_layouts() {
  static const std::vector<LoopLayout> all = {
      {"in a row, uniform count",
       [](int n) {
         std::string body;
         for (int i = 0; i < n; ++i) body += "  " + one_loop(i, "count") + "\n";
         return loop_program("", body);
       }},
      {"in a row, constant count",
       [](int n) {
         std::string body;
         for (int i = 0; i < n; ++i) body += "  " + one_loop(i, "3") + "\n";
         return loop_program("", body);
       }},
      {"in a row, computed count",
       [](int n) {
         std::string body;
         for (int i = 0; i < n; ++i) body += "  " + one_loop(i, "LtInt(p.x) % 4 + 2") + "\n";
         return loop_program("", body);
       }},
      {"a function's loop, n calls",
       [](int n) {
         std::string body;
         for (int i = 0; i < n; ++i) body += "  x = f(x, " + lens(i) + ");\n";
         return loop_program(
             "LtFloat f(LtFloat x, LtFloat k) {\n  for (LtInt i = 0; i < count; ++i) { x = x * 1.0001 + k; "
             "}\n"
             "  return x;\n}\n",
             body);
       }},
      {"n/2 nested pairs in a row",
       [](int n) {
         std::string body;
         for (int i = 0; i < n / 2; ++i)
           body += "  for (LtInt j = 0; j < count; ++j) { " + one_loop(i, "count") + " }\n";
         return loop_program("", body);
       }},
      {"in a row inside one loop",
       [](int n) {
         std::string body = "  for (LtInt j = 0; j < count; ++j) {\n";
         for (int i = 0; i < n; ++i) body += "    " + one_loop(i, "count") + "\n";
         return loop_program("", body + "  }\n");
       }},
      {"nested n deep (count 2)",
       [](int n) {
         std::string body;
         for (int i = 0; i < n; ++i)
           body += "  for (LtInt i" + std::to_string(i) + " = 0; i" + std::to_string(i) +
                   " < count - 1; ++i" + std::to_string(i) + ")\n";
         return loop_program("", body + "    x = x * 1.0001 + 0.1;\n");
       }},
  };
  return all;
}

const char* kConstant = "LtColor main(LtVec2 p) {\n  return LtColor(0.5, 0.25, 0.0, 1.0);\n}\n";

// The child: one program compiled and drawn as lsrender would; prints `units=… compile_ms=…`.
int child(const fs::path& file, bool past_limits) {
  try {
    auto context = rt::create_context(rt::Backend::Egl, 1, 1);
    rt::Renderer renderer(*context);
    lightshop::scene::Scene scene;
    lightshop::scene::Camera camera;
    camera.position = {0, 0, 2};
    camera.lower_left = {-1, -1, 0};
    camera.right = {2, 0, 0};
    camera.up = {0, 2, 0};
    scene.cameras.push_back(camera);
    scene.lightfields.emplace_back();
    renderer.set_scene(scene);
    lf::SynthOptions small;
    small.cols = small.rows = 2;
    small.width = small.height = 8;
    small.samples = 1;
    renderer.set_lightfield(0, lf::synthesize(lf::synth_scenes().front().name, small));
    lightshop::DiagnosticList diagnostics;
    if (past_limits) {
      // Compiled here without the loop limit (E0501), to measure what the driver does past it.
      std::ifstream in(file);
      std::stringstream text;
      text << in.rdbuf();
      lightshop::SourceManager sources;
      lightshop::compiler::CompileOptions options;
      options.loop_limits = false;
      lightshop::compiler::CompileResult r =
          lightshop::compiler::compile(sources, sources.add(file.string(), text.str()), options);
      if (!r.ok || !renderer.set_program_glsl(r.glsl, r.interface, diagnostics)) {
        std::cerr << lightshop::render_human(r.diagnostics.all(), sources)
                  << lightshop::render_human(diagnostics.all(), renderer.sources());
        return 1;
      }
    } else if (!renderer.load_program(file, diagnostics)) {
      std::cerr << lightshop::render_human(diagnostics.all(), renderer.sources());
      return 1;
    }
    // LIGHTSHOP_BENCH_DUMP=FILE writes the GLSL as the driver gets it; LIGHTSHOP_BENCH_GLSL=FILE
    // draws that file instead, with the program's interface (for measuring edited generated code,
    // docs/performance.md).
    if (const char* dump = std::getenv("LIGHTSHOP_BENCH_DUMP")) std::ofstream(dump) << renderer.glsl();
    if (const char* glsl = std::getenv("LIGHTSHOP_BENCH_GLSL")) {
      std::ifstream in(glsl);
      std::stringstream text;
      text << in.rdbuf();
      if (!in || !renderer.set_program_glsl(text.str(), renderer.interface(), diagnostics)) {
        std::cerr << "budget_bench: " << glsl << " did not compile\n"
                  << lightshop::render_human(diagnostics.all(), renderer.sources());
        return 1;
      }
    }
    renderer.draw(1, 1);
    const rt::StartupTimes& t = renderer.startup_times();
    // A second frame, timed as the first was: equal times say the first frame compiled nothing
    // (llvmpipe compiled the program at the one pixel drawn before it).
    const auto start = std::chrono::steady_clock::now();
    renderer.draw(1, 1);
    const double next_frame =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::printf("units=%lld compile_ms=%.1f frame_ms=%.2f next_frame_ms=%.2f\n",
                static_cast<long long>(renderer.interface().complexity),
                t.driver_compile + t.first_draw_compile + t.first_draw, t.first_draw, next_frame);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
}

struct Run {
  long long units = 0;
  double compile_ms = 0;
  double frame_ms = 0, next_frame_ms = 0;  // the first frame after the compile, and the next
  double peak_mb = 0;
  bool ok = false;
  bool timed_out = false;
};

int g_child_seconds = 120;

Run spawn(const std::string& self, const fs::path& file, bool past_limits = false) {
  int fds[2];
  if (pipe(fds) != 0) return {};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  std::string path = file.string();
  std::vector<char*> args = {const_cast<char*>(self.c_str()), const_cast<char*>("--child"), path.data()};
  if (past_limits) args.push_back(const_cast<char*>("--past-limits"));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  Run run;
  if (rc != 0) {
    close(fds[0]);
    return run;
  }
  int status = 0;
  rusage usage{};
  // A child past the time limit is ended and reported as such.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(g_child_seconds);
  pid_t waited = 0;
  while ((waited = wait4(pid, &status, WNOHANG, &usage)) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      wait4(pid, &status, 0, &usage);
      close(fds[0]);
      run.timed_out = true;
      return run;
    }
    usleep(20000);
  }
  // The child's one line fits in the pipe, so it is read once the child has ended.
  std::string out;
  char buffer[256];
  for (ssize_t got; (got = read(fds[0], buffer, sizeof buffer)) > 0;) out.append(buffer, size_t(got));
  close(fds[0]);
  if (waited != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return run;
  run.peak_mb = usage.ru_maxrss / 1024.0;  // kilobytes on Linux
  run.ok = std::sscanf(out.c_str(), "units=%lld compile_ms=%lf frame_ms=%lf next_frame_ms=%lf", &run.units,
                       &run.compile_ms, &run.frame_ms, &run.next_frame_ms) == 4;
  return run;
}

Run median_of(const std::string& self, const fs::path& file, int rounds) {
  std::vector<Run> runs;
  for (int r = 0; r < rounds; ++r) {
    Run run = spawn(self, file);
    if (!run.ok) return run;
    runs.push_back(run);
  }
  std::sort(runs.begin(), runs.end(), [](const Run& a, const Run& b) { return a.peak_mb < b.peak_mb; });
  return runs[runs.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 3 && std::string(argv[1]) == "--child")
    return child(argv[2], argc == 4 && std::string(argv[3]) == "--past-limits");
  long long target_units = 60000;
  int rounds = 1;
  bool loops_only = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--units" && i + 1 < argc)
      target_units = std::atoll(argv[++i]);
    else if (a == "--rounds" && i + 1 < argc)
      rounds = std::max(1, std::atoi(argv[++i]));
    else if (a == "--loops")
      loops_only = true;
    else if (a == "--child-seconds" && i + 1 < argc)
      g_child_seconds = std::max(1, std::atoi(argv[++i]));
    else {
      std::cerr << "usage: budget_bench [--units N] [--rounds R] [--child-seconds S] [--loops]\n";
      return 2;
    }
  }
  setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
  const std::string self = fs::canonical("/proc/self/exe").string();
  const fs::path dir = fs::temp_directory_path() / ("budget_bench." + std::to_string(getpid()));
  fs::create_directories(dir);
  auto write = [&](const std::string& name, const std::string& text) {
    fs::path p = dir / name;
    std::ofstream(p) << text;
    return p;
  };

  // The device the children render on: the same choice (--gpu auto, or LIGHTSHOP_GPU) as here.
  std::printf("renderer: %s\n", rt::create_context(rt::Backend::Egl, 1, 1)->description().c_str());
  const Run floor = median_of(self, write("constant.lsl", kConstant), rounds);
  if (!floor.ok) {
    std::cerr << "budget_bench: the constant-colour program did not run\n";
    return 1;
  }
  std::printf("floor (a constant colour): %.0f MB peak, %.1f ms driver compile; budget %lld units\n",
              floor.peak_mb, floor.compile_ms,
              static_cast<long long>(lightshop::compiler::kComplexityBudget));
  std::printf("%-11s %9s %8s %8s %9s %9s %10s %10s %10s\n", "family", "units/it", "items", "units", "MB",
              "ms", "MB/kunit", "ms/kunit", "vs arith");
  double arithmetic_mb_per_kunit = 0;
  for (const Family& f : loops_only ? std::vector<Family>{} : families()) {
    // Units per item from a program of 100 items, then two sizes: half the target, the target.
    Run probe = median_of(self, write("probe.lsl", f.program(100)), 1);
    if (!probe.ok) {
      std::fprintf(stderr, "budget_bench: %s did not run\n", f.name);
      return 1;
    }
    const double per_item = static_cast<double>(probe.units) / 100.0;
    const int large = std::max(2, static_cast<int>(target_units / per_item));
    const int small = large / 2;
    Run a = median_of(self, write("small.lsl", f.program(small)), rounds);
    Run b = median_of(self, write("large.lsl", f.program(large)), rounds);
    if (!a.ok || !b.ok) {
      std::fprintf(stderr, "budget_bench: %s at %d or %d items did not run\n", f.name, small, large);
      return 1;
    }
    // The slope between the two sizes: what one more thousand units costs.
    const double kunits = static_cast<double>(b.units - a.units) / 1000.0;
    const double mb = (b.peak_mb - a.peak_mb) / kunits;
    const double ms = (b.compile_ms - a.compile_ms) / kunits;
    if (arithmetic_mb_per_kunit == 0) arithmetic_mb_per_kunit = mb;
    for (const Run* r : {&a, &b})
      std::printf("%-11s %9.1f %8d %8lld %9.0f %9.0f %10s %10s %10s\n", f.name, per_item,
                  r == &a ? small : large, r->units, r->peak_mb - floor.peak_mb,
                  r->compile_ms - floor.compile_ms, r == &a ? "" : std::to_string(mb).substr(0, 6).c_str(),
                  r == &a ? "" : std::to_string(ms).substr(0, 6).c_str(),
                  r == &a ? "" : std::to_string(mb / arithmetic_mb_per_kunit).substr(0, 5).c_str());
  }
  // Loops: the driver's compile time against the number of loops, shape by shape, compiled past
  // the loop limit (E0501) to show why it is where it is. A shape stops at its first size past
  // --child-seconds.
  std::printf(
      "\ndriver compile and first frame, ms above the floor, against the number of loops n (limit %lld "
      "in a row, %d deep)\n%-28s",
      static_cast<long long>(lightshop::compiler::kLoopsInSequenceLimit),
      lightshop::compiler::kLoopNestingLimit, "shape");
  const std::vector<int> sizes = {8, 10, 12, 13, 14, 16};
  for (int n : sizes) std::printf(" %8d", n);
  std::printf("   first/next frame ms\n");
  for (const LoopLayout& shape : loop_layouts()) {
    std::printf("%-28s", shape.name);
    Run last;
    for (size_t k = 0; k < sizes.size(); ++k) {
      const int n = sizes[k];
      Run r = spawn(self, write("loops.lsl", shape.program(n)), true);
      if (r.timed_out) {
        std::printf(" %8s", ">limit");
        for (size_t rest = k + 1; rest < sizes.size(); ++rest) std::printf(" %8s", "");
        break;
      }
      last = r;
      if (!r.ok) {
        std::fprintf(stderr, "\nbudget_bench: %s, %d loops, did not run\n", shape.name, n);
        return 1;
      }
      std::printf(" %8.0f", r.compile_ms - floor.compile_ms);
      std::fflush(stdout);
    }
    std::printf("   %.2f / %.2f\n", last.frame_ms, last.next_frame_ms);
  }
  std::printf(
      "MB/kunit and ms/kunit: the driver's extra peak memory and compile time per 1 000 estimated\n"
      "units between the two sizes; 'vs arith' near 1 for every family means the weights are right\n");
  fs::remove_all(dir);
  return 0;
}
