// lsrender --backend cpu as a process: the reference interpreter renders the examples, quilts,
// sequences and shards as the GL backend does, gives the same errors, stops loops where GL does,
// and traces one pixel.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "cli_test_support.h"

namespace lsrender_cli_test {
namespace {

// --backend cpu is the reference interpreter: the same scene, program and outputs, rendered
// without GL. Compared with llvmpipe's render, within the half-float EXR's and the texture unit's
// 8-bit filter weights' precision.
TEST(LsrenderCli, CpuBackendMatchesTheGlBackendOnTheExamples) {
  fs::path dir = temp_dir("cpu");
  for (const auto& [example, shader] : std::vector<std::pair<std::string, std::string>>{
           {"refocus", "refocus.lsl"}, {"toy", "toy.lsl"}, {"warp", "warp.lsl"}, {"orbit", "orbit.lsl"}}) {
    std::string out;
    const std::string base = kLsrender + " " + scene_and(example, shader) + " --size 24x20 -q";
    ASSERT_EQ(run(base + " -o " + (dir / "gl.exr").string(), &out), 0) << out;
    ASSERT_EQ(run(base + " --backend cpu -o " + (dir / "cpu.exr").string(), &out), 0) << out;
    int w = 0, h = 0, w2 = 0, h2 = 0;
    auto gl = read_image(dir / "gl.exr", w, h);
    auto cpu = read_image(dir / "cpu.exr", w2, h2);
    ASSERT_EQ(w, w2);
    ASSERT_EQ(h, h2);
    ASSERT_EQ(gl.size(), cpu.size());
    double worst = 0;
    for (size_t i = 0; i < gl.size(); ++i)
      worst = std::max(worst, static_cast<double>(std::abs(gl[i] - cpu[i])));
    EXPECT_LT(worst, 6e-3) << example;
  }
  fs::remove_all(dir);
}

// Quilts, sequences, shards and sample depths are the backends' common output code: the CPU
// backend writes the same files, with the same pixels within the GL texture unit's precision.
TEST(LsrenderCli, CpuBackendWritesTheSameQuiltsSequencesAndShards) {
  fs::path dir = temp_dir("cpu-outputs");
  const std::string base = kLsrender + " " + scene_and("refocus", "refocus.lsl") + " -q";
  for (const std::string backend : {"gl", "cpu"}) {
    const std::string option = backend == "cpu" ? " --backend cpu" : "";
    fs::create_directories(dir / backend);
    std::string out;
    ASSERT_EQ(
        run(base + option + " --size 8x6 --quilt 2x2 --depth float -o " + (dir / backend / "q.exr").string(),
            &out),
        0)
        << out;
    ASSERT_EQ(run(base + option + " --size 4x4 --frames 1-4 --shard 1/2 --depth 16 -o " +
                      (dir / backend / "seq" / "%02d.png").string(),
                  &out),
              0)
        << out;
  }
  int w = 0, h = 0, w2 = 0, h2 = 0;
  auto gl = read_image(dir / "gl" / "q_qs2x2a1.333.exr", w, h);
  auto cpu = read_image(dir / "cpu" / "q_qs2x2a1.333.exr", w2, h2);
  ASSERT_EQ(w, 16);
  ASSERT_EQ(h, 12);
  ASSERT_EQ(gl.size(), cpu.size());
  double worst = 0;
  for (size_t i = 0; i < gl.size(); ++i)
    worst = std::max(worst, static_cast<double>(std::abs(gl[i] - cpu[i])));
  EXPECT_LT(worst, 6e-3);
  // --shard 1/2 of frames 1-4: frames 2 and 4 only, on both.
  for (const std::string backend : {"gl", "cpu"}) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir / backend / "seq"))
      names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"02.png", "04.png"})) << backend;
  }
  fs::remove_all(dir);
}

TEST(LsrenderCli, CpuBackendGivesTheSameErrors) {
  fs::path dir = temp_dir("cpu-errors");
  write(dir / "scene.toml", kSimpleScene);
  write(dir / "s.lsl", kSimpleShader);
  write(dir / "bad.lsl", "LtColor main(LtVec2 p) { return LtVec4(nosuch); }\n");
  const std::string scene = (dir / "scene.toml").string();
  for (const std::string& args :
       {(dir / "s.lsl").string() + " --set nosuch=1", (dir / "s.lsl").string() + " --camera nocam",
        (dir / "s.lsl").string() + " --set nocam.fov=30",
        (dir / "s.lsl").string() + " --set 0.focal_distance=-1", (dir / "bad.lsl").string()}) {
    std::string gl, cpu;
    const std::string base = kLsrender + " " + scene + " " + args + " -o " + (dir / "x.png").string();
    const int gl_status = run_stderr(base, &gl);
    EXPECT_EQ(run_stderr(base + " --backend cpu", &cpu), gl_status);
    EXPECT_EQ(gl_status, 1);
    EXPECT_EQ(cpu, gl);
  }
  EXPECT_FALSE(fs::exists(dir / "x.png"));
  std::string out;
  EXPECT_EQ(run(kLsrender + " " + scene + " " + (dir / "s.lsl").string() + " --backend cpu --watch", &out),
            2);
  fs::remove_all(dir);
}

// The budgets (docs/language.md, "Limits") are the front end's, so the interpreter refuses what
// GL refuses, before it runs anything: the complexity budget (E0500), loops one after another
// (E0501), calls nested (E0502) and the scalars a pixel's variables hold (E0503).
TEST(LsrenderCli, CpuBackendRefusesWhatTheBudgetsRefuse) {
  fs::path dir = temp_dir("cpu-budgets");
  write(dir / "scene.toml", kSimpleScene);
  // Each function calls the one before twice: 2^18 copies of f0 once inlined.
  std::string doubling = "LtFloat f0(LtFloat x) { return x * x + 1.0; }\n";
  for (int i = 1; i <= 18; ++i)
    doubling += "LtFloat f" + std::to_string(i) + "(LtFloat x) { return f" + std::to_string(i - 1) +
                "(x) + f" + std::to_string(i - 1) + "(x + 1.0); }\n";
  write(dir / "complex.lsl", doubling + "LtColor main(LtVec2 p) { return LtVec4(f18(p.x)); }\n");
  std::string loops = "LtColor main(LtVec2 p) {\n  LtFloat s = 0.0;\n";
  for (int i = 0; i < 13; ++i) loops += "  for (LtInt i = 0; i < 2; ++i) s += 1.0;\n";
  write(dir / "loops.lsl", loops + "  return LtVec4(s);\n}\n");
  std::string chain = "LtFloat f0(LtFloat x) { return x; }\n";
  for (int i = 1; i < 100; ++i)
    chain += "LtFloat f" + std::to_string(i) + "(LtFloat x) { return f" + std::to_string(i - 1) + "(x); }\n";
  write(dir / "deep.lsl", chain + "LtColor main(LtVec2 p) { return LtVec4(f99(p.x)); }\n");
  write(dir / "array.lsl",
        "LtColor main(LtVec2 p) {\n  LtMat4 a[65536];\n  a[1] = LtMat4(p.x);\n  return a[1][0];\n}\n");
  for (const auto& [file, code] : std::vector<std::pair<std::string, std::string>>{
           {"complex.lsl", "E0500"}, {"loops.lsl", "E0501"}, {"deep.lsl", "E0502"}, {"array.lsl", "E0503"}}) {
    SCOPED_TRACE(file);
    std::string gl, cpu;
    const std::string base = kLsrender + " --color never " + (dir / "scene.toml").string() + " " +
                             (dir / file).string() + " --size 2x2 -o " + (dir / "x.png").string();
    EXPECT_EQ(run_stderr(base, &gl), 1);
    EXPECT_EQ(run_stderr(base + " --backend cpu", &cpu), 1);
    EXPECT_NE(cpu.find("error[" + code + "]"), std::string::npos) << cpu;
    EXPECT_EQ(cpu, gl);
    EXPECT_FALSE(fs::exists(dir / "x.png"));
  }
  fs::remove_all(dir);
}

// The loop limits (docs/language.md, "Loops and their limit") mean the same in the interpreter
// as in the generated GLSL on llvmpipe: the same error at the same loop, for the same pixels.
TEST(LsrenderCli, CpuBackendStopsLoopsWhereGlDoes) {
  fs::path dir = temp_dir("cpu-loops");
  write(dir / "scene.toml", kSimpleScene);
  auto nested = [](int outer, int inner) {
    return "LtColor main(LtVec2 p) {\n  LtFloat n = 0.0;\n  for (LtInt i = 0; i < " + std::to_string(outer) +
           "; ++i) {\n    for (LtInt j = 0; j < " + std::to_string(inner) +
           "; ++j) { n += 1.0; }\n  }\n  return LtVec4(n / 1000000.0);\n}\n";
  };
  const std::vector<std::string> programs = {
      "LtColor main(LtVec2 p) {\n  LtInt n = 0;\n  while (n >= 0) { n++; }\n  return LtVec4(1);\n}\n",
      nested(30000, 2),  // the pass limit in the inner loop
      nested(40000, 1),  // the pass limit in the outer loop
      nested(400, 300),  // the inner loop's iteration limit, over its entries
      nested(300, 300),  // within both limits
      // Only the left half of the pixels runs past the limit.
      "LtColor main(LtVec2 p) {\n  LtInt k = p.x < 2.0 ? 200000 : 10;\n  LtFloat n = 0.0;\n"
      "  for (LtInt i = 0; i < k; ++i) n += 1.0;\n  return LtVec4(n / 10.0);\n}\n"};
  int failing = 0;
  for (size_t i = 0; i < programs.size(); ++i) {
    const fs::path shader = dir / ("loop" + std::to_string(i) + ".lsl");
    write(shader, programs[i]);
    const std::string base =
        kLsrender + " " + (dir / "scene.toml").string() + " " + shader.string() + " --size 4x4 -o ";
    std::string gl, cpu;
    fs::remove(dir / "gl.exr");
    fs::remove(dir / "cpu.exr");
    const int gl_status = run_stderr(base + (dir / "gl.exr").string(), &gl);
    EXPECT_EQ(run_stderr(base + (dir / "cpu.exr").string() + " --backend cpu", &cpu), gl_status) << cpu;
    // The same words, but for the `wrote FILE` line, which names each run's own output.
    const auto without_written = [](std::string text) {
      const auto at = text.find("lsrender: wrote ");
      return at == std::string::npos ? text : text.substr(0, at);
    };
    EXPECT_EQ(without_written(cpu), without_written(gl)) << programs[i];
    if (gl_status != 0) {
      ++failing;
      EXPECT_NE(gl.find("error[R0006]"), std::string::npos) << gl;
      EXPECT_FALSE(fs::exists(dir / "cpu.exr"));
    } else {
      EXPECT_TRUE(fs::exists(dir / "cpu.exr"));
    }
  }
  EXPECT_EQ(failing, 5);
  // The pixel debugger says where the pixel's program ended.
  std::string out;
  ASSERT_EQ(run(kLsrender + " " + (dir / "scene.toml").string() + " " + (dir / "loop1.lsl").string() +
                    " --size 4x4 --trace 0,0",
                &out),
            0)
      << out;
  EXPECT_NE(
      out.find("stopped at " + (dir / "loop1.lsl").string() + ":4:5: error[R0006]: the loops of this pixel"),
      std::string::npos)
      << out;
  fs::remove_all(dir);
}

TEST(LsrenderCli, TraceShowsEachStatementOfOnePixel) {
  std::string out;
  const std::string base =
      kLsrender + " " + scene_and("refocus", "refocus.lsl") + " --size 64x64 --trace 32,32";
  ASSERT_EQ(run(base, &out), 0) << out;
  EXPECT_NE(out.find("pixel (32, 32)"), std::string::npos) << out;
  EXPECT_NE(out.find("refocus.lsl:10"), std::string::npos) << out;
  EXPECT_NE(out.find("8 iterations"), std::string::npos) << out;                  // the outer loop
  EXPECT_NE(out.find("64 iterations over 8 entries"), std::string::npos) << out;  // the inner one
  EXPECT_NE(out.find("LiSampleLF(cards, …) = ("), std::string::npos) << out;
  EXPECT_NE(out.find("count = 1  …  last 64"), std::string::npos) << out;
  ASSERT_EQ(run(base + " --trace-format json", &out), 0) << out;
  EXPECT_NE(out.find("\"kind\": \"loop\""), std::string::npos) << out;
  EXPECT_NE(out.find("\"iterations\": 64"), std::string::npos) << out;
  EXPECT_EQ(run(base + " -o x.png", &out), 2);  // a trace renders nothing
  EXPECT_EQ(run(kLsrender + " " + scene_and("refocus", "refocus.lsl") + " --size 64x64 --trace 64,0", &out),
            2);
}

// Imports (docs/language.md, "Imports"): the shader's imports are found beside it, in the scene's
// include_dirs and in --include-dir, the same on both backends; an output over an imported file
// is refused as one over the shader is.
TEST(LsrenderCli, ShaderImportsAreFoundAsLscFindsThem) {
  fs::path dir = temp_dir("imports");
  fs::create_directories(dir / "lib");
  fs::create_directories(dir / "other");
  write(dir / "scene.toml",
        "include_dirs = [\"lib\"]\n[[camera]]\nname = \"camera0\"\neye = [0.0, 0.0, 3.0]\n"
        "target = [0.0, 0.0, 0.0]\nup = [0.0, 1.0, 0.0]\nfov = 40.0\n");
  write(dir / "s.lsl",
        "import \"level.lsl\";\nLtColor main(LtVec2 p) { return LtVec4(level(), 0.0, 0.0, 1.0); }\n");
  write(dir / "lib" / "level.lsl", "LtFloat level() { return 0.25; }\n");
  write(dir / "other" / "level.lsl", "LtFloat level() { return 0.75; }\n");
  const std::string base = kLsrender + " " + (dir / "scene.toml").string() + " " + (dir / "s.lsl").string() +
                           " --size 4x4 -q --depth float";
  for (const std::string backend : {"", " --backend cpu"}) {
    std::string out;
    ASSERT_EQ(run(base + backend + " -o " + (dir / "a.exr").string(), &out), 0) << out;
    int w = 0, h = 0;
    EXPECT_NEAR(read_image(dir / "a.exr", w, h)[0], 0.25, 1e-4) << backend;
    // --include-dir comes before the scene's folders.
    ASSERT_EQ(
        run(base + backend + " --include-dir " + (dir / "other").string() + " -o " + (dir / "b.exr").string(),
            &out),
        0)
        << out;
    EXPECT_NEAR(read_image(dir / "b.exr", w, h)[0], 0.75, 1e-4) << backend;
  }
  std::string out;
  // Another name of the imported file (inputs are known by identity).
  fs::create_symlink(dir / "lib" / "level.lsl", dir / "level.exr");
  EXPECT_EQ(run(base + " -o " + (dir / "level.exr").string(), &out), 2) << out;
  EXPECT_NE(out.find("is the input"), std::string::npos) << out;
  write(dir / "lib" / "level.lsl", "LtFloat level() {\n  return nope;\n}\n");
  EXPECT_EQ(run(base + " -o " + (dir / "c.exr").string(), &out), 1);
  EXPECT_NE(out.find("level.lsl:2:10: error[E0200]"), std::string::npos) << out;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace lsrender_cli_test
