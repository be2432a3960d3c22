// lsrender's outputs as a process: quilts against single renders from cameras this test computes
// itself, sample depths read back with OpenImageIO, sequences split into shards, folders made for
// sequences, and the usage errors of every new option.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "run_command.h"

namespace {

namespace fs = std::filesystem;
const std::string kLsrender = LSRENDER_PATH;
const std::string kLsfield = LSFIELD_PATH;

// Every shader is compiled afresh (no Mesa disk cache), as on a first run.
int run(const std::string& command, std::string* out = nullptr) {
  return lightshop::test_support::run_command("export MESA_SHADER_CACHE_DISABLE=true; " + command, out);
}

struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name)
      : path(fs::temp_directory_path() / ("lsrender-outputs-" + name + "-" + std::to_string(getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  fs::path operator/(const std::string& s) const { return path / s; }
};

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Pixels {
  int width = 0, height = 0, channels = 0;
  OIIO::TypeDesc format;
  std::vector<float> values;
  std::string attribute;  // LightShop:QuiltGeometry
  float at(int x, int y, int c) const { return values[(static_cast<size_t>(y) * width + x) * channels + c]; }
};

Pixels read_image(const fs::path& p) {
  Pixels px;
  auto in = OIIO::ImageInput::open(p.string());
  EXPECT_TRUE(in) << p;
  if (!in) return px;
  px.width = in->spec().width;
  px.height = in->spec().height;
  px.channels = in->spec().nchannels;
  px.format = in->spec().format;
  px.attribute = in->spec().get_string_attribute("LightShop:QuiltGeometry");
  px.values.resize(static_cast<size_t>(px.width) * px.height * px.channels);
  in->read_image(0, 0, 0, px.channels, OIIO::TypeDesc::FLOAT, px.values.data());
  return px;
}

// The stored 16-bit values: straight alpha as written, not premultiplied by the reader.
std::vector<uint16_t> read_u16(const fs::path& p) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(p.string(), &config);
  EXPECT_TRUE(in) << p;
  if (!in) return {};
  std::vector<uint16_t> v(static_cast<size_t>(in->spec().width) * in->spec().height * in->spec().nchannels);
  in->read_image(0, 0, 0, in->spec().nchannels, OIIO::TypeDesc::UINT16, v.data());
  return v;
}

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

std::string vec(const double v[3]) {
  return "[" + num(v[0]) + ", " + num(v[1]) + ", " + num(v[2]) + "]";
}

// A smooth pattern on the plane z = −1 seen along each pixel's ray: every camera sees it
// differently, and nothing in it jumps at a pixel.
const char* kPlaneShader = R"(LtColor main(LtVec2 p)
{
  LtRay r = LiGetRay(0, p, LtVec2(0, 0));
  LtFloat t = (-1.0 - r.pos.z) / r.dir.z;
  LtVec3 h = r.pos + t * r.dir;
  return LtVec4(0.5 + 0.5 * sin(h.x * 7.0), 0.5 + 0.5 * cos(h.y * 5.0), 0.5 + 0.25 * sin((h.x + h.y) * 3.0), 1);
}
)";

TEST(LsrenderOutputs, QuiltTilesAreSingleRendersFromTheSweptCameras) {
  TempDir dir("quilt");
  // A look-at camera focused nearer than its target, looking slightly down.
  const double eye[3] = {0.1, 0.3, 2.0}, target[3] = {0.0, 0.0, -1.0}, up[3] = {0.0, 1.0, 0.0};
  const double fov = 40, focus = 1.5, cone = 30;
  const int cols = 3, rows = 2, n = cols * rows, tw = 32, th = 24;
  write(dir / "scene.toml", "[[camera]]\nname = \"view\"\neye = " + vec(eye) + "\ntarget = " + vec(target) +
                                "\nfov = 40.0\nfocus_distance = 1.5\n");
  write(dir / "plane.lsl", kPlaneShader);
  std::string out;
  const std::string base =
      kLsrender + " " + (dir / "scene.toml").string() + " " + (dir / "plane.lsl").string();
  ASSERT_EQ(run(base + " --size 32x24 --quilt 3x2 --viewcone 30 --depth float -o " + (dir / "q.exr").string(),
                &out),
            0)
      << out;
  const fs::path quilt_file = dir / "q_qs3x2a1.333.exr";
  ASSERT_TRUE(fs::exists(quilt_file)) << out;
  Pixels quilt = read_image(quilt_file);
  ASSERT_EQ(quilt.width, cols * tw);
  ASSERT_EQ(quilt.height, rows * th);

  // The cameras, from docs/scene-format.md's look-at conversion and the Looking Glass sweep: view
  // i moves along the camera's right axis by focus·tan(θ), θ = cone·(i/(n−1) − ½), and its image
  // plane shifts by that offset times (1 − 1/focus) to keep the focus-plane rectangle.
  double f[3] = {target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]};
  double fl = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
  for (double& c : f) c /= fl;
  double r[3] = {f[1] * up[2] - f[2] * up[1], f[2] * up[0] - f[0] * up[2], f[0] * up[1] - f[1] * up[0]};
  double rl = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  for (double& c : r) c /= rl;
  const double u[3] = {r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]};
  const double h = 2 * std::tan(fov / 2 * M_PI / 180), w = h * tw / th;
  double worst = 0;
  std::vector<Pixels> tiles;
  for (int i = 0; i < n; ++i) {
    const double theta = cone * M_PI / 180 * (static_cast<double>(i) / (n - 1) - 0.5);
    const double offset = focus * std::tan(theta);
    double position[3], lower_left[3], right[3], upv[3];
    for (int k = 0; k < 3; ++k) {
      position[k] = eye[k] + offset * r[k];
      right[k] = w * r[k];
      upv[k] = h * u[k];
      lower_left[k] = eye[k] + f[k] - right[k] / 2 - upv[k] / 2 + offset * r[k] * (1 - 1 / focus);
    }
    const std::string name = "view" + std::to_string(i);
    write(dir / (name + ".toml"), "[[camera]]\nposition = " + vec(position) +
                                      "\nlower_left = " + vec(lower_left) + "\nright = " + vec(right) +
                                      "\nup = " + vec(upv) + "\nfocal_distance = 1.5\n");
    ASSERT_EQ(run(kLsrender + " " + (dir / (name + ".toml")).string() + " " + (dir / "plane.lsl").string() +
                      " --size 32x24 --depth float -o " + (dir / (name + ".exr")).string(),
                  &out),
              0)
        << out;
    tiles.push_back(read_image(dir / (name + ".exr")));
    // View 0 is the bottom-left tile; views run rightward, then upward.
    const int x0 = (i % cols) * tw, y0 = quilt.height - (i / cols + 1) * th;
    for (int y = 0; y < th; ++y)
      for (int x = 0; x < tw; ++x)
        for (int c = 0; c < 4; ++c)
          worst = std::max(
              worst, static_cast<double>(std::abs(quilt.at(x0 + x, y0 + y, c) - tiles.back().at(x, y, c))));
  }
  EXPECT_LT(worst, 1e-4);
  // The sweep really moves the camera: the outermost views differ.
  double spread = 0;
  for (size_t k = 0; k < tiles[0].values.size(); ++k)
    spread = std::max(spread, static_cast<double>(std::abs(tiles[0].values[k] - tiles[n - 1].values[k])));
  EXPECT_GT(spread, 0.1);

  // lsfield imports it: six views in one row, with the cameras and the focus plane recorded.
  ASSERT_EQ(run(kLsfield + " import quilt " + quilt_file.string() + " -o " + (dir / "q.lsf").string(), &out),
            0)
      << out;
  ASSERT_EQ(run(kLsfield + " info --json " + (dir / "q.lsf").string(), &out), 0) << out;
  EXPECT_NE(out.find("\"views\": [\n    6,\n    1\n  ]"), std::string::npos) << out;
  EXPECT_NE(out.find("\"st_z\": -1.5"), std::string::npos) << out;
  const double half = focus * std::tan(cone / 2 * M_PI / 180);
  EXPECT_NE(quilt.attribute.find("uv_min=" + num(-half) + ",0 uv_max=" + num(half) + ",0"), std::string::npos)
      << quilt.attribute;
  // On the focus plane the quilt shows what the centre camera shows: st is its image rectangle
  // scaled by the focus distance.
  EXPECT_NE(quilt.attribute.find("st_min=" + num(-w / 2 * focus).substr(0, 8)), std::string::npos)
      << quilt.attribute;
}

TEST(LsrenderOutputs, QuiltNamesAndUsageErrors) {
  TempDir dir("quilt-usage");
  write(dir / "scene.toml", "[[camera]]\neye = [0.0, 0.0, 2.0]\n");
  write(dir / "plane.lsl", kPlaneShader);
  const std::string base =
      kLsrender + " " + (dir / "scene.toml").string() + " " + (dir / "plane.lsl").string();
  std::string out;
  ASSERT_EQ(run(base + " -q --size 8x16 --quilt 4x1 -o " + (dir / "toy.png").string(), &out), 0) << out;
  EXPECT_TRUE(fs::exists(dir / "toy_qs4x1a0.5.png"));
  EXPECT_EQ(read_image(dir / "toy_qs4x1a0.5.png").width, 32);
  // A sequence of quilts: every frame named as a quilt.
  ASSERT_EQ(run(base + " -q --size 8x8 --quilt 2x2 --frames 1-2 -o " + (dir / "seq/%02d.png").string(), &out),
            0)
      << out;
  EXPECT_TRUE(fs::exists(dir / "seq/01_qs2x2a1.png"));
  EXPECT_TRUE(fs::exists(dir / "seq/02_qs2x2a1.png"));
  EXPECT_EQ(run(base + " --quilt 4 -o x.png", &out), 2);
  EXPECT_NE(out.find("--quilt must be CxR"), std::string::npos) << out;
  EXPECT_EQ(run(base + " --quilt 0x3 -o x.png", &out), 2);
  EXPECT_EQ(run(base + " --viewcone 20 -o x.png", &out), 2);
  EXPECT_NE(out.find("--viewcone applies to --quilt only"), std::string::npos) << out;
  EXPECT_EQ(run(base + " --quilt 2x2 --viewcone 180 -o x.png", &out), 2);
  EXPECT_EQ(run(base + " --quilt 2x2 --bench 2", &out), 2);
  EXPECT_EQ(run(base + " --quilt 9x9 --size 2000x2000 -o x.png", &out), 2);
  EXPECT_NE(out.find("more than 16384 a side"), std::string::npos) << out;
  // A name that says another layout than the one rendered.
  EXPECT_EQ(run(base + " --quilt 2x2 --size 8x8 -o " + (dir / "a_qs5x9a0.75.png").string(), &out), 2);
  EXPECT_NE(out.find("the name says another quilt layout"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "a_qs5x9a0.75.png"));
  EXPECT_EQ(run(base + " -q --quilt 2x2 --size 8x8 -o " + (dir / "b_qs2x2a1.png").string(), &out), 0) << out;
  EXPECT_TRUE(fs::exists(dir / "b_qs2x2a1.png"));
}

// Linear 0.2 in sRGB, from the sRGB definition (IEC 61966-2-1).
double srgb(double linear) {
  return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1 / 2.4) - 0.055;
}

TEST(LsrenderOutputs, DepthsHoldWhatTheyPromise) {
  TempDir dir("depth");
  write(dir / "scene.toml", "[[camera]]\n");
  // Linear premultiplied: colour above half's largest finite value, a mid grey, and alpha 1.
  write(dir / "bright.lsl", "LtColor main(LtVec2 p) { return LtVec4(100000.0, 0.2, 70000.5, 1.0); }\n");
  write(dir / "grey.lsl", "LtColor main(LtVec2 p) { return LtVec4(0.2, 0.2, 0.2, 0.6); }\n");
  const std::string scene = kLsrender + " " + (dir / "scene.toml").string() + " ";
  const std::string bright = scene + (dir / "bright.lsl").string() + " --size 4x4 ";
  const std::string grey = scene + (dir / "grey.lsl").string() + " --size 4x4 ";
  std::string out;
  ASSERT_EQ(run(bright + "--depth float -o " + (dir / "f.exr").string(), &out), 0) << out;
  Pixels f = read_image(dir / "f.exr");
  EXPECT_EQ(f.format, OIIO::TypeDesc::FLOAT);
  EXPECT_EQ(f.at(1, 1, 0), 100000.0f);
  EXPECT_EQ(f.at(1, 1, 2), 70000.5f);
  // The default stays half, where such values overflow.
  ASSERT_EQ(run(bright + "-o " + (dir / "h.exr").string(), &out), 0) << out;
  Pixels half = read_image(dir / "h.exr");
  EXPECT_EQ(half.format, OIIO::TypeDesc::HALF);
  EXPECT_TRUE(std::isinf(half.at(1, 1, 0)));
  ASSERT_EQ(run(bright + "--depth float -o " + (dir / "f.tif").string(), &out), 0) << out;
  EXPECT_EQ(read_image(dir / "f.tif").at(2, 2, 0), 100000.0f);
  ASSERT_EQ(run(bright + "--depth half -o " + (dir / "h.tif").string(), &out), 0) << out;
  EXPECT_EQ(read_image(dir / "h.tif").format, OIIO::TypeDesc::HALF);

  // 16 bits: sRGB-encoded straight colour (0.2 / 0.6) to within one step of 65535.
  const double expected = srgb(0.2 / 0.6) * 65535, alpha = 0.6 * 65535;
  for (const char* name : {"g.png", "g.tif"}) {
    ASSERT_EQ(run(grey + "--depth 16 -o " + (dir / name).string(), &out), 0) << out;
    std::vector<uint16_t> v = read_u16(dir / name);
    ASSERT_EQ(v.size(), 64u) << name;
    EXPECT_LE(std::abs(v[0] - expected), 1.0) << name << ": " << v[0] << " for " << expected;
    EXPECT_LE(std::abs(v[3] - alpha), 1.0) << name;
  }
  // 8 bits (the default) cannot come that close: the same colour is a multiple of 257.
  ASSERT_EQ(run(grey + "-o " + (dir / "g8.png").string(), &out), 0) << out;
  std::vector<uint16_t> eight = read_u16(dir / "g8.png");
  EXPECT_EQ(eight[0] % 257, 0);
  EXPECT_GT(std::abs(eight[0] - expected), 1.0);

  // Depths a type cannot hold are usage errors, before anything renders.
  for (const char* bad :
       {"--depth 16 -o x.jpg", "--depth half -o x.png", "--depth float -o x.jpeg", "--depth 8 -o x.exr",
        "--depth 16 -o x.exr", "--depth 12 -o x.tif", "--depth -o x.png"}) {
    EXPECT_EQ(run(grey + bad, &out), 2) << bad;
    EXPECT_EQ(out.find("Try 'lsrender --help'") == std::string::npos, false) << bad << ": " << out;
  }
  EXPECT_EQ(run(grey + "--depth 16 -o x.jpg", &out), 2);
  EXPECT_NE(out.find("JPEG holds 8 only"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists("x.jpg"));
}

TEST(LsrenderOutputs, ShardsPartitionASequenceAndFoldersAreMade) {
  TempDir dir("shard");
  write(dir / "scene.toml", "[[camera]]\n");
  write(dir / "t.lsl", "LtColor main(LtVec2 p) { return LtVec4(LiTime(), p.x / 8.0, 0.5, 1.0); }\n");
  const std::string base = kLsrender + " " + (dir / "scene.toml").string() + " " + (dir / "t.lsl").string() +
                           " --size 8x8 -q --frames 3-12 ";
  std::string out;
  // One machine, into a folder that does not exist yet.
  ASSERT_EQ(run(base + "-o " + (dir / "all/deeper/%04d.png").string(), &out), 0) << out;
  // Three shards: shard 1 renders 4, 7, 10.
  ASSERT_EQ(run(base + "--shard 1/3 -o " + (dir / "sharded/%04d.png").string(), &out), 0) << out;
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir / "sharded")) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"0004.png", "0007.png", "0010.png"}));
  // Slurm's variables: task 6 of an array 4-6 is shard 2 of 3; task 0 (shard 0) as I/N.
  ASSERT_EQ(run("SLURM_ARRAY_TASK_ID=6 SLURM_ARRAY_TASK_MIN=4 SLURM_ARRAY_TASK_COUNT=3 " + base +
                    "--shard slurm -o " + (dir / "sharded/%04d.png").string(),
                &out),
            0)
      << out;
  ASSERT_EQ(run(base + "--shard 0/3 -o " + (dir / "sharded/%04d.png").string(), &out), 0) << out;
  // Together, byte for byte the single-machine sequence.
  int count = 0;
  for (int frame = 3; frame <= 12; ++frame) {
    char name[16];
    std::snprintf(name, sizeof name, "%04d.png", frame);
    ASSERT_TRUE(fs::exists(dir / "sharded" / name)) << name;
    EXPECT_EQ(read_bytes(dir / "sharded" / name), read_bytes(dir / "all/deeper" / name)) << name;
    ++count;
  }
  EXPECT_EQ(count, 10);
  // A shard run again renders nothing: its frames are on disk.
  ASSERT_EQ(run(kLsrender + " " + (dir / "scene.toml").string() + " " + (dir / "t.lsl").string() +
                    " --size 8x8 --frames 3-12 --shard 2/3 -o " + (dir / "sharded/%04d.png").string(),
                &out),
            0);
  EXPECT_NE(out.find("3 frames already on disk"), std::string::npos) << out;
  EXPECT_NE(out.find("rendered 0 frames"), std::string::npos) << out;

  for (const char* bad :
       {"--shard 3/3", "--shard 1/0", "--shard -1/3", "--shard 1", "--shard a/b", "--shard 1/3/4",
        "--shard ' 1/3'", "--shard 1/9999999", "--shard slurm", "--shard"}) {
    EXPECT_EQ(
        run("env -u SLURM_ARRAY_TASK_ID " + base + bad + " -o " + (dir / "bad/%04d.png").string(), &out), 2)
        << bad;
    EXPECT_NE(out.find("error"), std::string::npos) << bad << ": " << out;
  }
  EXPECT_EQ(run("SLURM_ARRAY_TASK_ID=9 SLURM_ARRAY_TASK_MIN=4 SLURM_ARRAY_TASK_COUNT=3 " + base +
                    "--shard slurm -o " + (dir / "bad/%04d.png").string(),
                &out),
            2);
  EXPECT_NE(out.find("task 9 is not one of the 3 tasks"), std::string::npos) << out;
  EXPECT_EQ(run("SLURM_ARRAY_TASK_ID=x SLURM_ARRAY_TASK_MIN=4 SLURM_ARRAY_TASK_COUNT=3 " + base +
                    "--shard slurm -o " + (dir / "bad/%04d.png").string(),
                &out),
            2);
  // An array with a step (--array=4-8:2): task 8 is the third.
  ASSERT_EQ(
      run("SLURM_ARRAY_TASK_ID=8 SLURM_ARRAY_TASK_MIN=4 SLURM_ARRAY_TASK_STEP=2 SLURM_ARRAY_TASK_COUNT=3 " +
              base + "--shard slurm -o " + (dir / "stepped/%04d.png").string(),
          &out),
      0)
      << out;
  names.clear();
  for (const auto& e : fs::directory_iterator(dir / "stepped")) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"0005.png", "0008.png", "0011.png"}));
  EXPECT_EQ(
      run("SLURM_ARRAY_TASK_ID=7 SLURM_ARRAY_TASK_MIN=4 SLURM_ARRAY_TASK_STEP=2 SLURM_ARRAY_TASK_COUNT=3 " +
              base + "--shard slurm -o " + (dir / "bad/%04d.png").string(),
          &out),
      2);
  EXPECT_EQ(run(kLsrender + " a.toml b.lsl --shard 0/2 -o x.png", &out), 2);
  EXPECT_NE(out.find("--shard needs --frames A-B"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "bad"));
}

}  // namespace
