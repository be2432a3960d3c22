#include <gtest/gtest.h>

#include <utility>

#include "ast.h"
#include "support.h"

namespace lightshop::compiler::testing {
namespace {

// Parses `text` and prints its expression statements fully parenthesised, to check precedence.
struct Parsed {
  std::unique_ptr<Module> module;
  DiagnosticList diagnostics;
  SourceManager sources;
};

Parsed parse_text(const std::string& text) {
  Parsed p;
  FileId id = p.sources.add("test.lsl", text);
  auto tokens = lex(p.sources.file(id), id, p.diagnostics);
  p.module = parse(tokens, p.sources.file(id).text(), id, p.diagnostics);
  return p;
}

std::string show(const Expr* e) {
  switch (e->kind) {
    case ExprKind::Binary:
    case ExprKind::Assign:
      return "(" + show(e->operands[0]) + " " + std::string(e->text) + " " + show(e->operands[1]) + ")";
    case ExprKind::Unary:
      return "(" + std::string(e->text) + show(e->operands[0]) + ")";
    case ExprKind::Ternary:
      return "(" + show(e->operands[0]) + " ? " + show(e->operands[1]) + " : " + show(e->operands[2]) + ")";
    case ExprKind::Member:
      return show(e->operands[0]) + "." + std::string(e->text);
    case ExprKind::Call: {
      std::string s = std::string(e->text) + "(";
      for (size_t i = 0; i < e->operands.size(); ++i) s += (i ? ", " : "") + show(e->operands[i]);
      return s + ")";
    }
    case ExprKind::Error:
      return "<error>";
    default:
      return std::string(e->text);
  }
}

std::string expression(const std::string& source) {
  Parsed p = parse_text("void f() { " + source + "; }");
  EXPECT_FALSE(p.diagnostics.has_errors()) << source;
  const FunctionDecl* f = p.module->items.at(0).function;
  return show(f->body->body.at(0)->expr);
}

TEST(Parser, FollowsGlslPrecedence) {
  // Each expression as written, and as the parser groups it.
  const std::pair<const char*, const char*> groupings[] = {
      {"a = b + c * d", "(a = (b + (c * d)))"},
      {"a || b && c == d < e + f", "(a || (b && (c == (d < (e + f)))))"},
      {"a = b = c", "(a = (b = c))"},
      {"-a.x * b", "((-a.x) * b)"},
      {"a ? b : c ? d : e", "(a ? b : (c ? d : e))"},
      {"a & b | c ^ d", "((a & b) | (c ^ d))"},
      {"a - b - c", "((a - b) - c)"},
  };
  for (const auto& [written, grouped] : groupings) EXPECT_EQ(expression(written), grouped);
}

TEST(Parser, ParsesDeclarationsWithUnknownTypes) {
  Parsed p = parse_text("void f() { LiInt i = 0; }");
  EXPECT_FALSE(p.diagnostics.has_errors());
  const Stmt* s = p.module->items.at(0).function->body->body.at(0);
  EXPECT_EQ(s->kind, StmtKind::Declaration);
  EXPECT_EQ(s->type.name, "LiInt");
}

TEST(Parser, RecoversAtTheNextStatement) {
  Parsed p = parse_text("void f() { a = ; b = 1; c = ) ; }\nvoid g() { }");
  EXPECT_EQ(p.diagnostics.error_count(), 2u);
  ASSERT_EQ(p.module->items.size(), 2u);
  EXPECT_EQ(p.module->items[1].function->name, "g");
}

TEST(Parser, ReportsAMissingSemicolonAfterThePreviousToken) {
  Parsed p = parse_text("void f() {\n  a = 1\n  b = 2;\n}");
  ASSERT_EQ(p.diagnostics.error_count(), 1u);
  EXPECT_EQ(p.sources.file(0).position(p.diagnostics.all()[0].span.begin).line, 2u);
}

}  // namespace
}  // namespace lightshop::compiler::testing
