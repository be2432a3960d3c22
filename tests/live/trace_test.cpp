// Tracing a clicked pixel in the live window (docs/live.md, "Tracing a pixel"), without a window:
// which output pixel a point of the view shows, and the trace of the state the window shows
// (unsaved text, parameters changed, the camera chosen), checked against the GL frame of the same
// state and against values worked out by hand. EGL on llvmpipe.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>

#include "lightshop/live/frame_pixel.h"
#include "lightshop/live/navigation.h"
#include "lightshop/live/session.h"
#include "lightshop/runtime/context.h"
#include "two_cameras.h"

namespace fs = std::filesystem;
using namespace lightshop;
using namespace std::chrono_literals;

namespace {

const std::string kScene = live_test::kTwoCameras + "\n[uniforms]\ngain = 0.5\n";

constexpr const char* kShader = R"(uniform LtFloat gain = 0.25 [[ float min = 0, float max = 1 ]];
LtColor main(LtVec2 currentPixel)
{
  LtRay r = LiGetRay(0, currentPixel, LtVec2(0, 0));
  LtFloat g = gain * 2.0;
  return LtVec4(g, 0.5 + 0.5 * r.dir.x, currentPixel.y / 16.0, 1);
}
)";

struct Fixture {
  fs::path dir = fs::temp_directory_path() / ("live-trace-" + std::to_string(getpid()));
  std::unique_ptr<runtime::Context> context = runtime::create_context(runtime::Backend::Egl);
  runtime::Renderer renderer{*context};
  std::unique_ptr<live::Session> session;
  Fixture() {
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "scene.toml") << kScene;
    std::ofstream(dir / "s.lsl") << kShader;
    live::SessionOptions o;
    o.scene = dir / "scene.toml";
    o.shader = dir / "s.lsl";
    o.disk_poll = 0ms;
    session = std::make_unique<live::Session>(renderer, o);
  }
  ~Fixture() { fs::remove_all(dir); }
  // The GL frame's pixel (x, y), from the lower-left, of a 16 × 16 output.
  std::vector<float> gl_pixel(int x, int y) {
    runtime::Image image = renderer.render(16, 16);
    const float* p = image.pixel(x, 15 - y);
    return {p[0], p[1], p[2], p[3]};
  }
};

}  // namespace

TEST(LiveTrace, TheViewPointGivesTheOutputPixel) {
  // 16 × 16 in a 400 × 300 view at (100, 0): 18.75 window pixels per output pixel, the frame
  // from x = 150 to 450.
  const live::FrameFit fit = live::fit_frame(100, 0, 400, 300, 16, 16);
  EXPECT_DOUBLE_EQ(fit.scale, 18.75);
  EXPECT_DOUBLE_EQ(fit.x, 150);
  EXPECT_DOUBLE_EQ(fit.y, 0);
  // Column 3, row 2 from the top: pixel (3, 13) from the lower-left.
  EXPECT_EQ(live::pixel_at(fit, 16, 16, 150 + 3 * 18.75 + 1, 2 * 18.75 + 1), std::make_pair(3, 13));
  EXPECT_EQ(live::pixel_at(fit, 16, 16, 449.9, 299.9), std::make_pair(15, 0));
  EXPECT_FALSE(live::pixel_at(fit, 16, 16, 149, 10));  // the margin beside the frame
  EXPECT_FALSE(live::pixel_at(fit, 16, 16, 450, 10));
  EXPECT_FALSE(live::pixel_at(fit, 16, 16, 200, 300));
}

TEST(LiveTrace, AClickedPixelIsTracedWithTheStateTheWindowShows) {
  Fixture f;
  ASSERT_TRUE(f.session->poll(live::Clock::now() + 1s));
  // A parameter changed in the window: gain 0.5 (the scene's) becomes 0.375.
  live::Parameter& gain = f.session->parameters().list().at(0);
  f.session->parameters().set(gain, {0.375});
  f.session->apply(gain);
  runtime::PixelTrace t = f.session->trace_pixel(3, 13, 16, 16, 0.0);
  ASSERT_TRUE(t.ok) << live::trace_report(t);
  const std::vector<float> gl = f.gl_pixel(3, 13);
  EXPECT_EQ(t.tracer.result.r, 0.75f);       // gain * 2
  EXPECT_EQ(t.tracer.result.b, 13.5f / 16);  // the pixel's centre, from the lower-left
  EXPECT_NEAR(t.tracer.result.g, gl[1], 1e-5);
  EXPECT_NEAR(t.tracer.result.r, gl[0], 1e-6);
  const std::string text = live::trace_report(t);
  EXPECT_NE(text.find("pixel (3, 13)"), std::string::npos) << text;
  EXPECT_NE(text.find("s.lsl:5"), std::string::npos) << text;
  EXPECT_NE(text.find("g = 0.75"), std::string::npos) << text;

  // The camera chosen in the window: the side camera looks along -x, so the ray's x differs.
  ASSERT_TRUE(f.session->choose_camera(1));
  t = f.session->trace_pixel(3, 13, 16, 16, 0.0);
  ASSERT_TRUE(t.ok) << live::trace_report(t);
  EXPECT_NEAR(t.tracer.result.g, f.gl_pixel(3, 13)[1], 1e-5);
  EXPECT_LT(t.tracer.result.g, 0.5f);

  // The camera moved in the window (an orbit of the side camera): its ray, not the file's.
  const float unmoved = t.tracer.result.g;
  std::optional<scene::Camera> orbited =
      live::orbit(f.session->cameras().at(static_cast<size_t>(f.session->view_camera())), 0.6, 0.0);
  ASSERT_TRUE(orbited);
  f.session->move_camera(*orbited);
  t = f.session->trace_pixel(3, 13, 16, 16, 0.0);
  ASSERT_TRUE(t.ok) << live::trace_report(t);
  EXPECT_NEAR(t.tracer.result.g, f.gl_pixel(3, 13)[1], 1e-5);
  EXPECT_GT(std::abs(t.tracer.result.g - unmoved), 0.05f);

  // Unsaved text is what is traced; an error in it is reported at its place.
  auto& doc = f.session->document(live::Document::Shader);
  doc.text.replace(doc.text.find("gain * 2.0"), 10, "gain * 4.0");
  t = f.session->trace_pixel(3, 13, 16, 16, 0.0);
  ASSERT_TRUE(t.ok) << live::trace_report(t);
  EXPECT_EQ(t.tracer.result.r, 1.5f);
  // A loop, as the panel writes it: `⟳` and `…` in ASCII (the window's font has no glyph for them).
  const std::string straight = "  LtFloat g = gain * 4.0;",
                    loop_text = "  LtFloat g = 0.0;\n  for (LtInt i = 0; i < 3; i++) g += gain;";
  doc.text.replace(doc.text.find(straight), straight.size(), loop_text);
  t = f.session->trace_pixel(3, 13, 16, 16, 0.0);
  ASSERT_TRUE(t.ok) << live::trace_report(t);
  EXPECT_EQ(t.tracer.result.r, 1.125f);
  const std::string loop = live::trace_report(t);
  EXPECT_NE(loop.find("i++)   -> 3 iterations"), std::string::npos) << loop;
  EXPECT_NE(loop.find("g = 0.375  ...  last 1.125"), std::string::npos) << loop;
  EXPECT_EQ(loop.find("\u2026"), std::string::npos) << loop;
  doc.text.replace(doc.text.find(loop_text), loop_text.size(), straight);
  doc.text.replace(doc.text.find("gain * 4.0"), 10, "gian * 4.0");
  t = f.session->trace_pixel(3, 13, 16, 16, 0.0);
  EXPECT_FALSE(t.ok);
  EXPECT_NE(live::trace_report(t).find("s.lsl:5:15: error[E0200]: unknown name `gian`"), std::string::npos)
      << live::trace_report(t);
  // A pixel outside the output.
  EXPECT_NE(live::trace_report(f.session->trace_pixel(16, 0, 16, 16, 0.0)).find("error[R0106]"),
            std::string::npos);
}
