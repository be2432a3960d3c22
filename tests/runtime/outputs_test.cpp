// lsrender's outputs as a process: quilts against single renders from cameras this test computes
// itself, sample depths read back with OpenImageIO, sequences split into shards, folders made for
// sequences, and the usage errors of every new option.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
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
  EXPECT_NE(out.find("--viewcone applies to --quilt and --display only"), std::string::npos) << out;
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

// Outputs past what memory or the limits allow end at once with a code, never the allocator's raw
// `std::bad_alloc`: a 16384² quilt (4 GiB as float RGBA) under a 3 GiB address-space limit is
// R0009 naming its size, and a --frames range past 10^6 frames is a usage error before any name is
// listed.
TEST(LsrenderOutputs, OutputsPastMemoryOrTheFrameLimitAreClearErrors) {
  TempDir dir("out-of-memory");
  write(dir / "scene.toml", "[[camera]]\neye = [0.0, 0.0, 2.0]\n");
  write(dir / "plane.lsl", kPlaneShader);
  const std::string base =
      kLsrender + " " + (dir / "scene.toml").string() + " " + (dir / "plane.lsl").string();
  std::string out;
  EXPECT_EQ(run("ulimit -v 3000000; " + base + " --backend cpu --quilt 2x2 --size 8192x8192 -o " +
                    (dir / "q.png").string(),
                &out),
            1);
  EXPECT_NE(out.find("error[R0009]: out of memory: a quilt of 16384x16384 pixels needs 4096 MiB"),
            std::string::npos)
      << out;
  EXPECT_EQ(out.find("bad_alloc"), std::string::npos) << out;
  EXPECT_EQ(run(base + " --size 2x2 --frames 0-100000000 -o " + (dir / "f_%d.png").string(), &out), 2);
  EXPECT_NE(
      out.find("--frames 0-100000000 is 100000001 frames, more than the limit of 1000000 for one sequence"),
      std::string::npos)
      << out;
  EXPECT_EQ(run(base + " --size 2x2 --frames 0-2000000000 -o " + (dir / "f_%d.png").string(), &out), 2);
  EXPECT_NE(out.find("--frames must be A-B, whole numbers with 0 <= A <= B <= 999999999"), std::string::npos)
      << out;
  EXPECT_FALSE(fs::exists(dir / "q_qs2x2a1.png"));
  EXPECT_FALSE(fs::exists(dir / "f_0.png"));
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

// Progressive refinement (docs/language.md, "Progressive refinement"): the refocus loop written
// one lens sample per frame and averaged gives the loop's image; the interpreter averages the
// same frames; the random numbers are the pcg3d hash's (values from an independent
// implementation of Jarzynski and Olano's definition); the lens cells cover the grid once each.
const char* kLoopRefocus = R"(uniform LtFloat stepSize = 0.125;
LtColor main(LtVec2 p)
{
  LtColor col = LtVec4(0, 0, 0, 0);
  LtFloat count = 0;
  for (LtFloat i = -1; i < 1; i += stepSize)
    for (LtFloat j = -1; j < 1; j += stepSize) {
      col += LiSampleLF(0, LiGetRay(0, p, LtVec2(i + stepSize / 2, j + stepSize / 2)));
      count += 1;
    }
  return col / count;
}
)";
const char* kFrameRefocus = R"(LtColor main(LtVec2 p)
{
  return LiSampleLF(0, LiGetRay(0, p, LiLensSample(LiFrameIndex(), LiFrameCount())));
}
)";
const char* kRefocusScene = R"([[camera]]
position = [0.0, 0.0, 0.0]
lower_left = [-1.0, -1.0, -1.0]
right = [2.0, 0.0, 0.0]
up = [0.0, 2.0, 0.0]
lens_width = 1.0
lens_height = 1.0
focal_distance = 0.7

[[lightfield]]
path = "cards.lsf"
)";

double psnr(const Pixels& a, const Pixels& b) {
  EXPECT_EQ(a.values.size(), b.values.size());
  if (a.values.size() != b.values.size() || a.values.empty()) return 0;
  double se = 0;
  for (size_t i = 0; i < a.values.size(); ++i)
    se += (a.values[i] - b.values[i]) * double(a.values[i] - b.values[i]);
  const double mse = se / a.values.size();
  return mse > 0 ? 10 * std::log10(1.0 / mse) : 999;
}

TEST(LsrenderOutputs, AccumulatedFramesReachTheLoopsImage) {
  TempDir dir("accumulate");
  std::string out;
  ASSERT_EQ(
      run(kLsfield + " synth refocus --views 8x8 --size 64x64 -o " + (dir / "cards.lsf").string(), &out), 0)
      << out;
  write(dir / "scene.toml", kRefocusScene);
  write(dir / "loop.lsl", kLoopRefocus);
  write(dir / "frames.lsl", kFrameRefocus);
  const std::string scene = (dir / "scene.toml").string();
  auto render = [&](const std::string& shader, const std::string& options, const std::string& name) {
    EXPECT_EQ(run(kLsrender + " " + scene + " " + (dir / shader).string() +
                      " -q --size 96x96 --depth float " + options + " -o " + (dir / name).string(),
                  &out),
              0)
        << out;
    return read_image(dir / name);
  };
  const Pixels loop = render("loop.lsl", "", "loop.exr");
  const Pixels frames = render("frames.lsl", "", "frames.exr");  // 256 frames by default
  const double full = psnr(loop, frames);
  std::printf("256 averaged frames against the 16x16 loop: %.1f dB\n", full);
  EXPECT_GE(full, 45);
  // Fewer frames are a coarser picture of the same thing.
  const Pixels four = render("frames.lsl", "--accumulate 4", "four.exr");
  const double coarse = psnr(loop, four);
  std::printf("4 averaged frames against the loop: %.1f dB\n", coarse);
  EXPECT_LT(coarse, full - 10);
  EXPECT_GT(coarse, 15);
  // The same average in the reference interpreter.
  const Pixels gl16 = render("frames.lsl", "--accumulate 16 --size 24x24", "gl16.exr");
  const Pixels cpu16 = render("frames.lsl", "--accumulate 16 --size 24x24 --backend cpu", "cpu16.exr");
  EXPECT_GE(psnr(gl16, cpu16), 60);
  // A program that does not read the frame index is drawn once: --accumulate changes nothing.
  const Pixels loop4 = render("loop.lsl", "--accumulate 4", "loop4.exr");
  EXPECT_EQ(loop4.values, loop.values);

  for (const char* bad : {"0", "4097", "x", "-3", ""}) {
    EXPECT_EQ(run(kLsrender + " " + scene + " " + (dir / "frames.lsl").string() + " --accumulate '" + bad +
                      "' -o " + (dir / "bad.png").string(),
                  &out),
              2)
        << bad;
    EXPECT_NE(out.find("--accumulate needs a number of frames from 1 to 4096"), std::string::npos) << out;
  }
  EXPECT_FALSE(fs::exists(dir / "bad.png"));
}

TEST(LsrenderOutputs, RandomNumbersAndLensCellsAreDefinedBitForBit) {
  TempDir dir("random");
  write(dir / "scene.toml", "[[camera]]\neye = [0.0, 0.0, 2.0]\n");
  // Pixel (5, 9) from the lower-left, index 3; and (-1, 2) floored from (-0.5, 2.5), index 7.
  write(dir / "random.lsl",
        "LtColor main(LtVec2 p) { return LtVec4(LiRandom2(p, 3), LiRandom(LtVec2(-0.5, 2.5), 7),\n"
        "  LiRandom2(LtVec2(-0.5, 2.5), 7).y); }\n");
  // One lens cell of a 16×16 grid per pixel: index x + 16·y.
  write(dir / "cells.lsl",
        "LtColor main(LtVec2 p) { LtInt k = LtInt(p.x) + 16 * LtInt(p.y);\n"
        "  return LtVec4(LiLensSample(k, 256), LiLensSample(k + 256, 300)); }\n");
  for (const char* backend : {"egl", "cpu"}) {
    SCOPED_TRACE(backend);
    std::string out;
    for (const char* name : {"random", "cells"})
      ASSERT_EQ(run(kLsrender + " " + (dir / "scene.toml").string() + " " +
                        (dir / (std::string(name) + ".lsl")).string() +
                        " -q --size 16x16 --depth float --backend " + backend + " -o " +
                        (dir / (std::string(name) + ".exr")).string(),
                    &out),
                0)
          << out;
    const Pixels r = read_image(dir / "random.exr");
    ASSERT_EQ(r.width, 16);
    const int row = 16 - 1 - 9;  // rows top first
    EXPECT_EQ(r.at(5, row, 0), 7003268.0f / 16777216.0f);
    EXPECT_EQ(r.at(5, row, 1), 16538043.0f / 16777216.0f);
    EXPECT_EQ(r.at(0, 0, 2), 3520229.0f / 16777216.0f);
    EXPECT_EQ(r.at(0, 0, 3), 15618422.0f / 16777216.0f);
    // Spread: the mean of 256 numbers from distinct pixels is near ½.
    double mean = 0;
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x) mean += r.at(x, y, 0) / 256.0;
    EXPECT_NEAR(mean, 0.5, 0.06);

    const Pixels c = read_image(dir / "cells.exr");
    std::set<std::pair<int, int>> cells;
    std::vector<std::pair<int, int>> order(256);
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x) {
        const int row_of = 16 - 1 - y;
        // The centre of cell (a, b) is -1 + (2a + 1)/16: exactly representable, so exact.
        const float u = c.at(x, row_of, 0), v = c.at(x, row_of, 1);
        const int a = static_cast<int>(std::lround((u + 1) * 8 - 0.5)),
                  b = static_cast<int>(std::lround((v + 1) * 8 - 0.5));
        EXPECT_EQ(u, -1 + (2 * a + 1) / 16.0f);
        EXPECT_EQ(v, -1 + (2 * b + 1) / 16.0f);
        cells.insert({a, b});
        order[static_cast<size_t>(x + 16 * y)] = {a, b};
        // 300 rounds down to 256, and the index is taken modulo the cells.
        EXPECT_EQ(c.at(x, row_of, 2), u);
        EXPECT_EQ(c.at(x, row_of, 3), v);
      }
    EXPECT_EQ(cells.size(), 256u) << "every cell once";
    // Each prefix of 4^k indices holds one cell of every 2^k × 2^k block.
    for (int k = 1; k <= 4; ++k) {
      const int n = 1 << (2 * k), block = 16 >> k;
      std::set<std::pair<int, int>> blocks;
      for (int i = 0; i < n; ++i)
        blocks.insert({order[size_t(i)].first / block, order[size_t(i)].second / block});
      EXPECT_EQ(blocks.size(), static_cast<size_t>(n)) << "prefix of " << n;
    }
  }
}

namespace {

const char* kLightFieldShader =
    "LtColor main(LtVec2 p) { return LiSampleLF(lf, LiGetRay(0, p, LtVec2(0))); }\n";

// The files of `folder` whose names end in `extension`, sorted.
std::vector<fs::path> files_in(const fs::path& folder, const std::string& extension) {
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::directory_iterator(folder))
    if (e.path().extension() == extension) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

// An output never replaces an input, and the light fields a scene reads are inputs: the view
// images of a folder light field, a quilt PNG, also when reached through a link or named by
// --quilt's suffix.
TEST(LsrenderOutputs, OutputsNeverReplaceTheLightFieldsTheSceneReads) {
  TempDir dir("lf-inputs");
  std::string out;
  ASSERT_EQ(run(kLsfield + " synth toy --views 2x2 --size 8x8 --samples 1 -o " + (dir / "lf").string(), &out),
            0)
      << out;
  write(dir / "scene.toml", "[[camera]]\n[[lightfield]]\nname = \"lf\"\npath = \"lf\"\n");
  write(dir / "lf.lsl", kLightFieldShader);
  const std::string base = kLsrender + " --backend cpu --size 8x8 " + (dir / "scene.toml").string() + " " +
                           (dir / "lf.lsl").string();
  const std::vector<fs::path> views = files_in(dir / "lf", ".png");
  ASSERT_FALSE(views.empty());
  const std::string before = read_bytes(views.front());
  fs::create_symlink(views.front(), dir / "link.png");
  for (const fs::path& output : {views.front(), views.back(), dir / "link.png"}) {
    EXPECT_EQ(run(base + " -o " + output.string(), &out), 2) << output;
    EXPECT_NE(out.find("is the input `" + (dir / "lf").string()), std::string::npos) << out;
    EXPECT_NE(out.find("refusing to overwrite it"), std::string::npos) << out;
  }
  EXPECT_EQ(read_bytes(views.front()), before);

  // A quilt that a scene reads back, named as it is or by the suffix --quilt adds.
  ASSERT_EQ(run(base + " -q --quilt 2x1 -o " + (dir / "q.png").string(), &out), 0) << out;
  const fs::path quilt = dir / "q_qs2x1a1.png";
  ASSERT_TRUE(fs::exists(quilt)) << out;
  const std::string quilt_before = read_bytes(quilt);
  write(dir / "quilt.toml",
        "[[camera]]\n[[lightfield]]\nname = \"lf\"\npath = \"q_qs2x1a1.png\"\nformat = \"quilt\"\n");
  const std::string quilt_base = kLsrender + " --backend cpu --size 8x8 " + (dir / "quilt.toml").string() +
                                 " " + (dir / "lf.lsl").string();
  for (const std::string& args : {" -o " + quilt.string(), " --quilt 2x1 -o " + (dir / "q.png").string()}) {
    EXPECT_EQ(run(quilt_base + args, &out), 2) << args;
    EXPECT_NE(out.find("the output `" + quilt.string() + "` is the input"), std::string::npos) << out;
  }
  EXPECT_EQ(read_bytes(quilt), quilt_before);
}

// A frame counts as on disk only when a file is there: a folder or a FIFO at its path is an
// error before anything renders. A name that fits the file system but not with the temporary
// file's suffix (`.NAME.tmp.HOST.PID.EXT`) is refused before rendering, not after.
TEST(LsrenderOutputs, FramesOnDiskAreFilesAndNamesFitTheirTemporaries) {
  TempDir dir("frame-paths");
  write(dir / "scene.toml", "[[camera]]\n");
  write(dir / "t.lsl", "LtColor main(LtVec2 p) { return LtVec4(LiTime(), p.x / 8.0, 0.5, 1.0); }\n");
  const std::string base = "timeout -k 5 120 " + kLsrender + " --backend cpu " +
                           (dir / "scene.toml").string() + " " + (dir / "t.lsl").string() + " --size 8x8 -q ";
  std::string out;
  fs::create_directories(dir / "f" / "0002.png");
  ASSERT_EQ(::mkfifo((dir / "f" / "0003.png").c_str(), 0600), 0);
  EXPECT_EQ(run(base + "--frames 1-4 -o " + (dir / "f/%04d.png").string(), &out), 2);
  EXPECT_NE(out.find("error[R0201]: " + (dir / "f/0002.png").string() + ": is a folder, not a file"),
            std::string::npos)
      << out;
  fs::remove(dir / "f" / "0002.png");
  EXPECT_EQ(run(base + "--frames 1-4 -o " + (dir / "f/%04d.png").string(), &out), 2);
  EXPECT_NE(out.find("error[R0201]: " + (dir / "f/0003.png").string() + ": is a FIFO, not a regular file"),
            std::string::npos)
      << out;
  EXPECT_EQ(files_in(dir / "f", ".png").size(), 1u) << "nothing rendered: only the FIFO is there";

  // 248 and 255 bytes: within NAME_MAX, beyond it with the temporary suffix.
  for (size_t length : {248u, 255u}) {
    const std::string name = std::string(length - 8, 'n') + "%04d.png";
    EXPECT_EQ(run(base + "--frames 1-2 -o " + (dir / "g" / name).string(), &out), 2) << length;
    EXPECT_NE(out.find("the name is too long for the temporary file"), std::string::npos) << out;
    const std::string single = (dir / (std::string(length - 4, 'n') + ".png")).string();
    EXPECT_EQ(run(base + "-o " + single, &out), 2) << length;
    EXPECT_NE(out.find("error[R0201]: " + single + ": the name is too long for the temporary file"),
              std::string::npos)
        << out;
  }
  EXPECT_FALSE(fs::exists(dir / "g"));
  // A name that fits is written.
  EXPECT_EQ(
      run(base + "--frames 1-2 -o " + (dir / "g" / (std::string(200, 'n') + "%04d.png")).string(), &out), 0)
      << out;
  EXPECT_EQ(files_in(dir / "g", ".png").size(), 2u);
}

// A write that fails at the disk (each format onto a full file system: a tmpfs of 16 KiB in a
// mount namespace of this test's own) gives LightShop's error and leaves no temporary file;
// libjpeg would end the process itself. Skipped where no unprivileged mount namespace can be made.
TEST(LsrenderOutputs, AWriteOntoAFullDiskLeavesNoTemporaryFile) {
  TempDir dir("full-disk");
  fs::create_directories(dir / "full");
  if (run("unshare --user --map-root-user --mount sh -c 'mount -t tmpfs -o size=16k tmpfs " +
          (dir / "full").string() + "'") != 0)
    GTEST_SKIP() << "no mount namespace to make a full file system in";
  write(dir / "scene.toml", "[[camera]]\n");
  // Noise: a JPEG of it is far larger than the file system.
  write(dir / "noise.lsl",
        "LtColor main(LtVec2 p) {\n  LtFloat n = fract(sin(dot(p, LtVec2(12.9898, 78.233))) * 43758.5453);\n"
        "  return LtVec4(n, fract(n * 7.0), fract(n * 13.0), 1);\n}\n");
  const std::string render = kLsrender + " --backend cpu --size 512x512 " + (dir / "scene.toml").string() +
                             " " + (dir / "noise.lsl").string();
  std::string out;
  for (const char* name : {"out.jpg", "out.tif", "out.exr", "out.png"}) {
    const std::string target = (dir / "full" / name).string();
    // The listing is taken inside the namespace, where the file system is.
    const int status =
        run("unshare --user --map-root-user --mount sh -c 'mount -t tmpfs -o size=16k tmpfs " +
                (dir / "full").string() + " && " + render + " -o " + target +
                "; status=$?; echo listing:; ls -A " + (dir / "full").string() + "; exit $status'",
            &out);
    EXPECT_EQ(status, 2) << out;
    EXPECT_NE(out.find("lsrender: error[R0201]: " + target + ": cannot write the image"), std::string::npos)
        << out;
    const std::string listing = out.substr(out.find("listing:") + 8);
    EXPECT_EQ(listing.find_first_not_of(" \n"), std::string::npos) << "left behind:" << listing;
  }
}

// lsrender killed by SIGTERM or SIGINT while it writes an image (its hidden temporary file is on
// disk): the exit status is the signal's, and no temporary is left beside the output, which is
// the old image as it was or the new one complete.
TEST(LsrenderOutputs, AKillWhileWritingLeavesNoTemporaryAndTheOutputWhole) {
  TempDir dir("killed");
  write(dir / "scene.toml", "[[camera]]\n");
  write(dir / "noise.lsl",
        "LtColor main(LtVec2 p) {\n  LtFloat n = fract(sin(dot(p, LtVec2(12.9898, 78.233))) * 43758.5453);\n"
        "  return LtVec4(n, fract(n * 7.0), fract(n * 13.0), 1);\n}\n");
  const fs::path out = dir / "out.png";
  write(out, "old");
  auto temporaries = [&] {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir.path))
      n += e.path().filename().string().find(".tmp.") != std::string::npos;
    return n;
  };
  int caught = 0;
  for (int signal : {SIGTERM, SIGINT}) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      for (int s : {SIGINT, SIGTERM, SIGHUP}) ::signal(s, SIG_DFL);
      const std::string scene = (dir / "scene.toml").string(), shader = (dir / "noise.lsl").string();
      ::execl(kLsrender.c_str(), kLsrender.c_str(), "--backend", "cpu", "--size", "1024x1024", "--depth",
              "16", "-q", scene.c_str(), shader.c_str(), "-o", out.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    int status = 0;
    bool ended = false;
    // Polls (no deadline asserted) until the temporary file is there or the process has ended.
    while (temporaries() == 0) {
      if (::waitpid(child, &status, WNOHANG) == child) {
        ended = true;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    if (!ended) {
      // Stopped first, so that a temporary seen now is one the signal finds mid-write.
      ::kill(child, SIGSTOP);
      ASSERT_EQ(::waitpid(child, &status, WUNTRACED), child);
      const bool mid_write = WIFSTOPPED(status) && temporaries() > 0;
      caught += mid_write;
      ::kill(child, signal);
      ::kill(child, SIGCONT);
      ASSERT_EQ(::waitpid(child, &status, 0), child);
      if (mid_write) {
        ASSERT_TRUE(WIFSIGNALED(status)) << "exit " << WEXITSTATUS(status);
        EXPECT_EQ(WTERMSIG(status), signal);
      }
    }
    EXPECT_EQ(temporaries(), 0) << "signal " << signal;
    const std::string now = read_bytes(out);
    if (now != "old") {
      EXPECT_EQ(read_image(out).width, 1024);  // the new one, complete
      write(out, "old");
    }
  }
  EXPECT_GT(caught, 0) << "every render had written its image before the signal";
}
