// Refocusing speed: LightShop's compiled §7.2 program against a refocus shader written directly in
// GLSL (the same maths: thin lens, two-plane quadralinear, border wrap), all drawn by the same
// renderer in the same process from the same light field, for 1, 16, 64 and 256 lens samples.
// The hand-written shader runs twice: on `GL_RGBA8` views (what people write; the sRGB bytes are
// filtered as they are, so its colours are not linear) and on `GL_SRGB8_ALPHA8` views (linear
// light, decoded by the texture unit). Prints one line per case and the ratios compiled /
// hand-written, and the PSNR of each image against the CPU reference sampler (linear light) at one
// lens count (docs/performance.md).
//
//   refocus_bench LIGHTFIELD [--format F] [--size WxH] [--frames N] [--rounds R] [--samples 1,4,8,16]
//                 [--psnr-samples S] [--backend egl|osmesa]
//
// Each case runs R interleved rounds of N frames per program; the best round's median is kept.
// LIGHTSHOP_BENCH_LAYOUT=array|volume and LIGHTSHOP_BENCH_TEXELS=encoded|srgb|linear force
// LightShop's texture layout and 8-bit texel format. Figures repeat within about 1 % only with
// LP_NUM_THREADS=0 (llvmpipe renders in the calling thread; docs/performance.md).
//
// The light field is the examples' `cards.lsf` (16×16 views of 256×256, examples/make-data.sh),
// or any other (`--format hci` for the HCI folder).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "hand_written.h"
#include "lightshop/lightfield/io.h"
#include "lightshop/lightfield/sampler.h"
#include "lightshop/runtime/context.h"
#include "lightshop/runtime/error.h"
#include "lightshop/runtime/renderer.h"

namespace rt = lightshop::runtime;
namespace lf = lightshop::lightfield;
namespace sc = lightshop::scene;
namespace compiler = lightshop::compiler;
using lightshop::bench::hand_written_interface;
using lightshop::bench::kHandWrittenRefocus;

namespace {

// The LightShop program: the paper's loop, as in examples/refocus/refocus.lsl.
const char* kProgram = R"(uniform LtFloat stepSize = 0.25;
LtColor main(LtVec2 currentPixel)
{
  LtColor col = LtVec4(0, 0, 0, 0);
  LtFloat count = 0;
  for (LtFloat i = -1; i < 1; i += stepSize) {
    for (LtFloat j = -1; j < 1; j += stepSize) {
      col += LiSampleLF(0, LiGetRay(0, currentPixel, LtVec2(i + stepSize / 2, j + stepSize / 2)));
      count += 1;
    }
  }
  return col / count;
}
)";

// CPU time of the whole process (llvmpipe's rasteriser threads included): on a machine that other
// jobs share, it moves far less than wall time, since waiting for a core is not counted.
double cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

struct Timing {
  double wall = 0, cpu = 0;  // medians, ms per frame
};

Timing measure(rt::Renderer& r, int w, int h, int frames) {
  r.draw(w, h);  // warm-up: llvmpipe compiles at the first draw
  std::vector<double> wall, cpu;
  for (int i = 0; i < frames; ++i) {
    auto t0 = std::chrono::steady_clock::now();
    double c0 = cpu_ms();
    r.draw(w, h);
    cpu.push_back(cpu_ms() - c0);
    wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  return {wall[wall.size() / 2], cpu[cpu.size() / 2]};
}

double max_difference(const rt::Image& a, const rt::Image& b) {
  double worst = 0;
  for (size_t i = 0; i < a.rgba.size(); ++i)
    worst = std::max(worst, static_cast<double>(std::abs(a.rgba[i] - b.rgba[i])));
  return worst;
}

double psnr(const rt::Image& image, const std::vector<float>& expected) {
  double sq = 0;
  for (size_t i = 0; i < expected.size(); ++i) {
    double e = static_cast<double>(image.rgba[i]) - expected[i];
    sq += e * e;
  }
  double mse = sq / static_cast<double>(expected.size());
  return mse > 0 ? 10 * std::log10(1.0 / mse) : 999;
}

// The same refocus on the CPU reference sampler (linear light, double-precision rays, the thin
// lens of docs/scene-format.md, "Camera rays"): lens samples at the centres of side×side cells of [-1, 1]².
std::vector<float> reference(const lf::LightField& field, const sc::CameraFrame& f, int w, int h, int side) {
  std::vector<float> out(static_cast<size_t>(w) * h * 4);
  auto add = [](sc::Vec3 x, sc::Vec3 y, double k) {
    return sc::Vec3{x[0] + k * y[0], x[1] + k * y[1], x[2] + k * y[2]};
  };
  auto len = [](sc::Vec3 x) { return std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]); };
  sc::Vec3 n{f.right[1] * f.up[2] - f.right[2] * f.up[1], f.right[2] * f.up[0] - f.right[0] * f.up[2],
             f.right[0] * f.up[1] - f.right[1] * f.up[0]};
  const double nl = len(n);
  auto rows = [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < w; ++x) {
        // Output row y counts from the top; the frame's rows from the bottom.
        sc::Vec3 P = add(add(f.lower_left, f.right, (x + 0.5) / w), f.up, (h - 1 - y + 0.5) / h);
        sc::Vec3 toP = add(P, f.position, -1);
        double image_distance = std::abs((toP[0] * n[0] + toP[1] * n[1] + toP[2] * n[2]) / nl);
        sc::Vec3 F = add(f.position, toP, f.focal_distance / image_distance);
        double acc[4] = {0, 0, 0, 0};
        for (int j = 0; j < side; ++j)
          for (int i = 0; i < side; ++i) {
            double a = (i + 0.5) / side * 2 - 1, b = (j + 0.5) / side * 2 - 1;
            sc::Vec3 L = add(add(f.position, f.right, a * f.lens_width / 2 / len(f.right)), f.up,
                             b * f.lens_height / 2 / len(f.up));
            sc::Vec3 d = add(F, L, -1);
            lf::Rgba c = lf::sample(field, lf::Ray{{L[0], L[1], L[2]}, {d[0], d[1], d[2]}});
            acc[0] += c.r, acc[1] += c.g, acc[2] += c.b, acc[3] += c.a;
          }
        for (int k = 0; k < 4; ++k)
          out[(static_cast<size_t>(y) * w + x) * 4 + k] = static_cast<float>(acc[k] / (side * side));
      }
  };
  std::thread half(rows, 0, h / 2);
  rows(h / 2, h);
  half.join();
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help") {
    std::cerr << "usage: refocus_bench LIGHTFIELD [--format F] [--size WxH] [--frames N] [--rounds R] "
                 "[--samples 1,4,8,16] "
                 "[--psnr-samples S] [--backend egl|osmesa]\n";
    return 2;
  }
  int width = 512, height = 512, frames = 3, rounds = 4, psnr_side = 4;
  std::string format;
  std::vector<int> sides = {1, 4, 8, 16};
  rt::Backend backend = rt::Backend::Egl;
  for (int i = 2; i + 1 < argc; i += 2) {
    std::string a = argv[i], v = argv[i + 1];
    if (a == "--size")
      std::sscanf(v.c_str(), "%dx%d", &width, &height);
    else if (a == "--frames")
      frames = std::max(1, std::atoi(v.c_str()));
    else if (a == "--rounds")
      rounds = std::max(1, std::atoi(v.c_str()));
    else if (a == "--backend")
      backend = *rt::parse_backend(v);
    else if (a == "--format")
      format = v;
    else if (a == "--psnr-samples")
      psnr_side = static_cast<int>(std::lround(std::sqrt(std::atof(v.c_str()))));
    else if (a == "--samples") {
      sides.clear();
      for (size_t p = 0; p < v.size();) {
        sides.push_back(std::atoi(v.c_str() + p));
        p = v.find(',', p);
        if (p == std::string::npos) break;
        ++p;
      }
    }
  }
  try {
    setenv("MESA_SHADER_CACHE_DISABLE", "true", 0);
    auto context = rt::create_context(backend);
    std::printf("renderer: %s\n", context->description().c_str());
    lf::LoadOptions load_options;
    if (!format.empty()) load_options.format = format;
    lf::LightField field = lf::load(argv[1], load_options);
    std::printf("light field: %dx%d views of %dx%d, %s\n", field.cols(), field.rows(), field.width(),
                field.height(), lf::to_string(field.encoding()));
    const lf::TwoPlane& tp = field.geometry().two_plane;

    // The refocus camera of examples/refocus: a lens as wide as the camera plane, focused on st.
    sc::Scene scene;
    sc::Camera camera;
    camera.position = {0.5 * (tp.uv_min.x + tp.uv_max.x), 0.5 * (tp.uv_min.y + tp.uv_max.y), tp.uv_z};
    camera.lower_left = {tp.st_min.x, tp.st_min.y, tp.st_z};
    camera.right = {tp.st_max.x - tp.st_min.x, 0, 0};
    camera.up = {0, tp.st_max.y - tp.st_min.y, 0};
    camera.lens_width = tp.uv_max.x - tp.uv_min.x;
    camera.lens_height = tp.uv_max.y - tp.uv_min.y;
    camera.focal_distance = (tp.uv_z - tp.st_z) * 1.1;
    scene.cameras.push_back(camera);
    scene.lightfields.emplace_back();
    sc::CameraFrame f = sc::camera_frame(camera, 1.0);

    // `rgba8`: the hand-written shader on GL_RGBA8 views; `baseline`: the same on GL_SRGB8_ALPHA8.
    rt::Renderer rgba8(*context), baseline(*context), lightshop(*context);
    // The hand-written shaders sample a 2D array texture, as written; LightShop picks its layout
    // and texel format itself unless LIGHTSHOP_BENCH_LAYOUT / LIGHTSHOP_BENCH_TEXELS force them.
    rgba8.set_texture_layout(rt::TextureLayout::Array);
    rgba8.set_texel_format(rt::TexelFormat::Raw);
    baseline.set_texture_layout(rt::TextureLayout::Array);
    baseline.set_texel_format(rt::TexelFormat::Srgb);
    if (const char* layout = std::getenv("LIGHTSHOP_BENCH_LAYOUT"))
      lightshop.set_texture_layout(std::string(layout) == "array" ? rt::TextureLayout::Array
                                                                  : rt::TextureLayout::Volume);
    if (const char* texels = std::getenv("LIGHTSHOP_BENCH_TEXELS")) {
      std::string t = texels;
      lightshop.set_texel_format(t == "srgb"     ? rt::TexelFormat::Srgb
                                 : t == "linear" ? rt::TexelFormat::Linear
                                 : t == "square" ? rt::TexelFormat::Square
                                                 : rt::TexelFormat::Encoded);
    }
    for (rt::Renderer* r : {&rgba8, &baseline, &lightshop}) {
      r->set_scene(scene);
      r->set_lightfield(0, field);
    }

    compiler::ProgramInterface bi = hand_written_interface(tp, f, field.cols(), field.rows(), width, height);
    lightshop::DiagnosticList diagnostics;
    if (!rgba8.set_program_glsl(kHandWrittenRefocus, bi, diagnostics) ||
        !baseline.set_program_glsl(kHandWrittenRefocus, bi, diagnostics) ||
        !lightshop.set_program_source("refocus_bench.lsl", kProgram, diagnostics)) {
      std::cerr << lightshop::render_human(diagnostics.all(), lightshop.sources());
      return 1;
    }
    // The runtime's choice (LIGHTSHOP_LOOP_STATUS=attachment forces the attachment).
    std::printf("loop status: %s\n",
                lightshop.loop_status_output() == compiler::LoopStatusOutput::StorageBuffer
                    ? "storage buffer"
                    : "R32I attachment");
    std::printf(
        "CPU ms per frame (process CPU time, llvmpipe's threads included) and wall ms; ratios on CPU time\n");
    std::printf("%-7s %10s %10s %10s %9s %9s %9s %10s %10s\n", "lens", "RGBA8 cpu", "sRGB cpu", "LS cpu",
                "RGBA8 wall", "LS wall", "LS/RGBA8", "LS/sRGB", "|LS-sRGB|");
    // LIGHTSHOP_BENCH_DUMP=FILE writes LightShop's GLSL as the driver gets it (for experiments);
    // LIGHTSHOP_BENCH_GLSL=FILE draws that file instead, with LightShop's interface;
    // LIGHTSHOP_BENCH_NO_STATUS=1 then leaves the loop status unattached and unread (for measuring
    // its cost with a file that does not write it).
    if (const char* dump = std::getenv("LIGHTSHOP_BENCH_DUMP")) {
      FILE* out = std::fopen(dump, "w");
      if (out) std::fputs(lightshop.glsl().c_str(), out), std::fclose(out);
    }
    if (const char* glsl = std::getenv("LIGHTSHOP_BENCH_GLSL")) {
      std::string text;
      if (FILE* in = std::fopen(glsl, "r")) {
        char buffer[4096];
        for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, in)) > 0;) text.append(buffer, n);
        std::fclose(in);
      }
      compiler::ProgramInterface li = lightshop.interface();
      if (std::getenv("LIGHTSHOP_BENCH_NO_STATUS")) li.loops.clear();
      if (!lightshop.set_program_glsl(text, li, diagnostics)) return 1;
    }
    for (int side : sides) {
      rgba8.set_uniform("lensSide", {double(side)});
      baseline.set_uniform("lensSide", {double(side)});
      lightshop.set_uniform("stepSize", {2.0 / side});
      // Interleaved rounds, the best of each kept, so that other load affects all alike.
      Timing r{1e30, 1e30}, b{1e30, 1e30}, l{1e30, 1e30};
      auto best = [](Timing& into, Timing t) {
        into = {std::min(into.wall, t.wall), std::min(into.cpu, t.cpu)};
      };
      for (int round = 0; round < rounds; ++round) {
        best(r, measure(rgba8, width, height, frames));
        best(b, measure(baseline, width, height, frames));
        best(l, measure(lightshop, width, height, frames));
      }
      double diff = max_difference(baseline.read_back(), lightshop.read_back());
      std::printf("%-7d %10.1f %10.1f %10.1f %9.1f %9.1f %9.3f %9.3f %10.2e\n", side * side, r.cpu, b.cpu,
                  l.cpu, r.wall, l.wall, l.cpu / r.cpu, l.cpu / b.cpu, diff);
      std::fflush(stdout);
    }
    if (psnr_side > 0) {
      // Accuracy against the CPU reference sampler, which filters linear light exactly.
      rgba8.set_uniform("lensSide", {double(psnr_side)});
      baseline.set_uniform("lensSide", {double(psnr_side)});
      lightshop.set_uniform("stepSize", {2.0 / psnr_side});
      std::vector<float> expected = reference(field, f, width, height, psnr_side);
      std::printf(
          "PSNR against the CPU reference (linear light), %d lens samples: hand RGBA8 %.1f dB, hand sRGB "
          "%.1f dB, "
          "LightShop %.1f dB\n",
          psnr_side * psnr_side, psnr(rgba8.render(width, height), expected),
          psnr(baseline.render(width, height), expected), psnr(lightshop.render(width, height), expected));
    }
  } catch (const rt::Error& e) {
    std::cerr << "refocus_bench: error[" << e.code() << "]: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "refocus_bench: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
