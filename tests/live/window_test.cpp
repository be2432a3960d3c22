// The live window under Xvfb, driven with real X input (xdotool) and read through its probe
// (LIGHTSHOP_LIVE_PROBE: the window's pixels and state on request). One window serves the steps
// in order; the X server and the window end with the test, also when it fails. The window's
// pictures in docs/live.md are the ones saved here (scripts/live-screenshots.sh copies them).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "../runtime/processes.h"
#include "two_cameras.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wshadow"
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#include <stb/stb_image.h>
#pragma GCC diagnostic pop

namespace fs = std::filesystem;
using nlohmann::json;
using namespace std::chrono_literals;

namespace {

struct Png {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  const unsigned char* at(int x, int y) const { return &rgb[(static_cast<size_t>(y) * width + x) * 3]; }
};

Png read_png(const fs::path& path) {
  Png png;
  int channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &png.width, &png.height, &channels, 3);
  if (!data) return png;
  png.rgb.assign(data, data + static_cast<size_t>(png.width) * png.height * 3);
  stbi_image_free(data);
  return png;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
void write_text(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

// Largest channel difference over two images of the same size (256 when the sizes differ).
int max_difference(const Png& a, const Png& b) {
  if (a.width != b.width || a.height != b.height || a.rgb.empty()) return 256;
  int worst = 0;
  for (size_t i = 0; i < a.rgb.size(); ++i) worst = std::max(worst, std::abs(int(a.rgb[i]) - int(b.rgb[i])));
  return worst;
}

fs::path shots_dir() {
  return fs::path(LIVE_SHOTS_DIR);
}

class LiveWindow {
 public:
  LiveWindow(const fs::path& dir, const fs::path& scene, const fs::path& shader, const std::string& size)
      : dir_(dir), probe_(dir / "probe") {
    fs::create_directories(probe_);
    fs::create_directories(dir / "captures");
    if (!display_.ok()) return;
    process_ = std::make_unique<lightshop::test::ChildProcess>(
        std::vector<std::string>{LSRENDER_PATH, "--watch", scene.string(), shader.string(), "--size", size,
                                 "--captures", (dir / "captures").string()},
        std::vector<std::string>{"DISPLAY=" + display_.display(), "LIGHTSHOP_LIVE_PROBE=" + probe_.string(),
                                 "MESA_SHADER_CACHE_DISABLE=true"},
        (dir / "log.txt").string());
  }
  bool ok() const { return display_.ok() && process_; }
  std::string log() const { return read_text(dir_ / "log.txt"); }

  // The window's state after its next frame (the window's pixels in window.png).
  json ask() {
    const std::string token = std::to_string(++token_);
    write_text(probe_ / "request.tmp", token + "\n");
    fs::rename(probe_ / "request.tmp", probe_ / "request");
    for (int i = 0; i < 600 && process_->running(); ++i) {
      std::this_thread::sleep_for(50ms);
      std::error_code ec;
      if (!fs::exists(probe_ / "state.json", ec)) continue;
      json j = json::parse(read_text(probe_ / "state.json"), nullptr, false);
      if (!j.is_discarded() && j.value("token", "") == token) return j;
    }
    return json();
  }
  // Asks until `condition(state)` holds (or about `seconds` pass: a bound that only ends a hang,
  // never a verdict on speed); the last state.
  template <class Condition>
  json wait(Condition condition, double seconds = 60) {
    auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    json j;
    do {
      j = ask();
      if (j.is_null() || condition(j)) return j;
      std::this_thread::sleep_for(50ms);
    } while (std::chrono::steady_clock::now() < end);
    return j;
  }
  Png window() const { return read_png(probe_ / "window.png"); }
  void keep(const std::string& name) const {
    fs::create_directories(shots_dir());
    fs::copy_file(probe_ / "window.png", shots_dir() / name, fs::copy_options::overwrite_existing);
  }
  int xdotool(const std::string& args) const {
    return std::system(("DISPLAY=" + display_.display() + " xdotool " + args + " >/dev/null 2>&1").c_str());
  }
  // Screen position of a point of a widget rectangle (fractions of its size).
  std::pair<int, int> point(const json& state, const std::string& rect, double fx = 0.5,
                            double fy = 0.5) const {
    if (rect != "view" && !state["rects"].contains(rect)) {
      ADD_FAILURE() << "the window has no widget `" << rect << "`";
      return {0, 0};
    }
    const json& r = rect == "view" ? state["view"] : state["rects"][rect];
    const int wx = state["window"][0], wy = state["window"][1];
    return {wx + static_cast<int>(r[0].get<double>() + (r[2].get<double>() - r[0].get<double>()) * fx),
            wy + static_cast<int>(r[1].get<double>() + (r[3].get<double>() - r[1].get<double>()) * fy)};
  }
  void move(std::pair<int, int> p) const {
    xdotool("mousemove " + std::to_string(p.first) + " " + std::to_string(p.second));
  }
  // A drag with button `button` from `a` to `b` in small steps (as a hand moves).
  void drag(std::pair<int, int> a, std::pair<int, int> b, int button) const {
    move(a);
    xdotool("mousedown " + std::to_string(button));
    for (int i = 1; i <= 8; ++i) {
      move({a.first + (b.first - a.first) * i / 8, a.second + (b.second - a.second) * i / 8});
      std::this_thread::sleep_for(30ms);
    }
    xdotool("mouseup " + std::to_string(button));
  }

 private:
  fs::path dir_, probe_;
  lightshop::test::VirtualDisplay display_;
  std::unique_ptr<lightshop::test::ChildProcess> process_;
  int token_ = 0;
};

// The centre pixel of the view (the frame is fitted there, centred).
std::array<int, 3> view_centre(const LiveWindow& w, const json& state) {
  Png png = w.window();
  if (png.rgb.empty()) return {-1, -1, -1};
  const int x = (state["view"][0].get<int>() + state["view"][2].get<int>()) / 2;
  const int y = (state["view"][1].get<int>() + state["view"][3].get<int>()) / 2;
  const unsigned char* p = png.at(x, y);
  return {p[0], p[1], p[2]};
}

// The middle of the view: the frame there, clear of the HUD (top left) and the stale border.
Png crop_view(const Png& png, const json& state) {
  Png out;
  const int vx0 = state["view"][0], vy0 = state["view"][1], vx1 = state["view"][2], vy1 = state["view"][3];
  const int x0 = vx0 + (vx1 - vx0) * 3 / 10, x1 = vx0 + (vx1 - vx0) * 7 / 10;
  const int y0 = vy0 + (vy1 - vy0) * 3 / 10, y1 = vy0 + (vy1 - vy0) * 7 / 10;
  out.width = x1 - x0;
  out.height = y1 - y0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) out.rgb.insert(out.rgb.end(), png.at(x, y), png.at(x, y) + 3);
  return out;
}

int run(const std::string& command) {
  return std::system(("MESA_SHADER_CACHE_DISABLE=true " + command + " >/dev/null 2>&1").c_str());
}

const std::string kScene =
    "# the window test's scene: two cameras, no light fields\n" + live_test::kTwoCameras;

// Red: the gain slider; green: the view direction (moves with the camera); blue: the K key.
constexpr const char* kShader =
    R"(uniform LtFloat gain = 0.25 [[ float min = 0, float max = 1, string label = "gain" ]];
uniform LtColor tint = LtVec4(1, 1, 1, 1);

LtColor main(LtVec2 currentPixel)
{
  LtRay ray = LiGetRay(0, currentPixel, LtVec2(0, 0));
  LtFloat key = LiKeyDown(LI_KEY_K) ? 1.0 : 0.0;
  return LtVec4(gain * tint.r, 0.5 + 0.5 * ray.dir.x, key, 1);
}
)";

bool has_tools() {
  return std::system("command -v Xvfb >/dev/null && command -v xdotool >/dev/null") == 0;
}

}  // namespace

TEST(LiveWindow, EditTweakNavigateCapture) {
  if (!has_tools()) GTEST_SKIP() << "Xvfb or xdotool is not installed";
  fs::path dir = fs::temp_directory_path() / ("live-window-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_text(dir / "scene.toml", kScene);
  write_text(dir / "s.lsl", kShader);
  LiveWindow w(dir, dir / "scene.toml", dir / "s.lsl", "96x96");
  ASSERT_TRUE(w.ok()) << "Xvfb did not start";

  json s = w.wait(
      [](const json& j) {
        return j["ready"] && j["draws"].get<int>() >= 1 && j["scale"] == 1.0 &&
               j["rects"].contains("param:gain");
      },
      90);
  ASSERT_FALSE(s.is_null()) << "the window did not answer; log: " << w.log();
  ASSERT_TRUE(s["ready"]) << w.log();
  auto start = view_centre(w, s);
  EXPECT_NEAR(start[0], 137, 2) << "gain 0.25 in sRGB";
  EXPECT_NEAR(start[1], 188, 2) << "the centre ray looks along -z: 0.5";
  EXPECT_EQ(start[2], 0);

  {
    SCOPED_TRACE("dragging the slider to the right raises gain and the red channel");
    w.drag(w.point(s, "param:gain", 0.3), w.point(s, "param:gain", 0.8), 1);
    s = w.wait(
        [](const json& j) { return j["parameters"]["gain"][0].get<double>() > 0.5 && j["scale"] == 1.0; });
    EXPECT_GT(s["parameters"]["gain"][0].get<double>(), 0.5);
    EXPECT_GT(view_centre(w, s)[0], start[0] + 40);
  }
  {
    SCOPED_TRACE("a right drag in the view orbits the camera");
    auto before = view_centre(w, s);
    auto c = w.point(s, "view");
    w.drag(c, {c.first + 120, c.second}, 3);
    s = w.wait(
        [&](const json& j) { return j["scale"] == 1.0 && std::abs(view_centre(w, j)[1] - before[1]) > 10; },
        60);
    EXPECT_GT(std::abs(view_centre(w, s)[1] - before[1]), 10) << "the view did not change";
    EXPECT_NE(s["command"].get<std::string>().find("main.eye="), std::string::npos);
  }
  {
    SCOPED_TRACE("a key held over the view reaches LiKeyDown");
    w.move(w.point(s, "view"));
    w.xdotool("click 1");
    w.xdotool("keydown k");
    s = w.wait([&](const json& j) { return view_centre(w, j)[2] > 200; }, 60);
    EXPECT_GT(view_centre(w, s)[2], 200);
    EXPECT_TRUE(s["keys"][75 / 32].get<uint32_t>() >> (75 % 32) & 1u);
    w.xdotool("keyup k");
    s = w.wait([&](const json& j) { return view_centre(w, j)[2] == 0 && j["scale"] == 1.0; }, 60);
    EXPECT_EQ(view_centre(w, s)[2], 0);
  }
  w.keep("live-window.png");
  {
    SCOPED_TRACE("an idle window looks at its files but draws and presents nothing new");
    // However busy the machine: look again (each look is a probe's frame) until the loop has run
    // five frames, or a minute shows that it stopped.
    const json a = w.ask();
    json b;
    int looks = 0, frames = 0;
    do {
      std::this_thread::sleep_for(std::chrono::milliseconds(1500));
      b = w.ask();
      ++looks;
      frames = b.is_null() ? 0 : b["frames"].get<int>() - a["frames"].get<int>();
    } while (!b.is_null() && frames < 5 && looks < 40);
    ASSERT_FALSE(b.is_null());
    const int presents = b["presents"].get<int>() - a["presents"].get<int>();
    EXPECT_GE(frames, 5) << "the loop stopped";
    // The probes' frames, and the one whose HUD turns to "idle".
    EXPECT_LE(presents, looks + 2) << "idle frames were presented (" << presents << " of " << frames << ")";
  }
  const int generation = s["generation"];
  const int previews = s["previews"];
  {
    SCOPED_TRACE("typing an error in the editor shows it and keeps the last frame");
    Png before = crop_view(w.window(), s);
    w.move(w.point(s, "editor:shader", 0.5, 0.9));
    w.xdotool("click 1");
    w.xdotool("key ctrl+End");
    // Every prefix of what is typed is an error (a leading space alone would be a valid program,
    // which a loaded machine's debounce may build between two keys).
    w.xdotool("type --delay 30 'oops'");
    s = w.wait([](const json& j) { return j["stale"] && !j["problems"].empty(); }, 60);
    ASSERT_TRUE(s["stale"]) << s.dump(1);
    EXPECT_EQ(s["problems"][0]["document"], "shader");
    EXPECT_EQ(s["problems"][0]["line"], 10);
    EXPECT_EQ(s["generation"], generation);
    EXPECT_EQ(s["previews"], previews) << "a program with errors was previewed";
    EXPECT_LE(max_difference(before, crop_view(w.window(), s)), 0) << "the last good frame changed";
    w.move(w.point(s, "editor:shader", 0.2, 0.9));  // off the text: the tooltip would hide it
    s = w.ask();
    w.keep("live-error.png");
  }
  {
    SCOPED_TRACE("fixing it renders again");
    for (int i = 0; i < 4; ++i) {
      w.xdotool("key BackSpace");
      w.ask();  // a frame between the taps, as between a hand's
    }
    // The build comes first, its picture from the renderer's thread after it.
    s = w.wait(
        [&](const json& j) {
          return !j["stale"] && j["generation"].get<int>() > generation && !j["showing_preview"];
        },
        60);
    EXPECT_FALSE(s["stale"]);
    EXPECT_GT(s["generation"].get<int>(), generation);
    EXPECT_TRUE(s["problems"].empty()) << s["problems"].dump();
    EXPECT_GT(s["previews"].get<int>(), previews) << "the fixed program was not previewed first";
    EXPECT_FALSE(s["showing_preview"]) << "the preview stayed after the GL frame";
  }
  {
    SCOPED_TRACE("Ctrl+click in the view traces that pixel into the Trace tab");
    // The 96 × 96 frame is fitted into the view and centred: click the middle of output pixel
    // (20, 70), counted from the lower-left, away from the centre so that a pixel mixed up with
    // its mirror or its neighbour shows.
    const int vx0 = s["view"][0], vy0 = s["view"][1], vx1 = s["view"][2], vy1 = s["view"][3];
    const double scale = std::min((vx1 - vx0) / 96.0, (vy1 - vy0) / 96.0);
    const double ox = vx0 + (vx1 - vx0 - 96 * scale) / 2, oy = vy0 + (vy1 - vy0 - 96 * scale) / 2;
    ASSERT_GE(scale, 3) << "the view is too small to click one pixel";
    const int cx = static_cast<int>(ox + 20.5 * scale), cy = static_cast<int>(oy + (95 - 70 + 0.5) * scale);
    const int wx = s["window"][0], wy = s["window"][1];
    // Yellow (the marker's colour) near the point, in the window's pixels.
    auto yellow_near = [&](const Png& png) {
      int count = 0;
      const int r = static_cast<int>(scale) + 8;
      for (int y = std::max(0, cy - r); y <= std::min(png.height - 1, cy + r); ++y)
        for (int x = std::max(0, cx - r); x <= std::min(png.width - 1, cx + r); ++x) {
          const unsigned char* p = png.at(x, y);
          count +=
              p[0] > 245 && std::abs(p[1] - 220) <= 10 && std::abs(p[2] - 90) <= 10;  // the frame's blue is 0
        }
      return count;
    };
    EXPECT_EQ(yellow_near(w.window()), 0) << "a marker before any click";
    w.move({wx + cx, wy + cy});
    w.xdotool("keydown ctrl");
    w.ask();  // a frame with Ctrl down before the click
    w.xdotool("click 1");
    w.ask();
    w.xdotool("keyup ctrl");
    s = w.wait([](const json& j) { return !j["trace"].get<std::string>().empty(); }, 60);
    const std::string trace = s["trace"];
    EXPECT_EQ(trace.rfind("pixel (20, 70) from the lower-left", 0), 0u) << trace;
    EXPECT_NE(trace.find("currentPixel = (20.5, 70.5)"), std::string::npos) << trace;
    EXPECT_NE(trace.find("s.lsl:6"), std::string::npos) << trace;  // the ray, with its value
    EXPECT_NE(trace.find("LiGetRay(0, ...) = ray("), std::string::npos) << trace;
    EXPECT_NE(trace.find("s.lsl:7"), std::string::npos) << trace;
    EXPECT_NE(trace.find("key = 0"), std::string::npos) << trace;
    EXPECT_EQ(s["message"], "traced pixel (20, 70) from the lower-left");
    EXPECT_TRUE(s["rects"].contains("text:trace"));
    // The traced colour is the one on screen at the click (the window shows it in sRGB): the
    // gain as dragged and the ray of the camera as orbited.
    const size_t at = trace.find("\nresult = (");
    ASSERT_NE(at, std::string::npos) << trace;
    float r = -1, g = -1, b = -1, a = -1;
    ASSERT_EQ(std::sscanf(trace.c_str() + at, "\nresult = (%f, %f, %f, %f)", &r, &g, &b, &a), 4) << trace;
    auto srgb = [](float c) {
      c = std::clamp(c, 0.0f, 1.0f);
      return 255 * (c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1 / 2.4f) - 0.055f);
    };
    const Png png = w.window();
    ASSERT_FALSE(png.rgb.empty());
    const unsigned char* shown = png.at(cx, cy);
    EXPECT_NEAR(shown[0], srgb(r), 2) << trace;
    EXPECT_NEAR(shown[1], srgb(g), 2) << trace;
    EXPECT_NEAR(shown[2], srgb(b), 2) << trace;
    EXPECT_GT(yellow_near(png), 8) << "no marker around the traced pixel";
    w.keep("live-trace.png");
    // Back to the parameters for the steps below.
    w.move(w.point(s, "tab:parameters"));
    w.xdotool("click 1");
    s = w.ask();
  }
  std::string command;
  fs::path capture;
  {
    SCOPED_TRACE("F12 writes a screenshot equal to a headless lsrender of the same state");
    w.xdotool("key F12");
    s = w.wait([](const json& j) { return !j["last_capture"].get<std::string>().empty(); }, 60);
    capture = s["last_capture"].get<std::string>();
    ASSERT_TRUE(fs::exists(capture)) << s.dump(1);
    command = s["command"];
    ASSERT_EQ(command.substr(0, 9), "lsrender ");
    const std::string out = " -o OUT.png";
    ASSERT_EQ(command.substr(command.size() - out.size()), out);
    std::string headless = std::string(LSRENDER_PATH) + command.substr(8, command.size() - 8 - out.size()) +
                           " -o " + (dir / "headless.png").string();
    ASSERT_EQ(run(headless), 0) << headless;
    Png a = read_png(capture), b = read_png(dir / "headless.png");
    EXPECT_EQ(a.width, 96);
    EXPECT_LE(max_difference(a, b), 1) << headless;
  }
  {
    SCOPED_TRACE("save parameters writes [uniforms]: the scene alone renders the same as --set did");
    const double gain = s["parameters"]["gain"][0];
    w.move(w.point(s, "button:save-parameters"));
    w.xdotool("click 1");
    s = w.wait(
        [](const json& j) {
          return j["message"].get<std::string>().find("parameters saved") != std::string::npos;
        },
        60);
    std::string scene = read_text(dir / "scene.toml");
    EXPECT_NE(scene.find("[uniforms]\ngain = "), std::string::npos) << scene;
    EXPECT_NE(scene.find("# the window test's scene"), std::string::npos);
    // The camera as moved in the window, with no uniform --set: the values come from the file.
    std::string cameras;
    std::istringstream words(command);
    for (std::string word, last; words >> word; last = word)
      if (last == "--set" && word.find('.') != std::string::npos && word.find('=') > word.find('.'))
        cameras += " --set " + word;
    std::string headless = std::string(LSRENDER_PATH) + " " + (dir / "scene.toml").string() + " " +
                           (dir / "s.lsl").string() + " --size 96x96" + cameras + " -o " +
                           (dir / "saved.png").string();
    ASSERT_EQ(run(headless), 0) << headless;
    EXPECT_LE(max_difference(read_png(capture), read_png(dir / "saved.png")), 1) << headless << "\n" << scene;
    (void)gain;
  }
  fs::remove_all(dir);
}

// The picture of the window for docs/live.md: the paper's toy scene (Figure 2's program).
TEST(LiveWindow, ToySceneScreenshot) {
  if (!has_tools()) GTEST_SKIP() << "Xvfb or xdotool is not installed";
  fs::path toy = fs::path(EXAMPLES_BUILD_DIR) / "toy";
  if (!fs::exists(toy / "data" / "statue.lsf")) GTEST_SKIP() << "the toy example's data is not prepared";
  fs::path dir = fs::temp_directory_path() / ("live-toy-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  LiveWindow w(dir, toy / "scene.toml", toy / "toy.lsl", "512x512");
  ASSERT_TRUE(w.ok());
  // The panels of a frame are laid out before that frame's build: the picture is taken once the
  // parameter of the program's `tint` is there, a frame later, tab labels and HUD included.
  json s = w.wait(
      [](const json& j) {
        return j["ready"] && j["draws"].get<int>() >= 1 && j["scale"] == 1.0 &&
               j["rects"].contains("param:tint");
      },
      90);
  ASSERT_TRUE(!s.is_null() && s["ready"]) << w.log();
  EXPECT_TRUE(s["rects"].contains("param:tint")) << "the program's parameter has no control";
  s = w.ask();
  EXPECT_TRUE(s["problems"].empty()) << s["problems"].dump();
  auto c = view_centre(w, s);
  EXPECT_GT(c[0] + c[1] + c[2], 60) << "the toy scene is not black at the centre";
  w.keep("live-toy.png");
  fs::remove_all(dir);
}

// Typing as people type: bursts of keys 8 ms apart (faster than the window draws), Return and
// BackSpace inside them, a hold, and twenty edits in a row, valid and invalid, each valid one
// drawn by GL and each invalid one shown. LIVE_TEST_LOAD=N runs N CPU-bound processes beside it
// (the live.window_typing_busy entry), where the keys used to be lost.
TEST(LiveWindow, TypingLikePeople) {
  if (!has_tools()) GTEST_SKIP() << "Xvfb or xdotool is not installed";
  std::vector<std::unique_ptr<lightshop::test::ChildProcess>> load;
  if (const char* n = std::getenv("LIVE_TEST_LOAD"))
    for (int i = 0; i < std::atoi(n); ++i)
      load.push_back(std::make_unique<lightshop::test::ChildProcess>(
          std::vector<std::string>{"sh", "-c", "while :; do :; done"}));
  fs::path dir = fs::temp_directory_path() / ("live-typing-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_text(dir / "scene.toml", kScene);
  write_text(dir / "s.lsl", kShader);
  LiveWindow w(dir, dir / "scene.toml", dir / "s.lsl", "256x256");
  ASSERT_TRUE(w.ok()) << "Xvfb did not start";
  json s = w.wait([](const json& j) { return j["ready"] && j["draws"].get<int>() >= 1; }, 90);
  ASSERT_FALSE(s.is_null()) << w.log();
  w.move(w.point(s, "editor:shader", 0.5, 0.9));
  w.xdotool("click 1");
  w.xdotool("key ctrl+End");
  std::string intended = kShader;
  // 8 ms a key, with Return pressed between the lines as a keyboard sends it (`xdotool type`
  // sends a newline as Linefeed, a key no keyboard has, and takes the rest of its command line as
  // text, so each line and each Return is a run of its own, started right after the last).
  auto type = [&](const std::string& text) {
    size_t from = 0;
    for (size_t nl = text.find('\n'); from <= text.size(); nl = text.find('\n', from)) {
      const std::string line = text.substr(from, nl == std::string::npos ? std::string::npos : nl - from);
      if (!line.empty()) w.xdotool("type --delay 8 '" + line + "'");
      if (nl == std::string::npos) break;
      w.xdotool("key Return");
      from = nl + 1;
    }
  };
  auto saved = [&]() {
    w.xdotool("key ctrl+s");
    w.wait([&](const json&) { return read_text(dir / "s.lsl") == intended; }, 60);
    return read_text(dir / "s.lsl");
  };
  {
    SCOPED_TRACE("eight lines typed 8 ms a key, Return included, arrive as eight lines");
    std::string typed;
    for (int i = 0; i < 8; ++i) typed += "uniform LtFloat k" + std::to_string(i) + " = 0.1;\n";
    type(typed);
    intended += typed;
    EXPECT_EQ(saved(), intended);
  }
  {
    SCOPED_TRACE("a thousand keys in bursts: twenty lines of 49 characters and Return, capitals included");
    std::string typed;
    for (int i = 0; i < 20; ++i) {
      std::string line = "// burst " + std::to_string(10 + i) + " ";
      while (line.size() < 49) line += "The Quick Brown Fox 123 ";
      typed += line.substr(0, 49) + "\n";
    }
    type(typed);
    intended += typed;
    EXPECT_EQ(saved(), intended);
  }
  {
    SCOPED_TRACE("three BackSpaces 12 ms apart delete three characters; two short holds two");
    w.xdotool("key --delay 12 BackSpace BackSpace BackSpace");
    intended.resize(intended.size() - 3);
    w.xdotool("keydown BackSpace sleep 0.15 keyup BackSpace keydown BackSpace sleep 0.15 keyup BackSpace");
    intended.resize(intended.size() - 2);
    EXPECT_EQ(saved(), intended);
    type("0.1;\n");
    intended += "0.1;\n";
    EXPECT_EQ(saved(), intended);
  }
  {
    SCOPED_TRACE("twenty edits in a row: each valid one is drawn, each invalid one shown");
    int drawn = 0, shown = 0;
    for (int i = 0; i < 20; ++i) {
      const json before = w.ask();
      const int generation = before["generation"];
      if (i % 4 == 3) {
        w.xdotool("type --delay 8 'oops'");
        s = w.wait([](const json& j) { return j["stale"] && !j["problems"].empty(); }, 60);
        shown += !s.is_null() && s["stale"] ? 1 : 0;
        w.xdotool("key --delay 8 BackSpace BackSpace BackSpace BackSpace");
        s = w.wait([&](const json& j) { return !j["stale"]; }, 60);
        EXPECT_TRUE(!s.is_null() && !s["stale"]) << "edit " << i << ": the fix did not build";
        continue;
      }
      const std::string line = "uniform LtFloat e" + std::to_string(i) + " = 0.5;\n";
      type(line);
      intended += line;
      s = w.wait(
          [&](const json& j) {
            return j["generation"].get<int>() > generation && j["picture_generation"] == j["generation"] &&
                   j["picture_complete"] && !j["stale"];
          },
          60);
      const bool ok = !s.is_null() && s["picture_generation"] == s["generation"] &&
                      s["generation"].get<int>() > generation;
      drawn += ok ? 1 : 0;
      EXPECT_TRUE(ok) << "edit " << i << " was not drawn: " << s.dump(1);
      EXPECT_TRUE(s["problems"].empty()) << s["problems"].dump();
    }
    EXPECT_EQ(drawn, 15);
    EXPECT_EQ(shown, 5);
    EXPECT_EQ(saved(), intended);
  }
  fs::remove_all(dir);
}

// Progressive refinement: the refocus written one lens sample per frame shows a picture at once
// and refines to the mean of 256 frames, as the HUD and the probe say; F12 then captures the
// refined picture, its embedded command renders it, and it is the 16×16 loop's image.
TEST(LiveWindow, RefinementReachesTheLoopsImage) {
  if (!has_tools()) GTEST_SKIP() << "Xvfb or xdotool is not installed";
  fs::path refocus = fs::path(EXAMPLES_BUILD_DIR) / "refocus";
  fs::path progressive = fs::path(EXAMPLES_BUILD_DIR) / "refocus-progressive";
  if (!fs::exists(refocus / "data" / "cards.lsf"))
    GTEST_SKIP() << "the refocus example's data is not prepared";
  fs::path dir = fs::temp_directory_path() / ("live-refine-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy_file(fs::path(EXAMPLES_SOURCE_DIR) / "refocus-progressive" / "refocus-progressive.lsl",
                dir / "p.lsl");
  LiveWindow w(dir, progressive / "scene.toml", dir / "p.lsl", "128x128");
  ASSERT_TRUE(w.ok());
  json s = w.wait([](const json& j) { return j["ready"] && j["refined"].get<int>() >= 1; }, 90);
  ASSERT_FALSE(s.is_null()) << w.log();
  EXPECT_EQ(s["refine_count"], 256);
  if (s["refined"].get<int>() < 256) w.keep("live-refine-early.png");
  s = w.wait([](const json& j) { return j["refined"] == 256 && j["picture_complete"] && !j["rendering"]; },
             120);
  ASSERT_EQ(s["refined"], 256) << s.dump(1);
  EXPECT_TRUE(s["problems"].empty()) << s["problems"].dump();
  w.keep("live-refine-done.png");
  w.xdotool("key F12");
  s = w.wait([](const json& j) { return !j["last_capture"].get<std::string>().empty(); }, 60);
  const fs::path capture = s["last_capture"].get<std::string>();
  ASSERT_TRUE(fs::exists(capture)) << s.dump(1);
  const std::string command = s["command"], out = " -o OUT.png";
  EXPECT_NE(command.find("--accumulate 256"), std::string::npos) << command;
  ASSERT_EQ(command.substr(command.size() - out.size()), out);
  const std::string headless = std::string(LSRENDER_PATH) +
                               command.substr(8, command.size() - 8 - out.size()) + " -o " +
                               (dir / "headless.png").string();
  ASSERT_EQ(run(headless), 0) << headless;
  EXPECT_LE(max_difference(read_png(capture), read_png(dir / "headless.png")), 1) << headless;
  // The loop itself, 16×16 lens samples, headless.
  const std::string loop = std::string(LSRENDER_PATH) + " " + (refocus / "scene.toml").string() + " " +
                           (fs::path(EXAMPLES_SOURCE_DIR) / "refocus" / "refocus.lsl").string() +
                           " --size 128x128 --set stepSizeX=0.125 --set stepSizeY=0.125 -o " +
                           (dir / "loop.png").string();
  ASSERT_EQ(run(loop), 0) << loop;
  EXPECT_LE(max_difference(read_png(capture), read_png(dir / "loop.png")), 1);
  fs::remove_all(dir);
}

// Heavy frames (the refocus loop with 32×32 lens samples, seconds a frame on llvmpipe) leave the
// window answering: probe round trips come back while a frame is in progress, a burst typed then
// arrives whole, and the edit abandons the frame of the old text and is drawn.
TEST(LiveWindow, HeavyFramesLeaveTheWindowAnswering) {
  if (!has_tools()) GTEST_SKIP() << "Xvfb or xdotool is not installed";
  const fs::path cards = fs::path(EXAMPLES_BUILD_DIR) / "refocus" / "data" / "cards.lsf";
  if (!fs::exists(cards)) GTEST_SKIP() << "the refocus example's data is not prepared";
  fs::path dir = fs::temp_directory_path() / ("live-heavy-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string scene = read_text(fs::path(EXAMPLES_SOURCE_DIR) / "refocus-progressive" / "scene.toml");
  const std::string relative = "\"../refocus/data/cards.lsf\"";
  ASSERT_NE(scene.find(relative), std::string::npos);
  scene.replace(scene.find(relative), relative.size(), "\"" + cards.string() + "\"");
  write_text(dir / "scene.toml", scene);
  std::string program = read_text(fs::path(EXAMPLES_SOURCE_DIR) / "refocus" / "refocus.lsl");
  for (size_t at; (at = program.find("= 0.25;")) != std::string::npos;) program.replace(at, 7, "= 0.0625;");
  // Reading the time, the program is drawn again and again: there is always a frame in progress.
  const std::string ret = "return col / count;";
  ASSERT_NE(program.find(ret), std::string::npos);
  program.replace(program.find(ret), ret.size(), "return col / count + LtVec4(0.0 * LiTime());");
  write_text(dir / "heavy.lsl", program);
  LiveWindow w(dir, dir / "scene.toml", dir / "heavy.lsl", "384x384");
  ASSERT_TRUE(w.ok());
  json s = w.wait([](const json& j) { return j["ready"] && j["draws"].get<int>() >= 1; }, 180);
  ASSERT_TRUE(!s.is_null() && s["draws"].get<int>() >= 1) << w.log();
  {
    SCOPED_TRACE("probe round trips while a frame draws");
    int mid_frame = 0;
    for (int i = 0; i < 10; ++i) {
      s = w.ask();
      ASSERT_FALSE(s.is_null()) << w.log();
      if (s["rendering"] && s["progress"].get<double>() < 1) ++mid_frame;
    }
    EXPECT_GE(mid_frame, 5) << "the window did not answer while frames drew";
  }
  {
    SCOPED_TRACE("a burst typed while a frame draws arrives whole, and its edit is drawn");
    s = w.wait([](const json& j) { return j["rendering"].get<bool>(); }, 60);
    const int abandoned = s["abandoned"], generation = s["generation"];
    w.move(w.point(s, "editor:shader", 0.5, 0.9));
    w.xdotool("click 1");
    w.xdotool("key ctrl+End");
    w.xdotool("type --delay 8 '// typed while a frame draws'");
    s = w.wait([&](const json& j) { return j["generation"].get<int>() > generation; }, 60);
    EXPECT_GT(s["generation"].get<int>(), generation) << "the edit was not built";
    EXPECT_GT(s["abandoned"].get<int>(), abandoned) << "the frame of the old text was not abandoned";
    w.xdotool("key ctrl+s");
    s = w.wait(
        [&](const json&) {
          return read_text(dir / "heavy.lsl").find("// typed while a frame draws") != std::string::npos;
        },
        60);
    EXPECT_NE(read_text(dir / "heavy.lsl").find("}\n// typed while a frame draws"), std::string::npos)
        << read_text(dir / "heavy.lsl");
  }
  fs::remove_all(dir);
}
