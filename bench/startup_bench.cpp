// Start-up of the HCI scene (examples/hci-refocus): the wall time from exec to the first image
// written, with where it goes, for both forms of the light field — the PNG folder imported on the
// fly (with the import cache warm, empty, and off: docs/lightfield-format.md, "The import cache")
// and a packed .lsf — against the floors a user meets whatever they run: a process that
// links the same libraries and exits (`lsrender --version`), opening the .lsf (`lsfield info`),
// and LightShop's own floor (the GL context, a constant-colour program, one 512×512 frame
// written). docs/performance.md, "Start-up", has the figures and how to read them.
//
// Every figure comes from fresh processes, alternated round by round so that other load on the
// machine touches all alike; medians over the rounds. The breakdown comes from this program run
// as a child (`--child FORM`), which does what lsrender does, in its order, and reports its
// phases; the parent times how long the child took to reach main() (the dynamic loader).
//
// usage: startup_bench [--rounds N] [--cold] [--baseline LSRENDER]
//   --cold: Mesa's shader cache off in every run; --baseline: another build's lsrender (say, the
//   last release's) timed on the same commands in the same rounds.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "lightshop/lightfield/io.h"
#include "lightshop/runtime/context.h"
#include "lightshop/runtime/error.h"
#include "lightshop/runtime/image.h"
#include "lightshop/runtime/renderer.h"

extern char** environ;

namespace fs = std::filesystem;
namespace rt = lightshop::runtime;

namespace {

double now_ms() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// The child: lsrender's steps for one image, each timed; one line `name=ms ...` on stdout.
int child(const std::string& form, const fs::path& scene, const fs::path& shader, const fs::path& out) {
  std::vector<std::pair<std::string, double>> phases;
  phases.emplace_back("main", now_ms());  // absolute: the parent subtracts its spawn time
  double t = now_ms();
  auto lap = [&](const char* name) {
    double n = now_ms();
    phases.emplace_back(name, n - t);
    t = n;
  };
  auto context = rt::create_context(rt::Backend::Egl);
  lap("context");
  rt::Renderer renderer(*context);
  lightshop::DiagnosticList diagnostics;
  bool ok = true;
  if (form == "bare") {
    ok = renderer.set_program_source(
        "constant.lsl", "LtColor main(LtVec2 p) { return LtColor(0.25, 0.5, 0.75, 1); }\n", diagnostics);
  } else {
    ok = renderer.load_scene(scene, diagnostics) && renderer.load_program(shader, diagnostics);
  }
  if (!ok) {
    std::cerr << lightshop::render_human(diagnostics.all(), renderer.sources());
    return 1;
  }
  const rt::StartupTimes& s = renderer.startup_times();
  double prepare = now_ms() - t;
  phases.emplace_back("compile", s.program_compile);
  phases.emplace_back("read", s.lightfield_read);
  phases.emplace_back("convert", s.texel_convert);
  phases.emplace_back("upload", s.texture_upload);
  phases.emplace_back("link", s.driver_compile);
  phases.emplace_back("prepare_other", prepare - s.program_compile - s.lightfield_read - s.texel_convert -
                                           s.texture_upload - s.driver_compile);
  // lsrender's first draw is llvmpipe's compile and the frame; drawn here as a 1×1 frame (the
  // compile, all but nothing of the frame) and then the 512×512 one, to tell them apart.
  t = now_ms();
  renderer.draw(1, 1);
  lap("jit");
  renderer.draw(512, 512);
  lap("frame");
  rt::write_image(renderer.read_back(), out);
  lap("write");
  phases.emplace_back("end", now_ms());
  for (const auto& [name, ms] : phases) std::printf("%s=%.3f ", name.c_str(), ms);
  std::printf("\n");
  return 0;
}

// Runs argv with stdout captured (stderr and stdin closed off); returns wall ms, or -1 on failure.
double run(const std::vector<std::string>& argv, double& spawned_at, std::string* output = nullptr) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) return -1;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[0]);
  pid_t pid = 0;
  spawned_at = now_ms();
  int rc = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(pipe_fds[1]);
  if (rc != 0) {
    close(pipe_fds[0]);
    return -1;
  }
  std::string text;
  char buffer[4096];
  for (ssize_t n; (n = read(pipe_fds[0], buffer, sizeof buffer)) > 0;)
    text.append(buffer, static_cast<size_t>(n));
  close(pipe_fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  const double wall = now_ms() - spawned_at;
  if (output) *output = text;
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? wall : -1;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

}  // namespace

int main(int argc, char** argv) {
  const fs::path source = LIGHTSHOP_SOURCE_DIR;
  const fs::path example = source / "examples" / "hci-refocus";
  if (argc >= 6 && std::string(argv[1]) == "--child") {
    try {
      return child(argv[2], argv[3], argv[4], argv[5]);
    } catch (const std::exception& e) {
      std::cerr << "startup_bench: " << e.what() << "\n";
      return 1;
    }
  }
  int rounds = 7;
  std::string baseline;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--rounds" && i + 1 < argc) {
      rounds = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--cold") {
      setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
    } else if (a == "--baseline" && i + 1 < argc) {
      baseline = argv[++i];
    } else {
      std::cerr << "usage: startup_bench [--rounds N] [--cold] [--baseline LSRENDER]\n";
      return 2;
    }
  }
  const fs::path data = source.parent_path() / "shared" / "data" / "hci-antinous-9x9-512";
  if (!fs::is_directory(data)) {
    std::printf("skipped: %s is absent\n", data.c_str());
    return 0;
  }
  const fs::path self = fs::canonical("/proc/self/exe");
  const std::string lsrender = LSRENDER_EXE, lsfield = LSFIELD_EXE;
  const fs::path tmp = fs::temp_directory_path() / ("lightshop-startup-bench-" + std::to_string(getpid()));
  fs::create_directories(tmp);
  // The packed form: `lsfield import`, and the example's scene pointing at it.
  double ignored = 0;
  const fs::path lsf = tmp / "hci.lsf";
  if (run({lsfield, "import", "hci", data.string(), "-o", lsf.string()}, ignored) < 0) {
    std::cerr << "startup_bench: lsfield import failed\n";
    return 1;
  }
  const fs::path scene_png = example / "scene.toml", shader = example / "refocus.lsl";
  const fs::path scene_lsf = tmp / "scene.toml";
  {
    std::ifstream in(scene_png);
    std::ofstream out(scene_lsf);
    for (std::string line; std::getline(in, line);) {
      if (line.starts_with("path = ")) line = "path = \"" + lsf.string() + "\"";
      if (line.starts_with("format = ")) continue;
      out << line << "\n";
    }
  }
  std::printf(
      "HCI antinous: 81 views of 512x512 (81 MiB as RGBA8; PNG files %.0f MiB), 512x512 output, %s\n",
      [&] {
        double bytes = 0;
        for (const auto& e : fs::directory_iterator(data)) bytes += static_cast<double>(e.file_size());
        return bytes / 1048576;
      }(),
      std::getenv("MESA_SHADER_CACHE_DISABLE") ? "Mesa's shader cache off" : "Mesa's shader cache as it is");
  std::printf("load average before: %s; %d rounds, medians\n", load_average().c_str(), rounds);
  // The device the children render on: the same choice (--gpu auto, or LIGHTSHOP_GPU) as here.
  std::printf("renderer: %s\n", rt::create_context(rt::Backend::Egl)->description().c_str());

  // The import cache: a folder of this run's own, filled once before the rounds (the warm case);
  // the first run's case gets an empty folder every round; the third case turns it off.
  const fs::path cache = tmp / "cache", empty_cache = tmp / "empty-cache";
  struct Form {
    std::string name, label;
    fs::path scene;
    std::string cache_dir;  // LIGHTSHOP_CACHE_DIR; "" turns the cache off
  };
  const std::vector<Form> forms = {{"png", "PNG, cached", scene_png, cache.string()},
                                   {"png-fill", "PNG, 1st run", scene_png, empty_cache.string()},
                                   {"png-off", "PNG, no cache", scene_png, ""},
                                   {"lsf", ".lsf", scene_lsf, cache.string()},
                                   {"bare", "floor", {}, cache.string()}};
  auto use_cache = [&](const Form& f) {
    if (f.name == "png-fill") fs::remove_all(empty_cache);
    if (f.cache_dir.empty()) {
      setenv("LIGHTSHOP_CACHE_DISABLE", "true", 1);
    } else {
      unsetenv("LIGHTSHOP_CACHE_DISABLE");
      setenv("LIGHTSHOP_CACHE_DIR", f.cache_dir.c_str(), 1);
    }
  };
  use_cache(forms[0]);
  const fs::path prime = tmp / "prime.png";
  if (run({lsrender, scene_png.string(), shader.string(), "-q", "-o", prime.string()}, ignored) < 0) {
    std::cerr << "startup_bench: the first lsrender run failed\n";
    return 1;
  }
  std::map<std::string, std::vector<double>> wall;
  std::map<std::string, std::map<std::string, std::vector<double>>> phase;
  for (int round = 0; round < rounds; ++round) {
    use_cache(forms[0]);
    wall["version"].push_back(run({lsrender, "--version"}, ignored));
    if (!baseline.empty()) {
      wall["baseline version"].push_back(run({baseline, "--version"}, ignored));
      for (const Form& f : forms)
        if (f.name == "png-off" || f.name == "lsf")
          wall["baseline " + f.name].push_back(
              run({baseline, f.scene.string(), shader.string(), "-q", "-o", (tmp / "baseline.png").string()},
                  ignored));
    }
    wall["info"].push_back(run({lsfield, "info", lsf.string()}, ignored));
    for (const Form& f : forms) {
      use_cache(f);
      if (f.name != "bare") {
        const fs::path out = tmp / ("lsrender-" + f.name + ".png");
        wall[f.name].push_back(
            run({lsrender, f.scene.string(), shader.string(), "-q", "-o", out.string()}, ignored));
      }
      use_cache(f);
      std::string text;
      double spawned = 0;
      const fs::path out = tmp / ("child-" + f.name + ".png");
      if (run({self.string(), "--child", f.name, f.scene.string(), shader.string(), out.string()}, spawned,
              &text) < 0) {
        std::cerr << "startup_bench: the " << f.label << " child failed\n";
        return 1;
      }
      std::istringstream fields(text);
      std::map<std::string, double> got;
      for (std::string item; fields >> item;)
        if (size_t eq = item.find('='); eq != std::string::npos)
          got[item.substr(0, eq)] = std::atof(item.c_str() + eq + 1);
      phase[f.name]["process start"].push_back(got["main"] - spawned);
      phase[f.name]["first image"].push_back(got["end"] - spawned);
      for (const char* k : {"context", "compile", "read", "convert", "upload", "link", "prepare_other", "jit",
                            "frame", "write"})
        phase[f.name][k].push_back(got[k]);
    }
  }
  for (const auto& [name, v] : wall)
    if (std::count(v.begin(), v.end(), -1.0)) {
      std::cerr << "startup_bench: a `" << name << "` run failed\n";
      return 1;
    }

  std::printf("\nwhole processes, exec to exit (ms)\n");
  std::printf("  %-48s %8.0f\n", "lsrender, PNG folder, import cache warm", median(wall["png"]));
  std::printf("  %-48s %8.0f\n", "lsrender, PNG folder, first run (cache filled)", median(wall["png-fill"]));
  std::printf("  %-48s %8.0f\n", "lsrender, PNG folder, import cache off", median(wall["png-off"]));
  std::printf("  %-48s %8.0f\n", "lsrender, packed .lsf", median(wall["lsf"]));
  std::printf("  %-48s %8.0f\n", "floor: lsrender --version (load, relocate, exit)", median(wall["version"]));
  std::printf("  %-48s %8.0f\n", "floor: lsfield info hci.lsf (open, map, check)", median(wall["info"]));
  if (!baseline.empty()) {
    std::printf("  baseline %s:\n", baseline.c_str());
    std::printf("  %-48s %8.0f\n", "  PNG folder", median(wall["baseline png-off"]));
    std::printf("  %-48s %8.0f\n", "  packed .lsf", median(wall["baseline lsf"]));
    std::printf("  %-48s %8.0f\n", "  --version", median(wall["baseline version"]));
  }

  std::printf("\nwhere the first image's time goes (ms; lsrender's steps in its order)\n");
  std::printf("  %-44s", "");
  for (const Form& f : forms) std::printf(" %13s", f.label.c_str());
  std::printf("\n");
  const std::vector<std::pair<const char*, const char*>> rows = {
      {"process start", "process start (dynamic loading to main)"},
      {"context", "EGL context (Mesa, LLVM)"},
      {"compile", "LightShop compile + glslang validation"},
      {"read", "light field: read + decode / map (+ cache)"},
      {"convert", "texels: sRGB bytes to linear bytes"},
      {"upload", "texture upload"},
      {"link", "driver compile + link"},
      {"prepare_other", "scene, program text, other"},
      {"jit", "first draw: llvmpipe's JIT"},
      {"frame", "first draw: the frame itself"},
      {"write", "read back + PNG write"},
      {"first image", "exec to first image written"}};
  for (const auto& [key, label] : rows) {
    std::printf("  %-44s", label);
    for (const Form& f : forms) std::printf(" %13.1f", median(phase[f.name][key]));
    std::printf("\n");
  }
  std::printf("\nload average after: %s\n", load_average().c_str());
  std::error_code ec;
  fs::remove_all(tmp, ec);
  return 0;
}
