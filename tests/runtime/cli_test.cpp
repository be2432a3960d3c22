// lsrender as a process (docs/cli.md): help, version, usage errors, diagnostics exactly as lsc
// prints them, hostile scenes and outputs, uniforms, cameras, mouse and keys. Outputs, sequences,
// --bench and the examples: cli_rendering_test.cpp; the CPU backend: cli_cpu_backend_test.cpp.
#include <gtest/gtest.h>

#include "cli_test_support.h"

namespace lsrender_cli_test {
namespace {

TEST(LsrenderCli, HelpVersionAndUsageErrors) {
  std::string out;
  EXPECT_EQ(run(kLsrender + " --help", &out), 0);
  EXPECT_NE(out.find("usage: lsrender SCENE.toml SHADER.lsl -o OUT"), std::string::npos);
  EXPECT_EQ(run(kLsrender + " --version", &out), 0);
  EXPECT_EQ(out.rfind("lsrender ", 0), 0u);
  EXPECT_EQ(run(kLsrender + " --bogus a.toml b.lsl -o x.png", &out), 2);
  EXPECT_NE(out.find("unknown option `--bogus`"), std::string::npos) << out;
  EXPECT_EQ(run(kLsrender + " a.toml b.lsl", &out), 2);  // no -o
  EXPECT_EQ(run(kLsrender + " a.toml b.lsl -o x.png --size 0x5", &out), 2);
  EXPECT_EQ(run(kLsrender + " a.toml b.lsl -o x.png --size 99999x5", &out), 2);
  EXPECT_EQ(run(kLsrender + " a.toml b.lsl -o x.bmpx", &out), 2);
  EXPECT_EQ(run(kLsrender + " a.toml b.lsl -o x.png --frames 1-3", &out), 2);  // no %04d
  EXPECT_EQ(run(kLsrender + " a.toml b.lsl -o x%04d%04d.png --frames 1-3", &out), 2);
  EXPECT_EQ(run(kLsrender + " a.toml b.lsl -o x.png --backend vulkan", &out), 2);
  EXPECT_EQ(run(kLsrender + " /nonexistent/a.toml /nonexistent/b.lsl -o x.png", &out), 2);
  EXPECT_NE(out.find("/nonexistent/a.toml: no such file"), std::string::npos) << out;
}

TEST(LsrenderCli, ShaderErrorsArePrintedExactlyAsLscPrintsThem) {
  fs::path dir = temp_dir("errors");
  write(dir / "scene.toml", kSimpleScene);
  write(dir / "bad.lsl",
        "LtColor main(LtVec2 p) {\n  return LiSampleLF(nothere, LiGetRay(0, p, LtVec2(0)));\n}\n");
  std::string lsc_err, lsrender_err;
  int lsc_status = run_stderr(kLsc + " --color never --scene " + (dir / "scene.toml").string() + " " +
                                  (dir / "bad.lsl").string() + " -o " + (dir / "bad.glsl").string(),
                              &lsc_err);
  int status = run_stderr(kLsrender + " --color never " + (dir / "scene.toml").string() + " " +
                              (dir / "bad.lsl").string() + " -o " + (dir / "out.png").string(),
                          &lsrender_err);
  EXPECT_EQ(lsc_status, 1);
  EXPECT_EQ(status, 1);
  EXPECT_NE(lsc_err.find("error["), std::string::npos) << lsc_err;
  EXPECT_EQ(lsrender_err, lsc_err);
  EXPECT_FALSE(fs::exists(dir / "out.png"));
  fs::remove_all(dir);
}

TEST(LsrenderCli, SceneErrorsNameFileLineAndKey) {
  fs::path dir = temp_dir("scene");
  write(dir / "scene.toml", "[[camera]]\nname = \"cam\"\nfocal_distnce = 2.0\n");
  write(dir / "ok.lsl", kSimpleShader);
  std::string err;
  EXPECT_EQ(run_stderr(kLsrender + " --color never " + (dir / "scene.toml").string() + " " +
                           (dir / "ok.lsl").string() + " -o " + (dir / "o.png").string(),
                       &err),
            1);
  EXPECT_NE(err.find((dir / "scene.toml").string() + ":3:1: error[S0002]: unknown key `focal_distnce`"),
            std::string::npos)
      << err;
  // A light field whose data is missing: the error points at its `path`.
  write(dir / "scene.toml", "[[camera]]\n[[lightfield]]\nname = \"lf\"\npath = \"missing.lsf\"\n");
  write(dir / "lf.lsl", "LtColor main(LtVec2 p) { return LiSampleLF(lf, LiGetRay(0, p, LtVec2(0))); }\n");
  EXPECT_EQ(run_stderr(kLsrender + " --color never " + (dir / "scene.toml").string() + " " +
                           (dir / "lf.lsl").string() + " -o " + (dir / "o.png").string(),
                       &err),
            1);
  EXPECT_NE(err.find((dir / "scene.toml").string() + ":4:8: error[R0004]: cannot load light field `lf`"),
            std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(dir / "o.png"));
  fs::remove_all(dir);
}

// Hostile inputs: a light field that is a FIFO or /dev/zero, a scene whose first key is dotted
// 100 000 parts deep, an output that is an input. Each is a clean error, never a hang or crash.
TEST(LsrenderCli, HostileScenesAndOutputs) {
  fs::path dir = temp_dir("hostile");
  // Bounded: a regression that opens a FIFO for reading fails (124) instead of hanging the suite.
  const std::string lsrender = "timeout -k 5 120 " + kLsrender;
  write(dir / "lf.lsl", "LtColor main(LtVec2 p) { return LiSampleLF(lf, LiGetRay(0, p, LtVec2(0))); }\n");
  ASSERT_EQ(::mkfifo((dir / "fifo.lsf").c_str(), 0600), 0);
  fs::create_symlink("/dev/zero", dir / "zero.lsf");
  std::string err;
  // The scene itself a FIFO, a device, a symlink to itself; the shader a FIFO.
  ASSERT_EQ(::mkfifo((dir / "fifo.toml").c_str(), 0600), 0);
  fs::create_symlink("/dev/zero", dir / "zero.toml");
  fs::create_symlink("/dev/urandom", dir / "random.toml");
  fs::create_symlink(dir / "self.toml", dir / "self.toml");
  for (const char* name : {"fifo.toml", "zero.toml", "random.toml", "self.toml"}) {
    EXPECT_EQ(run_stderr(lsrender + " --color never " + (dir / name).string() + " " +
                             (dir / "lf.lsl").string() + " -o " + (dir / "o.png").string(),
                         &err),
              2)
        << name;
    EXPECT_NE(err.find(name + std::string(": is a")), std::string::npos) << err;
  }
  write(dir / "scene.toml", "[[camera]]\n");
  ASSERT_EQ(::mkfifo((dir / "fifo.lsl").c_str(), 0600), 0);
  EXPECT_EQ(run_stderr(lsrender + " --color never " + (dir / "scene.toml").string() + " " +
                           (dir / "fifo.lsl").string() + " -o " + (dir / "o.png").string(),
                       &err),
            2);
  EXPECT_NE(err.find("fifo.lsl: is a FIFO, not a regular file"), std::string::npos) << err;
  for (const char* name : {"fifo.lsf", "zero.lsf"}) {
    write(dir / "scene.toml",
          std::string("[[camera]]\n[[lightfield]]\nname = \"lf\"\npath = \"") + name + "\"\n");
    EXPECT_EQ(run_stderr(lsrender + " --color never " + (dir / "scene.toml").string() + " " +
                             (dir / "lf.lsl").string() + " -o " + (dir / "o.png").string(),
                         &err),
              1)
        << name;
    EXPECT_NE(err.find("error[R0004]: cannot load light field `lf`"), std::string::npos) << err;
  }
  std::string key = "a";
  for (int i = 0; i < 100000; ++i) key += ".a";
  write(dir / "deep.toml", key + " = 1\n");
  EXPECT_EQ(run_stderr(lsrender + " --color never " + (dir / "deep.toml").string() + " " +
                           (dir / "lf.lsl").string() + " -o " + (dir / "o.png").string(),
                       &err),
            1);
  EXPECT_NE(err.find("deep.toml:1:128: error[S0012]"), std::string::npos) << err.substr(0, 400);
  EXPECT_FALSE(fs::exists(dir / "o.png"));
  write(dir / "shader.png", kSimpleShader);
  write(dir / "scene.toml", "[[camera]]\n");
  EXPECT_EQ(run_stderr(lsrender + " " + (dir / "scene.toml").string() + " " + (dir / "shader.png").string() +
                           " -o " + (dir / "shader.png").string(),
                       &err),
            2);
  EXPECT_NE(err.find("refusing to overwrite it"), std::string::npos) << err;
  fs::remove_all(dir);
}

TEST(LsrenderCli, UniformsFromDefaultsSceneAndSet) {
  fs::path dir = temp_dir("uniforms");
  write(dir / "scene.toml", kSimpleScene);
  write(dir / "s.lsl", kSimpleShader);
  std::string base =
      kLsrender + " " + (dir / "scene.toml").string() + " " + (dir / "s.lsl").string() + " --size 8x4";
  std::string out;
  ASSERT_EQ(run(base + " -o " + (dir / "scene.exr").string(), &out), 0) << out;
  ASSERT_EQ(run(base + " --set level=0.75 --time 5 -o " + (dir / "set.exr").string(), &out), 0) << out;
  int w = 0, h = 0;
  auto scene = read_image(dir / "scene.exr", w, h);
  ASSERT_EQ(w, 8);
  ASSERT_EQ(h, 4);
  EXPECT_NEAR(scene[0], 0.5, 1e-3);  // the scene's value beats the default
  auto set = read_image(dir / "set.exr", w, h);
  EXPECT_NEAR(set[0], 0.75, 1e-3);     // --set beats the scene
  EXPECT_NEAR(set[2], 0.5, 1e-3);      // LiTime() = 5
  EXPECT_NEAR(set[1], 0.5 / 8, 1e-3);  // first pixel centre 0.5 of 8
  EXPECT_EQ(run(base + " --set nosuch=1 -o " + (dir / "x.png").string(), &out), 1);
  EXPECT_NE(out.find("error[R0101]: the program has no uniform `nosuch`"), std::string::npos) << out;
  EXPECT_EQ(run(base + " --set level=1,2 -o " + (dir / "x.png").string(), &out), 1);
  EXPECT_NE(out.find("error[R0102]"), std::string::npos) << out;
  EXPECT_EQ(run(base + " --set level=abc -o " + (dir / "x.png").string(), &out), 1);
  EXPECT_NE(out.find("error[R0103]"), std::string::npos) << out;
  EXPECT_EQ(run(base + " --camera nocam -o " + (dir / "x.png").string(), &out), 1);
  EXPECT_NE(out.find("error[R0104]: the scene has no camera `nocam` (it has: cam)"), std::string::npos)
      << out;
  EXPECT_FALSE(fs::exists(dir / "x.png"));
  fs::remove_all(dir);
}

// LtInt uniforms take integers in range, from --set and [uniforms] alike: 1.5 is not rounded to
// 2 nor 2147483648 wrapped; the error names the uniform and the value.
TEST(LsrenderCli, IntegerUniformsRejectFractionsAndOutOfRangeValues) {
  for (const std::string backend : {"", " --backend cpu"}) {
    SCOPED_TRACE("backend:" + backend);
    fs::path dir = temp_dir("intuniforms");
    write(dir / "scene.toml", "[[camera]]\nname = \"cam\"\n");
    write(dir / "s.lsl",
          "uniform LtInt count = 3;\nLtColor main(LtVec2 p) { return LtVec4(LtFloat(count) / 4.0); }\n");
    std::string base = kLsrender + " --color never " + (dir / "scene.toml").string() + " " +
                       (dir / "s.lsl").string() + " --size 4x4" + backend;
    std::string out;
    ASSERT_EQ(run(base + " --set count=2 -o " + (dir / "ok.exr").string(), &out), 0) << out;
    int w = 0, h = 0;
    EXPECT_NEAR(read_image(dir / "ok.exr", w, h)[0], 0.5, 1e-3);
    EXPECT_EQ(run(base + " --set count=1.5 -o " + (dir / "x.png").string(), &out), 1);
    EXPECT_NE(out.find("error[R0102]: uniform `count` is LtInt, but 1.5 is not an integer"),
              std::string::npos)
        << out;
    EXPECT_EQ(run(base + " --set count=2147483648 -o " + (dir / "x.png").string(), &out), 1);
    EXPECT_NE(out.find("uniform `count` is LtInt, but 2147483648 is outside its range"), std::string::npos)
        << out;
    write(dir / "scene.toml", "[[camera]]\nname = \"cam\"\n[uniforms]\ncount = 2.7\n");
    EXPECT_EQ(run(base + " -o " + (dir / "x.png").string(), &out), 1);
    EXPECT_NE(out.find("scene.toml:4:9: error[R0102]: uniform `count` is LtInt, but 2.7 is not an integer"),
              std::string::npos)
        << out;
    EXPECT_FALSE(fs::exists(dir / "x.png"));
    fs::remove_all(dir);
  }
}

// Two image-plane cameras; the program reads camera 1 only, with the lens sample (1, 0). For a
// 1×1 output the pixel centre maps to the image-plane centre, one unit in front of the lens:
// toImage = (0, 0, -1). A thin lens of width w puts the ray's origin at position + (w/2, 0, 0)
// and aims it at position + toImage * focal_distance (docs/scene-format.md, "Camera rays"), so
// dir.x / dir.z is (w/2) / focal_distance.
const char* kTwoCameras = R"([[camera]]
name = "a"
[[camera]]
name = "b"
position = [0, 0, 5]
lower_left = [-1, -1, 4]
)";
const char* kReadsCameraOne = R"(LtColor main(LtVec2 p) {
  LtRay r = LiGetRay(1, p, LtVec2(1, 0));
  return LtVec4(r.pos.x, r.pos.z, r.dir.x / r.dir.z, 1);
}
)";

// Both backends: the reference interpreter binds cameras exactly as the GL renderer does.
TEST(LsrenderCli, CameraAttributesAndRebindingTheCameraTheProgramReads) {
  for (const std::string backend : {"", " --backend cpu"}) {
    SCOPED_TRACE("backend:" + backend);
    fs::path dir = temp_dir("camera-set");
    write(dir / "scene.toml", kTwoCameras);
    write(dir / "s.lsl", kReadsCameraOne);
    std::string base = kLsrender + " " + (dir / "scene.toml").string() + " " + (dir / "s.lsl").string() +
                       " --size 1x1" + backend;
    auto render = [&](const std::string& options, std::vector<float>& px) {
      std::string out;
      fs::path image = dir / "out.exr";
      fs::remove(image);
      int status = run(base + " " + options + " -o " + image.string(), &out);
      int w = 0, h = 0;
      if (status == 0) px = read_image(image, w, h);
      return status == 0 && px.size() >= 3 ? std::string() : out;
    };
    std::vector<float> px;
    ASSERT_EQ(render("", px), "");
    EXPECT_NEAR(px[0], 0.0, 1e-3);  // a pinhole at (0, 0, 5)
    EXPECT_NEAR(px[1], 5.0, 1e-3);
    EXPECT_NEAR(px[2], 0.0, 1e-3);
    // --camera replaces the camera the program reads (id 1), not id 0.
    ASSERT_EQ(render("--camera a", px), "");
    EXPECT_NEAR(px[1], 0.0, 1e-3);
    ASSERT_EQ(render("--camera 0", px), "");
    EXPECT_NEAR(px[1], 0.0, 1e-3);
    // A thin lens from the command line, with the scene file's key names.
    ASSERT_EQ(render("--set b.lens_width=0.5 --set b.focal_distance=2", px), "");
    EXPECT_NEAR(px[0], 0.25, 1e-3);
    EXPECT_NEAR(px[1], 5.0, 1e-3);
    EXPECT_NEAR(px[2], 0.25 / 2.0, 1e-3);
    ASSERT_EQ(render("--set 1.lens_width=0.5 --set 1.focal_distance=0.5", px), "");  // by id
    EXPECT_NEAR(px[2], 0.25 / 0.5, 1e-3);
    ASSERT_EQ(render("--set b.position=0,0,7 --set b.lower_left=[-1,-1,6]", px), "");
    EXPECT_NEAR(px[1], 7.0, 1e-3);

    std::string out;
    fs::path x = dir / "x.png";
    EXPECT_EQ(run(base + " --set b.fov=30 -o " + x.string(), &out), 1);
    EXPECT_NE(
        out.find("error[R0105]: `fov` belongs to the look-at form, and camera `b` uses the image-plane form"),
        std::string::npos)
        << out;
    EXPECT_NE(out.find("(it has: position, lower_left, right, up, lens_width, lens_height, focal_distance)"),
              std::string::npos)
        << out;
    EXPECT_EQ(run(base + " --set b.focal_distance=-1 -o " + x.string(), &out), 1);
    EXPECT_NE(out.find("error[R0105]: `focal_distance` must be positive, found -1"), std::string::npos)
        << out;
    EXPECT_EQ(run(base + " --set b.lens_width=wide -o " + x.string(), &out), 1);
    EXPECT_NE(out.find("error[R0105]: `lens_width` takes a number, found `wide`"), std::string::npos) << out;
    EXPECT_EQ(run(base + " --set b.right=0,1,0 --set b.up=0,2,0 -o " + x.string(), &out), 1);
    EXPECT_NE(out.find("must span a plane"), std::string::npos) << out;
    EXPECT_EQ(run(base + " --set c.fov=30 -o " + x.string(), &out), 1);
    EXPECT_NE(out.find("error[R0104]: the scene has no camera `c` (it has: a, b)"), std::string::npos) << out;
    EXPECT_NE(out.find("<command line>:1:7"), std::string::npos) << out;

    // A program reading both cameras: plain --camera is ambiguous, OLD=NEW says which.
    write(dir / "both.lsl", R"(LtColor main(LtVec2 p) {
  return LtVec4(LiGetRay(0, p, LtVec2(0)).pos.z, LiGetRay(1, p, LtVec2(0)).pos.z, 0, 1);
}
)");
    std::string both = kLsrender + " " + (dir / "scene.toml").string() + " " + (dir / "both.lsl").string() +
                       " --size 1x1" + backend;
    EXPECT_EQ(run(both + " --camera a -o " + x.string(), &out), 1);
    EXPECT_NE(out.find("the program reads several cameras (`a` (id 0) and `b` (id 1)): say which one `a` "
                       "replaces, as --camera OLD=a"),
              std::string::npos)
        << out;
    ASSERT_EQ(run(both + " --camera a=b -o " + (dir / "both.exr").string(), &out), 0) << out;
    int w = 0, h = 0;
    px = read_image(dir / "both.exr", w, h);
    ASSERT_GE(px.size(), 3u);
    EXPECT_NEAR(px[0], 5.0, 1e-3);
    EXPECT_NEAR(px[1], 5.0, 1e-3);
    EXPECT_FALSE(fs::exists(x));
    fs::remove_all(dir);
  }
}

// The rules of a --set value (docs/cli.md, "Values"), the same for every entry point that parses
// one (bindings::parse_values and scene::uniform_value_problem).
TEST(LsrenderCli, SetValuesAreReadByOneRule) {
  fs::path dir = temp_dir("set-values");
  write(dir / "scene.toml", kTwoCameras);
  write(dir / "s.lsl", R"(uniform LtFloat gain = 1.0;
uniform LtBool on = true;
uniform LtVec3 tint = LtVec3(1, 1, 1);
LtColor main(LtVec2 p) {
  LtRay r = LiGetRay(1, p, LtVec2(0));
  return LtVec4(tint * gain * r.pos.z, on ? 1.0 : 0.5);
}
)");
  const std::string base = kLsrender + " " + (dir / "scene.toml").string() + " " + (dir / "s.lsl").string() +
                           " --size 1x1 --backend cpu -o " + (dir / "x.exr").string();
  struct Case {
    const char* set;
    const char* says;  // "" when the value is taken
  };
  const Case cases[] = {
      {"gain=1e39", "error[R0103]: cannot read `1e39` as a value: `1e39` is beyond a 32-bit float's range"},
      {"gain=-1e39", "beyond a 32-bit float's range"},
      {"gain=inf", "error[R0103]"},
      {"gain=true", "error[R0102]: uniform `gain` is LtFloat, a number, but a boolean was given"},
      {"on=2", "error[R0102]: uniform `on` is LtBool: true or false (or 1 or 0), but 2 was given"},
      {"on=0.5", "but 0.5 was given"},
      {"on=-1", "but -1 was given"},
      {"tint=1,,3", "error[R0103]: cannot read `1,,3` as a value: an empty element"},
      {"tint=1,2,", "an empty element"},
      {"tint=,1,2", "an empty element"},
      {"tint=[1, true, 3]", "error[R0103]"},
      {"b.lens_width=1e39", "error[R0105]: `lens_width` takes a number, found `1e39`"},
      {"gain=3.4e38", ""},
      {"on=true", ""},
      {"on=0", ""},
      {"tint=[1, 2, 3]", ""},
      {"tint=1 2 3", ""},
  };
  for (const Case& c : cases) {
    std::string out;
    const int status = run(base + " --set '" + c.set + "'", &out);
    if (*c.says) {
      EXPECT_EQ(status, 1) << c.set << "\n" << out;
      EXPECT_NE(out.find(c.says), std::string::npos) << c.set << "\n" << out;
    } else {
      EXPECT_EQ(status, 0) << c.set << "\n" << out;
    }
  }
  fs::remove_all(dir);
}

// A --set of a uniform the program declares but never reads is taken, with a warning (R0101) that
// it changes nothing, on both backends; one it reads gets none.
TEST(LsrenderCli, SetOfAUniformNeverReadWarns) {
  fs::path dir = temp_dir("set-unread");
  write(dir / "scene.toml", "[[camera]]\nname = \"view\"\n");
  write(dir / "s.lsl",
        "uniform LtFloat gain = 1;\nuniform LtFloat spare = 1;\n"
        "LtColor main(LtVec2 p) { return LtVec4(gain, 0, 0, 1); }\n");
  for (const char* backend : {"cpu", "egl"}) {
    const std::string base = kLsrender + " " + (dir / "scene.toml").string() + " " +
                             (dir / "s.lsl").string() + " --size 1x1 --backend " + backend + " -o " +
                             (dir / "x.exr").string();
    std::string out;
    EXPECT_EQ(run(base + " --set spare=2", &out), 0) << out;
    EXPECT_NE(
        out.find(
            "<command line>:1:7: warning[R0101]: the program declares uniform `spare` but never reads it, "
            "so this value changes nothing"),
        std::string::npos)
        << backend << "\n"
        << out;
    EXPECT_EQ(run(base + " --set gain=0.5", &out), 0) << out;
    EXPECT_EQ(out.find("warning"), std::string::npos) << backend << "\n" << out;
  }
  fs::remove_all(dir);
}

// A camera is checked as a whole once every --set is in: values that only together make a
// camera that makes sense are taken; a camera the program never reads gets a warning.
TEST(LsrenderCli, CameraValuesAreAppliedTogetherThenChecked) {
  fs::path dir = temp_dir("set-together");
  write(dir / "scene.toml", kTwoCameras);
  write(dir / "s.lsl", kReadsCameraOne);
  const std::string base = kLsrender + " " + (dir / "scene.toml").string() + " " + (dir / "s.lsl").string() +
                           " --size 1x1 --backend cpu -o " + (dir / "x.exr").string();
  std::string out;
  // `right` alone parallel to `up` is degenerate; with the new `up` after it, a rotated plane.
  EXPECT_EQ(run(base + " --set b.right=0,2,0", &out), 1);
  EXPECT_NE(out.find("must span a plane"), std::string::npos) << out;
  EXPECT_EQ(run(base + " --set b.right=0,2,0 --set b.up=-2,0,0", &out), 0) << out;
  EXPECT_EQ(out.find("warning"), std::string::npos) << out;
  // Camera `a` is not the one the program reads.
  EXPECT_EQ(run(base + " --set a.lens_width=0.5", &out), 0) << out;
  EXPECT_NE(
      out.find("warning[R0105]: the program never reads camera `a` (id 0), so this value changes nothing "
               "(it reads `b` (id 1))"),
      std::string::npos)
      << out;
  // Through --camera it is: no warning.
  EXPECT_EQ(run(base + " --camera a --set a.lens_width=0.5", &out), 0) << out;
  EXPECT_EQ(out.find("warning"), std::string::npos) << out;
  fs::remove_all(dir);
}

// A program over 16 MiB is the program's error, E0005 (exit 1), as lsc reports it: with the scene
// given or found, on either backend.
TEST(LsrenderCli, AProgramOverTheSizeLimitIsE0005AsInLsc) {
  fs::path dir = temp_dir("big");
  write(dir / "scene.toml", kSimpleScene);
  write(dir / "big.lsl",
        std::string(kSimpleShader) + std::string((16u << 20) + 1 - std::string(kSimpleShader).size(), ' '));
  const std::string says =
      (dir / "big.lsl").string() + ":1:1: error[E0005]: file is 16777217 bytes; the limit is 16777216";
  std::string out;
  for (const std::string& args :
       {(dir / "scene.toml").string() + " " + (dir / "big.lsl").string(),
        (dir / "scene.toml").string() + " " + (dir / "big.lsl").string() + " --backend cpu",
        (dir / "big.lsl").string()}) {
    EXPECT_EQ(run(kLsrender + " " + args + " -o " + (dir / "x.png").string(), &out), 1) << args;
    EXPECT_NE(out.find(says), std::string::npos) << args << "\n" << out.substr(0, 400);
  }
  EXPECT_FALSE(fs::exists(dir / "x.png"));
  fs::remove_all(dir);
}

TEST(LsrenderCli, NewcomersSlipsGetAPointer) {
  fs::path dir = temp_dir("newcomer");
  write(dir / "scene.toml", kSimpleScene);
  write(dir / "s.lsl", kSimpleShader);
  std::string out;
  // The program and the scene swapped.
  EXPECT_EQ(run(kLsrender + " " + (dir / "s.lsl").string() + " " + (dir / "scene.toml").string() + " -o " +
                    (dir / "x.png").string(),
                &out),
            2);
  EXPECT_NE(out.find("is a program, where the scene goes: the order is SCENE.toml SHADER.lsl"),
            std::string::npos)
      << out;
  // A misspelt option, also one of the output options.
  EXPECT_EQ(run(kLsrender + " --sise 8x8 a.toml b.lsl -o x.png", &out), 2);
  EXPECT_NE(out.find("unknown option `--sise`; did you mean `--size`?"), std::string::npos) << out;
  EXPECT_EQ(run(kLsrender + " --quilts 2x2 a.toml b.lsl -o x.png", &out), 2);
  EXPECT_NE(out.find("did you mean `--quilt`?"), std::string::npos) << out;
  // A JPEG cannot hold alpha: said once, and the image is still written.
  write(dir / "half.lsl", "LtColor main(LtVec2 p) { return LtVec4(0.5, 0.5, 0.5, 0.5); }\n");
  EXPECT_EQ(run(kLsrender + " --backend cpu --size 4x2 " + (dir / "scene.toml").string() + " " +
                    (dir / "half.lsl").string() + " -o " + (dir / "half.jpg").string(),
                &out),
            0)
      << out;
  EXPECT_NE(out.find("lsrender: warning: " + (dir / "half.jpg").string() +
                     ": JPEG holds no alpha: 8 of 8 pixels are not opaque"),
            std::string::npos)
      << out;
  EXPECT_TRUE(fs::exists(dir / "half.jpg"));
  EXPECT_EQ(run(kLsrender + " --backend cpu --size 4x2 " + (dir / "scene.toml").string() + " " +
                    (dir / "s.lsl").string() + " -o " + (dir / "opaque.jpg").string(),
                &out),
            0)
      << out;
  EXPECT_EQ(out.find("JPEG holds no alpha"), std::string::npos) << out;
  fs::remove_all(dir);
}

TEST(LsrenderCli, MouseAndKeysForHeadlessRenders) {
  for (const std::string backend : {"", " --backend cpu"}) {
    SCOPED_TRACE("backend:" + backend);
    fs::path dir = temp_dir("mouse-keys");
    write(dir / "scene.toml", "[[camera]]\n");
    write(dir / "s.lsl", R"(LtColor main(LtVec2 p) {
  LtVec4 m = LiMouse();
  LtFloat keys = 0;
  if (LiKeyDown(LI_KEY_A)) keys += 0.5;
  if (LiKeyDown(LI_KEY_SPACE)) keys += 0.25;
  if (LiKeyDown(LI_KEY_LEFT)) keys += 0.125;
  return LtVec4(m.x / 100, m.y / 100, keys, m.z * 0.5 + m.w * 0.25);
}
)");
    std::string base = kLsrender + " " + (dir / "scene.toml").string() + " " + (dir / "s.lsl").string() +
                       " --size 1x1" + backend;
    std::string out;
    int w = 0, h = 0;
    ASSERT_EQ(run(base + " -o " + (dir / "none.exr").string(), &out), 0) << out;
    auto px = read_image(dir / "none.exr", w, h);
    ASSERT_EQ(px.size(), 4u);
    EXPECT_NEAR(px[0], 0.0, 1e-3);
    EXPECT_NEAR(px[2], 0.0, 1e-3);
    ASSERT_EQ(run(base + " --mouse 30,40.5,3 --key A --key LEFT -o " + (dir / "held.exr").string(), &out), 0)
        << out;
    px = read_image(dir / "held.exr", w, h);
    ASSERT_EQ(px.size(), 4u);
    EXPECT_NEAR(px[0], 0.30, 1e-3);
    EXPECT_NEAR(px[1], 0.405, 1e-3);
    EXPECT_NEAR(px[2], 0.625, 1e-3);
    EXPECT_NEAR(px[3], 0.75, 1e-3);  // both buttons
    ASSERT_EQ(run(base + " --mouse 0,0,2 --key SPACE -o " + (dir / "right.exr").string(), &out), 0) << out;
    px = read_image(dir / "right.exr", w, h);
    ASSERT_EQ(px.size(), 4u);
    EXPECT_NEAR(px[2], 0.25, 1e-3);
    EXPECT_NEAR(px[3], 0.25, 1e-3);  // the right button only

    EXPECT_EQ(run(base + " --mouse 10 -o x.png", &out), 2);
    EXPECT_NE(out.find("--mouse must be X,Y or X,Y,BUTTONS"), std::string::npos) << out;
    EXPECT_EQ(run(base + " --mouse 1,2,4 -o x.png", &out), 2);
    EXPECT_EQ(run(base + " --mouse 1,nan -o x.png", &out), 2);
    EXPECT_EQ(run(base + " --key a -o x.png", &out), 2);
    EXPECT_NE(out.find("unknown key `a` (an LI_KEY_* name without the prefix: BACKSPACE TAB ENTER"),
              std::string::npos)
        << out;
    EXPECT_EQ(run(base + " --key LI_KEY_A -o x.png", &out), 2);
    EXPECT_EQ(run(base + " --key", &out), 2);
    fs::remove_all(dir);
  }
}

// Runtime failures name their codes: an output that is a folder or a FIFO (R0201, exit status 2), and a
// window (--watch) where no window system answers (R0001).
TEST(LsrenderCli, RuntimeFailuresNameTheirCodes) {
  fs::path dir = temp_dir("runtime-codes");
  write(dir / "scene.toml", kSimpleScene);
  write(dir / "s.lsl", kSimpleShader);
  fs::create_directories(dir / "folder.png");
  ASSERT_EQ(::mkfifo((dir / "fifo.png").c_str(), 0600), 0);
  std::string inputs = " --color never " + (dir / "scene.toml").string() + " " + (dir / "s.lsl").string();
  std::string err;
  // Refused before rendering, in words (the final rename would fail only after the frame).
  for (const char* name : {"folder.png", "fifo.png"}) {
    EXPECT_EQ(run_stderr("timeout -k 5 60 " + kLsrender + inputs + " -o " + (dir / name).string(), &err), 2);
    EXPECT_NE(err.find("error[R0201]: " + (dir / name).string() + ": is a"), std::string::npos) << err;
    EXPECT_NE(err.find("an output can only replace a regular file"), std::string::npos) << err;
  }
  EXPECT_TRUE(fs::is_empty(dir / "folder.png"));
  EXPECT_EQ(run_stderr("env -u DISPLAY -u WAYLAND_DISPLAY timeout -k 5 60 " + kLsrender + inputs + " --watch",
                       &err),
            1);
  EXPECT_NE(err.find("error[R0001]"), std::string::npos) << err;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace lsrender_cli_test
