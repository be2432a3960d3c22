// The driver's compile: how long each example's first frame waits for its program to be
// compiled, with Mesa's shader cache off, against the hand-written refocus shader
// (bench/hand_written.h) on the README's refocus example — the figure an edit in the live window
// waits for (docs/performance.md, "The driver's compile").
//
//   compile_bench EXAMPLES [--rounds N] [--only NAME] [--size WxH] [--dump FILE] [--variant FILE]...
//
// EXAMPLES are folders of examples with their data (examples/make-data.sh, or the test fixture's
// copy under build/tests/runtime/examples; the source folder too for the examples on real data,
// which find it from there); an example in several is taken from the first. Each round compiles every program
// afresh, the examples in turn and the hand-written shader beside the refocus example, alternating which goes
// first; the medians over the rounds are printed. A compile is timed from handing over the source to the end
// of the first frame, less a later frame of the same program (what the frame itself costs): wall time first,
// then the process's CPU time, then the driver's part (the runtime's own split, runtime::StartupTimes). The
// first round loads the light fields and is not counted. "undo" is the text of the round before handed over
// again (an edit undone in the live window): the renderer uses the program it linked then
// (runtime/renderer.h). `--dump FILE` writes the refocus example's GLSL as the driver gets it; each
// `--variant FILE` (such a file, edited) is compiled beside it with the same interface, for experiments.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "hand_written.h"
#include "lightshop/runtime/context.h"
#include "lightshop/runtime/error.h"
#include "lightshop/runtime/renderer.h"

namespace rt = lightshop::runtime;
namespace sc = lightshop::scene;
namespace fs = std::filesystem;

namespace {

double cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

double wall_ms() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

struct Sample {
  double wall = 0, cpu = 0, driver = 0;
};

struct Case {
  std::string name;
  std::unique_ptr<rt::Renderer> renderer;
  std::string source;                               // LightShop source, or GLSL for the hand-written case
  lightshop::compiler::ProgramInterface interface;  // the hand-written case's
  bool hand_written = false;
  std::vector<Sample> samples;
  std::vector<Sample> undone;  // the previous round's text again: a program used again
  std::string failure;
};

// One compile: the program handed over, its first frame, less a second frame. `round` makes the
// text new each time, so that no cache of any kind can answer.
bool compile_once(Case& c, int round, int width, int height, Sample& out) {
  lightshop::DiagnosticList diagnostics;
  // A new uniform (LightShop) or comment (GLSL) changes the text the driver gets.
  const std::string tag = std::to_string(round + 1);
  const std::string text = c.source + (c.hand_written ? "\n// round " + tag + "\n"
                                                      : "\nuniform LtFloat benchRound" + tag + " = 0;\n");
  const double w0 = wall_ms(), c0 = cpu_ms();
  const bool ok = c.hand_written ? c.renderer->set_program_glsl(text, c.interface, diagnostics)
                                 : c.renderer->set_program_source(c.name + ".lsl", text, diagnostics);
  if (!ok) {
    c.failure = lightshop::render_human(diagnostics.all(), c.renderer->sources());
    return false;
  }
  c.renderer->draw(width, height);
  const double w1 = wall_ms(), c1 = cpu_ms();
  c.renderer->draw(width, height);
  const double w2 = wall_ms(), c2 = cpu_ms();
  const rt::StartupTimes& t = c.renderer->startup_times();
  out = {(w1 - w0) - (w2 - w1), (c1 - c0) - (c2 - c1), t.driver_compile + t.first_draw_compile};
  return true;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help") {
    std::cerr << "usage: compile_bench EXAMPLES... [--rounds N] [--only NAME] [--size WxH] [--dump FILE] "
                 "[--variant FILE]...\n";
    return 2;
  }
  std::vector<fs::path> examples;
  int rounds = 5, width = 64, height = 64;
  std::string only, dump;
  std::vector<std::string> variants;
  for (int i = 1; i < argc; i += 2) {
    const std::string a = argv[i], v = i + 1 < argc ? argv[i + 1] : "";
    if (a.rfind("--", 0) != 0) {
      examples.push_back(fs::absolute(a));
      --i;
      continue;
    }
    if (a == "--rounds")
      rounds = std::max(1, std::atoi(v.c_str()));
    else if (a == "--only")
      only = v;
    else if (a == "--size")
      std::sscanf(v.c_str(), "%dx%d", &width, &height);
    else if (a == "--dump")
      dump = v;
    else if (a == "--variant")
      variants.push_back(v);
  }
  setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
  try {
    auto context = rt::create_context(rt::Backend::Egl);
    std::printf("renderer: %s\n", context->description().c_str());
    std::vector<Case> cases;
    std::vector<fs::path> folders;
    // The same example in several folders: the first whose light fields are all there.
    auto has_data = [&](const fs::path& folder) {
      rt::Renderer probe(*context);
      lightshop::DiagnosticList ignored;
      if (!probe.load_scene(folder / "scene.toml", ignored)) return false;
      for (const sc::LightFieldRef& lf : probe.scene().lightfields)
        if (!fs::exists(lf.path)) return false;
      return true;
    };
    std::map<std::string, fs::path> by_name;
    for (const fs::path& dir : examples)
      for (const auto& entry : fs::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        if (!fs::exists(entry.path() / "scene.toml") || (!only.empty() && name != only)) continue;
        if (!by_name.count(name) || (!has_data(by_name[name]) && has_data(entry.path())))
          by_name[name] = entry.path();
      }
    for (const auto& [name, folder] : by_name) folders.push_back(folder);
    for (const fs::path& folder : folders) {
      const std::string name = folder.filename().string();
      if (!only.empty() && name != only) continue;
      for (const auto& file : fs::directory_iterator(folder)) {
        if (file.path().extension() != ".lsl") continue;
        Case c;
        c.name = name;
        c.renderer = std::make_unique<rt::Renderer>(*context);
        c.source = read_text(file.path());
        lightshop::DiagnosticList diagnostics;
        if (!c.renderer->load_scene(folder / "scene.toml", diagnostics)) {
          std::printf("%-20s skipped: its scene does not load\n", name.c_str());
          continue;
        }
        Sample warm;
        if (!compile_once(c, -1, width, height, warm)) {
          std::printf("%-20s skipped: %s\n", name.c_str(), c.failure.c_str());
          continue;
        }
        const auto geometries = c.renderer->sampled_colour_geometries();
        if (name == "refocus" && !dump.empty()) std::ofstream(dump) << c.renderer->glsl();
        if (name == "refocus") {
          for (const std::string& variant : variants) {
            Case e;
            e.name = "refocus (" + fs::path(variant).filename().string() + ")";
            e.hand_written = true;
            e.renderer = std::make_unique<rt::Renderer>(*context);
            e.renderer->load_scene(folder / "scene.toml", diagnostics);
            e.interface = c.renderer->interface();
            e.source = read_text(variant);
            if (compile_once(e, -1, width, height, warm))
              cases.push_back(std::move(e));
            else
              std::printf("%-20s skipped: %s\n", e.name.c_str(), e.failure.c_str());
          }
        }
        cases.push_back(std::move(c));
        if (name != "refocus") continue;
        // The hand-written shader on the same light field, camera and scene, on GL_RGBA8 views
        // (what a GLSL programmer writes; LightShop's default format is GL_RGBA8 too).
        Case h;
        h.name = "refocus (hand-written)";
        h.hand_written = true;
        h.renderer = std::make_unique<rt::Renderer>(*context);
        h.renderer->set_texture_layout(rt::TextureLayout::Array);
        h.renderer->set_texel_format(rt::TexelFormat::Raw);
        h.renderer->load_scene(folder / "scene.toml", diagnostics);
        auto layouts = h.renderer->prepare_lightfields({0}, diagnostics);
        const std::vector<sc::Camera>& cameras = h.renderer->scene().cameras;
        if (!layouts || geometries.empty() || cameras.empty()) {
          std::printf("%-20s skipped: no light field 0 or camera\n", h.name.c_str());
          continue;
        }
        const lightshop::lightfield::Geometry& g = geometries.begin()->second;
        h.interface = lightshop::bench::hand_written_interface(g.two_plane, sc::camera_frame(cameras[0], 1.0),
                                                               g.cols, g.rows, width, height);
        // The README's loop: stepSizeX = stepSizeY = 0.25, 8×8 lens samples.
        h.interface.uniforms.back().default_value = {8};
        h.source = lightshop::bench::kHandWrittenRefocus;
        if (compile_once(h, -1, width, height, warm))
          cases.push_back(std::move(h));
        else
          std::printf("%-20s skipped: %s\n", h.name.c_str(), h.failure.c_str());
      }
    }
    for (int round = 0; round < rounds; ++round) {
      const size_t n = cases.size();
      for (size_t k = 0; k < n; ++k) {
        Case& c = cases[round % 2 ? n - 1 - k : k];  // alternate the order round by round
        Sample sample;
        if (compile_once(c, round, width, height, sample)) c.samples.push_back(sample);
        // An edit undone: the text of the round before comes back.
        if (round > 0 && compile_once(c, round - 1, width, height, sample)) c.undone.push_back(sample);
      }
    }
    std::printf("first-frame compile, Mesa's shader cache off, median of %d rounds, %dx%d frames (ms)\n",
                rounds, width, height);
    std::printf("%-24s %9s %9s %9s %11s %11s\n", "program", "wall", "cpu", "driver", "undo wall", "undo cpu");
    std::map<std::string, Sample> medians;
    for (const Case& c : cases) {
      std::vector<double> wall, cpu, driver, undo_wall, undo_cpu;
      for (const Sample& s : c.samples)
        wall.push_back(s.wall), cpu.push_back(s.cpu), driver.push_back(s.driver);
      for (const Sample& s : c.undone) undo_wall.push_back(s.wall), undo_cpu.push_back(s.cpu);
      Sample m{median(wall), median(cpu), median(driver)};
      medians[c.name] = m;
      std::printf("%-24s %9.1f %9.1f %9.1f %11.1f %11.1f\n", c.name.c_str(), m.wall, m.cpu, m.driver,
                  median(undo_wall), median(undo_cpu));
    }
    if (medians.count("refocus") && medians.count("refocus (hand-written)")) {
      const Sample& l = medians["refocus"];
      const Sample& h = medians["refocus (hand-written)"];
      std::printf("refocus / hand-written: wall %.2f, cpu %.2f, driver %.2f\n", l.wall / h.wall,
                  l.cpu / h.cpu, l.driver / h.driver);
    }
  } catch (const rt::Error& e) {
    std::cerr << "compile_bench: error[" << e.code() << "]: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "compile_bench: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
