// A recursive-descent parser that never gives up. Expressions use precedence climbing with GLSL's
// precedence table. After an error the parser is in panic mode: it reports nothing more until it
// has resynchronised at a `;`, a `}` or a statement keyword, so one mistake gives one message.
#include <cstdlib>
#include <charconv>
#include <string>

#include "ast.h"
#include "diagnostic_codes.h"
#include "front_end_limits.h"

namespace lightshop::compiler {
namespace {

struct BinaryOp {
  std::string_view op;
  int precedence;
};

// Higher binds tighter. Assignment (1) and the conditional (2) are handled separately.
constexpr BinaryOp kBinaryOps[] = {
    {"||", 3}, {"^^", 4}, {"&&", 5}, {"|", 6}, {"^", 7}, {"&", 8}, {"==", 9}, {"!=", 9},
    {"<", 10}, {">", 10}, {"<=", 10}, {">=", 10}, {"<<", 11}, {">>", 11}, {"+", 12}, {"-", 12},
    {"*", 13}, {"/", 13}, {"%", 13}};

int binary_precedence(const Token& t) {
  if (t.kind != TokenKind::Punct) return -1;
  for (const BinaryOp& b : kBinaryOps)
    if (b.op == t.text) return b.precedence;
  return -1;
}

bool is_assignment_op(const Token& t) {
  if (t.kind != TokenKind::Punct) return false;
  static constexpr std::string_view ops[] = {"=", "+=", "-=", "*=", "/=", "%=", "<<=", ">>=", "&=", "|=", "^="};
  for (std::string_view o : ops)
    if (t.text == o) return true;
  return false;
}

std::string describe(const Token& t) {
  switch (t.kind) {
    case TokenKind::EndOfFile: return "the end of the file";
    case TokenKind::Identifier: return "identifier `" + std::string(t.text) + "`";
    case TokenKind::IntLiteral:
    case TokenKind::FloatLiteral: return "number `" + std::string(t.text) + "`";
    case TokenKind::Keyword: return "keyword `" + std::string(t.text) + "`";
    case TokenKind::TypeName: return "type `" + std::string(t.text) + "`";
    case TokenKind::StringLiteral: return "string " + std::string(t.text);
    default: return "`" + std::string(t.text) + "`";
  }
}

// Whether a string token ends with its closing quote (not an escaped one).
bool is_terminated_string(std::string_view text) {
  if (text.size() < 2 || text.back() != '"') return false;
  size_t backslashes = 0;
  for (size_t i = text.size() - 1; i > 1 && text[i - 1] == '\\'; --i) ++backslashes;
  return backslashes % 2 == 0;
}

// Bytes that start no token are dropped (the lexer reported them); a malformed number stays, as an
// error expression, so that `x = 1e;` gives one message, not two.
bool is_stray_bytes(const Token& t) {
  return t.kind == TokenKind::Error && !(t.text.size() > 0 && ((t.text[0] >= '0' && t.text[0] <= '9') || t.text[0] == '.'));
}

class Parser {
 public:
  Parser(const std::vector<Token>& tokens, std::string_view text, FileId file, DiagnosticList& diagnostics)
      : diagnostics_(diagnostics), file_(file), text_(text), module_(std::make_unique<Module>()) {
    tokens_.reserve(tokens.size());
    for (const Token& t : tokens)
      if (t.kind != TokenKind::LineComment && t.kind != TokenKind::BlockComment && !is_stray_bytes(t))
        tokens_.push_back(t);
    if (tokens_.empty() || tokens_.back().kind != TokenKind::EndOfFile)
      tokens_.push_back(Token{TokenKind::EndOfFile, Span{file, 0, 0}, {}});
    // A `/*` without `*/` swallowed the rest of the file: the lexer said so, and whatever it left
    // open (`}`, `)`) is the same mistake, not another one.
    for (auto t = tokens.rbegin(); t != tokens.rend(); ++t) {
      if (t->kind == TokenKind::EndOfFile) continue;
      if (t->kind == TokenKind::BlockComment &&
          (t->text.size() < 4 || t->text.substr(t->text.size() - 2) != "*/"))
        reported_end_ = true;
      break;
    }
  }

  std::unique_ptr<Module> run() {
    while (!at_end()) {
      size_t before = pos_;
      parse_top_level();
      if (pos_ == before) advance();  // guarantees progress whatever went wrong
    }
    return std::move(module_);
  }

 private:
  // ---- token helpers ----
  const Token& peek(size_t ahead = 0) const {
    size_t i = pos_ + ahead;
    return i < tokens_.size() ? tokens_[i] : tokens_.back();
  }
  const Token& previous() const { return tokens_[pos_ == 0 ? 0 : pos_ - 1]; }
  bool at_end() const { return peek().kind == TokenKind::EndOfFile; }
  const Token& advance() {
    const Token& t = peek();
    if (!at_end()) ++pos_;
    return t;
  }
  bool is_punct(std::string_view p, size_t ahead = 0) const {
    return peek(ahead).kind == TokenKind::Punct && peek(ahead).text == p;
  }
  bool is_keyword(std::string_view k, size_t ahead = 0) const {
    return peek(ahead).kind == TokenKind::Keyword && peek(ahead).text == k;
  }
  bool accept_punct(std::string_view p) {
    if (!is_punct(p)) return false;
    advance();
    return true;
  }
  Span span_from(const Token& first) const {
    uint32_t end = pos_ > 0 ? tokens_[pos_ - 1].span.end : first.span.end;
    return Span{file_, first.span.begin, std::max(end, first.span.begin)};
  }
  Span span_from(Span first) const {
    uint32_t end = pos_ > 0 ? tokens_[pos_ - 1].span.end : first.end;
    return Span{file_, first.begin, std::max(end, first.begin)};
  }

  void error(std::string_view code, Span span, std::string message) {
    if (panic_) return;
    panic_ = true;
    // Everything still open at the end of the file is one mistake, reported once.
    if (at_end()) {
      if (reported_end_) return;
      reported_end_ = true;
    }
    diagnostics_.error(code, span, std::move(message));
  }
  // Missing punctuation is reported just after the previous token: that is where it belongs.
  bool expect_punct(std::string_view p, std::string_view context) {
    if (accept_punct(p)) return true;
    Span at = pos_ > 0 ? Span{file_, previous().span.end, previous().span.end} : peek().span;
    if (is_punct(";") || is_punct("}") || is_punct(")") || at_end() || p == ";") {
      error(codes::kExpected, at, "expected `" + std::string(p) + "` " + std::string(context) + ", found " + describe(peek()));
      // A `;` missing at the end of a line, before something that starts a statement on the next:
      // carry on as if it were there, so the next statement is still checked.
      if (p == ";" && newline_between(previous(), peek()) && starts_statement(peek())) panic_ = false;
    } else
      error(codes::kExpected, peek().span, "expected `" + std::string(p) + "` " + std::string(context) + ", found " + describe(peek()));
    return false;
  }

  bool newline_between(const Token& a, const Token& b) const {
    if (b.span.begin <= a.span.end || b.span.begin > text_.size()) return false;
    return text_.substr(a.span.end, b.span.begin - a.span.end).find('\n') != std::string_view::npos;
  }
  static bool starts_statement(const Token& t) {
    if (t.kind == TokenKind::TypeName || t.kind == TokenKind::Identifier) return true;
    if (t.kind == TokenKind::Keyword)
      return t.text == "if" || t.text == "for" || t.text == "while" || t.text == "do" || t.text == "return" ||
             t.text == "break" || t.text == "continue" || t.text == "const";
    return t.kind == TokenKind::Punct && (t.text == "{" || t.text == "}");
  }

  // Skips to the end of the current statement: past a `;`, or up to a `}` closing the enclosing
  // block, counting nested braces so a skipped block is skipped whole.
  void synchronize_statement() {
    int depth = 0;
    while (!at_end()) {
      const Token& t = peek();
      if (t.kind == TokenKind::Punct) {
        if (t.text == "{") ++depth;
        else if (t.text == "}") {
          if (depth == 0) break;
          --depth;
          if (depth == 0) {
            advance();
            break;
          }
        } else if (t.text == ";" && depth == 0) {
          advance();
          break;
        }
      }
      advance();
    }
    panic_ = false;
  }

  // Skips tokens up to (not past) the end of the statement, without consuming `;` or `}`.
  void skip_rest_of_statement() {
    int depth = 0;
    while (!at_end()) {
      if (is_punct("{")) ++depth;
      else if (is_punct("}")) {
        if (depth == 0) return;
        --depth;
      } else if (is_punct(";") && depth == 0) return;
      advance();
    }
  }

  // Skips a balanced `{ ... }` starting at the current `{`, iteratively.
  void skip_balanced_braces() {
    int depth = 0;
    while (!at_end()) {
      if (is_punct("{")) ++depth;
      else if (is_punct("}")) {
        --depth;
        if (depth <= 0) {
          advance();
          return;
        }
      }
      advance();
    }
  }

  struct DepthGuard {
    Parser& p;
    explicit DepthGuard(Parser& parser) : p(parser) { ++p.depth_; }
    ~DepthGuard() { --p.depth_; }
    bool too_deep() const { return p.depth_ > limits::kMaxNestingDepth; }
  };

  void report_too_deep() {
    if (!reported_depth_) {
      reported_depth_ = true;
      panic_ = false;  // this error is always reported, whatever came before
      error(codes::kNestingTooDeep, peek().span,
            "nesting is deeper than " + std::to_string(limits::kMaxNestingDepth) + " levels");
    }
    panic_ = true;
  }

  // ---- types ----
  bool starts_type() const { return peek().kind == TypeName; }
  static constexpr TokenKind TypeName = TokenKind::TypeName;

  TypeSyntax parse_type() {
    TypeSyntax type;
    const Token& t = advance();
    type.span = t.span;
    type.name = t.text;
    if (accept_punct("[")) {
      type.is_array = true;
      if (!is_punct("]")) type.array_size = parse_expression();
      expect_punct("]", "to close the array size");
      type.span = span_from(t);
    }
    return type;
  }

  // ---- top level ----
  void parse_top_level() {
    if (accept_punct(";")) return;
    const Token& first = peek();
    if (first.kind == TokenKind::Keyword) {
      std::string_view k = first.text;
      if (k == "const" || k == "uniform") {
        advance();
        GlobalKind kind = k == "const" ? GlobalKind::Constant : GlobalKind::Uniform;
        if (is_keyword("const") && kind == GlobalKind::Uniform) advance();
        parse_global(kind, first);
        return;
      }
      if (k == "struct" || k == "precision" || k == "layout" || k == "attribute" || k == "varying" ||
          k == "in" || k == "out" || k == "highp" || k == "mediump" || k == "lowp") {
        error(codes::kUnsupported, first.span,
              "`" + std::string(k) + "` declarations are not part of LightShop; see docs/language.md");
        synchronize_top_level();
        return;
      }
    }
    if (is_punct("#")) {
      error(codes::kUnsupported, first.span, "preprocessor directives are not supported");
      // A directive runs to the end of its line.
      advance();
      while (!at_end() && !newline_between(previous(), peek())) advance();
      panic_ = false;
      return;
    }
    if (first.kind == TokenKind::TypeName || (first.kind == TokenKind::Identifier && peek(1).kind == TokenKind::Identifier)) {
      if (peek(1).kind == TokenKind::Identifier && is_punct("(", 2)) {
        parse_function();
        return;
      }
      parse_global(GlobalKind::Variable, first);
      return;
    }
    error(codes::kExpected, first.span, "expected a function or a declaration, found " + describe(first));
    synchronize_top_level();
  }

  void synchronize_top_level() {
    int depth = 0;
    while (!at_end()) {
      if (is_punct("{")) ++depth;
      else if (is_punct("}")) {
        --depth;
        if (depth <= 0) {
          advance();
          break;
        }
      } else if (depth == 0 && is_punct(";")) {
        advance();
        break;
      } else if (depth == 0 && (peek().kind == TokenKind::TypeName || is_keyword("uniform") || is_keyword("const")) &&
                 pos_ > 0) {
        break;
      }
      advance();
    }
    panic_ = false;
  }

  void parse_global(GlobalKind kind, const Token& first) {
    in_uniform_ = kind == GlobalKind::Uniform;
    Stmt* decl = parse_declaration_after_qualifiers(kind == GlobalKind::Constant, first);
    in_uniform_ = false;
    module_->globals.emplace_back();
    GlobalDecl* g = &module_->globals.back();
    g->kind = kind;
    g->declaration = decl;
    module_->items.push_back(TopLevel{TopLevel::Global, nullptr, g, decl->span});
    if (panic_) synchronize_top_level();
  }

  void parse_function() {
    const Token& first = peek();
    module_->functions.emplace_back();
    FunctionDecl* f = &module_->functions.back();
    f->return_type = parse_type();
    const Token& name = advance();
    f->name = name.text;
    f->name_span = name.span;
    advance();  // (
    if (is_keyword("void") || (peek().kind == TokenKind::TypeName && (peek().text == "void" || peek().text == "LtVoid") && is_punct(")", 1)))
      advance();
    if (!is_punct(")")) {
      while (true) {
        Param p;
        const Token& pfirst = peek();
        while (true) {
          if (is_keyword("const")) p.is_const = true;
          else if (is_keyword("in")) p.qualifier = ParamQualifier::In;
          else if (is_keyword("out")) p.qualifier = ParamQualifier::Out;
          else if (is_keyword("inout")) p.qualifier = ParamQualifier::InOut;
          else break;
          advance();
        }
        if (peek().kind == TokenKind::TypeName || (peek().kind == TokenKind::Identifier && peek(1).kind == TokenKind::Identifier)) {
          p.type = parse_type();
        } else {
          error(codes::kExpected, peek().span, "expected a parameter type, found " + describe(peek()));
          break;
        }
        if (peek().kind == TokenKind::Identifier) {
          const Token& pn = advance();
          p.name = pn.text;
          p.name_span = pn.span;
        } else {
          p.name_span = Span{file_, previous().span.end, previous().span.end};
        }
        if (is_punct("[")) {
          advance();
          p.type.is_array = true;
          if (!is_punct("]")) p.type.array_size = parse_expression();
          expect_punct("]", "to close the array size");
        }
        p.span = span_from(pfirst);
        f->params.push_back(p);
        if (!accept_punct(",")) break;
      }
    }
    if (!panic_) expect_punct(")", "to close the parameter list");
    if (panic_) {
      // Find the body so the rest of the file still parses.
      while (!at_end() && !is_punct("{") && !is_punct(";")) advance();
      panic_ = false;
    }
    if (accept_punct(";")) {
      f->span = span_from(first);
      module_->items.push_back(TopLevel{TopLevel::Function, f, nullptr, f->span});
      return;
    }
    if (!is_punct("{")) {
      error(codes::kExpected, peek().span, "expected `{` to begin the body of `" + std::string(f->name) + "`");
      synchronize_top_level();
      return;
    }
    f->body = parse_block();
    f->span = span_from(first);
    module_->items.push_back(TopLevel{TopLevel::Function, f, nullptr, f->span});
  }

  // ---- statements ----
  Stmt* parse_block() {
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

  bool starts_declaration() const {
    if (is_keyword("const")) return true;
    if (peek().kind == TokenKind::TypeName) return !is_punct("(", 1);
    // `LiInt i = 0;`: an unknown type followed by a name is still a declaration.
    return peek().kind == TokenKind::Identifier && peek(1).kind == TokenKind::Identifier;
  }

  Stmt* parse_statement() {
    DepthGuard guard(*this);
    const Token& first = peek();
    if (guard.too_deep()) {
      report_too_deep();
      if (is_punct("{")) skip_balanced_braces();
      else synchronize_statement();
      panic_ = false;
      return module_->new_stmt(StmtKind::Error, span_from(first));
    }
    size_t start = pos_;
    Stmt* s = parse_statement_inner();
    if (panic_) {
      // A statement that still reached its own `;` is already resynchronised.
      if (pos_ > start && previous().kind == TokenKind::Punct && previous().text == ";") panic_ = false;
      else synchronize_statement();
      s->span = span_from(first);
    }
    return s;
  }

  // `if (a) … else if (b) … else …`: a chain, not nesting. An `else if` arm does not count as a
  // nesting level; the arms open at once (in all chains together) have a limit of their own, so a
  // flat 300-arm chain is fine while every pass that recurses along a chain stays bounded.
  Stmt* parse_if() {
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

  Stmt* parse_statement_inner() {
    const Token& first = peek();
    if (is_punct("{")) return parse_block();
    if (accept_punct(";")) return module_->new_stmt(StmtKind::Empty, first.span);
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
          error(codes::kExpected, peek().span, "expected `while` after the body of `do`, found " + describe(peek()));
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
      if (k == "switch" || k == "discard" || k == "case" || k == "default" || k == "struct" || k == "precision") {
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

  Stmt* parse_declaration(const Token& first) {
    bool is_const = false;
    if (is_keyword("const")) {
      is_const = true;
      advance();
    }
    Stmt* s = parse_declaration_after_qualifiers(is_const, first);
    return s;
  }

  Stmt* parse_declaration_after_qualifiers(bool is_const, const Token& first) {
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

  // `[[ TYPE NAME = VALUE, ... ]]`: kept as written; metadata.cpp checks the names and types.
  const Metadata* parse_metadata() {
    const Token& open = advance();
    advance();
    module_->metadata.emplace_back();
    Metadata* m = &module_->metadata.back();
    if (!in_uniform_)
      error(codes::kInvalidMetadata, Span{file_, open.span.begin, open.span.end + 1},
            "design metadata `[[ ... ]]` belongs on `uniform` declarations only");
    auto closing = [&] { return is_punct("]") && is_punct("]", 1); };
    auto skip_to_close = [&] {
      while (!at_end() && !closing() && !is_punct(";")) advance();
    };
    bool line_ended = false;  // an unterminated string took the rest of the line (already reported)
    while (!at_end() && !closing()) {
      MetadataEntry e;
      const Token& type = peek();
      if (type.kind != TokenKind::TypeName && type.kind != TokenKind::Identifier) {
        error(codes::kExpected, type.span,
              "expected a metadata entry such as `float min = 0` or `string label = \"...\"`, found " + describe(type));
        skip_to_close();
        break;
      }
      advance();
      e.type = type.text;
      e.type_span = type.span;
      if (peek().kind != TokenKind::Identifier && peek().kind != TokenKind::Keyword) {
        error(codes::kExpected, peek().span, "expected the metadata name after `" + std::string(type.text) + "`, found " + describe(peek()));
        skip_to_close();
        break;
      }
      const Token& name = advance();
      e.name = name.text;
      e.name_span = name.span;
      if (!accept_punct("=")) {
        error(codes::kExpected, peek().span, "expected `=` and a value after `" + std::string(name.text) + "`, found " + describe(peek()));
        skip_to_close();
        break;
      }
      const Token& first = peek();
      bool negative = accept_punct("-");
      const Token& v = peek();
      if (v.kind == TokenKind::IntLiteral || v.kind == TokenKind::FloatLiteral) {
        advance();
        e.value_kind = MetadataEntry::Value::Number;
        e.is_integer = v.kind == TokenKind::IntLiteral;
        e.number = std::strtod(std::string(v.text).c_str(), nullptr);
        if (e.is_integer && v.text.size() > 1 && (v.text[1] == 'x' || v.text[1] == 'X'))
          e.number = static_cast<double>(std::strtoll(std::string(v.text).c_str(), nullptr, 16));
        if (negative) e.number = -e.number;
      } else if (!negative && v.kind == TokenKind::StringLiteral) {
        advance();
        e.value_kind = MetadataEntry::Value::String;
        std::string_view body = v.text.substr(1, is_terminated_string(v.text) ? v.text.size() - 2 : v.text.size() - 1);
        for (size_t i = 0; i < body.size(); ++i) {
          if (body[i] == '\\' && i + 1 < body.size() && (body[i + 1] == '"' || body[i + 1] == '\\')) ++i;
          e.text += body[i];
        }
      } else if (!negative && v.kind == TokenKind::Keyword && (v.text == "true" || v.text == "false")) {
        advance();
        e.value_kind = MetadataEntry::Value::Bool;
        e.number = v.text == "true" ? 1 : 0;
      } else {
        error(codes::kExpected, v.span, "expected a number, a string or `true`/`false` as the value of `" +
                                            std::string(name.text) + "`, found " + describe(v));
        skip_to_close();
        break;
      }
      e.value_span = span_from(first);
      m->entries.push_back(std::move(e));
      if (v.kind == TokenKind::StringLiteral && !is_terminated_string(v.text)) {
        line_ended = true;
        break;
      }
      if (!accept_punct(",")) break;
    }
    if (line_ended) {
      m->span = span_from(open);
      panic_ = true;  // say nothing more about this declaration; the next one parses afresh
      return m;
    }
    if (!closing()) {
      error(codes::kExpected, peek().span, "expected `]]` to close the metadata, found " + describe(peek()));
      skip_to_close();
    }
    if (closing()) {
      advance();
      advance();
      panic_ = false;  // resynchronised at `]]`
    }
    m->span = span_from(open);
    return m;
  }

  // ---- expressions ----
  Expr* error_expr(Span span) { return module_->new_expr(ExprKind::Error, span); }

  // Records the height of `e` from its operands'. A tree taller than kMaxExpressionDepth (a chain
  // of 20 000 `+` or of 100 000 swizzles) is one error, and the rest of its statement is skipped.
  Expr* sized(Expr* e) {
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

  Expr* parse_expression() {
    Expr* e = parse_assignment();
    if (is_punct(",")) {
      error(codes::kUnsupported, peek().span, "the comma operator is not part of LightShop; use separate statements");
    }
    return e;
  }

  Expr* parse_assignment() {
    DepthGuard guard(*this);
    if (guard.too_deep()) {
      Span at = peek().span;
      report_too_deep();
      skip_rest_of_statement();
      return error_expr(at);
    }
    Expr* lhs = parse_conditional();
    if (is_assignment_op(peek())) {
      const Token& op = advance();
      Expr* rhs = parse_assignment();
      Expr* e = module_->new_expr(ExprKind::Assign, Span{file_, lhs->span.begin, rhs->span.end});
      e->text = op.text;
      e->name_span = op.span;
      e->operands = {lhs, rhs};
      return sized(e);
    }
    return lhs;
  }

  Expr* parse_conditional() {
    Expr* cond = parse_binary(3);
    if (!is_punct("?")) return cond;
    advance();
    DepthGuard guard(*this);
    if (guard.too_deep()) {
      Span at = peek().span;
      report_too_deep();
      skip_rest_of_statement();
      return error_expr(at);
    }
    Expr* a = parse_assignment();
    expect_punct(":", "in the conditional expression");
    Expr* b = parse_assignment();
    Expr* e = module_->new_expr(ExprKind::Ternary, Span{file_, cond->span.begin, b->span.end});
    e->operands = {cond, a, b};
    return sized(e);
  }

  Expr* parse_binary(int min_precedence) {
    Expr* lhs = parse_unary();
    while (true) {
      int prec = binary_precedence(peek());
      if (prec < min_precedence) return lhs;
      const Token& op = advance();
      Expr* rhs = parse_binary(prec + 1);
      Expr* e = module_->new_expr(ExprKind::Binary, Span{file_, lhs->span.begin, rhs->span.end});
      e->text = op.text;
      e->name_span = op.span;
      e->operands = {lhs, rhs};
      lhs = sized(e);
      if (lhs->kind == ExprKind::Error) return lhs;
    }
  }

  Expr* parse_unary() {
    DepthGuard guard(*this);
    if (guard.too_deep()) {
      Span at = peek().span;
      report_too_deep();
      skip_rest_of_statement();
      return error_expr(at);
    }
    const Token& t = peek();
    if (t.kind == TokenKind::Punct && (t.text == "-" || t.text == "+" || t.text == "!" || t.text == "~")) {
      advance();
      Expr* operand = parse_unary();
      Expr* e = module_->new_expr(ExprKind::Unary, Span{file_, t.span.begin, operand->span.end});
      e->text = t.text;
      e->name_span = t.span;
      e->operands = {operand};
      return sized(e);
    }
    if (t.kind == TokenKind::Punct && (t.text == "++" || t.text == "--")) {
      advance();
      Expr* operand = parse_unary();
      Expr* e = module_->new_expr(ExprKind::PreIncrement, Span{file_, t.span.begin, operand->span.end});
      e->text = t.text;
      e->name_span = t.span;
      e->operands = {operand};
      return sized(e);
    }
    return parse_postfix(parse_primary());
  }

  ExprList parse_arguments() {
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

  Expr* parse_postfix(Expr* e) {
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
      } else if (is_punct("++") || is_punct("--")) {
        const Token& op = advance();
        Expr* p = module_->new_expr(ExprKind::PostIncrement, span_from(e->span));
        p->text = op.text;
        p->name_span = op.span;
        p->operands = {e};
        e = sized(p);
      } else {
        return e;
      }
    }
  }

  Expr* parse_primary() {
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
                "expected `(` after the type `" + std::string(type.name) + "` to construct a value, found " + describe(peek()));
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
      default: break;
    }
    error(codes::kExpected, t.span, "expected an expression, found " + describe(t));
    return error_expr(t.span);
  }

  DiagnosticList& diagnostics_;
  FileId file_;
  std::string_view text_;
  std::unique_ptr<Module> module_;
  std::vector<Token> tokens_;
  size_t pos_ = 0;
  int depth_ = 0;
  bool panic_ = false;
  bool in_uniform_ = false;  // parsing a `uniform` declaration (design metadata allowed)
  bool reported_depth_ = false;
  bool reported_chain_ = false;
  int open_else_if_arms_ = 0;
  bool reported_expression_depth_ = false;
  bool reported_end_ = false;
};

}  // namespace

std::unique_ptr<Module> parse(const std::vector<Token>& tokens, std::string_view text, FileId file,
                              DiagnosticList& diagnostics) {
  return Parser(tokens, text, file, diagnostics).run();
}

}  // namespace lightshop::compiler
