#include <gtest/gtest.h>

#include "support.h"

namespace lightshop::compiler::testing {
namespace {

TEST(Lexer, SplitsOperatorsByMaximalMunch) {
  LexOutput out = lex_text("a<<=b>>c++ != d&&e^^f");
  std::vector<std::string> want = {"a", "<<=", "b", ">>", "c", "++", "!=", "d", "&&", "e", "^^", "f"};
  EXPECT_EQ(out.texts, want);
  EXPECT_FALSE(out.diagnostics.has_errors());
}

TEST(Lexer, ClassifiesNumbersKeywordsAndTypes) {
  LexOutput out = lex_text("1 1.5 .5 1e3 2.0f 0x1F if LtVec3 vec3 foo");
  std::vector<TokenKind> kinds;
  for (const Token& t : out.tokens) kinds.push_back(t.kind);
  std::vector<TokenKind> want = {TokenKind::IntLiteral,   TokenKind::FloatLiteral, TokenKind::FloatLiteral,
                                 TokenKind::FloatLiteral, TokenKind::FloatLiteral, TokenKind::IntLiteral,
                                 TokenKind::Keyword,      TokenKind::TypeName,     TokenKind::TypeName,
                                 TokenKind::Identifier,   TokenKind::EndOfFile};
  EXPECT_EQ(kinds, want);
}

TEST(Lexer, KeepsCommentsAsTokens) {
  LexOutput out = lex_text("a // line\n/* block */ b");
  ASSERT_EQ(out.texts.size(), 4u);
  EXPECT_EQ(out.tokens[1].kind, TokenKind::LineComment);
  EXPECT_EQ(out.tokens[2].kind, TokenKind::BlockComment);
}

TEST(Lexer, SpansAreByteOffsets) {
  LexOutput out = lex_text("ab  cd");
  EXPECT_EQ(out.tokens[1].span.begin, 4u);
  EXPECT_EQ(out.tokens[1].span.end, 6u);
  EXPECT_EQ(out.sources.file(0).position(4).column, 5u);
}

TEST(Lexer, OneDiagnosticPerRunOfBadBytes) {
  LexOutput out = lex_text("a $$$ b");
  EXPECT_EQ(out.diagnostics.error_count(), 1u);
  EXPECT_EQ(out.diagnostics.all()[0].code, "E0001");
}

TEST(Lexer, ReportsMalformedNumbersAndUnterminatedComments) {
  EXPECT_EQ(lex_text("1e").diagnostics.all().at(0).code, "E0003");
  EXPECT_EQ(lex_text("0x").diagnostics.all().at(0).code, "E0003");
  EXPECT_EQ(lex_text("12abc").diagnostics.all().at(0).code, "E0003");
  EXPECT_EQ(lex_text("/* never closed").diagnostics.all().at(0).code, "E0002");
}

TEST(Lexer, AlwaysEndsWithEndOfFile) {
  for (const std::string& text :
       std::vector<std::string>{"", " ", "/*", "\x01\x02", "a", std::string("\0\0", 2)}) {
    LexOutput out = lex_text(text);
    ASSERT_FALSE(out.tokens.empty());
    EXPECT_EQ(out.tokens.back().kind, TokenKind::EndOfFile);
  }
}

}  // namespace
}  // namespace lightshop::compiler::testing
