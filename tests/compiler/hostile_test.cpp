// Hostile input: every case must end in a clean error or a success, never a crash or a hang.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string_view>

#include "support.h"

namespace lightshop::compiler::testing {
namespace {

// UTF-8 characters (bytes that do not continue one) in `line`.
uint32_t characters(std::string_view line) {
  return uint32_t(std::count_if(line.begin(), line.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

// Checks every diagnostic `text` gets and returns how many there were.
size_t expect_clean(const std::string& text, bool should_fail = true) {
  CompileOutput out = compile_text(text);
  if (should_fail) {
    EXPECT_FALSE(out.result.ok);
    EXPECT_TRUE(out.result.diagnostics.has_errors());
  }
  // Every place a diagnostic or note names lies inside its file, so rendering it cannot read
  // outside the text, and every diagnostic is rendered at its place: `FILE:LINE:COL` of the span's
  // first byte, a column at most one past the end of its line.
  for (const Diagnostic& d : out.result.diagnostics.all()) {
    const SourceFile& file = out.sources.file(d.span.file);
    EXPECT_LE(d.span.begin, d.span.end) << d.code << ": " << d.message;
    EXPECT_LE(d.span.end, uint32_t(file.text().size())) << d.code << ": " << d.message;
    for (const DiagnosticNote& note : d.notes) {
      if (!note.has_span) continue;
      EXPECT_LE(note.span.begin, note.span.end) << d.code << " note: " << note.message;
      EXPECT_LE(note.span.end, uint32_t(out.sources.file(note.span.file).text().size())) << note.message;
    }
    const LineColumn at = file.position(d.span.begin);
    EXPECT_LE(at.line, file.line_count()) << d.code << ": " << d.message;
    EXPECT_LE(at.column, characters(file.line_text(at.line)) + 1) << d.code << ": " << d.message;
    const std::string place = file.path() + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) +
                              ": " + (d.severity == Severity::Error ? "error" : "warning") + "[" + d.code +
                              "]";
    EXPECT_NE(out.human.find(place), std::string::npos) << place << " is not rendered:\n" << out.human;
  }
  return out.result.diagnostics.all().size();
}

TEST(Hostile, EmptyAndWhitespaceFiles) {
  expect_clean("");
  expect_clean("   \n\t\n");
}

TEST(Hostile, RandomBytes) {
  std::mt19937 rng(1234);
  size_t checked = 0;
  for (int round = 0; round < 200; ++round) {
    std::string text(size_t(rng() % 400), '\0');
    for (char& c : text) c = char(rng() % 256);
    checked += expect_clean(text, false);
  }
  EXPECT_GT(checked, 200u) << "random bytes should get diagnostics to check";
}

TEST(Hostile, RandomTokens) {
  size_t checked = 0;
  const char* pieces[] = {"LtColor", "main", "(",   ")",          "{",        "}",     ";",    "LtVec2", "p",
                          "return",  "=",    "+",   "if",         "for",      "1",     "2.5",  ",",      "[",
                          "]",       ".",    "xyz", "LiSampleLF", "LiGetRay", "while", "else", "?",      ":"};
  std::mt19937 rng(42);
  for (int round = 0; round < 300; ++round) {
    std::string text;
    int n = int(rng() % 60);
    for (int i = 0; i < n; ++i) text += std::string(pieces[rng() % (sizeof pieces / sizeof *pieces)]) + " ";
    checked += expect_clean(text, false);
  }
  EXPECT_GT(checked, 300u) << "random tokens should get diagnostics to check";
}

TEST(Hostile, NulBytes) {
  expect_clean(std::string("LtColor main(LtVec2 p) {\0 return LtVec4(0); }", 46));
}

TEST(Hostile, HugeIdentifier) {
  CompileOutput out = compile_text("LtColor main(LtVec2 p) { LtFloat " + std::string(100000, 'a') +
                                   " = 1.0; return LtVec4(0); }");
  EXPECT_FALSE(out.result.ok);
  EXPECT_EQ(codes_of(out).at(0), "E0004");
}

TEST(Hostile, DeepParentheses) {
  std::string text = "LtColor main(LtVec2 p) { LtFloat x = " + std::string(100000, '(') + "1.0" +
                     std::string(100000, ')') + "; return LtVec4(x); }";
  CompileOutput out = compile_text(text);
  EXPECT_FALSE(out.result.ok);
  EXPECT_EQ(codes_of(out), std::vector<std::string>{"E0101"});
}

TEST(Hostile, DeepBlocksAndUnaryChains) {
  expect_clean("LtColor main(LtVec2 p) { " + std::string(100000, '{') + std::string(100000, '}') +
               " return LtVec4(0); }");
  expect_clean("LtColor main(LtVec2 p) { LtFloat x = " + std::string(100000, '-') +
               "1.0; return LtVec4(x); }");
  expect_clean("LtColor main(LtVec2 p) { " + std::string(100000, '{'));
}

std::string repeat(const std::string& piece, int n, const std::string& separator = "") {
  std::string out;
  for (int i = 0; i < n; ++i) out += (i ? separator : "") + piece;
  return out;
}

// `else if` arms are a chain, not nesting: a flat 300-arm chain compiles (and glslang takes it);
// the arms have their own limit, so 100 000 of them are one error, not a stack overflow.
TEST(Hostile, ElseIfChainsHaveTheirOwnLimit) {
  auto chain = [](int arms) {
    std::string s = "LtColor main(LtVec2 p) { LtFloat y = 0.0; if (p.x < 0.0) { y = 0.0; }";
    for (int i = 1; i < arms; ++i)
      s += " else if (p.x < " + std::to_string(i) + ".0) { y = " + std::to_string(i) + ".0; }";
    return s + " else { y = 1.0; } return LtVec4(y); }";
  };
  for (int arms : {300, 1024}) {
    CompileOutput fine = compile_text(chain(arms));
    EXPECT_TRUE(fine.result.ok) << arms << "\n" << fine.human.substr(0, 2000);
  }
  for (int arms : {1026, 100000}) {
    CompileOutput over = compile_text(chain(arms));
    EXPECT_EQ(codes_of(over), std::vector<std::string>{"E0101"}) << over.human.substr(0, 2000);
    EXPECT_NE(over.human.find("chain has more than 1024 arms"), std::string::npos)
        << over.human.substr(0, 2000);
  }
}

// Chains are built by loops, not recursion, so the nesting limit alone did not bound them: the
// checker and the writer recursed 20 000 levels deep and overflowed the stack.
TEST(Hostile, LongOperatorChainsAreOneLimitError) {
  for (int n : {20000, 10000}) {
    CompileOutput sum = compile_text("LtColor main(LtVec2 p) { LtFloat x = " + repeat("1.0", n, " + ") +
                                     "; return LtVec4(x); }");
    EXPECT_EQ(codes_of(sum), std::vector<std::string>{"E0101"}) << sum.human.substr(0, 2000);
    EXPECT_NE(sum.human.find("deeper than 1024 levels"), std::string::npos) << sum.human.substr(0, 2000);
  }
  CompileOutput swizzles = compile_text("LtColor main(LtVec2 p) { LtVec4 v = LtVec4(1.0); LtVec4 w = v" +
                                        repeat(".xyzw", 100000) + "; return w; }");
  EXPECT_EQ(codes_of(swizzles), std::vector<std::string>{"E0101"});
  CompileOutput indexes = compile_text("LtColor main(LtVec2 p) { LtVec4 v = LtVec4(1.0); LtFloat w = v" +
                                       repeat(".x", 3000) + "; return LtVec4(w); }");
  EXPECT_EQ(codes_of(indexes), std::vector<std::string>{"E0101"});
  // Chains nested in parentheses add up: 200 levels of 10-term sums.
  std::string nested = "1.0";
  for (int i = 0; i < 200; ++i) nested = "(" + nested + " + " + repeat("1.0", 9, " + ") + ")";
  CompileOutput deep =
      compile_text("LtColor main(LtVec2 p) { LtFloat x = " + nested + "; return LtVec4(x); }");
  EXPECT_EQ(codes_of(deep), std::vector<std::string>{"E0101"});
  // Below the limit a long chain compiles, and glslang takes its GLSL.
  CompileOutput fine = compile_text("LtColor main(LtVec2 p) { LtFloat x = " + repeat("1.0", 1000, " + ") +
                                    "; return LtVec4(x); }");
  EXPECT_TRUE(fine.result.ok) << fine.human.substr(0, 2000);
  CompileOutput fine_swizzles = compile_text("LtColor main(LtVec2 p) { LtVec4 v = LtVec4(1.0); return v" +
                                             repeat(".wzyx", 1000) + "; }");
  EXPECT_TRUE(fine_swizzles.result.ok) << fine_swizzles.human.substr(0, 2000);
}

// Calls and constructors with very many arguments (200 000, 1 MB of text) are one clear error, in
// time linear in the arguments: the evaluation-order check pairs only the operands that access a
// variable, up to its comparison limit (a quadratic walk over every pair took minutes).
TEST(Hostile, CallsWithVeryManyArgumentsAreOneError) {
  const int n = 200000;
  const std::string f = "LtFloat f(LtFloat x) { return x; }\n";
  CompileOutput literals = compile_text(f + "LtColor main(LtVec2 p) { LtFloat s = f(" +
                                        repeat("1.0", n, ", ") + "); return LtVec4(s); }");
  EXPECT_EQ(codes_of(literals), std::vector<std::string>{"E0305"}) << literals.human.substr(0, 2000);
  CompileOutput names = compile_text(f + "LtColor main(LtVec2 p) { LtFloat x = 1.0; LtFloat s = max(" +
                                     repeat("f(x)", n, ", ") + "); return LtVec4(s); }");
  // (and past the comparison limit, E0320 says the expression is too large to check)
  EXPECT_EQ(codes_of(names), (std::vector<std::string>{"E0305", "E0320"})) << names.human.substr(0, 2000);
  CompileOutput constructor = compile_text("LtColor main(LtVec2 p) { LtFloat x = 1.0; return LtVec4(" +
                                           repeat("x++", n, ", ") + "); }");
  ASSERT_FALSE(codes_of(constructor).empty());
  EXPECT_EQ(codes_of(constructor)[0], "E0307") << constructor.human.substr(0, 2000);
  for (const std::string& code : codes_of(constructor))
    EXPECT_TRUE(code == "E0307" || code == "E0320") << code;
  // Within the arity, unsequenced writes are still found.
  CompileOutput writes =
      compile_text("LtColor main(LtVec2 p) { LtFloat x = 1.0; return LtVec4(x++, x++, x, x); }");
  EXPECT_EQ(codes_of(writes), std::vector<std::string>{"E0320"}) << writes.human.substr(0, 2000);
}

// Each unknown name or function is compared with every name in scope for a "did you mean": a
// program of 20 000 misspelt names (0.5 MB) took 17 s in `lsc --check`. Each is still an error
// (the first 1 000 are kept, as for any program), but only the first 256 of a check get a
// suggestion, and a name is compared only with names of a near length, without allocating.
TEST(Hostile, ThousandsOfUnknownNamesGetSuggestionsForTheFirstOnly) {
  std::string body;
  for (int i = 0; i < 20000; ++i) body += "  radus = 1.0;\n";
  CompileOutput out = compile_text("LtColor main(LtVec2 p) {\n  LtFloat radius = 0.0;\n" + body +
                                   "  return LtVec4(radius); }");
  const std::vector<std::string> codes = codes_of(out);
  EXPECT_EQ(codes.size(), 1000u);
  for (const std::string& code : codes) EXPECT_EQ(code, "E0200");
  size_t suggestions = 0;
  for (size_t at = out.human.find("did you mean `radius`?"); at != std::string::npos;
       at = out.human.find("did you mean `radius`?", at + 1))
    ++suggestions;
  EXPECT_EQ(suggestions, 256u);
}

TEST(Hostile, HugeAndOutOfRangeLiteralsAreUserErrors) {
  CompileOutput digits = compile_text("LtColor main(LtVec2 p) { LtFloat x = 1." + std::string(1100, '1') +
                                      "; return LtVec4(x); }");
  EXPECT_EQ(codes_of(digits), std::vector<std::string>{"E0007"}) << digits.human.substr(0, 2000);
  CompileOutput huge = compile_text("LtColor main(LtVec2 p) { LtFloat x = 1e99999; return LtVec4(x); }");
  EXPECT_EQ(codes_of(huge), std::vector<std::string>{"E0008"}) << huge.human;
  CompileOutput edge = compile_text(
      "LtColor main(LtVec2 p) { LtFloat x = 3.4e38; LtFloat y = 1e-99999; return LtVec4(x, y, 0, 1); }");
  EXPECT_TRUE(edge.result.ok) << edge.human;
}

TEST(Hostile, TenThousandStatements) {
  std::string text = "LtColor main(LtVec2 p) {\n  LtFloat x = 0.0;\n";
  for (int i = 0; i < 10000; ++i) text += "  x += " + std::to_string(i) + ".0;\n";
  text += "  return LtVec4(x);\n}\n";
  CompileOutput out = compile_text(text);
  EXPECT_TRUE(out.result.ok) << out.human.substr(0, 2000);
}

// A chain of 20 000 functions, each calling the next, once took a GL driver gigabytes and
// overflowed the interpreter's stack: it is one E0502 at the call from `main`, with a few notes.
TEST(Hostile, TwentyThousandNestedCallsAreOneLimitError) {
  std::string text = "LtFloat f0(LtFloat x) { return x + 1.0; }\n";
  for (int i = 1; i < 20000; ++i)
    text +=
        "LtFloat f" + std::to_string(i) + "(LtFloat x) { return f" + std::to_string(i - 1) + "(x) * 0.5; }\n";
  text += "LtColor main(LtVec2 p) { return LtVec4(f19999(p.x)); }\n";
  ASSERT_EQ(expect_clean(text), 1u);
  const CompileOutput out = compile_text(text);
  const Diagnostic& d = out.result.diagnostics.all()[0];
  EXPECT_EQ(d.code, "E0502");
  EXPECT_NE(d.message.find("a chain of 20 001 functions"), std::string::npos) << d.message;
  EXPECT_LE(d.notes.size(), 10u);
}

// Integer division by constants GLSL leaves undefined is folded by the language's rule, in the
// compiler's own process too (docs/language.md, "Operators"): no trap, and array sizes follow.
TEST(Hostile, ConstantIntegerDivisionThatGlslLeavesUndefinedIsFoldedByTheRule) {
  CompileOutput out = compile_text(
      "const LtInt kLo = -2147483647 - 1;\n"
      "LtColor main(LtVec2 p) {\n"
      "  LtFloat a[kLo / -1 + 2147483647 + 3];\n"
      "  LtFloat b[1 + 7 / 0 + 7 % 0 + kLo % -1];\n"
      "  a[a.length() - 1] = 1.0;\n"
      "  b[0] = 1.0;\n"
      "  return LtVec4(a[1] + b[0] + LtFloat(b.length()));\n"
      "}\n");
  ASSERT_TRUE(out.result.ok) << out.human;
  // `a` has two elements and `b` one: a[1] is in range, b[1] would not be.
  EXPECT_NE(out.result.glsl.find("float a[2]"), std::string::npos) << out.result.glsl;
  EXPECT_NE(out.result.glsl.find("float b[1]"), std::string::npos) << out.result.glsl;
}

TEST(Hostile, TenThousandErrorsAreCapped) {
  std::string text = "LtColor main(LtVec2 p) {\n";
  for (int i = 0; i < 10000; ++i) text += "  undefined" + std::to_string(i) + " = 1;\n";
  text += "  return LtVec4(0);\n}\n";
  CompileOutput out = compile_text(text);
  EXPECT_FALSE(out.result.ok);
  EXPECT_LE(out.result.diagnostics.all().size(), 1001u);
}

TEST(Hostile, FileOverTheSizeLimit) {
  std::string text(17u << 20, ' ');
  CompileOutput out = compile_text(text);
  EXPECT_EQ(codes_of(out), std::vector<std::string>{"E0005"});
}

}  // namespace
}  // namespace lightshop::compiler::testing

namespace lightshop::compiler::testing {
namespace {

TEST(Hostile, ABinaryFileGivesAFewErrorsNotThousands) {
  std::string text;
  std::mt19937 rng(7);
  for (int i = 0; i < 200000; ++i) text += char(rng() % 32);  // control bytes only
  CompileOutput out = compile_text(text);
  EXPECT_FALSE(out.result.ok);
  EXPECT_LE(out.result.diagnostics.all().size(), 25u);
  EXPECT_NE(out.human.find("does not look like a LightShop program"), std::string::npos);
  EXPECT_EQ(out.human.find('\x01'), std::string::npos) << "control bytes are not echoed";
}

}  // namespace
}  // namespace lightshop::compiler::testing
