// lsrender as a process: frames on disk, --bench, EGL and OSMesa, finding a shader's scene, every
// example scene, loop and complexity limits, the driver's memory, real light fields, --watch.
#include <gtest/gtest.h>

#include "cli_test_support.h"

namespace lsrender_cli_test {
namespace {

TEST(LsrenderCli, FramesSkipWhatIsOnDiskUnlessOverwrite) {
  fs::path dir = temp_dir("frames");
  write(dir / "scene.toml", kSimpleScene);
  write(dir / "s.lsl", kSimpleShader);
  std::string base =
      kLsrender + " " + (dir / "scene.toml").string() + " " + (dir / "s.lsl").string() + " --size 4x4 -q";
  write(dir / "f_0002.exr", "placeholder");
  std::string out;
  ASSERT_EQ(run(base + " --frames 1-3 --fps 10 -o " + (dir / "f_%04d.exr").string(), &out), 0) << out;
  EXPECT_TRUE(fs::exists(dir / "f_0001.exr"));
  EXPECT_TRUE(fs::exists(dir / "f_0003.exr"));
  EXPECT_EQ(fs::file_size(dir / "f_0002.exr"), 11u);  // skipped, as a render farm expects
  int w, h;
  auto third = read_image(dir / "f_0003.exr", w, h);
  EXPECT_NEAR(third[2], 0.03, 1e-3);  // time = 3 / 10 s, over 10
  ASSERT_EQ(run(base + " --frames 2-2 --overwrite -o " + (dir / "f_%04d.exr").string(), &out), 0) << out;
  EXPECT_GT(fs::file_size(dir / "f_0002.exr"), 11u);
  fs::remove_all(dir);
}

TEST(LsrenderCli, BenchPrintsFrameTimesLast) {
  fs::path dir = temp_dir("bench");
  write(dir / "scene.toml", kSimpleScene);
  write(dir / "s.lsl", kSimpleShader);
  std::string out;
  ASSERT_EQ(run(kLsrender + " " + (dir / "scene.toml").string() + " " + (dir / "s.lsl").string() +
                    " --size 16x16 --bench 3",
                &out),
            0);
  std::string last = out.substr(out.rfind("frame_ms"));
  double m, a, b;
  EXPECT_EQ(std::sscanf(last.c_str(), "frame_ms median=%lf min=%lf max=%lf", &m, &a, &b), 3) << out;
  EXPECT_LE(a, m);
  EXPECT_LE(m, b);
  fs::remove_all(dir);
}

TEST(LsrenderCli, EglAndOsMesaWriteIdenticalFiles) {
  fs::path dir = temp_dir("backends");
  std::string out;
  std::string base = kLsrender + " " + scene_and("toy", "toy.lsl") + " --size 96x96";
  ASSERT_EQ(run(base + " -o " + (dir / "egl.exr").string(), &out), 0) << out;
  ASSERT_EQ(run(base + " --backend osmesa -o " + (dir / "osmesa.exr").string(), &out), 0) << out;
  int w, h;
  EXPECT_EQ(read_image(dir / "egl.exr", w, h), read_image(dir / "osmesa.exr", w, h));
  fs::remove_all(dir);
}

// Given only the shader, lsrender finds its scene as lsc and the language server do, says which,
// and renders exactly what naming the scene renders.
TEST(LsrenderCli, FindsTheShadersSceneWhenOnlyTheShaderIsGiven) {
  fs::path dir = temp_dir("discovery");
  fs::create_directories(dir / "scenes");
  write(dir / "scenes" / "s.toml", kSimpleScene);
  write(dir / "named.lsl", std::string("// lightshop: scene=scenes/s.toml\n") + kSimpleShader);
  std::string out;
  ASSERT_EQ(
      run(kLsrender + " " + (dir / "named.lsl").string() + " --size 32x32 -o " + (dir / "found.png").string(),
          &out),
      0)
      << out;
  EXPECT_NE(out.find("lsrender: using scene " + (dir / "scenes" / "s.toml").string() +
                     " (named on the shader's first line)"),
            std::string::npos)
      << out;
  ASSERT_EQ(run(kLsrender + " " + (dir / "scenes" / "s.toml").string() + " " + (dir / "named.lsl").string() +
                    " --size 32x32 -o " + (dir / "given.png").string(),
                &out),
            0)
      << out;
  int w, h;
  std::vector<float> found = read_image(dir / "found.png", w, h);
  ASSERT_FALSE(found.empty());
  EXPECT_EQ(found, read_image(dir / "given.png", w, h));
  // The scene's `level = 0.5` (not the default 0.25), sRGB-encoded in the PNG.
  EXPECT_NEAR(found[0], 1.055 * std::pow(0.5, 1.0 / 2.4) - 0.055, 1.0 / 255.0)
      << "the scene's uniform value was applied";
  // No directive and no scene.toml beside it: a usage error that says how to name one.
  write(dir / "alone.lsl", kSimpleShader);
  EXPECT_EQ(run(kLsrender + " " + (dir / "alone.lsl").string() + " -o " + (dir / "x.png").string(), &out), 2);
  EXPECT_NE(
      out.find("names none (`// lightshop: scene=PATH` on its first line) and has no scene.toml beside it"),
      std::string::npos)
      << out;
  EXPECT_FALSE(fs::exists(dir / "x.png"));
  fs::remove_all(dir);
}

// lsc --scene and lsrender tell what a light field holds by the same function: a packed ray table
// sampled as colours is E0401 in both, with the same message.
TEST(LsrenderCli, LscAndLsrenderAgreeOnWhatALightFieldHolds) {
  fs::path dir = temp_dir("contents");
  write(dir / "s.lsl",
        "LtColor main(LtVec2 p) { return LiSampleLF(glassBall, LiGetRay(0, p, LtVec2(0))); }\n");
  std::string scene = (kExamples / "toy" / "scene.toml").string(), from_lsc, from_lsrender;
  EXPECT_EQ(run(kLsc + " --check --color never --scene " + scene + " " + (dir / "s.lsl").string(), &from_lsc),
            1);
  EXPECT_EQ(run(kLsrender + " --color never " + scene + " " + (dir / "s.lsl").string() + " --size 8x8 -o " +
                    (dir / "x.png").string(),
                &from_lsrender),
            1);
  const std::string message =
      "error[E0401]: light field `glassBall` is a ray table; sample it with `LiWarpRayLookup`";
  EXPECT_NE(from_lsc.find(message), std::string::npos) << from_lsc;
  EXPECT_NE(from_lsrender.find(message), std::string::npos) << from_lsrender;
  EXPECT_FALSE(fs::exists(dir / "x.png"));
  fs::remove_all(dir);
}

// Every example renders, and each image shows something (coverage and colour where expected).
TEST(LsrenderCli, EveryExampleRenders) {
  fs::path dir = temp_dir("examples");
  struct Case {
    const char* example;
    const char* shader;
    const char* extra;
  };
  for (const Case& c :
       {Case{"refocus", "refocus.lsl", ""}, Case{"multifocal", "multifocal.lsl", "--set stepSize=1"},
        Case{"toy", "toy.lsl", ""}, Case{"relight", "relight.lsl", "--set keyWeight=0.5"},
        Case{"warp", "warp.lsl", "--time 1"}, Case{"orbit", "orbit.lsl", "--time 2"},
        Case{"eye", "eye.lsl", "--set samples=3"}}) {
    SCOPED_TRACE(c.example);
    std::string out;
    fs::path image = dir / (std::string(c.example) + ".png");
    ASSERT_EQ(run(kLsrender + " " + scene_and(c.example, c.shader) + " --size 128x128 " + c.extra + " -o " +
                      image.string(),
                  &out),
              0)
        << out;
    int w, h;
    auto px = read_image(image, w, h);
    ASSERT_EQ(px.size(), 128u * 128u * 4u);
    double coverage = 0;
    for (size_t i = 3; i < px.size(); i += 4) coverage += px[i];
    coverage /= 128.0 * 128.0;
    EXPECT_GT(coverage, 0.05);
  }
  fs::remove_all(dir);
}

// The README's refocus with a zero step never ends its outer loop: an error at a loop of the
// program (the pass limit of docs/language.md comes first), exit 1, no image; never a picture of
// whatever the driver accumulated before giving up. Each outer iteration is 10 passes (its own,
// and the heavy lens loop's 8 iterations and the pass that ends it): after 6 500 of them, pass
// 65 001 is the outer loop's.
TEST(LsrenderCli, ARunawayLoopIsAnErrorAtTheLoopAndWritesNothing) {
  fs::path dir = temp_dir("runaway");
  std::string err;
  EXPECT_EQ(run_stderr(kLsrender + " --color never " + scene_and("refocus", "refocus.lsl") +
                           " --set stepSizeX=0 --size 2x2 -o " + (dir / "r.png").string(),
                       &err),
            1);
  EXPECT_NE(
      err.find("refocus.lsl:10:3: error[R0006]: the loops of this pixel did not finish within 65000 passes"),
      std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(dir / "r.png"));
  fs::remove_all(dir);
}

// A program far past the complexity budget (docs/language.md) is an error before any driver
// sees it, from lsc and lsrender alike: 500 samples once `hundred` and `ten` are inlined.
std::string inlined_samples_program() {
  std::string ten = "LtColor ten(LtVec2 p, LtFloat k) {\n  LtColor c = LtVec4(0, 0, 0, 0);\n";
  for (int i = 0; i < 10; ++i)
    ten += "  c += LiSampleLF(cards, LiGetRay(0, p, LtVec2(k, 0." + std::to_string(i) + ")));\n";
  ten += "  return c / 10.0;\n}\n";
  std::string hundred = "LtColor hundred(LtVec2 p) {\n  LtColor c = LtVec4(0, 0, 0, 0);\n";
  for (int i = 0; i < 10; ++i) hundred += "  c += ten(p, 0." + std::to_string(i) + ");\n";
  hundred += "  return c / 10.0;\n}\n";
  return ten + hundred +
         "LtColor main(LtVec2 p) {\n  return (hundred(p) + hundred(p) + hundred(p) + hundred(p) + "
         "hundred(p)) / 5.0;\n}\n";
}

TEST(LsrenderCli, AProgramOverTheComplexityBudgetIsAnErrorBeforeTheDriver) {
  fs::path dir = temp_dir("budget");
  write(dir / "big.lsl", inlined_samples_program());
  const std::string scene = (kExamples / "refocus" / "scene.toml").string();
  std::string err;
  EXPECT_EQ(run_stderr(kLsrender + " --color never " + scene + " " + (dir / "big.lsl").string() +
                           " --size 2x2 -o " + (dir / "big.png").string(),
                       &err),
            1);
  EXPECT_NE(err.find("big.lsl:29:9: error[E0500]: this program is too large for a GL driver to compile"),
            std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(dir / "big.png"));
  EXPECT_EQ(run_stderr(kLsc + " --color never --scene " + scene + " " + (dir / "big.lsl").string() + " -o " +
                           (dir / "big.frag").string(),
                       &err),
            1);
  EXPECT_NE(err.find("big.lsl:29:9: error[E0500]"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "big.frag"));
  fs::remove_all(dir);
}

// The driver's compile is bounded in memory: with a bound of 1 MiB (LIGHTSHOP_DRIVER_MEMORY_MB),
// compiling 40 samples is an error that ends lsrender, with nothing written.
TEST(LsrenderCli, TheDriversCompileIsBoundedInMemory) {
  fs::path dir = temp_dir("driverbound");
  std::string program = "LtColor main(LtVec2 p) {\n  LtColor c = LtVec4(0, 0, 0, 0);\n";
  for (int i = 0; i < 40; ++i)
    program +=
        "  c += LiSampleLF(cards, LiGetRay(0, p, LtVec2(" + std::to_string(i % 7) + ".0 / 7.0, 0.5)));\n";
  write(dir / "forty.lsl", program + "  return c / 40.0;\n}\n");
  const std::string command = kLsrender + " --color never " +
                              (kExamples / "refocus" / "scene.toml").string() + " " +
                              (dir / "forty.lsl").string() + " --size 2x2 -o " + (dir / "forty.png").string();
  std::string err;
  EXPECT_EQ(run_stderr("LIGHTSHOP_DRIVER_MEMORY_MB=1 " + command, &err), 1);
  EXPECT_NE(err.find("error[R0007]: the GL driver, compiling "), std::string::npos) << err;
  EXPECT_NE(err.find("used more than 1 MiB"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "forty.png"));
  EXPECT_EQ(run_stderr(command, &err), 0) << err;  // within the default bound
  EXPECT_TRUE(fs::exists(dir / "forty.png"));
  fs::remove_all(dir);
}

// The driver's compile is bounded in time too (R0007), and the verdict depends on no machine's
// speed or load: the watchdog looks at its bound when the driver starts, so a bound of a
// microsecond (LIGHTSHOP_DRIVER_SECONDS) is already past at the program's first compile step, on
// any machine; with the default bound (120 s) the same program, twelve loops in a row and a nest
// twelve deep (about a second for llvmpipe), renders.
TEST(LsrenderCli, TheDriversFirstFrameCompileIsBoundedInTime) {
  fs::path dir = temp_dir("driverseconds");
  std::string program = "uniform LtInt count = 2;\nLtColor main(LtVec2 p) {\n  LtFloat x = p.x;\n";
  for (int i = 0; i < 12; ++i)
    program +=
        "  for (LtInt i = 0; i < count; ++i) { x = x * 1.0001 + " + std::to_string(i) + ".0 / 16.0; }\n";
  for (int i = 0; i < 12; ++i)
    program += "  for (LtInt i" + std::to_string(i) + " = 0; i" + std::to_string(i) + " < count; ++i" +
               std::to_string(i) + ")\n";
  write(dir / "loops.lsl", program + "    x = x * 0.5 + 0.25;\n  return LtColor(x, x, x, 1.0);\n}\n");
  const std::string command = kLsrender + " --color never " +
                              (kExamples / "refocus" / "scene.toml").string() + " " +
                              (dir / "loops.lsl").string() + " --size 2x2 -o " + (dir / "loops.png").string();
  std::string err;
  EXPECT_EQ(run_stderr("LIGHTSHOP_DRIVER_SECONDS=0.000001 " + command, &err), 1);
  EXPECT_NE(err.find("error[R0007]: the GL driver, compiling "), std::string::npos) << err;
  EXPECT_NE(err.find("took more than 1e-06 s"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "loops.png"));
  EXPECT_EQ(run_stderr(command, &err), 0) << err;  // within the default bound
  EXPECT_TRUE(fs::exists(dir / "loops.png"));
  fs::remove_all(dir);
}

TEST(LsrenderCli, RealLightFieldExamples) {
  const fs::path data = kSourceExamples / ".." / ".." / "shared" / "data";
  for (const char* name : {"hci-refocus", "stanford-refocus"}) {
    fs::path folder = data / (std::string(name) == "hci-refocus" ? "hci-antinous-9x9-512"
                                                                 : "stanford-lego-knights-17x17-256");
    if (!fs::exists(folder)) {
      std::printf("skipped %s: %s is absent\n", name, folder.string().c_str());
      continue;
    }
    fs::path dir = temp_dir(name);
    std::string out;
    ASSERT_EQ(
        run(kLsrender + " " + (kSourceExamples / name / "scene.toml").string() + " " +
                (kSourceExamples / name / "refocus.lsl").string() +
                " --size 128x128 --set stepSizeX=0.5 --set stepSizeY=0.5 -o " + (dir / "o.png").string(),
            &out),
        0)
        << out;
    EXPECT_TRUE(fs::exists(dir / "o.png"));
    fs::remove_all(dir);
  }
}

// --watch: a window (under Xvfb) that re-renders on save; with -o it also writes each render. The
// X server and lsrender end with the test, also when it fails.
TEST(LsrenderCli, WatchReRendersOnSave) {
  if (run("command -v Xvfb >/dev/null") != 0) GTEST_SKIP() << "Xvfb is not installed";
  fs::path dir = temp_dir("watch");
  write(dir / "scene.toml", kSimpleScene);
  write(dir / "s.lsl", kSimpleShader);
  fs::path image = dir / "w.exr";
  lightshop::test::VirtualDisplay display;
  ASSERT_TRUE(display.ok()) << "Xvfb did not start";
  lightshop::test::ChildProcess lsrender({kLsrender, "--watch", (dir / "scene.toml").string(),
                                          (dir / "s.lsl").string(), "--size", "8x8", "-o", image.string()},
                                         {"DISPLAY=" + display.display(), "MESA_SHADER_CACHE_DISABLE=true"},
                                         (dir / "log.txt").string());
  auto wait_for = [&](auto condition) {
    for (int i = 0; i < 300 && !condition() && lsrender.running(); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    return condition();
  };
  int w, h;
  ASSERT_TRUE(wait_for([&] { return fs::exists(image) && !read_image(image, w, h).empty(); }))
      << "no first render; log: " << read_text(dir / "log.txt");
  EXPECT_NEAR(read_image(image, w, h)[0], 0.5, 1e-3);
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));  // a new modification time
  write(dir / "s.lsl",
        std::string(kSimpleShader).replace(std::string(kSimpleShader).find("level,"), 6, "0.125,"));
  EXPECT_TRUE(wait_for([&] {
    auto px = read_image(image, w, h);
    return !px.empty() && std::abs(px[0] - 0.125) < 1e-3;
  })) << "the window did not re-render after the save";
  lsrender.stop();
  fs::remove_all(dir);
}

}  // namespace
}  // namespace lsrender_cli_test
