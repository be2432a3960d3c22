// How a shader finds its scene (docs/editors.md): the first-line directive, else scene.toml
// beside it, else none.
#include "lightshop/lsp/workspace.h"

#include <gtest/gtest.h>
#include <unistd.h>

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

// Imports in the editor (docs/editors.md): imported names are known, an imported file's error is
// shown at the import it comes through, an open document is read in place of its file, and a
// file-scope name of a program of several files is not renamed in one file.
TEST(Imports, ImportedNamesDiagnosticsAtTheImportAndOpenDocuments) {
  fs::path folder = fs::temp_directory_path() / ("lightshop-lsp-imports-" + std::to_string(::getpid()));
  fs::create_directories(folder / "lib");
  std::ofstream(folder / "lib" / "focus.lsl") << "LtFloat twice(LtFloat x) {\n  return 2.0 * x;\n}\n";
  DocumentStore documents;
  Workspace workspace(documents);
  const std::string text =
      "import \"lib/focus.lsl\";\nLtColor main(LtVec2 p) { return LtVec4(twice(p.x)); }\n";
  Document& main = documents.open("file://" + (folder / "main.lsl").string(), "lightshop", 1, text);
  const Checked& clean = workspace.check(main);
  EXPECT_TRUE(clean.analysis.diagnostics.all().empty()) << clean.analysis.diagnostics.all().front().message;
  ASSERT_EQ(clean.analysis.files.size(), 2u);
  // The use of `twice` in main.lsl refers to its definition in lib/focus.lsl.
  const compiler::Reference* use = clean.analysis.reference_at(uint32_t(text.find("twice(p.x)")));
  ASSERT_TRUE(use);
  const compiler::Symbol& twice = clean.analysis.symbols[size_t(use->symbol)];
  ASSERT_TRUE(twice.declared_at);
  EXPECT_EQ(clean.sources.file(twice.declared_at->file).path(), (folder / "lib" / "focus.lsl").string());

  // The imported file open with an error: shown at the import in main.lsl, its place a note.
  documents.open("file://" + (folder / "lib" / "focus.lsl").string(), "lightshop", 1,
                 "LtFloat twice(LtFloat x) {\n  return nope;\n}\n");
  const Checked& broken = workspace.check(main);
  ASSERT_EQ(broken.analysis.diagnostics.all().size(), 1u);
  const Diagnostic& d = broken.analysis.diagnostics.all().front();
  EXPECT_EQ(d.code, "E0200");
  EXPECT_EQ(d.span.file, broken.file);
  EXPECT_EQ(d.span.begin, 0u);
  EXPECT_NE(d.message.find("lib/focus.lsl:2:10"), std::string::npos) << d.message;
  ASSERT_FALSE(d.notes.empty());
  EXPECT_EQ(broken.sources.file(d.notes.front().span.file).path(), (folder / "lib" / "focus.lsl").string());
  fs::remove_all(folder);
}

}  // namespace
}  // namespace lightshop::lsp
