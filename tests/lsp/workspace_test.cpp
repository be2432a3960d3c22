// How a shader finds its scene (docs/editors.md): the first-line directive, else scene.toml
// beside it, else none.
#include "lightshop/lsp/workspace.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "lightshop/lsp/document_store.h"

namespace lightshop::lsp {
namespace {

namespace fs = std::filesystem;

TEST(FindScene, Directive) {
  auto s =
      find_scene("// lightshop: scene=../scenes/toy.toml\nLtColor main", std::string("/work/shaders/a.lsl"));
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->from_directive);
  EXPECT_EQ(s->path, fs::path("/work/scenes/toy.toml"));
  EXPECT_EQ(s->directive_begin, 0u);
  EXPECT_EQ(s->directive_end, 38u);
  EXPECT_EQ(std::string("// lightshop: scene=../scenes/toy.toml")
                .substr(s->path_begin, s->path_end - s->path_begin),
            "../scenes/toy.toml");
}

TEST(FindScene, DirectiveSpellings) {
  auto spaced = find_scene("  //   lightshop:  scene = toy.toml  \r\nx", std::string("/a/b.lsl"));
  ASSERT_TRUE(spaced);
  EXPECT_EQ(spaced->path, fs::path("/a/toy.toml"));
  auto absolute = find_scene("// lightshop: scene=/abs/s.toml", std::string("/a/b.lsl"));
  ASSERT_TRUE(absolute);
  EXPECT_EQ(absolute->path, fs::path("/abs/s.toml"));
  // Only the first line counts, and only this spelling.
  EXPECT_FALSE(find_scene("\n// lightshop: scene=toy.toml", std::string("/nonexistent/b.lsl")));
  EXPECT_FALSE(find_scene("// scene: toy.toml", std::string("/nonexistent/b.lsl")));
  EXPECT_FALSE(find_scene("// lightshop: scene=", std::string("/nonexistent/b.lsl")));
}

TEST(FindScene, BesideTheShader) {
  fs::path folder = fs::temp_directory_path() / "lightshop-find-scene-test";
  fs::create_directories(folder);
  std::string shader = (folder / "a.lsl").string();
  EXPECT_FALSE(find_scene("LtColor main", shader));
  std::ofstream(folder / "scene.toml") << "[[camera]]\n";
  auto s = find_scene("LtColor main", shader);
  ASSERT_TRUE(s);
  EXPECT_FALSE(s->from_directive);
  EXPECT_EQ(s->path, folder / "scene.toml");
  // The directive wins over the file beside.
  auto d = find_scene("// lightshop: scene=other.toml\n", shader);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->path, folder / "other.toml");
  // A document without a path (untitled) has no scene beside it.
  EXPECT_FALSE(find_scene("LtColor main", std::nullopt));
  fs::remove_all(folder);
}

TEST(SceneDocuments, ByNameOrLanguage) {
  Document a("file:///x/scene.toml", "toml", 1, "");
  Document b("file:///x/toy.scene.toml", "toml", 1, "");
  Document c("file:///x/toy_scene.toml", "toml", 1, "");
  Document d("file:///x/Cargo.toml", "toml", 1, "");
  Document e("file:///x/anything.toml", "lightshop-scene", 1, "");
  EXPECT_TRUE(is_scene_document(a));
  EXPECT_TRUE(is_scene_document(b));
  EXPECT_TRUE(is_scene_document(c));
  EXPECT_FALSE(is_scene_document(d));
  EXPECT_TRUE(is_scene_document(e));
}

}  // namespace
}  // namespace lightshop::lsp
