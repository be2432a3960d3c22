// The live session without a window: builds from the editor's text, problems at their place, the
// last good frame kept, files deleted and brought back, light fields reloaded, parameters saved
// into the scene, camera navigation through the attribute table. EGL on llvmpipe.
#include "lightshop/live/session.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "lightshop/lightfield/lightfield.h"
#include "lightshop/lightfield/lsf.h"
#include "lightshop/live/adaptive.h"
#include "lightshop/live/highlight.h"
#include "lightshop/live/navigation.h"
#include "lightshop/live/parameters.h"
#include "lightshop/runtime/context.h"
#include "lightshop/scene/camera_attributes.h"
#include "synthetic.h"
#include "two_cameras.h"

namespace fs = std::filesystem;
using namespace lightshop;
using namespace std::chrono_literals;

namespace {

fs::path temp_dir(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("live-session-" + name + "-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}
void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}
std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kScene = "# a test scene\n" + live_test::kTwoCameras + "\n[uniforms]\ngain = 0.5  # kept\n";

constexpr const char* kShader =
    R"(uniform LtFloat gain = 0.25 [[ float min = 0, float max = 1, string label = "Gain" ]];
uniform LtColor tint = LtVec4(1, 1, 1, 1);
uniform LtBool flip = false;
uniform LtInt steps = 3 [[ float min = 1, float max = 8 ]];
LtColor main(LtVec2 currentPixel)
{
  LtRay r = LiGetRay(0, currentPixel, LtVec2(0, 0));
  LtFloat g = flip ? 1.0 - gain : gain;
  return LtVec4(g * tint.r, 0.5 + 0.5 * r.dir.x, LtFloat(steps) / 8.0, 1);
}
)";

struct Fixture {
  fs::path dir;
  std::unique_ptr<runtime::Context> context = runtime::create_context(runtime::Backend::Egl);
  runtime::Renderer renderer{*context};
  std::unique_ptr<live::Session> session;
  explicit Fixture(const std::string& name, const std::string& scene = kScene,
                   const std::string& shader = kShader, live::SessionOptions o = {})
      : dir(temp_dir(name)) {
    write(dir / "scene.toml", scene);
    write(dir / "s.lsl", shader);
    o.scene = dir / "scene.toml";
    o.shader = dir / "s.lsl";
    o.disk_poll = 0ms;
    session = std::make_unique<live::Session>(renderer, o);
  }
  ~Fixture() { fs::remove_all(dir); }
  // Polls until a build happened (each poll looks at the disk: disk_poll is 0).
  bool built(live::Clock::time_point at = live::Clock::now() + 1s) { return session->poll(at); }
  const float* centre() {
    image = renderer.render(16, 16);
    return image.pixel(8, 8);
  }
  runtime::Image image;
};

}  // namespace

TEST(LiveParameters, ControlsFollowTypesAndMetadata) {
  Fixture f("controls");
  ASSERT_TRUE(f.built());
  auto& list = f.session->parameters().list();
  ASSERT_EQ(list.size(), 4u);
  EXPECT_EQ(list[0].control, live::Control::Slider);
  EXPECT_EQ(list[0].label, "Gain");
  EXPECT_EQ(list[0].value, std::vector<double>{0.5});  // the scene's [uniforms] over the default
  EXPECT_EQ(list[1].control, live::Control::Color);
  EXPECT_EQ(list[2].control, live::Control::Checkbox);
  EXPECT_EQ(list[3].control, live::Control::Slider);
  EXPECT_TRUE(list[3].info.is_integer);
  // Clamped to the declared range, integers rounded.
  f.session->parameters().set(list[0], {7.0});
  EXPECT_EQ(list[0].value, std::vector<double>{1.0});
  f.session->parameters().set(list[3], {2.6});
  EXPECT_EQ(list[3].value, std::vector<double>{3.0});
}

TEST(LiveSession, ErrorsKeepTheLastFrameAndPointAtTheirPlace) {
  Fixture f("errors");
  ASSERT_TRUE(f.built());
  EXPECT_FALSE(f.session->stale());
  EXPECT_NEAR(f.centre()[0], 0.5, 1e-3);
  const int generation = f.session->generation();

  auto& doc = f.session->document(live::Document::Shader);
  doc.text.replace(doc.text.find("return LtVec4"), 6, "retrun");
  auto t = live::Clock::now();
  f.session->edited(live::Document::Shader, t);
  EXPECT_FALSE(f.session->poll(t + 10ms)) << "built before the debounce";
  EXPECT_TRUE(f.session->poll(t + 100ms));
  EXPECT_TRUE(f.session->stale());
  EXPECT_EQ(f.session->generation(), generation);
  ASSERT_GE(f.session->error_count(), 1u);
  const live::Problem& p = f.session->problems().front();
  EXPECT_EQ(p.document, live::Document::Shader);
  EXPECT_EQ(p.line, 9u);
  EXPECT_EQ(std::count(doc.text.begin(), doc.text.begin() + p.begin, '\n'), 8)
      << "a place on line 9 of the text built";
  // The renderer still holds the last good program.
  EXPECT_NEAR(f.centre()[0], 0.5, 1e-3);

  doc.text.replace(doc.text.find("retrun"), 6, "return");
  f.session->edited(live::Document::Shader, t);
  EXPECT_TRUE(f.session->poll(t + 100ms));
  EXPECT_FALSE(f.session->stale());
  EXPECT_EQ(f.session->generation(), generation + 1);
  EXPECT_EQ(f.session->error_count(), 0u);
}

TEST(LiveSession, SceneErrorsArePlacedInTheSceneDocument) {
  Fixture f("scene-errors");
  ASSERT_TRUE(f.built());
  auto& doc = f.session->document(live::Document::Scene);
  doc.text.replace(doc.text.find("fov = 40.0"), 10, "fov = -4.0");
  f.session->edited(live::Document::Scene, live::Clock::now());
  EXPECT_TRUE(f.built());
  EXPECT_TRUE(f.session->stale());
  ASSERT_GE(f.session->error_count(), 1u);
  EXPECT_EQ(f.session->problems().front().document, live::Document::Scene);
  EXPECT_EQ(f.session->problems().front().line, 6u);
}

TEST(LiveSession, SaveIsAtomicAndOutsideEditsReload) {
  Fixture f("save");
  ASSERT_TRUE(f.built());
  auto& doc = f.session->document(live::Document::Shader);
  doc.text += "// saved\n";
  EXPECT_EQ(f.session->save(live::Document::Shader), "");
  EXPECT_EQ(read(f.dir / "s.lsl"), doc.text);
  EXPECT_FALSE(doc.modified());
  for (const auto& e : fs::directory_iterator(f.dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos);

  // An outside editor writes the file: the document follows (it has no unsaved edits).
  std::this_thread::sleep_for(20ms);
  std::string outside = std::string(kShader);
  outside.replace(outside.find("0.25 [["), 4, "0.75");
  write(f.dir / "s.lsl", outside);
  fs::last_write_time(f.dir / "s.lsl", fs::file_time_type::clock::now() + 2s);
  EXPECT_TRUE(f.built());
  EXPECT_EQ(doc.text, outside);
}

// `lsrender --watch` follows the shader's imports (docs/language.md, "Imports"): an imported file
// edited on disk rebuilds, an error in it is a problem naming that file, and fixing it rebuilds.
TEST(LiveSession, AnImportedFileChangedOnDiskRebuilds) {
  const std::string shader =
      "import \"level.lsl\";\nLtColor main(LtVec2 p) { return LtVec4(level(), 0.0, 0.0, 1.0); }\n";
  // Found through the session's include folder (lsrender --include-dir).
  const fs::path lib = temp_dir("imports-lib");
  write(lib / "level.lsl", "LtFloat level() { return 0.25; }\n");
  live::SessionOptions o;
  o.include_dirs = {lib};
  Fixture f("imports", kScene, shader, o);
  ASSERT_TRUE(f.built());
  ASSERT_FALSE(f.session->stale());
  EXPECT_NEAR(f.centre()[0], 0.25, 1e-3);

  write(lib / "level.lsl", "LtFloat level() { return 0.75; }\n");
  fs::last_write_time(lib / "level.lsl", fs::file_time_type::clock::now() + 2s);
  EXPECT_TRUE(f.built());
  EXPECT_NEAR(f.centre()[0], 0.75, 1e-3);

  write(lib / "level.lsl", "LtFloat level() { return undefined_name; }\n");
  fs::last_write_time(lib / "level.lsl", fs::file_time_type::clock::now() + 4s);
  EXPECT_TRUE(f.built());
  bool named = false;
  for (const live::Problem& p : f.session->problems())
    named = named || (p.code == "E0200" && p.summary.find("level.lsl:1:") != std::string::npos);
  EXPECT_TRUE(named) << "the error names the imported file";
  EXPECT_NEAR(f.centre()[0], 0.75, 1e-3) << "the last good program keeps drawing";

  write(lib / "level.lsl", "LtFloat level() { return 0.5; }\n");
  fs::last_write_time(lib / "level.lsl", fs::file_time_type::clock::now() + 6s);
  EXPECT_TRUE(f.built());
  EXPECT_NEAR(f.centre()[0], 0.5, 1e-3);
  fs::remove_all(lib);
}

TEST(LiveSession, DeletedFileIsReportedAndPickedUpAgain) {
  Fixture f("deleted");
  ASSERT_TRUE(f.built());
  fs::rename(f.dir / "s.lsl", f.dir / "s.lsl.away");
  EXPECT_TRUE(f.built());
  EXPECT_TRUE(f.session->document(live::Document::Shader).missing);
  bool reported = false;
  for (const live::Problem& p : f.session->problems())
    reported = reported || (p.document == live::Document::Shader && p.code == "missing");
  EXPECT_TRUE(reported);
  EXPECT_FALSE(f.session->stale()) << "the editor's text still builds";

  std::string back = kShader;
  back.replace(back.find("0.5 + 0.5"), 9, "0.0 + 0.0");
  write(f.dir / "s.lsl", back);
  fs::remove(f.dir / "s.lsl.away");
  EXPECT_TRUE(f.built());
  EXPECT_FALSE(f.session->document(live::Document::Shader).missing);
  EXPECT_EQ(f.session->document(live::Document::Shader).text, back);
  for (const live::Problem& p : f.session->problems()) EXPECT_NE(p.code, "missing");
  EXPECT_NEAR(f.centre()[1], 0.0, 1e-3);
}

// A document grown past the size limit every reader of programs and scenes has is refused before
// it is read, with that limit's code: E0005 for the program, S0011 for the scene.
TEST(LiveSession, OversizedDocumentsGetTheSizeLimitsCodes) {
  Fixture f("oversized");
  ASSERT_TRUE(f.built());
  const std::string shader_text = f.session->document(live::Document::Shader).text;
  for (const char* name : {"s.lsl", "scene.toml"}) fs::resize_file(f.dir / name, (16u << 20) + 1);  // sparse
  f.built();
  std::map<live::Document, std::string> codes;
  for (const live::Problem& p : f.session->problems()) {
    if (p.document) codes[*p.document] = p.code;
    EXPECT_NE(p.message.find("is larger than 16 MiB: not read"), std::string::npos) << p.message;
  }
  EXPECT_EQ(codes[live::Document::Shader], "E0005");
  EXPECT_EQ(codes[live::Document::Scene], "S0011");
  EXPECT_EQ(f.session->document(live::Document::Shader).text, shader_text) << "the editor's text is kept";
}

// A changed light field is read again; one that did not change keeps its texture.
TEST(LiveSession, ChangedLightFieldsReload) {
  auto solid = [](float value) {
    lightfield::Geometry g;
    lightfield::LightField lf(g, lightfield::Content::color, lightfield::Encoding::rgba32f, 2, 2);
    auto bytes = lf.mutable_payload();
    float* p = reinterpret_cast<float*>(bytes.data());
    for (size_t i = 0; i < bytes.size() / sizeof(float); ++i) p[i] = (i % 4 == 3) ? 1.0f : value;
    return lf;
  };
  fs::path dir = temp_dir("lf-data");
  lightfield::save_lsf(solid(0.25f), dir / "a.lsf", lightfield::Encoding::rgba32f);
  lightfield::save_lsf(solid(0.5f), dir / "b.lsf", lightfield::Encoding::rgba32f);
  std::string scene = "[[camera]]\nposition = [0.0, 0.0, 2.0]\n\n[[lightfield]]\nname = \"a\"\npath = \"" +
                      (dir / "a.lsf").string() +
                      "\"\nwrap = \"clamp\"\n\n[[lightfield]]\nname = \"b\"\npath = \"" +
                      (dir / "b.lsf").string() + "\"\nwrap = \"clamp\"\n";
  Fixture f("lf", scene,
            "LtColor main(LtVec2 currentPixel)\n{\n  LtRay r = LiGetRay(0, currentPixel, LtVec2(0, 0));\n"
            "  return LtVec4(LiSampleLF(a, r).r, LiSampleLF(b, r).r, 0, 1);\n}\n");
  ASSERT_TRUE(f.built());
  ASSERT_FALSE(f.session->stale()) << (f.session->problems().empty() ? "" : f.session->problems()[0].summary);
  EXPECT_NEAR(f.centre()[0], 0.25, 2e-3);
  EXPECT_NEAR(f.centre()[1], 0.5, 2e-3);
  EXPECT_FALSE(f.built()) << "nothing changed";
  lightfield::save_lsf(solid(0.75f), dir / "a.lsf", lightfield::Encoding::rgba32f);
  fs::last_write_time(dir / "a.lsf", fs::file_time_type::clock::now() + 2s);
  EXPECT_TRUE(f.built());
  EXPECT_NEAR(f.centre()[0], 0.75, 2e-3);
  EXPECT_NEAR(f.centre()[1], 0.5, 2e-3);
  // A light field that fails to load is a problem at its path in the scene, and the frame is stale.
  write(dir / "a.lsf", "not a light field");
  fs::last_write_time(dir / "a.lsf", fs::file_time_type::clock::now() + 4s);
  EXPECT_TRUE(f.built());
  EXPECT_TRUE(f.session->stale());
  ASSERT_GE(f.session->error_count(), 1u);
  const live::Problem& p = f.session->problems().front();
  EXPECT_EQ(p.document, live::Document::Scene);
  EXPECT_EQ(f.session->document(live::Document::Scene).text.substr(p.begin, 1), "\"");
  fs::remove_all(dir);
}

// A shader edit is first drawn by the reference interpreter, in the state the window shows (a
// moved camera, a parameter changed), small and with the output's aspect; the GL build follows at
// the next poll and draws the same picture: two implementations, compared pixel by pixel.
TEST(LiveSession, EditsArePreviewedByTheInterpreterFirst) {
  fs::path data = temp_dir("preview-data");
  lightfield::save_lsf(test_support::synthetic("statue", 4, 4, 32, 32), data / "statue.lsf",
                       lightfield::Encoding::rgba32f);
  const std::string scene =
      "[[camera]]\nname = \"main\"\neye = [0.0, 0.0, 2.5]\ntarget = [0.0, 0.0, 0.0]\n\n"
      "[[lightfield]]\nname = \"statue\"\npath = \"" +
      (data / "statue.lsf").string() + "\"\n";
  const std::string shader =
      "uniform LtFloat gain = 1;\nLtColor main(LtVec2 currentPixel)\n{\n"
      "  LtRay r = LiGetRay(main, currentPixel, LtVec2(0, 0));\n"
      "  return LiSampleLF(statue, r) * gain * 0.5 + LtVec4(0, 0, 0, 0.5);\n}\n";
  live::SessionOptions o;
  o.preview_pixels = 24 * 12;
  o.output_width = 48;
  o.output_height = 24;
  Fixture f("preview", scene, shader, o);
  ASSERT_TRUE(f.built());
  ASSERT_FALSE(f.session->stale()) << f.session->problems()[0].summary;
  EXPECT_EQ(f.session->previews(), 0) << "the first build is not previewed";
  const int generation = f.session->generation();

  scene::Camera moved = f.session->cameras()[0];
  moved.eye = {0.3, 0.2, 2.2};
  f.session->move_camera(moved);
  live::Parameter& gain = f.session->parameters().list()[0];
  f.session->parameters().set(gain, {0.8});
  f.session->apply(gain);

  auto& doc = f.session->document(live::Document::Shader);
  doc.text.replace(doc.text.find("* 0.5"), 5, "* 0.75");
  auto t = live::Clock::now();
  f.session->edited(live::Document::Shader, t);
  ASSERT_TRUE(f.session->poll(t + 100ms));
  EXPECT_EQ(f.session->previews(), 1);
  EXPECT_EQ(f.session->generation(), generation) << "the preview comes before the build";
  ASSERT_TRUE(f.session->preview());
  const runtime::Image preview = f.session->preview()->image;
  EXPECT_LE(preview.width * preview.height, o.preview_pixels);
  EXPECT_NEAR(static_cast<double>(preview.width) / preview.height, 2.0, 0.2) << "the output's aspect";

  ASSERT_TRUE(f.session->poll(t + 100ms));
  EXPECT_EQ(f.session->generation(), generation + 1);
  EXPECT_EQ(f.session->previews(), 1);
  const runtime::Image gl = f.renderer.render(preview.width, preview.height);
  float difference = 0, low = 1, high = 0;
  for (size_t i = 0; i < gl.rgba.size(); ++i) {
    difference = std::max(difference, std::abs(gl.rgba[i] - preview.rgba[i]));
    if (i % 4 == 0) low = std::min(low, gl.rgba[i]), high = std::max(high, gl.rgba[i]);
  }
  EXPECT_LE(difference, 3e-3f) << "the preview and the GL frame differ";
  EXPECT_GT(high - low, 0.1f) << "the frame is flat: the comparison shows nothing";

  // An edit with an error is not previewed: the build reports it, and the last frame stays.
  doc.text += "oops";
  f.session->edited(live::Document::Shader, t);
  ASSERT_TRUE(f.session->poll(t + 100ms));
  EXPECT_EQ(f.session->previews(), 1);
  EXPECT_TRUE(f.session->stale());
  fs::remove_all(data);
}

TEST(LiveSession, SaveParametersWritesTheSceneUniforms) {
  Fixture f("save-params");
  ASSERT_TRUE(f.built());
  auto& params = f.session->parameters();
  params.set(*params.find("gain"), {0.875});
  params.set(*params.find("tint"), {1.0, 0.5, 0.25, 1.0});
  params.set(*params.find("flip"), {1.0});
  EXPECT_EQ(f.session->save_parameters(), "");
  std::string text = read(f.dir / "scene.toml");
  EXPECT_NE(text.find("gain = 0.875  # kept\n"), std::string::npos) << text;
  EXPECT_NE(text.find("tint = [1.0, 0.5, 0.25, 1.0]\n"), std::string::npos) << text;
  EXPECT_NE(text.find("flip = true\n"), std::string::npos) << text;
  EXPECT_NE(text.find("# a test scene\n"), std::string::npos);
  EXPECT_FALSE(params.find("gain")->changed);
  EXPECT_EQ(params.find("gain")->value, std::vector<double>{0.875});
  // The scene now draws the same: 1 - 0.875 (flip) times tint.r.
  EXPECT_NEAR(f.centre()[0], 0.125, 1e-3);
}

TEST(LiveParameters, WithUniformsAddsATableAndRefusesWhatItCannotEdit) {
  std::string why;
  auto out =
      live::with_uniforms("[[camera]]\nposition = [0.0, 0.0, 1.0]\n", "s.toml", {{"x", "2", {2}}}, why);
  ASSERT_TRUE(out) << why;
  EXPECT_EQ(*out, "[[camera]]\nposition = [0.0, 0.0, 1.0]\n\n[uniforms]\nx = 2\n");
  out = live::with_uniforms("uniforms = { x = 1 }\n", "s.toml", {{"x", "2", {2}}}, why);
  EXPECT_FALSE(out);
  EXPECT_NE(why.find("inline table"), std::string::npos);
  // A multi-line array is replaced whole.
  out = live::with_uniforms("[uniforms]\nv = [\n  1.0,\n  2.0,\n]\nw = 1\n", "s.toml",
                            {{"v", "[3.0, 4.0]", {3, 4}}}, why);
  ASSERT_TRUE(out) << why;
  EXPECT_EQ(*out, "[uniforms]\nv = [3.0, 4.0]\nw = 1\n");
}

TEST(LiveNavigation, OrbitPanDollyKeepThePivot) {
  scene::Camera c;
  c.form = scene::Camera::Form::LookAt;
  c.eye = {0, 0, 3};
  c.target = {0, 0, 0};
  auto o = live::orbit(c, M_PI / 2, 0);
  ASSERT_TRUE(o);
  EXPECT_NEAR(o->eye[0], 3, 1e-9);  // a quarter turn about +y: +z goes to +x
  EXPECT_NEAR(o->eye[2], 0, 1e-9);
  EXPECT_EQ(o->target, c.target);
  auto p = live::pan(c, 0.1, 0);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->eye[0], 0.3, 1e-9);
  EXPECT_NEAR(p->target[0], 0.3, 1e-9);
  auto d = live::dolly(c, 0.5);
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->eye[2], 1.5, 1e-9);
  // Image-plane cameras turn about the point in focus, their frame turning with them.
  scene::Camera ip;
  ip.position = {0, 0, 2};
  ip.lower_left = {-1, -1, 1};
  ip.right = {2, 0, 0};
  ip.up = {0, 2, 0};
  ip.focal_distance = 2.0;
  auto q = live::orbit(ip, M_PI, 0);
  ASSERT_TRUE(q);
  EXPECT_NEAR(q->position[2], -2, 1e-9);
  EXPECT_NEAR(q->right[0], -2, 1e-9);
  EXPECT_NEAR(live::pivot(*q)[2], 0, 1e-9);
  // Lens attributes through the table; a refused value changes nothing.
  EXPECT_EQ(live::set_attribute(c, "aperture", 0.25), "");
  EXPECT_EQ(c.aperture, 0.25);
  EXPECT_NE(live::set_attribute(c, "aperture", -1), "");
  EXPECT_EQ(c.aperture, 0.25);
  EXPECT_EQ(live::lens_keys(ip).focus, "focal_distance");
}

TEST(LiveAdaptive, LowerScaleWhileInteracting) {
  live::AdaptiveResolution a(40.0, 250ms);
  auto t = live::Clock::now();
  EXPECT_EQ(a.scale(t), 1.0);
  a.drawn(1.0, 400.0);
  EXPECT_TRUE(!a.slow());
  a.interacting(t);
  EXPECT_EQ(a.scale(t + 10ms), 0.25);  // 400 ms × 0.25² = 25 ms
  EXPECT_EQ(a.scale(t + 300ms), 1.0);
  // A program just rebuilt is drawn first at the scale that fits, input or not.
  EXPECT_EQ(a.fitting_scale(), 0.25);
  EXPECT_EQ(a.fitting_scale(15), 0.125);  // 400 ms × 0.125² = 6 ms
  a.drawn(1.0, 900.0);
  EXPECT_TRUE(a.slow());
  EXPECT_EQ(a.fitting_scale(), 0.125);  // 900 ms × 0.25² = 56 ms: too much
  live::AdaptiveResolution fresh;
  EXPECT_EQ(fresh.fitting_scale(), 1.0);  // nothing measured yet
}

TEST(LiveHighlight, ShaderColoursComeFromTheLexer) {
  std::string text = "uniform LtFloat x = 1.5; // c\nLtColor main(LtVec2 p) { return LiOver(x, x); }";
  auto styles = live::highlight_shader(text);
  auto style_of = [&](std::string_view word) {
    size_t at = text.find(word);
    for (const auto& s : styles)
      if (s.begin == at) return s.style;
    return live::Style::Plain;
  };
  EXPECT_EQ(style_of("uniform"), live::Style::Keyword);
  EXPECT_EQ(style_of("LtFloat"), live::Style::Type);
  EXPECT_EQ(style_of("1.5"), live::Style::Number);
  EXPECT_EQ(style_of("// c"), live::Style::Comment);
  EXPECT_EQ(style_of("LiOver"), live::Style::Builtin);
  auto toml = live::highlight_toml("[[camera]]\nfov = 40.0 # wide\nname = \"a\"\n");
  ASSERT_GE(toml.size(), 5u);
  EXPECT_EQ(toml[0].style, live::Style::Header);
  EXPECT_EQ(toml[1].style, live::Style::Key);
  EXPECT_EQ(toml[2].style, live::Style::Number);
  EXPECT_EQ(toml[3].style, live::Style::Comment);
}

// Hostile edits (each used to end the session): `INT_MIN / -1` builds and previews a value; a
// chain of 3 000 calls and a program over the complexity budget are problems with their codes,
// found before the preview or any driver runs them, and the last good frame stays.
TEST(LiveSession, HostileEditsAreProblemsNotSignalsOrHangs) {
  live::SessionOptions o;
  o.preview_pixels = 8 * 8;
  o.output_width = 8;
  o.output_height = 8;
  Fixture f("hostile", kScene, kShader, o);
  ASSERT_TRUE(f.built());
  auto& doc = f.session->document(live::Document::Shader);
  auto t = live::Clock::now();

  doc.text =
      "LtColor main(LtVec2 p) {\n  LtInt a = -2147483647 - 1;\n  LtInt b = a / -1 + a % -1;\n"
      "  return LtColor(b == a ? 1.0 : 0.0, 0, 0, 1);\n}\n";
  f.session->edited(live::Document::Shader, t);
  ASSERT_TRUE(f.session->poll(t + 100ms));
  EXPECT_EQ(f.session->previews(), 1) << "the interpreter previewed it";
  ASSERT_TRUE(f.session->poll(t + 100ms));
  ASSERT_FALSE(f.session->stale()) << f.session->problems()[0].summary;
  EXPECT_NEAR(f.centre()[0], 1.0, 1e-3) << "INT_MIN / -1 is INT_MIN, the rule of docs/language.md";

  std::string chain = "LtFloat f0(LtFloat x) { return x + 1.0; }\n";
  for (int i = 1; i < 3000; ++i)
    chain +=
        "LtFloat f" + std::to_string(i) + "(LtFloat x) { return f" + std::to_string(i - 1) + "(x) + 1.0; }\n";
  chain += "LtColor main(LtVec2 p) { return LtColor(f2999(0.0), 0, 0, 1); }\n";
  std::string doubling = "LtFloat g0(LtFloat x) { return sin(x) * cos(x); }\n";
  for (int i = 1; i < 30; ++i)
    doubling += "LtFloat g" + std::to_string(i) + "(LtFloat x) { return g" + std::to_string(i - 1) +
                "(x) + g" + std::to_string(i - 1) + "(x + 1.0); }\n";
  doubling += "LtColor main(LtVec2 p) { return LtColor(g29(p.x), 0, 0, 1); }\n";
  for (const auto& [text, code] : {std::pair{chain, "E0502"}, std::pair{doubling, "E0500"}}) {
    doc.text = text;
    f.session->edited(live::Document::Shader, t);
    ASSERT_TRUE(f.session->poll(t + 100ms));
    EXPECT_TRUE(f.session->stale()) << code;
    ASSERT_GE(f.session->error_count(), 1u) << code;
    EXPECT_EQ(f.session->problems().front().code, code) << f.session->problems().front().summary;
    EXPECT_NEAR(f.centre()[0], 1.0, 1e-3) << code << ": the last good program stays";
  }
}
