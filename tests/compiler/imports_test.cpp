// Imports (docs/language.md, "Imports"): files found relative to the importer and on the search
// path, each read and parsed once, names visible through imports only, every error code with
// both places, the limits checked before a file is read, and `#line` naming the right file (read
// back from glslang's own messages).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <tuple>

#include "diagnostic_codes.h"
#include "lightshop/compiler/import_files.h"
#include "support.h"

namespace lightshop::compiler::testing {
namespace {

namespace fs = std::filesystem;

constexpr const char* kMain = "LtColor main(LtVec2 p) { return LtVec4(1.0); }\n";

struct Program {
  SourceManager sources;
  CompileResult result;
  std::string human;
  std::vector<std::string> paths() const {
    std::vector<std::string> out;
    for (FileId f : result.files) out.push_back(sources.file(f).path());
    return out;
  }
};

// Compiles `root` of `files` (names to texts) with a loader over them.
Program compile_files(const std::map<std::string, std::string>& files, const std::string& root,
                      ImportLoader* loader = nullptr, Target target = Target::Glsl450) {
  Program p;
  MemoryImportLoader memory(files);
  CompileOptions options;
  options.target = target;
  options.imports = loader ? loader : &memory;
  FileId id = p.sources.add(root, files.at(root));
  p.result = compile(p.sources, id, options);
  p.human = render_human(p.result.diagnostics.all(), p.sources);
  return p;
}

std::vector<std::string> codes(const Program& p) {
  std::vector<std::string> out;
  for (const Diagnostic& d : p.result.diagnostics.all()) out.push_back(d.code);
  return out;
}

const Diagnostic& only(const Program& p) {
  EXPECT_EQ(p.result.diagnostics.all().size(), 1u) << p.human;
  static const Diagnostic none;
  return p.result.diagnostics.all().empty() ? none : p.result.diagnostics.all().front();
}

std::string path_of(const Program& p, Span s) {
  return p.sources.file(s.file).path();
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(Imports, ImportedNamesAreVisible) {
  Program p = compile_files({{"main.lsl",
                              "import \"lib/focus.lsl\";\n"
                              "LtColor main(LtVec2 p) { return LtVec4(twice(p.x)); }\n"},
                             {"lib/focus.lsl", "LtFloat twice(LtFloat x) { return 2.0 * x; }\n"}},
                            "main.lsl");
  ASSERT_TRUE(p.result.ok) << p.human;
  EXPECT_EQ(p.paths(), (std::vector<std::string>{"main.lsl", "lib/focus.lsl"}));
  EXPECT_NE(p.result.glsl.find("float twice(float x)"), std::string::npos);
}

TEST(Imports, PathsAreRelativeToTheImportingFile) {
  // lib/a.lsl's `b.lsl` is lib/b.lsl, and its `../c.lsl` is c.lsl; a top-level b.lsl is not it.
  Program p = compile_files(
      {{"main.lsl", "import \"lib/a.lsl\";\nLtColor main(LtVec2 p) { return LtVec4(fa()); }\n"},
       {"lib/a.lsl", "import \"b.lsl\";\nimport \"../c.lsl\";\nLtFloat fa() { return fb() + fc(); }\n"},
       {"lib/b.lsl", "LtFloat fb() { return 1.0; }\n"},
       {"b.lsl", "LtFloat wrong() { return 0.0; }\n"},
       {"c.lsl", "LtFloat fc() { return 2.0; }\n"}},
      "main.lsl");
  ASSERT_TRUE(p.result.ok) << p.human;
  EXPECT_EQ(p.paths(), (std::vector<std::string>{"main.lsl", "lib/a.lsl", "lib/b.lsl", "c.lsl"}));
  EXPECT_EQ(p.result.glsl.find("wrong"), std::string::npos);
}

TEST(Imports, SearchFoldersComeAfterTheImportingFilesFolder) {
  std::map<std::string, std::string> files{
      {"src/main.lsl", "import \"shared.lsl\";\nLtColor main(LtVec2 p) { return LtVec4(which()); }\n"},
      {"inc/shared.lsl", "LtFloat which() { return 1.0; }\n"}};
  MemoryImportLoader loader(files, {"inc"});
  Program p = compile_files(files, "src/main.lsl", &loader);
  ASSERT_TRUE(p.result.ok) << p.human;
  EXPECT_EQ(p.paths(), (std::vector<std::string>{"src/main.lsl", "inc/shared.lsl"}));
  files["src/shared.lsl"] = "LtFloat which() { return 2.0; }\n";
  MemoryImportLoader beside(files, {"inc"});
  Program q = compile_files(files, "src/main.lsl", &beside);
  ASSERT_TRUE(q.result.ok) << q.human;
  EXPECT_EQ(q.paths(), (std::vector<std::string>{"src/main.lsl", "src/shared.lsl"}));
}

// A imports B and C, which both import D: D is read, parsed and written once, and its names
// reach A through either.
TEST(Imports, ADiamondReadsTheSharedFileOnce) {
  std::map<std::string, std::string> files{
      {"a.lsl",
       "import \"b.lsl\";\nimport \"c.lsl\";\n"
       "LtColor main(LtVec2 p) { return shade(left()) + shade(right()); }\n"},
      {"b.lsl", "import \"d.lsl\";\nLayer left() { return Layer(LtVec4(1.0), kHalf); }\n"},
      {"c.lsl", "import \"./d.lsl\";\nLayer right() { return Layer(LtVec4(0.5), kHalf); }\n"},
      {"d.lsl",
       "struct Layer { LtVec4 color; LtFloat weight; };\nconst LtFloat kHalf = 0.5;\n"
       "LtVec4 shade(Layer l) { return l.color * l.weight; }\n"}};
  struct Counting : MemoryImportLoader {
    using MemoryImportLoader::MemoryImportLoader;
    std::map<std::string, int> reads;
    ImportText read(const ImportFound& f, size_t max) override {
      ++reads[f.path];
      return MemoryImportLoader::read(f, max);
    }
  } loader(files);
  Program p = compile_files(files, "a.lsl", &loader);
  ASSERT_TRUE(p.result.ok) << p.human;
  EXPECT_EQ(p.paths(), (std::vector<std::string>{"a.lsl", "b.lsl", "d.lsl", "c.lsl"}));
  EXPECT_EQ(loader.reads["d.lsl"], 1);
  EXPECT_EQ(count(p.result.glsl, "struct lss_Layer {"), 1u);
  EXPECT_EQ(count(p.result.glsl, "const float kHalf"), 1u);
  EXPECT_EQ(count(p.result.glsl, "vec4 shade("), 1u);
  // Deterministic: the same files give the same bytes.
  Program again = compile_files(files, "a.lsl");
  EXPECT_EQ(p.result.glsl, again.result.glsl);
  EXPECT_TRUE(glslang_accepts(p.result.glsl, Target::Glsl450));
}

TEST(Imports, EveryTargetCompilesAProgramOfSeveralFiles) {
  std::map<std::string, std::string> files{
      {"a.lsl",
       "import \"b.lsl\";\nuniform LtFloat gain = 1.0;\n"
       "LtColor main(LtVec2 p) { return LtVec4(scaled(p.x) * gain); }\n"},
      {"b.lsl", "uniform LtBool on = true;\nLtFloat scaled(LtFloat x) { return on ? x * 0.5 : 0.0; }\n"}};
  for (Target t : {Target::Glsl330, Target::Glsl450, Target::GlslEs300, Target::SpirV}) {
    Program p = compile_files(files, "a.lsl", nullptr, t);
    EXPECT_TRUE(p.result.ok) << target_name(t) << "\n" << p.human;
    ASSERT_EQ(p.result.interface.uniforms.size(), 2u);
  }
}

// ---------------------------------------------------------------- errors, with both places
TEST(Imports, AMissingFileIsE0700WithWhereItLookedAndWhatWasMeant) {
  Program p = compile_files({{"main.lsl", "import \"lib/focuss.lsl\";\n" + std::string(kMain)},
                             {"lib/focus.lsl", "LtFloat twice(LtFloat x) { return 2.0 * x; }\n"}},
                            "main.lsl");
  const Diagnostic& d = only(p);
  EXPECT_EQ(d.code, codes::kImportNotFound);
  EXPECT_EQ(d.message, "cannot find `lib/focuss.lsl` to import");
  EXPECT_EQ(path_of(p, d.span), "main.lsl");
  EXPECT_NE(p.human.find("did you mean `lib/focus.lsl`?"), std::string::npos) << p.human;
  ASSERT_EQ(d.fixes.size(), 1u);
  EXPECT_EQ(d.fixes[0].replacement, "\"lib/focus.lsl\"");
  EXPECT_TRUE(p.result.glsl.empty());
}

TEST(Imports, AProgramGivenAsTextAloneCannotImport) {
  CompileOutput out = compile_text("import \"focus.lsl\";\n" + std::string(kMain));
  EXPECT_EQ(codes_of(out), std::vector<std::string>{std::string(codes::kImportNotFound)});
  EXPECT_NE(out.human.find("given as text alone"), std::string::npos) << out.human;
}

TEST(Imports, ACycleIsE0701AtTheImportThatClosesIt) {
  Program p = compile_files({{"main.lsl", "import \"a.lsl\";\n" + std::string(kMain)},
                             {"a.lsl", "import \"b.lsl\";\nLtFloat fa() { return 1.0; }\n"},
                             {"b.lsl", "import \"a.lsl\";\nLtFloat fb() { return 1.0; }\n"}},
                            "main.lsl");
  const Diagnostic& d = only(p);
  EXPECT_EQ(d.code, codes::kImportCycle);
  EXPECT_EQ(path_of(p, d.span), "b.lsl");
  EXPECT_EQ(
      d.message,
      "import cycle: `a.lsl`, which imports `b.lsl`, which imports `a.lsl`; a file cannot import itself");
  ASSERT_FALSE(d.notes.empty());
  EXPECT_EQ(path_of(p, d.notes[0].span), "a.lsl");  // the other import of the cycle
}

TEST(Imports, AFileImportingItselfIsACycle) {
  Program p = compile_files({{"main.lsl", "import \"main.lsl\";\n" + std::string(kMain)}}, "main.lsl");
  EXPECT_EQ(codes(p), std::vector<std::string>{std::string(codes::kImportCycle)});
}

TEST(Imports, ANameDefinedInTwoFilesIsE0702NamingBoth) {
  Program p = compile_files(
      {{"main.lsl", "import \"lib.lsl\";\nLtFloat twice(LtFloat y) { return y; }\n" + std::string(kMain)},
       {"lib.lsl", "LtFloat twice(LtFloat x) { return 2.0 * x; }\n"}},
      "main.lsl");
  const Diagnostic& d = only(p);
  EXPECT_EQ(d.code, codes::kDefinedInTwoFiles);
  EXPECT_EQ(path_of(p, d.span), "main.lsl");
  ASSERT_FALSE(d.notes.empty());
  EXPECT_EQ(path_of(p, d.notes[0].span), "lib.lsl");
  // Globals and structs too.
  Program g =
      compile_files({{"main.lsl", "import \"lib.lsl\";\nconst LtFloat k = 1.0;\nstruct S { LtFloat a; };\n" +
                                      std::string(kMain)},
                     {"lib.lsl", "const LtFloat k = 2.0;\nstruct S { LtFloat b; };\n"}},
                    "main.lsl");
  EXPECT_EQ(codes(g), (std::vector<std::string>{std::string(codes::kDefinedInTwoFiles),
                                                std::string(codes::kDefinedInTwoFiles)}))
      << g.human;
}

TEST(Imports, AnImportInsideAFunctionIsE0703) {
  Program p = compile_files(
      {{"main.lsl", "LtColor main(LtVec2 p) {\n  import \"lib.lsl\";\n  return LtVec4(1.0);\n}\n"},
       {"lib.lsl", "LtFloat f() { return 1.0; }\n"}},
      "main.lsl");
  const Diagnostic& d = only(p);
  EXPECT_EQ(d.code, codes::kImportNotAtFileScope);
  EXPECT_EQ(p.sources.file(d.span.file).position(d.span.begin).line, 2u);
  EXPECT_TRUE(p.paths().size() == 1) << "an import inside a function is not loaded";
  Program q = compile_files({{"main.lsl", "import lib;\n" + std::string(kMain)}}, "main.lsl");
  EXPECT_EQ(codes(q), std::vector<std::string>{std::string(codes::kImportNotAtFileScope)});
}

TEST(Imports, ANameOfAFileNotImportedIsE0706) {
  // k.lsl imports d.lsl and j.lsl; j.lsl names d.lsl's constant without importing it.
  Program p = compile_files({{"k.lsl",
                              "import \"d.lsl\";\nimport \"j.lsl\";\n"
                              "LtColor main(LtVec2 p) { return LtVec4(k2()); }\n"},
                             {"d.lsl", "const LtFloat kHalf = 0.5;\n"},
                             {"j.lsl", "LtFloat k2() { return kHalf; }\n"}},
                            "k.lsl");
  const Diagnostic& d = only(p);
  EXPECT_EQ(d.code, codes::kNotImported);
  EXPECT_EQ(path_of(p, d.span), "j.lsl");
  ASSERT_FALSE(d.notes.empty());
  EXPECT_EQ(path_of(p, d.notes[0].span), "d.lsl");
  // Through an import of an import, the name is visible.
  Program q =
      compile_files({{"a.lsl", "import \"b.lsl\";\nLtColor main(LtVec2 p) { return LtVec4(kHalf); }\n"},
                     {"b.lsl", "import \"d.lsl\";\n"},
                     {"d.lsl", "const LtFloat kHalf = 0.5;\n"}},
                    "a.lsl");
  EXPECT_TRUE(q.result.ok) << q.human;
}

TEST(Imports, ErrorsInAnImportedFileNameThatFile) {
  Program p = compile_files({{"main.lsl", "import \"lib.lsl\";\n" + std::string(kMain)},
                             {"lib.lsl", "LtFloat f() {\n  return undefined_name;\n}\n"}},
                            "main.lsl");
  const Diagnostic& d = only(p);
  EXPECT_EQ(d.code, codes::kUnknownName);
  EXPECT_EQ(path_of(p, d.span), "lib.lsl");
  EXPECT_EQ(p.sources.file(d.span.file).position(d.span.begin).line, 2u);
}

// ---------------------------------------------------------------- limits, before reading
struct Generated : ImportLoader {
  // `f0.lsl` imports `f1.lsl`, ... (a chain), or main imports `w0.lsl` .. `wN.lsl` (wide).
  size_t bytes_each = 10;
  int reads = 0;
  size_t last_max = 0;
  ImportFound find(const std::string&, const std::string& spec) override {
    ImportFound f;
    f.status = ImportFound::Status::Found;
    f.path = spec;
    return f;
  }
  ImportText read(const ImportFound& f, size_t max) override {
    ++reads;
    last_max = max;
    ImportText t;
    if (bytes_each > max) {
      t.status = ImportText::Status::TooLarge;
      return t;
    }
    t.status = ImportText::Status::Ok;
    int n = std::atoi(f.path.c_str() + 1);
    t.text = f.path[0] == 'f' ? "import \"f" + std::to_string(n + 1) + ".lsl\";\n" : "";
    t.text.resize(std::max(t.text.size(), bytes_each), ' ');
    return t;
  }
};

TEST(Imports, ImportsNestedPastTheLimitAreE0704AndTheDeeperFileIsNotRead) {
  Generated loader;
  Program p = compile_files({{"main.lsl", "import \"f1.lsl\";\n" + std::string(kMain)}}, "main.lsl", &loader);
  EXPECT_EQ(codes(p), std::vector<std::string>{std::string(codes::kImportLimit)}) << p.human;
  EXPECT_EQ(loader.reads, kMaxImportDepth);
  EXPECT_EQ(p.result.files.size(), size_t(kMaxImportDepth) + 1);
}

TEST(Imports, MoreFilesThanTheLimitAreE0704) {
  Generated loader;
  std::string text;
  for (size_t i = 0; i < kMaxProgramFiles + 5; ++i) text += "import \"w" + std::to_string(i) + ".lsl\";\n";
  Program p = compile_files({{"main.lsl", text + kMain}}, "main.lsl", &loader);
  EXPECT_EQ(loader.reads, int(kMaxProgramFiles) - 1);
  EXPECT_EQ(codes(p).front(), codes::kImportLimit);
  EXPECT_EQ(p.result.files.size(), kMaxProgramFiles);
}

TEST(Imports, TextPastTheProgramsLimitIsE0704AndTheLoaderIsToldTheBytesLeft) {
  Generated loader;
  loader.bytes_each = kMaxProgramBytes / 3;
  std::string text = "import \"w0.lsl\";\nimport \"w1.lsl\";\nimport \"w2.lsl\";\n" + std::string(kMain);
  Program p = compile_files({{"main.lsl", text}}, "main.lsl", &loader);
  EXPECT_EQ(codes(p), std::vector<std::string>{std::string(codes::kImportLimit)}) << p.human;
  EXPECT_EQ(loader.last_max, kMaxProgramBytes - text.size() - 2 * loader.bytes_each);
  EXPECT_EQ(p.result.files.size(), 3u);
}

// ---------------------------------------------------------------- #line, read back from glslang
TEST(Imports, LineDirectivesNameEachFileAsItsSourceString) {
  std::map<std::string, std::string> files{
      {"main.lsl", "import \"lib.lsl\";\n\nLtColor main(LtVec2 p) {\n  return LtVec4(twice(p.x));\n}\n"},
      {"lib.lsl", "// a helper\nLtFloat twice(LtFloat x) {\n  return 2.0 * x;\n}\n"}};
  Program p = compile_files(files, "main.lsl");
  ASSERT_TRUE(p.result.ok) << p.human;
  EXPECT_NE(p.result.glsl.find("#line 2 2\nfloat twice(float x) {"), std::string::npos) << p.result.glsl;
  EXPECT_NE(p.result.glsl.find("#line 3 1\nvec4 ls_main(vec2 p) {"), std::string::npos) << p.result.glsl;
  // An error glslang finds in each function's text comes back at the line of the file it is in.
  for (const auto& [from, to, file, line] :
       {std::tuple<std::string, std::string, std::string, uint32_t>{"2.0 * x;", "2.0 * x + nope1;", "lib.lsl",
                                                                    3},
        {"vec4(twice(p.x));", "vec4(twice(p.x) + nope2);", "main.lsl", 4}}) {
    std::string glsl = p.result.glsl;
    size_t at = glsl.find(from);
    ASSERT_NE(at, std::string::npos);
    glsl.replace(at, from.size(), to);
    std::string log;
    ASSERT_FALSE(glslang_accepts(glsl, Target::Glsl450, &log));
    DiagnosticList mapped = map_driver_log(log, p.sources, p.result.files);
    ASSERT_FALSE(mapped.all().empty()) << log;
    const Diagnostic& d = mapped.all().front();
    EXPECT_EQ(p.sources.file(d.span.file).path(), file) << log;
    EXPECT_EQ(p.sources.file(d.span.file).position(d.span.begin).line, line) << log;
  }
}

// ---------------------------------------------------------------- files
struct TempDir {
  fs::path path = fs::temp_directory_path() / ("imports_test_" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

Program compile_file(const fs::path& root, const std::vector<ImportFolder>& search) {
  Program p;
  FileImportLoader loader(search);
  CompileOptions options;
  options.imports = &loader;
  FileId id = p.sources.add(root.string(), read_file(root));
  p.result = compile(p.sources, id, options);
  p.human = render_human(p.result.diagnostics.all(), p.sources);
  return p;
}

TEST(ImportFiles, FilesAreFoundBesideTheImporterThenOnTheSearchPathInOrder) {
  TempDir t;
  fs::create_directories(t.path / "src");
  fs::create_directories(t.path / "one");
  fs::create_directories(t.path / "two");
  write_file(t.path / "src" / "main.lsl",
             "import \"x.lsl\";\nLtColor main(LtVec2 p) { return LtVec4(x()); }\n");
  write_file(t.path / "two" / "x.lsl", "LtFloat x() { return 2.0; }\n");
  Program p = compile_file(t.path / "src" / "main.lsl", {{t.path / "one", ""}, {t.path / "two", ""}});
  ASSERT_TRUE(p.result.ok) << p.human;
  EXPECT_EQ(p.paths().back(), (t.path / "two" / "x.lsl").string());
  write_file(t.path / "one" / "x.lsl", "LtFloat x() { return 1.0; }\n");
  EXPECT_EQ(
      compile_file(t.path / "src" / "main.lsl", {{t.path / "one", ""}, {t.path / "two", ""}}).paths().back(),
      (t.path / "one" / "x.lsl").string());
  write_file(t.path / "src" / "x.lsl", "LtFloat x() { return 0.0; }\n");
  EXPECT_EQ(compile_file(t.path / "src" / "main.lsl", {{t.path / "one", ""}}).paths().back(),
            (t.path / "src" / "x.lsl").string());
}

TEST(ImportFiles, TheLibraryIsFoundByItsName) {
  TempDir t;
  fs::create_directories(t.path / "library");
  write_file(t.path / "library" / "focus.lsl", "LtFloat refocus(LtFloat x) { return x; }\n");
  write_file(t.path / "main.lsl",
             "import \"lightshop/focus.lsl\";\nLtColor main(LtVec2 p) { return LtVec4(refocus(1.0)); }\n");
  ::setenv("LIGHTSHOP_LIBRARY_DIR", (t.path / "library").c_str(), 1);
  Program p = compile_file(t.path / "main.lsl", import_search_path({}));
  ::unsetenv("LIGHTSHOP_LIBRARY_DIR");
  ASSERT_TRUE(p.result.ok) << p.human;
  EXPECT_EQ(p.paths().back(), (t.path / "library" / "focus.lsl").string());
  // Without the prefix the library is not on the search path.
  EXPECT_EQ(library_folder().prefix, "lightshop");
}

TEST(ImportFiles, TheEnvironmentsFoldersComeAfterTheCommandLines) {
  TempDir t;
  ::setenv("LIGHTSHOP_INCLUDE_PATH", ("::" + (t.path / "a").string() + ":" + (t.path / "b").string()).c_str(),
           1);
  std::vector<ImportFolder> search = import_search_path({t.path / "cli"});
  ::unsetenv("LIGHTSHOP_INCLUDE_PATH");
  ASSERT_EQ(search.size(), 4u);
  EXPECT_EQ(search[0].folder, t.path / "cli");
  EXPECT_EQ(search[1].folder, t.path / "a");
  EXPECT_EQ(search[2].folder, t.path / "b");
  EXPECT_EQ(search[3].prefix, "lightshop");
}

TEST(ImportFiles, AFolderOrFifoIsE0705AndNeverOpened) {
  TempDir t;
  fs::create_directories(t.path / "dir.lsl");
  ASSERT_EQ(::mkfifo((t.path / "fifo.lsl").c_str(), 0600), 0);
  for (const char* name : {"dir.lsl", "fifo.lsl"}) {
    write_file(t.path / "main.lsl", "import \"" + std::string(name) + "\";\n" + kMain);
    Program p = compile_file(t.path / "main.lsl", {});
    EXPECT_EQ(codes(p), std::vector<std::string>{std::string(codes::kImportUnreadable)}) << p.human;
  }
}

TEST(ImportFiles, AnotherNameOfTheSameFileIsOneFile) {
  TempDir t;
  fs::create_directories(t.path / "lib");
  write_file(t.path / "lib" / "d.lsl", "const LtFloat kD = 1.0;\n");
  fs::create_symlink(t.path / "lib", t.path / "alias");
  write_file(t.path / "main.lsl",
             "import \"lib/d.lsl\";\nimport \"alias/d.lsl\";\nimport \"lib/../lib/d.lsl\";\n"
             "LtColor main(LtVec2 p) { return LtVec4(kD); }\n");
  Program p = compile_file(t.path / "main.lsl", {});
  ASSERT_TRUE(p.result.ok) << p.human;
  EXPECT_EQ(p.result.files.size(), 2u);
}

// ---------------------------------------------------------------- lsc
TEST(LscImports, DepsPrintsEveryFileTheProgramReadsInLineOrder) {
  TempDir t;
  fs::create_directories(t.path / "lib");
  fs::create_directories(t.path / "inc");
  write_file(t.path / "main.lsl",
             "import \"lib/b.lsl\";\nimport \"shared.lsl\";\n"
             "LtColor main(LtVec2 p) { return LtVec4(fb() + fs()); }\n");
  write_file(t.path / "lib" / "b.lsl", "import \"d.lsl\";\nLtFloat fb() { return fd(); }\n");
  write_file(t.path / "lib" / "d.lsl", "LtFloat fd() { return 1.0; }\n");
  write_file(t.path / "inc" / "shared.lsl", "import \"../lib/d.lsl\";\nLtFloat fs() { return fd(); }\n");
  const std::string lsc = std::string(LSC_PATH) + " --no-scene ";
  std::string out;
  ASSERT_EQ(
      run_command("cd " + t.path.string() + " && " + lsc + "--deps --include-dir inc main.lsl 2>/dev/null",
                  &out),
      0)
      << out;
  EXPECT_EQ(out, "main.lsl\nlib/b.lsl\nlib/d.lsl\ninc/shared.lsl\n");
  // Without the folder the import is missing: E0700 on stderr, exit 1, the files read so far on stdout.
  ASSERT_EQ(
      run_command("cd " + t.path.string() + " && " + lsc + "--deps main.lsl 2>" + (t.path / "err").string(),
                  &out),
      1);
  EXPECT_EQ(out, "main.lsl\nlib/b.lsl\nlib/d.lsl\n");
  EXPECT_NE(read_file(t.path / "err").find("main.lsl:2:8: error[E0700]: cannot find `shared.lsl` to import"),
            std::string::npos)
      << read_file(t.path / "err");
  // The environment's folders are on the search path too.
  ASSERT_EQ(run_command("cd " + t.path.string() + " && LIGHTSHOP_INCLUDE_PATH=" + (t.path / "inc").string() +
                            " " + lsc + "--deps main.lsl",
                        &out),
            0)
      << out;
  EXPECT_EQ(out, "main.lsl\nlib/b.lsl\nlib/d.lsl\n" + (t.path / "inc" / "shared.lsl").string() + "\n");
  // The GLSL names each file by its line of --deps.
  ASSERT_EQ(
      run_command("cd " + t.path.string() + " && " + lsc + "--include-dir inc main.lsl -o out.glsl", &out), 0)
      << out;
  std::string glsl = read_file(t.path / "out.glsl");
  EXPECT_NE(glsl.find("#line 1 3\nfloat fd()"), std::string::npos) << glsl;
  EXPECT_NE(glsl.find("#line 2 4\nfloat fs()"), std::string::npos) << glsl;
  EXPECT_EQ(count(glsl, "float fd()"), 1u);
}

TEST(LscImports, DepfileIsAMakeRuleWrittenBesideTheOutput) {
  TempDir t;
  fs::create_directories(t.path / "my lib");
  write_file(t.path / "main.lsl",
             "import \"my lib/b.lsl\";\nLtColor main(LtVec2 p) { return LtVec4(fb()); }\n");
  write_file(t.path / "my lib" / "b.lsl", "LtFloat fb() { return 1.0; }\n");
  std::string out;
  const std::string lsc = std::string(LSC_PATH) + " --no-scene ";
  ASSERT_EQ(
      run_command("cd " + t.path.string() + " && " + lsc + "main.lsl -o out.glsl --depfile out.d", &out), 0)
      << out;
  EXPECT_EQ(read_file(t.path / "out.d"), "out.glsl: \\\n  main.lsl \\\n  my\\ lib/b.lsl\n");
  EXPECT_EQ(run_command(lsc + (t.path / "main.lsl").string() + " --depfile x.d", &out), 2) << "needs -o";
  EXPECT_EQ(run_command(lsc + (t.path / "main.lsl").string() + " --deps -o x.glsl", &out), 2);
  EXPECT_EQ(run_command(lsc + "--include-dir " + (t.path / "main.lsl").string() + " " +
                            (t.path / "main.lsl").string(),
                        &out),
            2)
      << "--include-dir names a folder";
}

}  // namespace

// For the coverage of every code (codes_test.cpp): the import codes, from programs of several
// files (E0703 is also in the fail suite).
std::set<std::string> codes_of_programs_of_several_files() {
  std::set<std::string> out;
  auto add = [&](const Program& p) {
    for (const std::string& c : codes(p)) out.insert(c);
  };
  add(compile_files({{"m.lsl", "import \"nope.lsl\";\n" + std::string(kMain)}}, "m.lsl"));
  add(compile_files({{"m.lsl", "import \"m.lsl\";\n" + std::string(kMain)}}, "m.lsl"));
  add(compile_files({{"m.lsl", "import \"l.lsl\";\nconst LtFloat k = 1.0;\n" + std::string(kMain)},
                     {"l.lsl", "const LtFloat k = 2.0;\n"}},
                    "m.lsl"));
  add(compile_files({{"m.lsl", "LtColor main(LtVec2 p) {\n  import \"l.lsl\";\n  return LtVec4(1.0);\n}\n"}},
                    "m.lsl"));
  Generated deep;
  add(compile_files({{"m.lsl", "import \"f1.lsl\";\n" + std::string(kMain)}}, "m.lsl", &deep));
  add(compile_files(
      {{"k.lsl", "import \"d.lsl\";\nimport \"j.lsl\";\nLtColor main(LtVec2 p) { return LtVec4(k2()); }\n"},
       {"d.lsl", "const LtFloat kHalf = 0.5;\n"},
       {"j.lsl", "LtFloat k2() { return kHalf; }\n"}},
      "k.lsl"));
  TempDir t;
  fs::create_directories(t.path / "dir.lsl");
  write_file(t.path / "m.lsl", "import \"dir.lsl\";\n" + std::string(kMain));
  add(compile_file(t.path / "m.lsl", {}));
  return out;
}

}  // namespace lightshop::compiler::testing
