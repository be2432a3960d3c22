// Parsing statements: blocks, `if`/`else if` chains, loops, jumps and local declarations.
#include <string>

#include "parser_impl.h"

namespace lightshop::compiler {

Stmt* Parser::parse_block() {
  const Token& open = advance();  // {
  Stmt* block = module_->new_stmt(StmtKind::Block, open.span);
  DepthGuard guard(*this);
  if (guard.too_deep()) {
    report_too_deep();
    --pos_;
    skip_balanced_braces();
    panic_ = false;
    block->span = span_from(open);
    return block;
  }
  while (!at_end() && !is_punct("}")) {
    size_t before = pos_;
    block->body.push_back(parse_statement());
    if (pos_ == before) {
      // Nothing consumed: skip the offending token so the loop ends.
      advance();
      panic_ = false;
    }
  }
  if (!accept_punct("}")) {
    error(codes::kExpected, Span{file_, previous().span.end, previous().span.end},
          "expected `}` to close the block, found " + describe(peek()));
    if (diagnostics_.all().size() > 0 && panic_) {
      Diagnostic& d = const_cast<Diagnostic&>(diagnostics_.all().back());
      if (d.code == codes::kExpected && d.notes.empty())
        d.notes.push_back(DiagnosticNote{open.span, true, "the block opened here"});
    }
  }
  block->span = span_from(open);
  return block;
}

bool Parser::starts_declaration() const {
  if (is_keyword("const")) return true;
  if (peek().kind == TokenKind::TypeName) return !is_punct("(", 1);
  // `LiInt i = 0;`: an unknown type followed by a name is still a declaration.
  return peek().kind == TokenKind::Identifier && peek(1).kind == TokenKind::Identifier;
}

Stmt* Parser::parse_statement() {
  DepthGuard guard(*this);
  const Token& first = peek();
  if (guard.too_deep()) {
    report_too_deep();
    if (is_punct("{"))
      skip_balanced_braces();
    else
      synchronize_statement();
    panic_ = false;
    return module_->new_stmt(StmtKind::Error, span_from(first));
  }
  size_t start = pos_;
  Stmt* s = parse_statement_inner();
  if (panic_) {
    // A statement that still reached its own `;` is already resynchronised.
    if (pos_ > start && previous().kind == TokenKind::Punct && previous().text == ";")
      panic_ = false;
    else
      synchronize_statement();
    s->span = span_from(first);
  }
  return s;
}

// `if (a) … else if (b) … else …`: a chain, not nesting. An `else if` arm does not count as a
// nesting level; the arms open at once (in all chains together) have a limit of their own, so a
// flat 300-arm chain is fine while every pass that recurses along a chain stays bounded.
Stmt* Parser::parse_if() {
  const Token& first = advance();  // if
  Stmt* s = module_->new_stmt(StmtKind::If, first.span);
  expect_punct("(", "after `if`");
  s->expr = parse_expression();
  expect_punct(")", "to close the condition");
  if (panic_) return s;
  s->then_branch = parse_statement();
  if (is_keyword("else")) {
    advance();
    if (is_keyword("if") && open_else_if_arms_ < limits::kMaxElseIfArms) {
      ++open_else_if_arms_;
      s->else_branch = parse_if();
      --open_else_if_arms_;
    } else {
      if (is_keyword("if") && !reported_chain_) {
        reported_chain_ = true;
        reported_depth_ = true;  // the arms beyond the limit nest: that is this error again
        diagnostics_.error(codes::kNestingTooDeep, peek().span,
                           "this `if … else if` chain has more than " +
                               std::to_string(limits::kMaxElseIfArms) +
                               " arms; use a lookup (an array) or split it");
      }
      s->else_branch = parse_statement();
    }
  }
  s->span = span_from(first);
  return s;
}

Stmt* Parser::parse_statement_inner() {
  const Token& first = peek();
  if (is_punct("{")) return parse_block();
  if (accept_punct(";")) return module_->new_stmt(StmtKind::Empty, first.span);
  if (first.kind == TokenKind::Identifier && first.text == "import" &&
      peek(1).kind == TokenKind::StringLiteral) {
    error(codes::kImportNotAtFileScope, Span{file_, first.span.begin, peek(1).span.end},
          "`import` is allowed only at file scope, outside every function; move it to the top of the file");
    synchronize_statement();
    return module_->new_stmt(StmtKind::Error, first.span);
  }
  if (first.kind == TokenKind::Keyword) {
    std::string_view k = first.text;
    if (k == "if") return parse_if();
    if (k == "while") {
      advance();
      Stmt* s = module_->new_stmt(StmtKind::While, first.span);
      expect_punct("(", "after `while`");
      s->expr = parse_expression();
      expect_punct(")", "to close the condition");
      if (panic_) return s;
      s->then_branch = parse_statement();
      s->span = span_from(first);
      return s;
    }
    if (k == "do") {
      advance();
      Stmt* s = module_->new_stmt(StmtKind::DoWhile, first.span);
      s->then_branch = parse_statement();
      if (!is_keyword("while")) {
        error(codes::kExpected, peek().span,
              "expected `while` after the body of `do`, found " + describe(peek()));
        return s;
      }
      advance();
      expect_punct("(", "after `while`");
      s->expr = parse_expression();
      expect_punct(")", "to close the condition");
      expect_punct(";", "after `do ... while (...)`");
      s->span = span_from(first);
      return s;
    }
    if (k == "for") {
      advance();
      Stmt* s = module_->new_stmt(StmtKind::For, first.span);
      expect_punct("(", "after `for`");
      if (panic_) return s;
      if (accept_punct(";")) {
        s->init = nullptr;
      } else if (starts_declaration()) {
        s->init = parse_declaration(peek());  // its span starts at its type, not at `for`
      } else {
        const Token& init_first = peek();
        Stmt* e = module_->new_stmt(StmtKind::Expression, init_first.span);
        e->expr = parse_expression();
        expect_punct(";", "after the loop's initialiser");
        e->span = span_from(init_first);
        s->init = e;
      }
      if (panic_) return s;
      if (!is_punct(";")) s->expr = parse_expression();
      expect_punct(";", "after the loop condition");
      if (!is_punct(")")) s->step = parse_expression();
      expect_punct(")", "to close the `for` header");
      if (panic_) return s;
      s->then_branch = parse_statement();
      s->span = span_from(first);
      return s;
    }
    if (k == "break" || k == "continue") {
      advance();
      Stmt* s = module_->new_stmt(k == "break" ? StmtKind::Break : StmtKind::Continue, first.span);
      expect_punct(";", "after `" + std::string(k) + "`");
      return s;
    }
    if (k == "return") {
      advance();
      Stmt* s = module_->new_stmt(StmtKind::Return, first.span);
      if (!is_punct(";")) s->expr = parse_expression();
      expect_punct(";", "after the return value");
      s->span = span_from(first);
      return s;
    }
    if (k == "switch" || k == "discard" || k == "case" || k == "default" || k == "struct" ||
        k == "precision") {
      error(codes::kUnsupported, first.span,
            "`" + std::string(k) + "` is not part of LightShop; see docs/language.md");
      return module_->new_stmt(StmtKind::Error, first.span);
    }
  }
  if (starts_declaration()) return parse_declaration(first);
  Stmt* s = module_->new_stmt(StmtKind::Expression, first.span);
  s->expr = parse_expression();
  expect_punct(";", "after the expression");
  s->span = span_from(first);
  return s;
}

Stmt* Parser::parse_declaration(const Token& first) {
  bool is_const = false;
  if (is_keyword("const")) {
    is_const = true;
    advance();
  }
  Stmt* s = parse_declaration_after_qualifiers(is_const, first);
  return s;
}

Stmt* Parser::parse_declaration_after_qualifiers(bool is_const, const Token& first) {
  Stmt* s = module_->new_stmt(StmtKind::Declaration, first.span);
  s->is_const = is_const;
  if (peek().kind != TokenKind::TypeName && peek().kind != TokenKind::Identifier) {
    error(codes::kExpected, peek().span, "expected a type, found " + describe(peek()));
    return s;
  }
  s->type = parse_type();
  while (true) {
    Declarator d;
    if (peek().kind != TokenKind::Identifier) {
      if (peek().kind == TokenKind::Keyword || peek().kind == TokenKind::TypeName)
        error(codes::kExpected, peek().span, describe(peek()) + " cannot be used as a variable name");
      else
        error(codes::kExpected, peek().span, "expected a variable name, found " + describe(peek()));
      break;
    }
    const Token& name = advance();
    d.name = name.text;
    d.name_span = name.span;
    if (accept_punct("[")) {
      d.is_array = true;
      if (!is_punct("]")) d.array_size = parse_expression();
      expect_punct("]", "to close the array size");
    }
    if (accept_punct("=")) d.init = parse_assignment();
    if (is_punct("[") && is_punct("[", 1)) d.metadata = parse_metadata();
    s->declarators.push_back(d);
    if (!accept_punct(",")) break;
  }
  expect_punct(";", "after the declaration");
  s->span = span_from(first);
  return s;
}

}  // namespace lightshop::compiler
