// The library written in LightShop rendered by lsrender: the eye's defocus against the thin lens
// focused where the dioptre relation says, the eye without aberrations against the plain lens,
// the refocus operators against the paper's loop, and every operator on GL (llvmpipe) against
// the reference interpreter (`--backend cpu`).
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "cli_test_support.h"
#include "library_support.h"

namespace lsl_library_test {
namespace {

using lsrender_cli_test::kExamples;
using lsrender_cli_test::kLsrender;
using lsrender_cli_test::read_image;
using lsrender_cli_test::run;
using lsrender_cli_test::temp_dir;
using lsrender_cli_test::write;

// Renders `program` (a file that lsrender reads, with its imports) with the scene of example
// `example`; returns the pixels.
std::vector<float> render(const fs::path& dir, const std::string& example, const std::string& name,
                          const std::string& program, const std::string& options, int& w, int& h) {
  const fs::path source = dir / (name + ".lsl"), image = dir / (name + ".exr");
  write(source, program);
  std::string out;
  EXPECT_EQ(run(kLsrender + " " + (kExamples / example / "scene.toml").string() + " " + source.string() +
                    " -q " + options + " -o " + image.string() + " 2>&1",
                &out),
            0)
      << name << ": " << out;
  return read_image(image, w, h);
}

std::vector<float> render(const fs::path& dir, const std::string& example, const std::string& name,
                          const std::string& program, const std::string& options) {
  int w = 0, h = 0;
  return render(dir, example, name, program, options, w, h);
}

double max_difference(const std::vector<float>& a, const std::vector<float>& b) {
  EXPECT_EQ(a.size(), b.size());
  double worst = a.size() == b.size() && !a.empty() ? 0 : 1;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    worst = std::max(worst, static_cast<double>(std::abs(a[i] - b[i])));
  return worst;
}

// Peak signal-to-noise ratio over every channel, the peak being 1 (linear colour).
double psnr(const std::vector<float>& a, const std::vector<float>& b) {
  EXPECT_EQ(a.size(), b.size());
  if (a.size() != b.size() || a.empty()) return 0;
  double sum = 0;
  for (size_t i = 0; i < a.size(); ++i)
    sum += (static_cast<double>(a[i]) - b[i]) * (static_cast<double>(a[i]) - b[i]);
  const double mse = sum / a.size();
  return mse == 0 ? 200.0 : 10 * std::log10(1.0 / mse);
}

// The thin lens of camera 0 over the lens disc: the centres of an N×N grid over [-1,1]² with
// a² + b² ≤ 1, written here without the library.
const char* const kThinLensDisc = R"(uniform LtInt samples = 8;
LtColor main(LtVec2 p)
{
  LtColor sum = LtVec4(0.0);
  LtFloat n = 0.0;
  for (LtInt i = 0; i < samples; i++) {
    for (LtInt j = 0; j < samples; j++) {
      LtVec2 s = LtVec2(-1.0 + (LtFloat(i) + 0.5) * 2.0 / LtFloat(samples), -1.0 + (LtFloat(j) + 0.5) * 2.0 / LtFloat(samples));
      if (dot(s, s) <= 1.0) {
        sum += LiSampleLF(cards, LiGetRay(0, p, s));
        n += 1.0;
      }
    }
  }
  return sum / n;
}
)";

const char* const kEyeDefocus = R"(import "lightshop/eye.lsl";
uniform LtFloat c4 = 0.0;
uniform LtFloat pupil = 6.0;
uniform LtInt samples = 8;
LtColor main(LtVec2 p)
{
  Eye e = lsEye(pupil, LtVec4(0.0), LtVec4(c4, 0.0, 0.0, 0.0), LtVec4(0.0), LtVec3(0.0));
  return lsEyeView(cards, 0, p, e, samples);
}
)";

// Defocus alone, Z(2,0) (ANSI j = 4), is a change of the eye's power by ΔD = 4√3·c₄/R²
// dioptres (R the pupil radius in mm, c₄ in µm), so the eye accommodated at f sees what a thin
// lens focused at f' sees, 1/f' = 1/f + ΔD·(R/1000 m)/(lens half-width) in scene units
// (docs/language.md, "The library written in LightShop"). examples/refocus's camera (lens 1
// wide, focused at 1) as a 6 mm pupil: refocusing it to 0.7, the near card, takes
// c₄ = (1/0.7 − 1)·0.5/0.003·3²/(4√3) = 92.79 µm. Both renders take the same lens points, so
// they agree to rounding: PSNR ≥ 45 dB is asked (measured: far above); the unrefocused lens is
// far from both (below 30 dB), so the comparison sees the focus change.
TEST(LslLibraryRender, EyeDefocusIsTheThinLensFocusChangeItsDioptresGive) {
  fs::path dir = temp_dir("lsl-eye-defocus");
  const double radius = 3.0, half_width = 0.5, f = 1.0, f_near = 0.7;
  const double dioptres = (1 / f_near - 1 / f) * half_width / (radius / 1000);
  const double c4 = dioptres * radius * radius / (4 * std::sqrt(3.0));
  const std::string size = " --size 96x96";
  auto eye = render(dir, "refocus", "eye", kEyeDefocus, size + " --set c4=" + std::to_string(c4));
  auto thin = render(dir, "refocus", "thin", kThinLensDisc, size + " --set middle.focal_distance=0.7");
  auto unfocused = render(dir, "refocus", "unfocused", kThinLensDisc, size);
  const double matched = psnr(eye, thin), unmatched = psnr(eye, unfocused);
  EXPECT_GE(matched, 45.0) << "c4 = " << c4;
  EXPECT_LT(unmatched, 30.0);
  std::printf(
      "eye defocus c4 = %.3f um (%.2f D): PSNR %.1f dB against the thin lens at 0.7, %.1f dB at 1.0\n", c4,
      dioptres, matched, unmatched);
  // A myopic eye (c₄ > 0) focuses nearer, a hyperopic one farther: the sign, at 1.6.
  const double c4_far =
      (1 / 1.6 - 1 / f) * half_width / (radius / 1000) * radius * radius / (4 * std::sqrt(3.0));
  auto eye_far = render(dir, "refocus", "eye-far", kEyeDefocus, size + " --set c4=" + std::to_string(c4_far));
  auto thin_far =
      render(dir, "refocus", "thin-far", kThinLensDisc, size + " --set middle.focal_distance=1.6");
  EXPECT_LT(c4_far, 0.0);
  EXPECT_GE(psnr(eye_far, thin_far), 45.0);
  fs::remove_all(dir);
}

// Zero coefficients warp no ray: the eye is the camera's own lens over the pupil disc (to the
// rounding of a renormalised direction, below half a step of the half-float EXR near 1: 2⁻¹¹).
TEST(LslLibraryRender, EyeWithoutAberrationIsTheCameraLens) {
  fs::path dir = temp_dir("lsl-eye-identity");
  auto eye = render(dir, "refocus", "eye", kEyeDefocus, "--size 64x64");
  auto thin = render(dir, "refocus", "thin", kThinLensDisc, "--size 64x64");
  EXPECT_LT(max_difference(eye, thin), 5e-4);
  fs::remove_all(dir);
}

// lsRefocus is the paper's loop (examples/refocus/refocus.lsl): the same samples, the same sums.
// lsRefocusAt at a distance is the camera focused there by the scene (examples/refocus's `near`).
TEST(LslLibraryRender, RefocusOperatorsAreThePapersLoop) {
  fs::path dir = temp_dir("lsl-refocus");
  const std::string paper = lsrender_cli_test::read_text(kExamples / "refocus" / "refocus.lsl");
  const std::string size = " --size 64x64";
  auto loop = render(dir, "refocus", "loop", paper, size);
  auto library =
      render(dir, "refocus", "library",
             "import \"lightshop/focus.lsl\";\nLtColor main(LtVec2 p) { return lsRefocus(cards, 0, p, "
             "LtVec2(0.25, 0.25)); }\n",
             size);
  EXPECT_LT(max_difference(loop, library), 1e-5);
  auto near = render(dir, "refocus", "near", paper, size + " --camera near");
  auto at =
      render(dir, "refocus", "at",
             "import \"lightshop/focus.lsl\";\nLtColor main(LtVec2 p) { return lsRefocusAt(cards, middle, p, "
             "LtVec2(0.25, 0.25), 0.7); }\n",
             size);
  EXPECT_LT(max_difference(near, at), 2e-3);
  EXPECT_GT(max_difference(loop, at), 0.05);  // and it is another focus than the camera's
  fs::remove_all(dir);
}

// lsc finds the library by name on its search path: every file compiles imported together, and
// the eye example reads eye.lsl and, through it, focus.lsl (`--deps`).
TEST(LslLibraryRender, TheLibraryIsImportedByNameFromTheSearchPath) {
  fs::path dir = temp_dir("lsl-imports");
  write(
      dir / "all.lsl",
      "import \"lightshop/composite.lsl\";\nimport \"lightshop/eye.lsl\";\nimport \"lightshop/focus.lsl\";\n"
      "import \"lightshop/warp.lsl\";\nLtColor main(LtVec2 p) { return LtVec4(lsZernike(4, p * 0.001)); }\n");
  std::string out;
  EXPECT_EQ(run(lsrender_cli_test::kLsc + " --check " + (dir / "all.lsl").string() + " 2>&1", &out), 0)
      << out;
  EXPECT_EQ(out, "");
  EXPECT_EQ(run(lsrender_cli_test::kLsc + " --deps " +
                    (lsrender_cli_test::kSourceExamples / "eye" / "eye.lsl").string() + " 2>/dev/null",
                &out),
            0)
      << out;
  EXPECT_NE(out.find((kLibrary / "eye.lsl").string()), std::string::npos) << out;
  EXPECT_NE(out.find((kLibrary / "focus.lsl").string()), std::string::npos) << out;
  // The library is written as `lsc --format` writes LightShop.
  for (const char* name : {"composite.lsl", "eye.lsl", "focus.lsl", "warp.lsl"}) {
    EXPECT_EQ(run(lsrender_cli_test::kLsc + " --format " + (kLibrary / name).string(), &out), 0) << name;
    EXPECT_EQ(out, lsrender_cli_test::read_text(kLibrary / name)) << name;
  }
  fs::remove_all(dir);
}

struct Case {
  std::string example, name, program, options;
};

// Every operator, drawn by GL and by the reference interpreter: the same pixels within the GL
// texture unit's 8-bit filter weights and the half-float EXR (the tolerance of
// tests/runtime/cli_cpu_backend_test.cpp).
TEST(LslLibraryRender, EveryOperatorMatchesTheCpuReference) {
  fs::path dir = temp_dir("lsl-cpu");
  const std::vector<Case> cases = {
      {"refocus", "refocus",
       "import \"lightshop/focus.lsl\";\nLtColor main(LtVec2 p) { return lsRefocus(cards, 0, p, "
       "LtVec2(0.5)); }\n",
       ""},
      {"refocus", "refocus-at",
       "import \"lightshop/focus.lsl\";\nLtColor main(LtVec2 p) { return lsRefocusAt(cards, 0, p, "
       "LtVec2(0.5), 1.6); }\n",
       ""},
      {"refocus", "multifocal",
       "import \"lightshop/focus.lsl\";\nLtColor main(LtVec2 p) { LtFloat y = p.y / LiResolution().y; return "
       "lsMultifocal(cards, 0, p, LtVec2(0.5), LtVec4(0.7, 1.0, 1.6, 0.0), LtVec4(step(0.66, y), step(0.33, "
       "y) "
       "* step(y, 0.66), step(y, 0.33), 0.0)); }\n",
       ""},
      {"refocus", "all-in-focus",
       "import \"lightshop/focus.lsl\";\nLtColor main(LtVec2 p) { return lsAllInFocus(cards, 0, p, "
       "LtVec2(0.5), 0.7, "
       "1.6, 3); }\n",
       ""},
      {"refocus", "layers",
       "import \"lightshop/composite.lsl\";\nimport \"lightshop/focus.lsl\";\nLtColor main(LtVec2 p) { Layer "
       "l[4] = "
       "Layer[4](Layer(lsRefocus(cards, near, p, LtVec2(1.0)), 0.5), Layer(lsRefocus(cards, far, p, "
       "LtVec2(1.0)), "
       "1.0), Layer(LtVec4(0.0), 0.0), Layer(LtVec4(0.0), 0.0)); return lsOverLayers(l, 2) * 0.5 + "
       "lsWeighted(l, 2) "
       "* 0.5; }\n",
       ""},
      {"crossing", "by-depth",
       "import \"lightshop/composite.lsl\";\nLtColor main(LtVec2 p) { return lsOverByDepth(a, b, "
       "LiGetRay(0, p, LtVec2(0.0))); }\n",
       "--camera back"},
      {"warp", "twist",
       "import \"lightshop/warp.lsl\";\nLtColor main(LtVec2 p) { return LiSampleLF(statue, "
       "lsTwist(LiGetRay(0, p, "
       "LtVec2(0.0)), LtVec3(0.0, 0.0, -1.0), LtVec3(0.0, 1.0, 0.0), 1.5)); }\n",
       ""},
      {"warp", "bend",
       "import \"lightshop/warp.lsl\";\nLtColor main(LtVec2 p) { return LiSampleLF(statue, "
       "lsBend(LiGetRay(0, p, "
       "LtVec2(0.0)), LtVec3(0.0, 0.0, -1.0), LtVec3(0.0, 1.0, 0.0), LtVec3(1.0, 0.0, 0.0), 0.8)); }\n",
       ""},
      {"warp", "matrix",
       "import \"lightshop/warp.lsl\";\nLtColor main(LtVec2 p) { return LiSampleLF(statue, "
       "LiWarpRay(lsAbout(lsRotate(LtVec3(0.0, 0.0, 1.0), 0.3), LtVec3(0.0, 0.0, -1.0)) * "
       "lsScale(LtVec3(1.2)), "
       "LiGetRay(0, p, LtVec2(0.0)))); }\n",
       ""},
      {"refocus", "eye",
       "import \"lightshop/eye.lsl\";\nLtColor main(LtVec2 p) { Eye e = lsEye(6.0, LtVec4(0.0, 2.0, -1.0, "
       "8.0), "
       "LtVec4(40.0, -12.0, 3.0, 6.0), LtVec4(-5.0, 2.0, 1.0, -1.0), LtVec3(4.0, 1.0, -2.0)); return "
       "lsEyeView(cards, 0, p, e, 4); }\n",
       ""},
  };
  for (const Case& c : cases) {
    int w = 0, h = 0, w2 = 0, h2 = 0;
    auto gl = render(dir, c.example, c.name + "-gl", c.program, c.options + " --size 24x20", w, h);
    auto cpu =
        render(dir, c.example, c.name + "-cpu", c.program, c.options + " --size 24x20 --backend cpu", w2, h2);
    EXPECT_EQ(w, 24) << c.name;
    EXPECT_EQ(h2, 20) << c.name;
    EXPECT_LT(max_difference(gl, cpu), 6e-3) << c.name;
    // Not a blank picture: every case shows its light field.
    double total = 0;
    for (float v : gl) total += v;
    EXPECT_GT(total, 1.0) << c.name;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace lsl_library_test
