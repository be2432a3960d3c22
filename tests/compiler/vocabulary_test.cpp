// The vocabulary (compiler/src/vocabulary.def) is the one list every tool derives from: the
// lexer's keywords and types, the rule for user names, the signature printer.
#include "lightshop/compiler/vocabulary.h"

#include <gtest/gtest.h>

#include "lightshop/compiler/analysis.h"
#include "support.h"

namespace lightshop::compiler::testing {
namespace {

TEST(Vocabulary, TheLexerReadsEveryKeywordAndTypeAsSuch) {
  for (const auto* list : {&keywords(), &reserved_keywords()})
    for (const std::string& k : *list) {
      LexOutput out = lex_text(k);
      ASSERT_FALSE(out.tokens.empty()) << k;
      EXPECT_EQ(out.tokens[0].kind, TokenKind::Keyword) << k;
    }
  for (const std::string& t : lexer_type_names()) {
    LexOutput out = lex_text(t);
    ASSERT_FALSE(out.tokens.empty()) << t;
    EXPECT_EQ(out.tokens[0].kind, TokenKind::TypeName) << t;
  }
  EXPECT_EQ(lex_text("void").tokens[0].kind, TokenKind::TypeName);
}

TEST(Vocabulary, UserNamesFollowOneRule) {
  for (const char* bad :
       {"switch", "struct", "vec3", "float", "LtFoo", "LiBar", "LI_X", "gl_Y", "return", "2x", "a-b", ""})
    EXPECT_FALSE(is_valid_user_name(bad)) << bad;
  for (const char* good : {"ls_y", "x", "_tmp", "Light", "Lamp", "Ltd", "lsu_a", "LIFE"})
    EXPECT_TRUE(is_valid_user_name(good)) << good << ": " << user_name_problem(good);
  EXPECT_EQ(user_name_problem("switch"), "`switch` is a keyword");
  EXPECT_EQ(user_name_problem("vec3"), "`vec3` is a type name");
}

TEST(Vocabulary, TheCheckerAcceptsExactlyTheNamesTheRuleAccepts) {
  // What rename and the scene accept must compile as a variable name.
  for (const char* name : {"ls_y", "Ltd", "LIFE"}) {
    CompileOutput out = compile_text(std::string("LtColor main(LtVec2 currentPixel) { LtFloat ") + name +
                                     " = 1.0; return LtVec4(" + name + "); }");
    EXPECT_TRUE(out.result.ok) << name << "\n" << out.human;
  }
  CompileOutput out =
      compile_text("LtColor main(LtVec2 currentPixel) { LtFloat LtFoo = 1.0; return LtVec4(LtFoo); }");
  EXPECT_EQ(codes_of(out), std::vector<std::string>{"E0205"}) << out.human;
}

TEST(Vocabulary, HoverAndTheCheckersNotesShowOneSignature) {
  const std::string text =
      "LtFloat f(out LtFloat x, inout LtColor c) { x = 1.0; return x; }\n"
      "LtColor main(LtVec2 currentPixel) { return LtVec4(f(1.0)); }\n";
  CompileOutput out = compile_text(text);
  ASSERT_FALSE(out.result.ok);
  const std::string shown = "LtFloat f(out LtFloat x, inout LtColor c)";
  EXPECT_NE(out.human.find("candidate: " + shown), std::string::npos) << out.human;
  SourceManager sources;
  FileId id = sources.add("test.lsl", text);
  Analysis a = analyze(sources, id, CompileOptions{});
  bool found = false;
  for (const Symbol& s : a.symbols)
    if (s.name == "f") found = s.type == shown;
  EXPECT_TRUE(found);
}

// A misremembered name shares its words with the one meant, though its spelling is far off.
TEST(Vocabulary, SuggestionsMatchWordsPrefixesAndInitials) {
  const std::vector<std::string> library = {"LiGetRay", "LiOver",  "LiSampleLF", "LiWarpRay", "LiUnder",
                                            "LiTime",   "LiMouse", "LiKeyDown",  "LiAdd",     "LiMultiply"};
  EXPECT_EQ(closest_match("LiGetCameraRay", library), "LiGetRay");
  EXPECT_EQ(closest_match("LiCompositeOver", library), "LiOver");
  EXPECT_EQ(closest_match("LiSampleLightField", library), "LiSampleLF");
  EXPECT_EQ(closest_match("SampleLightField", library), "LiSampleLF");
  EXPECT_EQ(closest_match("LiMult", library), "LiMultiply");
  EXPECT_EQ(closest_match("LiKey", library), "LiKeyDown");
  // Sharing one word of two is not enough (`LiGetColor` is not `LiGetRay`).
  EXPECT_EQ(closest_match("LiKeyPressed", library), "");
  // The library's namespace alone is no match, and nothing is suggested for an unrelated name.
  EXPECT_EQ(closest_match("LiBlendTogether", library), "");
  EXPECT_EQ(closest_match("brightness", library), "");
}

TEST(Vocabulary, SuggestionsComeFromTheSameLists) {
  EXPECT_EQ(closest_match("LtVce3", type_names()), "LtVec3");
  EXPECT_EQ(closest_match("dri", ray_members()), "dir");
}

}  // namespace
}  // namespace lightshop::compiler::testing
