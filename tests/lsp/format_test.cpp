// The formatter (compiler/src/format.cpp): its layout rules, that it keeps comments, that it is
// idempotent and keeps every token, and that a file that does not lex is left alone.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "lightshop/compiler/format.h"
#include "lightshop/compiler/tokens.h"

namespace lightshop::compiler {
namespace {

std::string format(const std::string& text, bool* had_errors = nullptr) {
  SourceManager sources;
  FileId id = sources.add("t.lsl", text);
  DiagnosticList diagnostics;
  std::string out = format_source(sources.file(id), id, diagnostics);
  if (had_errors) *had_errors = diagnostics.has_errors();
  return out;
}

void expect_format(const std::string& input, const std::string& expected) {
  std::string once = format(input);
  EXPECT_EQ(once, expected);
  EXPECT_EQ(format(once), once) << "not idempotent";
}

TEST(Format, BracesIndentationAndSpacing) {
  expect_format(
      "LtColor main (LtVec2 currentPixel)\n{\n    LtColor col=LtVec4(0,0,0,0);\nreturn col*2.0;}\n",
      "LtColor main(LtVec2 currentPixel)\n{\n  LtColor col = LtVec4(0, 0, 0, 0);\n  return col * 2.0;\n}\n");
}

TEST(Format, AFunctionsBodyOpensOnTheLineAfterItsSignatureAsInTheExamples) {
  expect_format("LtColor main(LtVec2 p) {\n  if (p.x > 0) {\n    return LtColor(1);\n  }\n  return LtColor(0);\n}\n",
                "LtColor main(LtVec2 p)\n{\n  if (p.x > 0) {\n    return LtColor(1);\n  }\n  return LtColor(0);\n}\n");
  // Every example is laid out so already: formatting it changes nothing.
  namespace fs = std::filesystem;
  int checked = 0;
  for (const auto& e : fs::recursive_directory_iterator(LIGHTSHOP_SOURCE_DIR "/examples")) {
    if (!e.is_regular_file() || e.path().extension() != ".lsl") continue;
    std::ifstream in(e.path());
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_EQ(format(text.str()), text.str()) << e.path();
    ++checked;
  }
  EXPECT_GT(checked, 5);
}

TEST(Format, ForLoopsKeepTheirSemicolons) {
  expect_format("void f(){for(LtInt i=0;i<4;i++){g(i);}}",
                "void f()\n{\n  for (LtInt i = 0; i < 4; i++) {\n    g(i);\n  }\n}\n");
}

TEST(Format, UnaryAndBinaryOperators) {
  expect_format("LtFloat f(LtFloat x){return -x*-2.0+!b-(+y)-a[0]++ - --c;}",
                "LtFloat f(LtFloat x)\n{\n  return -x * -2.0 + !b - (+y) - a[0]++ - --c;\n}\n");
  expect_format("LtFloat y = a>b?a:b;", "LtFloat y = a > b ? a : b;\n");
  expect_format("x+=1;y-=2;z*=3;w/=4;", "x += 1;\ny -= 2;\nz *= 3;\nw /= 4;\n");
  expect_format("b = (a&&c)||!d;", "b = (a && c) || !d;\n");
}

TEST(Format, ElseChainsAndStructs) {
  expect_format("void f(){if(a){x=1;}\nelse if(b){x=2;}else{x=3;}}",
                "void f()\n{\n  if (a) {\n    x = 1;\n  } else if (b) {\n    x = 2;\n  } else {\n    x = 3;\n  }\n}\n");
  expect_format("struct S{LtFloat a;LtRay r;};", "struct S {\n  LtFloat a;\n  LtRay r;\n};\n");
}

TEST(Format, CommentsAreKept) {
  expect_format("// lightshop: scene=scene.toml\nuniform LtFloat s=0.25;   // step\n/* block\n   comment */\nvoid f(){ // opens\n  // inside\n  x=1; /* trailing */\n}\n",
                "// lightshop: scene=scene.toml\nuniform LtFloat s = 0.25; // step\n/* block\n   comment */\nvoid f()\n{ // opens\n  // inside\n  x = 1; /* trailing */\n}\n");
}

TEST(Format, BlankLinesCollapseToOne) {
  expect_format("LtFloat a;\n\n\n\nLtFloat b;\nvoid f() {\n\n  x = 1;\n\n\n  y = 2;\n\n}\n",
                "LtFloat a;\n\nLtFloat b;\nvoid f()\n{\n  x = 1;\n\n  y = 2;\n}\n");
}

TEST(Format, ContinuationLinesAreKept) {
  expect_format("void f() {\n  col = LiOver(a,\n b);\n}\n",
                "void f()\n{\n  col = LiOver(a,\n      b);\n}\n");
}

TEST(Format, LexicalErrorsLeaveTheTextAlone) {
  bool errors = false;
  std::string text = "void f() {   x = 1 $ 2; }";
  EXPECT_EQ(format(text, &errors), text);
  EXPECT_TRUE(errors);
  EXPECT_EQ(format(""), "");
  EXPECT_EQ(format("\n\n  \n"), "");
}

TEST(Format, SyntaxErrorsStillFormat) {
  expect_format("void f( {x=", "void f( {\n  x =\n");
}

// Every program in the repository: idempotent and keeping every token.
std::vector<std::string> tokens_of(const std::string& text) {
  SourceManager sources;
  FileId id = sources.add("t.lsl", text);
  DiagnosticList d;
  std::vector<std::string> out;
  for (const Token& t : lex(sources.file(id), id, d)) out.emplace_back(t.text);
  return out;
}

TEST(Format, RepositoryProgramsAreStable) {
  namespace fs = std::filesystem;
  int checked = 0;
  for (const char* dir : {LIGHTSHOP_SOURCE_DIR "/examples", LIGHTSHOP_SOURCE_DIR "/tests/compiler",
                          LIGHTSHOP_SOURCE_DIR "/tests/lsp/robustness"}) {
    if (!fs::exists(dir)) continue;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
      if (!e.is_regular_file() || e.path().extension() != ".lsl") continue;
      std::ifstream in(e.path(), std::ios::binary);
      std::stringstream buffer;
      buffer << in.rdbuf();
      bool errors = false;
      std::string once = format(buffer.str(), &errors);
      if (errors) continue;
      EXPECT_EQ(format(once), once) << e.path();
      EXPECT_EQ(tokens_of(once), tokens_of(buffer.str())) << e.path();
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
}

}  // namespace
}  // namespace lightshop::compiler
