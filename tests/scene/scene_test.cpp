#include "lightshop/scene/scene.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace ls = lightshop;
using ls::scene::Scene;

namespace {

struct Parsed {
  ls::SourceManager sources;
  ls::DiagnosticList diagnostics;
  std::optional<Scene> scene;
};

// One helper for every test, so a change of the API touches only this.
std::unique_ptr<Parsed> parse(const std::string& text, const std::string& path = "/scenes/demo/scene.toml") {
  auto p = std::make_unique<Parsed>();
  ls::FileId id = p->sources.add(path, text);
  p->scene = ls::scene::parse_scene(p->sources, id, path, p->diagnostics);
  return p;
}

// "LINE:COL CODE" of the only diagnostic.
std::string only_error(const Parsed& p) {
  if (p.diagnostics.all().size() != 1) {
    std::string all;
    for (const auto& d : p.diagnostics.all()) all += d.code + " " + d.message + "\n";
    return "expected one diagnostic, got " + std::to_string(p.diagnostics.all().size()) + ":\n" + all;
  }
  const auto& d = p.diagnostics.all()[0];
  auto lc = p.sources.file(d.span.file).position(d.span.begin);
  return std::to_string(lc.line) + ":" + std::to_string(lc.column) + " " + d.code;
}

}  // namespace

TEST(Scene, ParsesTheDesignExample) {
  auto p = parse(R"([[camera]]
name = "camera0"
position = [0.0, 0.0, 0.0]
lower_left = [-1.0, -1.0, -1.0]
right = [2.0, 0.0, 0.0]
up = [0.0, 2.0, 0.0]
lens_width = 0.5
lens_height = 0.25
focal_distance = 2.0

[[camera]]
name = "orbit"
eye = [0.0, 0.0, 3.0]
target = [0.0, 0.0, 0.0]
up = [0.0, 1.0, 0.0]
fov = 90.0
aperture = 0.1

[[lightfield]]
name = "buddha"
path = "data/buddha"
format = "stanford"
sampling = "nearest"
wrap = "clamp"
transform = [1,0,0,5, 0,1,0,0, 0,0,1,0, 0,0,0,1]

[uniforms]
stepSizeX = 0.25
count = 3
flag = true
tint = [1.0, 0.5, 0.25]
)");
  ASSERT_TRUE(p->scene) << ls::render_human(p->diagnostics.all(), p->sources);
  const Scene& s = *p->scene;
  ASSERT_EQ(s.cameras.size(), 2u);
  EXPECT_EQ(s.cameras[0].name, "camera0");
  EXPECT_EQ(s.cameras[1].id, 1);
  EXPECT_EQ(s.cameras[1].form, ls::scene::Camera::Form::LookAt);
  auto f0 = ls::scene::camera_frame(s.cameras[0], 1.0);
  EXPECT_DOUBLE_EQ(f0.focal_distance, 2.0);
  EXPECT_DOUBLE_EQ(f0.lens_width, 0.5);
  // 90° vertical fov at distance 1: the image plane is 2 high; aspect 2 makes it 4 wide.
  auto f1 = ls::scene::camera_frame(s.cameras[1], 2.0);
  EXPECT_NEAR(f1.up[1], 2.0, 1e-12);
  EXPECT_NEAR(f1.right[0], 4.0, 1e-12);
  EXPECT_NEAR(f1.lower_left[0], -2.0, 1e-12);
  EXPECT_NEAR(f1.lower_left[1], -1.0, 1e-12);
  EXPECT_NEAR(f1.lower_left[2], 2.0, 1e-12);
  EXPECT_NEAR(f1.focal_distance, 3.0, 1e-12);
  EXPECT_NEAR(f1.lens_width, 0.1, 1e-12);

  ASSERT_EQ(s.lightfields.size(), 1u);
  const auto& lf = s.lightfields[0];
  EXPECT_EQ(lf.path, std::filesystem::path("/scenes/demo/data/buddha"));
  EXPECT_EQ(lf.format, ls::scene::ImportFormat::Stanford);
  EXPECT_EQ(lf.sampling, ls::scene::Sampling::nearest);
  EXPECT_EQ(lf.wrap, ls::scene::Wrap::clamp);
  EXPECT_DOUBLE_EQ(lf.transform[3], 5.0);

  ASSERT_EQ(s.uniforms.size(), 4u);
  EXPECT_TRUE(s.find_uniform("count")->all_integers);
  EXPECT_TRUE(s.find_uniform("flag")->is_bool);
  EXPECT_EQ(s.find_uniform("tint")->values.size(), 3u);

  auto symbols = ls::scene::symbols(s);
  EXPECT_EQ(symbols.camera_count, 2);
  EXPECT_EQ(symbols.lightfield_count, 1);
  ASSERT_NE(symbols.find("buddha"), nullptr);
  EXPECT_EQ(symbols.find("buddha")->kind, ls::compiler::SceneObjectKind::LightField);
  EXPECT_EQ(symbols.find("orbit")->id, 1);
  ASSERT_TRUE(symbols.find("buddha")->declared_at);
}

TEST(Scene, DefaultsAndImagePlaneFocalDistance) {
  auto p = parse("[[camera]]\nposition = [0, 0, 1]\n[[lightfield]]\npath = \"/abs/lf.lsf\"\n");
  ASSERT_TRUE(p->scene);
  auto f = ls::scene::camera_frame(p->scene->cameras[0], 1.0);
  EXPECT_DOUBLE_EQ(f.focal_distance, 2.0);  // position z=1 to the default image plane z=-1
  const auto& lf = p->scene->lightfields[0];
  EXPECT_EQ(lf.path, std::filesystem::path("/abs/lf.lsf"));
  EXPECT_EQ(lf.sampling, ls::scene::Sampling::quadralinear);
  EXPECT_EQ(lf.wrap, ls::scene::Wrap::border);
  EXPECT_EQ(lf.transform, ls::scene::identity());
}

TEST(Scene, TranslateRotateScale) {
  auto p = parse("[[lightfield]]\npath = \"x\"\ntranslate = [1, 2, 3]\nrotate = [0, 0, 90]\nscale = 2\n");
  ASSERT_TRUE(p->scene);
  const auto& m = p->scene->lightfields[0].transform;
  auto q = ls::scene::transform_point(m, {1, 0, 0});  // scaled to (2,0,0), rotated to (0,2,0), moved
  EXPECT_NEAR(q[0], 1.0, 1e-12);
  EXPECT_NEAR(q[1], 4.0, 1e-12);
  EXPECT_NEAR(q[2], 3.0, 1e-12);
  auto inv = ls::scene::inverse(m);
  ASSERT_TRUE(inv);
  auto back = ls::scene::transform_point(*inv, q);
  EXPECT_NEAR(back[0], 1.0, 1e-12);
  EXPECT_NEAR(back[1], 0.0, 1e-12);
}

TEST(SceneErrors, PointAtTheKey) {
  EXPECT_EQ(only_error(*parse("[[camera]]\nname = \"a\"\nfocal_distnce = 2.0\n")), "3:1 S0002");
  EXPECT_EQ(only_error(*parse("[[camera]]\nposition = [0, 0]\n")), "2:12 S0003");
  EXPECT_EQ(only_error(*parse("[[lightfield]]\nname = \"x\"\n")), "1:1 S0004");
  EXPECT_EQ(only_error(*parse("[[camera]]\nname = \"a\"\n[[lightfield]]\nname = \"a\"\npath = \"p\"\n")),
            "4:8 S0005");
  EXPECT_EQ(only_error(*parse("[[lightfield]]\npath = \"p\"\nwrap = \"mirror\"\n")), "3:8 S0006");
  EXPECT_EQ(only_error(*parse("[[camera]]\neye = [0, 0, 1]\nlower_left = [0, 0, 0]\n")), "2:7 S0007");
  EXPECT_EQ(only_error(*parse("[[lightfield]]\npath = \"p\"\nscale = 0\n")), "3:9 S0008");
  EXPECT_EQ(only_error(*parse("[[camera]]\nname = \"2cam\"\n")), "2:8 S0009");
  EXPECT_EQ(only_error(*parse("[uniforms]\nx = \"text\"\n")), "2:5 S0010");
  EXPECT_EQ(only_error(*parse("[[camera]\n")), "1:10 S0001");
}

TEST(SceneErrors, SuggestsTheKeyMeant) {
  auto p = parse("[[lightfield]]\npath = \"p\"\nsampling = \"quadrilinear\"\n");
  ASSERT_EQ(p->diagnostics.all().size(), 1u);
  EXPECT_NE(p->diagnostics.all()[0].message.find("did you mean `quadralinear`"), std::string::npos)
      << p->diagnostics.all()[0].message;
  std::string human = ls::render_human(p->diagnostics.all(), p->sources);
  EXPECT_NE(human.find("/scenes/demo/scene.toml:3:12: error[S0006]"), std::string::npos) << human;
}

TEST(SceneErrors, UnreadableFile) {
  ls::SourceManager sources;
  ls::DiagnosticList diagnostics;
  auto scene = ls::scene::load_scene("/nonexistent/scene.toml", sources, diagnostics);
  EXPECT_FALSE(scene);
  ASSERT_EQ(diagnostics.all().size(), 1u);
  EXPECT_EQ(diagnostics.all()[0].code, "S0011");
}

// The scene library does not look at light-field data: without a probe (scene/contents.h has the
// light-field library's) every light field's content is Unknown, never a guess from other keys.
TEST(Scene, SymbolsLeaveContentToTheProbe) {
  auto p = parse(
      "[[lightfield]]\nname = \"ball\"\npath = \"rays\"\n[[lightfield]]\nname = \"packed\"\npath = "
      "\"x.lsf\"\n");
  ASSERT_TRUE(p->scene);
  auto symbols = ls::scene::symbols(*p->scene);
  EXPECT_EQ(symbols.find("ball")->content, ls::compiler::LightFieldContent::Unknown);
  EXPECT_EQ(symbols.find("packed")->content, ls::compiler::LightFieldContent::Unknown);
  auto probed = ls::scene::symbols(*p->scene, [](const ls::scene::LightFieldRef& ref) {
    return ref.name == "ball" ? ls::compiler::LightFieldContent::RayTable
                              : ls::compiler::LightFieldContent::Color;
  });
  EXPECT_EQ(probed.find("ball")->content, ls::compiler::LightFieldContent::RayTable);
  EXPECT_EQ(probed.find("packed")->content, ls::compiler::LightFieldContent::Color);
}

namespace {

// Reads `path` through load_scene and returns the only diagnostic's code and message.
std::string load_error(const std::filesystem::path& path) {
  ls::SourceManager sources;
  ls::DiagnosticList diagnostics;
  auto scene = ls::scene::load_scene(path, sources, diagnostics);
  if (scene) return "loaded";
  if (diagnostics.all().size() != 1) return "diagnostics: " + std::to_string(diagnostics.all().size());
  return diagnostics.all()[0].code + " " + diagnostics.all()[0].message;
}

}  // namespace

// toml++ recursed once per part of a dotted key: 100 000 parts overflowed the stack.
TEST(SceneErrors, DeeplyDottedKeysAreALimitNotACrash) {
  std::string key = "a";
  for (int i = 0; i < 100000; ++i) key += ".a";
  auto p = parse(key + " = 1\n");
  EXPECT_EQ(only_error(*p), "1:128 S0012");
  auto header = parse("[" + key + "]\n");
  EXPECT_EQ(only_error(*header), "1:129 S0012");
  // Inline tables and arrays count with the key parts that hold them.
  std::string nested = "x = ";
  for (int i = 0; i < 40; ++i) nested += "{ a.b = ";
  nested += "1";
  for (int i = 0; i < 40; ++i) nested += " }";
  auto inline_tables = parse(nested + "\n");
  ASSERT_FALSE(inline_tables->scene);
  EXPECT_EQ(inline_tables->diagnostics.all().at(0).code, "S0012");
  // Dots inside strings, comments and values are not keys.
  auto fine = parse(
      "# a.b.c.d\n[[camera]]\nposition = [0.5, 0.5, 1.5] # x.y.z\n[[lightfield]]\npath = "
      "\"a.b.c.d.e.lsf\"\n");
  EXPECT_TRUE(fine->scene) << only_error(*fine);
}

TEST(SceneErrors, OnlyRegularFilesAreRead) {
  auto dir =
      std::filesystem::temp_directory_path() / ("lightshop-scene-hostile-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::filesystem::create_symlink("/dev/zero", dir / "zero.toml");
  std::filesystem::create_symlink("/dev/urandom", dir / "random.toml");
  std::filesystem::create_symlink(dir / "loop.toml", dir / "loop.toml");
  ASSERT_EQ(::mkfifo((dir / "fifo.toml").c_str(), 0600), 0);
  EXPECT_EQ(load_error(dir / "zero.toml"),
            "S0011 cannot read the scene file: is a device, not a regular file");
  EXPECT_EQ(load_error(dir / "random.toml"),
            "S0011 cannot read the scene file: is a device, not a regular file");
  EXPECT_EQ(load_error(dir / "fifo.toml"), "S0011 cannot read the scene file: is a FIFO, not a regular file");
  EXPECT_EQ(load_error(dir / "loop.toml"),
            "S0011 cannot read the scene file: is a symlink loop, not a regular file");
  EXPECT_EQ(load_error(dir), "S0011 cannot read the scene file: is a folder, not a file");
  {
    std::ofstream big(dir / "big.toml");
    big << "# " << std::string((16u << 20) + 1, 'x') << "\n";
  }
  EXPECT_EQ(load_error(dir / "big.toml").substr(0, 42), "S0011 cannot read the scene file: is too l");
  std::filesystem::remove_all(dir);
}

TEST(SceneErrors, NulInAPathIsRefused) {
  auto p = parse(std::string("[[lightfield]]\npath = \"a\\u0000b.lsf\"\n"));
  EXPECT_EQ(only_error(*p), "2:8 S0003");
}
