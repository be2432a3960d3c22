// lsrender's video outputs as a process, checked with FFmpeg's own tools (ffprobe for the
// stream, ffmpeg to decode a frame) against the PNG lsrender writes of the same frame; quilt
// view cones against a light field's camera plane; and the progress and `wrote FILE` lines.
// The video tests are skipped where ffprobe is missing or this build has no video output.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "run_command.h"

namespace {

namespace fs = std::filesystem;
const std::string kLsrender = LSRENDER_PATH;
const std::string kLsfield = LSFIELD_PATH;

int run(const std::string& command, std::string* out = nullptr) {
  return lightshop::test_support::run_command("export MESA_SHADER_CACHE_DISABLE=true; " + command, out);
}

struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name)
      : path(fs::temp_directory_path() / ("lsrender-video-" + name + "-" + std::to_string(getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  fs::path operator/(const std::string& s) const { return path / s; }
  std::string str(const std::string& s) const { return (path / s).string(); }
};

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

// Opaque, smooth and moving: every frame differs, and nothing is lost to alpha (a video has none).
constexpr const char* kWave =
    "LtColor main(LtVec2 p) {\n"
    "  LtFloat t = LiTime();\n"
    "  LtFloat r = 0.5 + 0.5 * sin(p.x * 0.11 + t * 3.0);\n"
    "  LtFloat g = 0.5 + 0.5 * cos(p.y * 0.07 - t * 2.0);\n"
    "  LtFloat b = 0.5 + 0.5 * sin((p.x + p.y) * 0.05 + t);\n"
    "  return LtVec4(r * r, g * g, b * b, 1.0);\n"
    "}\n";

bool have(const char* tool) {
  return run(std::string("command -v ") + tool + " >/dev/null 2>&1") == 0;
}

// Whether this lsrender encodes video: a build without FFmpeg refuses every video name.
bool video_built() {
  TempDir dir("probe");
  write(dir / "scene.toml", "[[camera]]\n");
  write(dir / "w.lsl", kWave);
  std::string out;
  run(kLsrender + " " + dir.str("scene.toml") + " " + dir.str("w.lsl") + " --size 8x8 --frames 0-0 -o " +
          dir.str("v.gif"),
      &out);
  return out.find("without FFmpeg") == std::string::npos;
}

#define SKIP_WITHOUT_VIDEO()                                                           \
  do {                                                                                 \
    if (!have("ffprobe") || !have("ffmpeg")) GTEST_SKIP() << "ffmpeg/ffprobe missing"; \
    if (!video_built()) GTEST_SKIP() << "lsrender built without FFmpeg's libraries";   \
  } while (0)

// ffprobe's view of the first video stream, every frame decoded and counted.
std::map<std::string, std::string> probe(const fs::path& video) {
  std::string out;
  EXPECT_EQ(
      run("ffprobe -v error -select_streams v:0 -count_frames -show_entries "
          "stream=codec_name,width,height,pix_fmt,r_frame_rate,nb_read_frames,color_space,color_transfer,"
          "color_primaries,color_range -of default=nw=1 " +
              video.string(),
          &out),
      0)
      << out;
  std::map<std::string, std::string> values;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);)
    if (size_t eq = line.find('='); eq != std::string::npos) values[line.substr(0, eq)] = line.substr(eq + 1);
  return values;
}

// Frame `index` (0-based) of `video`, decoded by ffmpeg to 8-bit RGB; the BT.709 matrix and video
// range named explicitly, so the comparison does not rest on ffmpeg reading the tags.
void decode_frame(const fs::path& video, int index, const fs::path& png, bool yuv) {
  const std::string convert =
      yuv ? "scale=in_color_matrix=bt709:in_range=tv:out_range=pc:flags=accurate_rnd+full_chroma_int+bicubic,"
          : "";
  std::string out;
  ASSERT_EQ(run("ffmpeg -v error -y -i " + video.string() + " -vf 'select=eq(n\\," + std::to_string(index) +
                    ")," + convert + "format=rgb24' -frames:v 1 " + png.string(),
                &out),
            0)
      << out;
}

std::vector<float> rgb(const fs::path& p, int& width, int& height) {
  auto in = OIIO::ImageInput::open(p.string());
  EXPECT_TRUE(in) << p;
  if (!in) return {};
  width = in->spec().width;
  height = in->spec().height;
  std::vector<float> v(static_cast<size_t>(width) * height * 3);
  in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, v.data());
  return v;
}

double psnr(const fs::path& a, const fs::path& b) {
  int wa = 0, ha = 0, wb = 0, hb = 0;
  std::vector<float> x = rgb(a, wa, ha), y = rgb(b, wb, hb);
  EXPECT_EQ(wa, wb);
  EXPECT_EQ(ha, hb);
  if (x.size() != y.size() || x.empty()) return 0;
  double se = 0;
  for (size_t i = 0; i < x.size(); ++i) se += (x[i] - y[i]) * (x[i] - y[i]);
  const double mse = se / static_cast<double>(x.size());
  return mse > 0 ? 10 * std::log10(1 / mse) : 99;
}

struct Wave {
  TempDir dir;
  std::string base;
  explicit Wave(const std::string& name) : dir(name) {
    write(dir / "scene.toml", "[[camera]]\n");
    write(dir / "wave.lsl", kWave);
    base = kLsrender + " " + dir.str("scene.toml") + " " + dir.str("wave.lsl") + " ";
  }
};

// The documented thresholds (docs/animation.md): yuv420p at the default quality is >= 35 dB from
// the PNG of the same frame; a GIF's 256 colours per frame, on this gradient over the whole
// colour cube (its worst case), >= 25 dB.
void check_video(const std::string& extension, const char* codec, double fps, const char* rate,
                 double min_psnr) {
  Wave w("v" + extension);
  std::string out;
  const std::string video = w.dir.str("wave." + extension);
  // Frames 1-24: video frame k is frame 1 + k, at time (1 + k) / fps.
  ASSERT_EQ(run(w.base + "--size 64x48 --frames 1-24 --fps " + std::to_string(fps) + " -o " + video, &out), 0)
      << out;
  EXPECT_NE(out.find("lsrender: wrote " + video), std::string::npos) << out;
  EXPECT_EQ(out.find('\r'), std::string::npos) << "progress drawn without a terminal: " << out;
  std::map<std::string, std::string> p = probe(video);
  EXPECT_EQ(p["codec_name"], codec);
  EXPECT_EQ(p["width"], "64");
  EXPECT_EQ(p["height"], "48");
  EXPECT_EQ(p["nb_read_frames"], "24");
  if (rate) {
    EXPECT_EQ(p["r_frame_rate"], rate);
  }
  const bool yuv = extension != "gif";
  if (yuv) {
    EXPECT_EQ(p["pix_fmt"], "yuv420p");
    EXPECT_EQ(p["color_space"], "bt709");
    EXPECT_EQ(p["color_transfer"], "bt709");
    EXPECT_EQ(p["color_primaries"], "bt709");
    EXPECT_EQ(p["color_range"], "tv");
  }
  // Nothing else in the folder: the temporary file was renamed.
  int files = 0;
  for (const auto& e : fs::directory_iterator(w.dir.path)) files += e.path().filename().string()[0] == '.';
  EXPECT_EQ(files, 0);
  for (int k : {0, 9, 23}) {
    const std::string frame = std::to_string(1 + k);
    ASSERT_EQ(run(w.base + "-q --size 64x48 --fps " + std::to_string(fps) + " --frames " + frame + "-" +
                      frame + " -o " + w.dir.str("png_%d.png"),
                  &out),
              0)
        << out;
    decode_frame(video, k, w.dir / ("decoded_" + frame + ".png"), yuv);
    const double db = psnr(w.dir / ("decoded_" + frame + ".png"), w.dir / ("png_" + frame + ".png"));
    EXPECT_GE(db, min_psnr) << extension << " frame " << k;
    std::printf("%s frame %d: %.1f dB\n", extension.c_str(), k, db);
  }
}

TEST(Video, Mp4IsH264InYuv420pTaggedBt709) {
  SKIP_WITHOUT_VIDEO();
  check_video("mp4", "h264", 24, "24/1", 35);
}

TEST(Video, WebmIsVp9InYuv420pTaggedBt709) {
  SKIP_WITHOUT_VIDEO();
  check_video("webm", "vp9", 30, "30/1", 35);
}

TEST(Video, GifHoldsEveryFrameInAPalette) {
  SKIP_WITHOUT_VIDEO();
  check_video("gif", "gif", 25, nullptr, 25);
}

TEST(Video, QualityTradesSizeForFidelity) {
  SKIP_WITHOUT_VIDEO();
  Wave w("quality");
  std::string out;
  for (const char* q : {"10", "95"})
    ASSERT_EQ(run(w.base + "-q --size 64x48 --frames 0-11 --quality " + q + " -o " +
                      w.dir.str(std::string("q") + q + ".mp4"),
                  &out),
              0)
        << out;
  EXPECT_LT(fs::file_size(w.dir / "q10.mp4"), fs::file_size(w.dir / "q95.mp4"));
}

TEST(Video, QuiltVideoCarriesTheQuiltName) {
  SKIP_WITHOUT_VIDEO();
  Wave w("quilt");
  std::string out;
  ASSERT_EQ(run(w.base + "--size 32x24 --quilt 2x2 --frames 0-3 -o " + w.dir.str("q.mp4"), &out), 0) << out;
  const fs::path named = w.dir / "q_qs2x2a1.333.mp4";
  ASSERT_TRUE(fs::exists(named)) << out;
  EXPECT_NE(out.find("wrote " + named.string()), std::string::npos) << out;
  std::map<std::string, std::string> p = probe(named);
  EXPECT_EQ(p["width"], "64");
  EXPECT_EQ(p["height"], "48");
  EXPECT_EQ(p["nb_read_frames"], "4");
}

TEST(Video, RefusedCombinationsWriteNothing) {
  Wave w("refused");
  std::string out;
  const bool built = video_built();
  for (const std::string& bad :
       {std::string("--frames 0-3 --shard 0/2 -o v.mp4"), std::string("-o v.mp4"),
        std::string("--frames 0-3 -o v%04d.mp4"), std::string("--size 33x32 --frames 0-3 -o v.webm"),
        std::string("--frames 0-3 --quality 101 -o v.mp4"), std::string("--quality 50 -o v.png"),
        std::string("--frames 0-3 --depth 16 -o v.mp4"), std::string("--frames 0-3 --overwrite -o v.gif"),
        std::string("--frames 0-200000 -o v.mp4"), std::string("--frames 0-3 -o missing/v.mp4")}) {
    std::string args = bad;
    const size_t o = args.rfind("-o ");
    args = args.substr(0, o + 3) + w.dir.str(args.substr(o + 3));
    EXPECT_EQ(run(w.base + args, &out), 2) << bad << ": " << out;
    EXPECT_NE(out.find("error"), std::string::npos) << bad << ": " << out;
    if (!built && bad.find("--shard") != std::string::npos) {
      EXPECT_NE(out.find("without FFmpeg"), std::string::npos);
    }
  }
  if (built) {
    ASSERT_EQ(run(w.base + "--frames 0-3 --shard 0/2 -o " + w.dir.str("v.mp4"), &out), 2);
    EXPECT_NE(out.find("collect.sh"), std::string::npos) << out;
    // A folder where the video would go: R0203 or R0201, and nothing written beside it.
    fs::create_directories(w.dir / "taken.mp4");
    EXPECT_EQ(run(w.base + "--frames 0-3 -o " + w.dir.str("taken.mp4"), &out), 2) << out;
    EXPECT_TRUE(out.find("R0201") != std::string::npos || out.find("R0203") != std::string::npos) << out;
  }
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(w.dir.path)) left.push_back(e.path().filename().string());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (built ? std::vector<std::string>{"scene.toml", "taken.mp4", "wave.lsl"}
                         : std::vector<std::string>{"scene.toml", "wave.lsl"}));
}

// A build without FFmpeg (none installed, or -DLIGHTSHOP_WITH_VIDEO=OFF) refuses every video
// output, a quilt video too, before anything renders: exit status 2, the reason and what to do
// instead, and nothing written.
TEST(Video, RefusedWithoutFfmpeg) {
  if (video_built()) GTEST_SKIP() << "lsrender encodes video";
  Wave w("novideo");
  for (const std::string& output :
       {std::string("--frames 0-3 -o v.mp4"), std::string("--frames 0-3 -o v.webm"),
        std::string("--frames 0-3 -o v.gif"), std::string("-o v.mp4"),
        std::string("--quilt 2x2 --frames 0-1 -o q.mp4")}) {
    std::string args = output;
    const size_t o = args.rfind("-o ");
    args = args.substr(0, o + 3) + w.dir.str(args.substr(o + 3));
    std::string out;
    EXPECT_EQ(run(w.base + "--size 16x16 " + args, &out), 2) << output << ": " << out;
    EXPECT_NE(out.find("lsrender: error: this build of LightShop has no video output: it was built without "
                       "FFmpeg's libraries"),
              std::string::npos)
        << output << ": " << out;
    EXPECT_NE(out.find("-o 'frames/%04d.png'"), std::string::npos) << out;
  }
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(w.dir.path)) left.push_back(e.path().filename().string());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"scene.toml", "wave.lsl"}));
}

// Progress is drawn on a terminal only (`script` gives the run one) and never with -q.
TEST(Video, ProgressOnATerminalOnly) {
  SKIP_WITHOUT_VIDEO();
  if (!have("script")) GTEST_SKIP() << "script (util-linux) missing";
  Wave w("progress");
  std::string out;
  auto on_terminal = [&](const std::string& args) {
    return run("script -qec " + lightshop::test_support::shell_quote(w.base + args) + " /dev/null", &out);
  };
  ASSERT_EQ(on_terminal("--size 16x16 --frames 0-5 -o " + w.dir.str("t.gif")), 0) << out;
  EXPECT_NE(out.find("\rlsrender: encoding "), std::string::npos) << out;
  EXPECT_NE(out.find("frame 6/6"), std::string::npos) << out;
  EXPECT_NE(out.find("wrote "), std::string::npos) << out;
  ASSERT_EQ(on_terminal("-q --size 16x16 --frames 0-5 -o " + w.dir.str("t.gif")), 0) << out;
  EXPECT_EQ(out.find("lsrender"), std::string::npos) << out;
  // lsfield's pack, through the same reporter.
  ASSERT_EQ(run(kLsfield + " synth plane --views 3x3 --size 16x16 -o " + w.dir.str("p.lsf"), &out), 0) << out;
  EXPECT_NE(out.find("lsfield: wrote " + w.dir.str("p.lsf")), std::string::npos) << out;
  EXPECT_EQ(out.find('\r'), std::string::npos) << out;
  ASSERT_EQ(run("script -qec " +
                    lightshop::test_support::shell_quote(kLsfield + " pack " + w.dir.str("p.lsf") +
                                                         " --encoding bc1 -o " + w.dir.str("p1.lsf")) +
                    " /dev/null",
                &out),
            0)
      << out;
  EXPECT_NE(out.find("\rlsfield: packing "), std::string::npos) << out;
  EXPECT_NE(out.find("lsfield: wrote "), std::string::npos) << out;
  ASSERT_EQ(run(kLsfield + " pack -q " + w.dir.str("p.lsf") + " -o " + w.dir.str("p2.lsf"), &out), 0) << out;
  EXPECT_EQ(out, "");
}

// A light field whose cameras span u, v in [-0.5, 0.5] on z = 0, sampled through a pinhole camera
// at the origin focused at 1: a sweep stays on that plane up to 2·atan(0.5 / 1) = 53.13°.
struct OnPlane {
  TempDir dir;
  std::string base;
  OnPlane(const std::string& name, const std::string& position) : dir(name) {
    std::string out;
    EXPECT_EQ(run(kLsfield + " -q synth plane --views 3x3 --size 16x16 -o " + dir.str("plane.lsf"), &out), 0)
        << out;
    write(dir / "scene.toml",
          "[[camera]]\nposition = " + position +
              "\nlower_left = [-1.0, -1.0, -1.0]\nright = [2.0, 0.0, 0.0]\nup = [0.0, 2.0, 0.0]\n"
              "focal_distance = 1.0\n\n[[lightfield]]\nname = \"plane\"\npath = \"plane.lsf\"\n");
    write(dir / "s.lsl",
          "LtColor main(LtVec2 p) { return LiSampleLF(plane, LiGetRay(0, p, LtVec2(0.5, 0.5))); }\n");
    base = kLsrender + " " + dir.str("scene.toml") + " " + dir.str("s.lsl") + " --size 8x8 --quilt 3x1 ";
  }
};

TEST(QuiltViewCone, FitFollowsTheCameraPlane) {
  OnPlane s("fit", "[0.0, 0.0, 0.0]");
  std::string out;
  ASSERT_EQ(run(s.base + "--viewcone fit -o " + s.dir.str("q.png"), &out), 0) << out;
  EXPECT_NE(out.find("--viewcone fit: 53.13°"), std::string::npos) << out;
  EXPECT_NE(out.find("light field `plane`"), std::string::npos) << out;
  EXPECT_EQ(out.find("warning"), std::string::npos) << out;
  // The quilt's own record of its cameras: u from -0.5 to 0.5, the light field's plane.
  auto in = OIIO::ImageInput::open(s.dir.str("q_qs3x1a1.png"));
  ASSERT_TRUE(in);
  const std::string geometry = in->spec().get_string_attribute("LightShop:QuiltGeometry");
  EXPECT_NE(geometry.find("uv_min=-0.5,0"), std::string::npos) << geometry;
  EXPECT_NE(geometry.find("uv_max=0.5,0"), std::string::npos) << geometry;
  // The default 35° fits: no warning.
  ASSERT_EQ(run(s.base + "-o " + s.dir.str("d.png"), &out), 0) << out;
  EXPECT_EQ(out.find("warning"), std::string::npos) << out;
  // 60° does not, and the warning says what does.
  ASSERT_EQ(run(s.base + "--viewcone 60 -o " + s.dir.str("w.png"), &out), 0) << out;
  EXPECT_NE(out.find("warning[R0108]"), std::string::npos) << out;
  EXPECT_NE(out.find("--viewcone 53.13"), std::string::npos) << out;
}

TEST(QuiltViewCone, OffCentreCameraWarnsAtTheDefault) {
  // 0.25 from the plane's edge: 2·atan(0.25) = 28.07°, narrower than the default 35°.
  OnPlane s("offcentre", "[0.25, 0.0, 0.0]");
  std::string out;
  ASSERT_EQ(run(s.base + "-o " + s.dir.str("q.png"), &out), 0) << out;
  EXPECT_NE(out.find("warning[R0108]: the quilt's 35° view cone"), std::string::npos) << out;
  EXPECT_NE(out.find("--viewcone 28.07"), std::string::npos) << out;
}

TEST(QuiltViewCone, FitNeedsACameraOnAPlane) {
  OnPlane s("offplane", "[0.0, 0.0, 2.0]");
  std::string out;
  EXPECT_EQ(run(s.base + "--viewcone fit -o " + s.dir.str("q.png"), &out), 2) << out;
  EXPECT_NE(out.find("error[R0108]"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(s.dir / "q_qs3x1a1.png"));
  // Without fit, a camera off every plane is no reason to warn.
  ASSERT_EQ(run(s.base + "-o " + s.dir.str("q.png"), &out), 0) << out;
  EXPECT_EQ(out.find("warning"), std::string::npos) << out;
  EXPECT_EQ(run(kLsrender + " " + s.dir.str("scene.toml") + " " + s.dir.str("s.lsl") + " --viewcone fit -o " +
                    s.dir.str("x.png"),
                &out),
            2)
      << out;
  EXPECT_NE(out.find("--viewcone applies to --quilt and --display only"), std::string::npos) << out;
}

}  // namespace
