#pragma once
// The parser's state, shared by the files that parse one part of the grammar each: parser.cpp
// (the driver, errors and panic-mode recovery), parse/declarations.cpp (types, globals, functions,
// design metadata), parse/statements.cpp and parse/expressions.cpp. A recursive-descent parser
// that never gives up. Expressions use precedence climbing with GLSL's precedence table. After an
// error the parser is in panic mode: it reports nothing more until it has resynchronised at a `;`,
// a `}` or a statement keyword, so one mistake gives one message. Only parser.cpp's parse()
// constructs it.
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "../ast.h"
#include "../diagnostic_codes.h"
#include "../front_end_limits.h"

namespace lightshop::compiler {

// How a token is named in a message: "`foo`", "the end of the file", ... (parser.cpp).
std::string describe(const Token& t);

class Parser {
 public:
  // Parses into a module of its own, or, given `into`, appends to `into` (the files of a program
  // share one module). `imported_types` are the struct names the file's imports declare.
  Parser(const std::vector<Token>& tokens, std::string_view text, FileId file, DiagnosticList& diagnostics,
         Module* into = nullptr, const std::vector<std::string_view>* imported_types = nullptr);
  std::unique_ptr<Module> run();
  // Parses only the function body whose `{` is at `offset`; every other body becomes an empty
  // block spanning its balanced braces (analyze_edit checks the spans against the last parse).
  void parse_only_body_at(uint32_t offset) { only_body_at_ = offset; }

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
  // ---- errors and recovery (parser.cpp) ----
  void error(std::string_view code, Span span, std::string message);
  bool expect_punct(std::string_view p, std::string_view context);
  bool newline_between(const Token& a, const Token& b) const;
  static bool starts_statement(const Token& t);
  void synchronize_statement();
  void skip_rest_of_statement();
  void skip_balanced_braces();

  struct DepthGuard {
    Parser& p;
    explicit DepthGuard(Parser& parser) : p(parser) { ++p.depth_; }
    ~DepthGuard() { --p.depth_; }
    bool too_deep() const { return p.depth_ > limits::kMaxNestingDepth; }
  };
  void report_too_deep();

  // ---- types and top-level declarations (parse/declarations.cpp) ----
  bool starts_type() const { return peek().kind == TypeName; }
  static constexpr TokenKind TypeName = TokenKind::TypeName;
  TypeSyntax parse_type();
  void parse_top_level();
  void synchronize_top_level();
  void parse_global(GlobalKind kind, const Token& first);
  void parse_function();
  void parse_struct();
  void parse_import();  // `import "file.lsl";` (the front end loads it; parse/declarations.cpp)
  // ---- statements (parse/statements.cpp) ----
  Stmt* parse_block();
  bool starts_declaration() const;
  Stmt* parse_statement();
  Stmt* parse_if();
  Stmt* parse_statement_inner();
  Stmt* parse_declaration(const Token& first);
  Stmt* parse_declaration_after_qualifiers(bool is_const, const Token& first);
  const Metadata* parse_metadata();  // parse/declarations.cpp

  // ---- expressions (parse/expressions.cpp) ----
  Expr* error_expr(Span span) { return module_->new_expr(ExprKind::Error, span); }
  Expr* sized(Expr* e);
  Expr* too_deep_expression();
  Expr* parse_expression();
  Expr* parse_assignment();
  Expr* parse_conditional();
  Expr* parse_binary(int min_precedence);
  Expr* parse_unary();
  ExprList parse_arguments();
  Expr* parse_postfix(Expr* e);
  Expr* parse_primary();

  DiagnosticList& diagnostics_;
  FileId file_;
  std::string_view text_;
  std::unique_ptr<Module> owned_;
  Module* module_;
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
  std::optional<uint32_t> only_body_at_;
};

}  // namespace lightshop::compiler
