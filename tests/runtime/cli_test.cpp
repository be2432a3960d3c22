// lsrender as a process (docs/cli.md): help, version, usage errors, diagnostics exactly as lsc
// prints them, outputs, sequences, --bench, backends, and every example scene.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "processes.h"
#include "run_command.h"

namespace {

namespace fs = std::filesystem;
const std::string kLsrender = LSRENDER_PATH;
const std::string kLsc = LSC_PATH;
const fs::path kExamples = EXAMPLES_BUILD_DIR;        // synthetic examples with generated data
const fs::path kSourceExamples = EXAMPLES_SOURCE_DIR;  // for the real-data examples

// Runs a shell command; stdout+stderr into *out; returns the exit status.
// Every shader is compiled afresh (no Mesa disk cache), as on a first run.
int run(const std::string& command, std::string* out = nullptr) {
  return lightshop::test_support::run_command("export MESA_SHADER_CACHE_DISABLE=true; " + command, out);
}

// Only stderr of a command.
int run_stderr(const std::string& command, std::string* err) {
  fs::path tmp = fs::temp_directory_path() / ("lsrender-cli-stderr-" + std::to_string(getpid()));
  int status = run("(" + command + " 2>" + tmp.string() + " >/dev/null)");
  std::ifstream in(tmp);
  std::stringstream s;
  s << in.rdbuf();
  *err = s.str();
  fs::remove(tmp);
  return status;
}

fs::path temp_dir(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("lsrender-cli-" + name + "-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<float> read_image(const fs::path& p, int& w, int& h) {
  auto in = OIIO::ImageInput::open(p.string());
  if (!in) return {};
  w = in->spec().width;
  h = in->spec().height;
  std::vector<float> px(static_cast<size_t>(w) * h * in->spec().nchannels);
  in->read_image(0, 0, 0, in->spec().nchannels, OIIO::TypeDesc::FLOAT, px.data());
  return px;
}

std::string scene_and(const std::string& example, const std::string& shader) {
  return (kExamples / example / "scene.toml").string() + " " + (kExamples / example / shader).string();
}

const char* kSimpleScene = R"([[camera]]
name = "cam"
[uniforms]
level = 0.5
)";
const char* kSimpleShader = R"(uniform LtFloat level = 0.25;
LtColor main(LtVec2 p) { return LtVec4(level, p.x / LiResolution().x, LiTime() / 10.0, 1); }
)";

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
  write(dir / "bad.lsl", "LtColor main(LtVec2 p) {\n  return LiSampleLF(nothere, LiGetRay(0, p, LtVec2(0)));\n}\n");
  std::string lsc_err, lsrender_err;
  int lsc_status = run_stderr(kLsc + " --color never --scene " + (dir / "scene.toml").string() + " " +
                                  (dir / "bad.lsl").string() + " -o " + (dir / "bad.glsl").string(),
                              &lsc_err);
  int status = run_stderr(kLsrender + " --color never " + (dir / "scene.toml").string() + " " + (dir / "bad.lsl").string() +
                              " -o " + (dir / "out.png").string(),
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
  EXPECT_EQ(run_stderr(kLsrender + " --color never " + (dir / "scene.toml").string() + " " + (dir / "ok.lsl").string() + " -o " +
                           (dir / "o.png").string(),
                       &err),
            1);
  EXPECT_NE(err.find((dir / "scene.toml").string() + ":3:1: error[S0002]: unknown key `focal_distnce`"), std::string::npos) << err;
  // A light field whose data is missing: the error points at its `path`.
  write(dir / "scene.toml", "[[camera]]\n[[lightfield]]\nname = \"lf\"\npath = \"missing.lsf\"\n");
  write(dir / "lf.lsl", "LtColor main(LtVec2 p) { return LiSampleLF(lf, LiGetRay(0, p, LtVec2(0))); }\n");
  EXPECT_EQ(run_stderr(kLsrender + " --color never " + (dir / "scene.toml").string() + " " + (dir / "lf.lsl").string() + " -o " +
                           (dir / "o.png").string(),
                       &err),
            1);
  EXPECT_NE(err.find((dir / "scene.toml").string() + ":4:8: error[R0004]: cannot load light field `lf`"), std::string::npos) << err;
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
    write(dir / "scene.toml", std::string("[[camera]]\n[[lightfield]]\nname = \"lf\"\npath = \"") + name + "\"\n");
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
  std::string base = kLsrender + " " + (dir / "scene.toml").string() + " " + (dir / "s.lsl").string() + " --size 8x4";
  std::string out;
  ASSERT_EQ(run(base + " -o " + (dir / "scene.exr").string(), &out), 0) << out;
  ASSERT_EQ(run(base + " --set level=0.75 --time 5 -o " + (dir / "set.exr").string(), &out), 0) << out;
  int w = 0, h = 0;
  auto scene = read_image(dir / "scene.exr", w, h);
  ASSERT_EQ(w, 8);
  ASSERT_EQ(h, 4);
  EXPECT_NEAR(scene[0], 0.5, 1e-3);  // the scene's value beats the default
  auto set = read_image(dir / "set.exr", w, h);
  EXPECT_NEAR(set[0], 0.75, 1e-3);  // --set beats the scene
  EXPECT_NEAR(set[2], 0.5, 1e-3);   // LiTime() = 5
  EXPECT_NEAR(set[1], 0.5 / 8, 1e-3);  // first pixel centre 0.5 of 8
  EXPECT_EQ(run(base + " --set nosuch=1 -o " + (dir / "x.png").string(), &out), 1);
  EXPECT_NE(out.find("error[R0101]: the program has no uniform `nosuch`"), std::string::npos) << out;
  EXPECT_EQ(run(base + " --set level=1,2 -o " + (dir / "x.png").string(), &out), 1);
  EXPECT_NE(out.find("error[R0102]"), std::string::npos) << out;
  EXPECT_EQ(run(base + " --set level=abc -o " + (dir / "x.png").string(), &out), 1);
  EXPECT_NE(out.find("error[R0103]"), std::string::npos) << out;
  EXPECT_EQ(run(base + " --camera nocam -o " + (dir / "x.png").string(), &out), 1);
  EXPECT_NE(out.find("error[R0104]: the scene has no camera `nocam` (it has: cam)"), std::string::npos) << out;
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
// and aims it at position + toImage * focal_distance (DESIGN.md §5), so dir.x / dir.z is
// (w/2) / focal_distance.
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

TEST(LsrenderCli, FramesSkipWhatIsOnDiskUnlessOverwrite) {
  fs::path dir = temp_dir("frames");
  write(dir / "scene.toml", kSimpleScene);
  write(dir / "s.lsl", kSimpleShader);
  std::string base = kLsrender + " " + (dir / "scene.toml").string() + " " + (dir / "s.lsl").string() + " --size 4x4 -q";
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
  ASSERT_EQ(run(kLsrender + " " + (dir / "scene.toml").string() + " " + (dir / "s.lsl").string() + " --size 16x16 --bench 3", &out), 0);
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
  for (const Case& c : {Case{"refocus", "refocus.lsl", ""}, Case{"multifocal", "multifocal.lsl", "--set stepSize=1"},
                        Case{"toy", "toy.lsl", ""}, Case{"relight", "relight.lsl", "--set keyWeight=0.5"},
                        Case{"warp", "warp.lsl", "--time 1"}, Case{"orbit", "orbit.lsl", "--time 2"}}) {
    SCOPED_TRACE(c.example);
    std::string out;
    fs::path image = dir / (std::string(c.example) + ".png");
    ASSERT_EQ(run(kLsrender + " " + scene_and(c.example, c.shader) + " --size 128x128 " + c.extra + " -o " + image.string(), &out), 0)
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
// whatever the driver accumulated before giving up.
TEST(LsrenderCli, ARunawayLoopIsAnErrorAtTheLoopAndWritesNothing) {
  fs::path dir = temp_dir("runaway");
  std::string err;
  EXPECT_EQ(run_stderr(kLsrender + " --color never " + scene_and("refocus", "refocus.lsl") +
                           " --set stepSizeX=0 --size 2x2 -o " + (dir / "r.png").string(),
                       &err),
            1);
  EXPECT_NE(err.find("refocus.lsl:11:5: error[R0006]: the loops of this pixel did not finish within 65000 passes"),
            std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(dir / "r.png"));
  fs::remove_all(dir);
}

// A program far past the complexity budget (docs/language.md) is an error before any driver
// sees it, from lsc and lsrender alike: 500 samples once `hundred` and `ten` are inlined.
std::string inlined_samples_program() {
  std::string ten = "LtColor ten(LtVec2 p, LtFloat k) {\n  LtColor c = LtVec4(0, 0, 0, 0);\n";
  for (int i = 0; i < 10; ++i) ten += "  c += LiSampleLF(cards, LiGetRay(0, p, LtVec2(k, 0." + std::to_string(i) + ")));\n";
  ten += "  return c / 10.0;\n}\n";
  std::string hundred = "LtColor hundred(LtVec2 p) {\n  LtColor c = LtVec4(0, 0, 0, 0);\n";
  for (int i = 0; i < 10; ++i) hundred += "  c += ten(p, 0." + std::to_string(i) + ");\n";
  hundred += "  return c / 10.0;\n}\n";
  return ten + hundred +
         "LtColor main(LtVec2 p) {\n  return (hundred(p) + hundred(p) + hundred(p) + hundred(p) + hundred(p)) / 5.0;\n}\n";
}

TEST(LsrenderCli, AProgramOverTheComplexityBudgetIsAnErrorBeforeTheDriver) {
  fs::path dir = temp_dir("budget");
  write(dir / "big.lsl", inlined_samples_program());
  const std::string scene = (kExamples / "refocus" / "scene.toml").string();
  std::string err;
  EXPECT_EQ(run_stderr(kLsrender + " --color never " + scene + " " + (dir / "big.lsl").string() + " --size 2x2 -o " +
                           (dir / "big.png").string(),
                       &err),
            1);
  EXPECT_NE(err.find("big.lsl:29:9: error[E0500]: this program is too large for a GL driver to compile"), std::string::npos)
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
    program += "  c += LiSampleLF(cards, LiGetRay(0, p, LtVec2(" + std::to_string(i % 7) + ".0 / 7.0, 0.5)));\n";
  write(dir / "forty.lsl", program + "  return c / 40.0;\n}\n");
  const std::string command = kLsrender + " --color never " + (kExamples / "refocus" / "scene.toml").string() + " " +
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

TEST(LsrenderCli, RealLightFieldExamples) {
  const fs::path data = kSourceExamples / ".." / ".." / "shared" / "data";
  for (const char* name : {"hci-refocus", "stanford-refocus"}) {
    fs::path folder = data / (std::string(name) == "hci-refocus" ? "hci-antinous-9x9-512" : "stanford-lego-knights-17x17-256");
    if (!fs::exists(folder)) {
      std::printf("skipped %s: %s is absent\n", name, folder.string().c_str());
      continue;
    }
    fs::path dir = temp_dir(name);
    std::string out;
    ASSERT_EQ(run(kLsrender + " " + (kSourceExamples / name / "scene.toml").string() + " " +
                      (kSourceExamples / name / "refocus.lsl").string() + " --size 128x128 --set stepSizeX=0.5 --set stepSizeY=0.5 -o " +
                      (dir / "o.png").string(),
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
  lightshop::test::ChildProcess lsrender({kLsrender, "--watch", (dir / "scene.toml").string(), (dir / "s.lsl").string(),
                                          "--size", "8x8", "-o", image.string()},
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
  write(dir / "s.lsl", std::string(kSimpleShader).replace(std::string(kSimpleShader).find("level,"), 6, "0.125,"));
  EXPECT_TRUE(wait_for([&] {
    auto px = read_image(image, w, h);
    return !px.empty() && std::abs(px[0] - 0.125) < 1e-3;
  })) << "the window did not re-render after the save";
  lsrender.stop();
  fs::remove_all(dir);
}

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
    for (size_t i = 0; i < gl.size(); ++i) worst = std::max(worst, static_cast<double>(std::abs(gl[i] - cpu[i])));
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
  for (const std::string& args : {(dir / "s.lsl").string() + " --set nosuch=1", (dir / "s.lsl").string() + " --camera nocam",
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
  EXPECT_EQ(run(kLsrender + " " + scene + " " + (dir / "s.lsl").string() + " --backend cpu --watch", &out), 2);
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
    const std::string base = kLsrender + " " + (dir / "scene.toml").string() + " " + shader.string() + " --size 4x4 -o ";
    std::string gl, cpu;
    fs::remove(dir / "gl.exr");
    fs::remove(dir / "cpu.exr");
    const int gl_status = run_stderr(base + (dir / "gl.exr").string(), &gl);
    EXPECT_EQ(run_stderr(base + (dir / "cpu.exr").string() + " --backend cpu", &cpu), gl_status) << cpu;
    EXPECT_EQ(cpu, gl) << programs[i];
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
  EXPECT_NE(out.find("stopped at " + (dir / "loop1.lsl").string() + ":4:5: error[R0006]: the loops of this pixel"),
            std::string::npos)
      << out;
  fs::remove_all(dir);
}

TEST(LsrenderCli, TraceShowsEachStatementOfOnePixel) {
  std::string out;
  const std::string base = kLsrender + " " + scene_and("refocus", "refocus.lsl") + " --size 64x64 --trace 32,32";
  ASSERT_EQ(run(base, &out), 0) << out;
  EXPECT_NE(out.find("pixel (32, 32)"), std::string::npos) << out;
  EXPECT_NE(out.find("refocus.lsl:10"), std::string::npos) << out;
  EXPECT_NE(out.find("8 iterations"), std::string::npos) << out;             // the outer loop
  EXPECT_NE(out.find("64 iterations over 8 entries"), std::string::npos) << out;  // the inner one
  EXPECT_NE(out.find("LiSampleLF(cards, …) = ("), std::string::npos) << out;
  EXPECT_NE(out.find("count = 1  …  last 64"), std::string::npos) << out;
  ASSERT_EQ(run(base + " --trace-format json", &out), 0) << out;
  EXPECT_NE(out.find("\"kind\": \"loop\""), std::string::npos) << out;
  EXPECT_NE(out.find("\"iterations\": 64"), std::string::npos) << out;
  EXPECT_EQ(run(base + " -o x.png", &out), 2);  // a trace renders nothing
  EXPECT_EQ(run(kLsrender + " " + scene_and("refocus", "refocus.lsl") + " --size 64x64 --trace 64,0", &out), 2);
}

}  // namespace
