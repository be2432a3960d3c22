// Parsing expressions by precedence climbing with GLSL's precedence table; a tree's height is
// bounded (sized()), so a chain of 20 000 operators is one error, not a stack overflow.
#include <optional>
#include <string>
#include <string_view>

#include "parser_impl.h"

namespace lightshop::compiler {
namespace {

// The operator a punctuation token names in one role: `role` is one of operators.h's lookups
// (binary_operator: precedences from operators.def, higher binds tighter; assignment_operator,
// unary_operator, increment_operator). Assignment (1) and the conditional (2) are handled
// separately from the binary operators.
std::optional<Op> operator_of(const Token& t, std::optional<Op> (*role)(std::string_view)) {
  if (t.kind != TokenKind::Punct) return std::nullopt;
  return role(t.text);
}

}  // namespace

// Records the height of `e` from its operands'. A tree taller than kMaxExpressionDepth (a chain
// of 20 000 `+` or of 100 000 swizzles) is one error, and the rest of its statement is skipped.
Expr* Parser::sized(Expr* e) {
  int height = 0;
  for (const Expr* operand : e->operands) height = std::max(height, operand->height);
  e->height = height + 1;
  if (e->height <= limits::kMaxExpressionDepth) return e;
  if (!reported_expression_depth_) {
    reported_expression_depth_ = true;
    panic_ = false;  // this error is always reported, whatever came before
    error(codes::kNestingTooDeep, e->name_span.end > e->name_span.begin ? e->name_span : e->span,
          "this expression is deeper than " + std::to_string(limits::kMaxExpressionDepth) +
              " levels (each operator, call, index and field access in a chain is one); split it "
              "with intermediate variables");
  }
  panic_ = true;
  skip_rest_of_statement();
  return error_expr(e->span);
}

// An expression nested past the limit: the error, once, and the rest of the statement skipped.
Expr* Parser::too_deep_expression() {
  Span at = peek().span;
  report_too_deep();
  skip_rest_of_statement();
  return error_expr(at);
}

Expr* Parser::parse_expression() {
  Expr* e = parse_assignment();
  if (is_punct(",")) {
    error(codes::kUnsupported, peek().span,
          "the comma operator is not part of LightShop; use separate statements");
  }
  return e;
}

Expr* Parser::parse_assignment() {
  DepthGuard guard(*this);
  if (guard.too_deep()) return too_deep_expression();
  Expr* lhs = parse_conditional();
  if (std::optional<Op> compound = operator_of(peek(), assignment_operator)) {
    const Token& op = advance();
    Expr* rhs = parse_assignment();
    Expr* e = module_->new_expr(ExprKind::Assign, Span{file_, lhs->span.begin, rhs->span.end});
    e->text = op.text;
    e->op = *compound;
    e->name_span = op.span;
    e->operands = {lhs, rhs};
    return sized(e);
  }
  return lhs;
}

Expr* Parser::parse_conditional() {
  Expr* cond = parse_binary(3);
  if (!is_punct("?")) return cond;
  advance();
  DepthGuard guard(*this);
  if (guard.too_deep()) return too_deep_expression();
  Expr* a = parse_assignment();
  expect_punct(":", "in the conditional expression");
  Expr* b = parse_assignment();
  Expr* e = module_->new_expr(ExprKind::Ternary, Span{file_, cond->span.begin, b->span.end});
  e->operands = {cond, a, b};
  return sized(e);
}

Expr* Parser::parse_binary(int min_precedence) {
  Expr* lhs = parse_unary();
  while (true) {
    const std::optional<Op> binary = operator_of(peek(), binary_operator);
    const int prec = binary ? precedence(*binary) : -1;
    if (prec < min_precedence) return lhs;
    const Token& op = advance();
    Expr* rhs = parse_binary(prec + 1);
    Expr* e = module_->new_expr(ExprKind::Binary, Span{file_, lhs->span.begin, rhs->span.end});
    e->text = op.text;
    e->op = *binary;
    e->name_span = op.span;
    e->operands = {lhs, rhs};
    lhs = sized(e);
    if (lhs->kind == ExprKind::Error) return lhs;
  }
}

Expr* Parser::parse_unary() {
  DepthGuard guard(*this);
  if (guard.too_deep()) return too_deep_expression();
  const Token& t = peek();
  if (std::optional<Op> prefix = operator_of(t, unary_operator)) {
    advance();
    Expr* operand = parse_unary();
    Expr* e = module_->new_expr(ExprKind::Unary, Span{file_, t.span.begin, operand->span.end});
    e->text = t.text;
    e->op = *prefix;
    e->name_span = t.span;
    e->operands = {operand};
    return sized(e);
  }
  if (std::optional<Op> increment = operator_of(t, increment_operator)) {
    advance();
    Expr* operand = parse_unary();
    Expr* e = module_->new_expr(ExprKind::PreIncrement, Span{file_, t.span.begin, operand->span.end});
    e->text = t.text;
    e->op = *increment;
    e->name_span = t.span;
    e->operands = {operand};
    return sized(e);
  }
  return parse_postfix(parse_primary());
}

ExprList Parser::parse_arguments() {
  ExprList args(&module_->arena);
  advance();  // (
  if (is_keyword("void") && is_punct(")", 1)) advance();
  if (!is_punct(")")) {
    while (true) {
      args.push_back(parse_assignment());
      if (!accept_punct(",")) break;
      if (panic_) break;
    }
  }
  expect_punct(")", "to close the argument list");
  return args;
}

Expr* Parser::parse_postfix(Expr* e) {
  while (true) {
    // Long postfix chains grow the tree, not the stack: sized() bounds them.
    if (is_punct(".")) {
      advance();
      if (peek().kind != TokenKind::Identifier) {
        error(codes::kExpected, peek().span, "expected a field name after `.`, found " + describe(peek()));
        return e;
      }
      const Token& name = advance();
      Expr* m = module_->new_expr(ExprKind::Member, Span{file_, e->span.begin, name.span.end});
      m->text = name.text;
      m->name_span = name.span;
      m->operands = {e};
      // `.length()` on arrays.
      if (name.text == "length" && is_punct("(") && is_punct(")", 1)) {
        advance();
        advance();
        m->kind = ExprKind::ArrayLength;
        m->span = span_from(e->span);
      }
      e = sized(m);
    } else if (is_punct("[") && !is_punct("[", 1)) {  // `[[` starts design metadata, never an index
      advance();
      Expr* index = parse_expression();
      expect_punct("]", "to close the index");
      Expr* i = module_->new_expr(ExprKind::Index, span_from(e->span));
      i->operands = {e, index};
      e = sized(i);
    } else if (std::optional<Op> increment = operator_of(peek(), increment_operator)) {
      const Token& op = advance();
      Expr* p = module_->new_expr(ExprKind::PostIncrement, span_from(e->span));
      p->text = op.text;
      p->op = *increment;
      p->name_span = op.span;
      p->operands = {e};
      e = sized(p);
    } else {
      return e;
    }
  }
}

Expr* Parser::parse_primary() {
  const Token& t = peek();
  switch (t.kind) {
    case TokenKind::IntLiteral: {
      advance();
      Expr* e = module_->new_expr(ExprKind::IntLiteral, t.span);
      e->text = t.text;
      return e;
    }
    case TokenKind::FloatLiteral: {
      advance();
      Expr* e = module_->new_expr(ExprKind::FloatLiteral, t.span);
      e->text = t.text;
      return e;
    }
    case TokenKind::Keyword:
      if (t.text == "true" || t.text == "false") {
        advance();
        Expr* e = module_->new_expr(ExprKind::BoolLiteral, t.span);
        e->text = t.text;
        return e;
      }
      break;
    case TokenKind::Identifier: {
      advance();
      if (is_punct("(")) {
        Expr* e = module_->new_expr(ExprKind::Call, t.span);
        e->text = t.text;
        e->name_span = t.span;
        e->operands = parse_arguments();  // same arena: a move
        e->span = span_from(t);
        return sized(e);
      }
      Expr* e = module_->new_expr(ExprKind::Name, t.span);
      e->text = t.text;
      e->name_span = t.span;
      return e;
    }
    case TokenKind::TypeName: {
      TypeSyntax type = parse_type();
      if (!is_punct("(")) {
        error(codes::kExpected, peek().span,
              "expected `(` after the type `" + std::string(type.name) + "` to construct a value, found " +
                  describe(peek()));
        return error_expr(type.span);
      }
      Expr* e = module_->new_expr(ExprKind::Construct, t.span);
      e->construct_type = type;
      e->text = type.name;
      e->name_span = type.span;
      e->operands = parse_arguments();  // same arena: a move
      e->span = span_from(t);
      return sized(e);
    }
    case TokenKind::Punct:
      if (t.text == "(") {
        advance();
        Expr* inner = parse_expression();
        expect_punct(")", "to close the parenthesis");
        // Keep the parenthesised span so diagnostics underline what the user wrote.
        inner->span = Span{file_, std::min(inner->span.begin, t.span.begin), previous().span.end};
        return inner;
      }
      break;
    case TokenKind::Error:
      advance();  // a malformed number, already reported
      return error_expr(t.span);
    default:
      break;
  }
  error(codes::kExpected, t.span, "expected an expression, found " + describe(t));
  return error_expr(t.span);
}

}  // namespace lightshop::compiler
