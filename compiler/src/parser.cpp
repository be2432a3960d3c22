// The parser's driver: parse(), errors and panic-mode recovery (parse/parser_impl.h says how the
// parser is divided).
#include <algorithm>
#include <string>

#include "parse/parser_impl.h"

namespace lightshop::compiler {
namespace {

// Bytes that start no token are dropped (the lexer reported them); a malformed number stays, as an
// error expression, so that `x = 1e;` gives one message, not two.
bool is_stray_bytes(const Token& t) {
  return t.kind == TokenKind::Error &&
         !(t.text.size() > 0 && ((t.text[0] >= '0' && t.text[0] <= '9') || t.text[0] == '.'));
}

}  // namespace

std::string describe(const Token& t) {
  switch (t.kind) {
    case TokenKind::EndOfFile:
      return "the end of the file";
    case TokenKind::Identifier:
      return "identifier `" + std::string(t.text) + "`";
    case TokenKind::IntLiteral:
    case TokenKind::FloatLiteral:
      return "number `" + std::string(t.text) + "`";
    case TokenKind::Keyword:
      return "keyword `" + std::string(t.text) + "`";
    case TokenKind::TypeName:
      return "type `" + std::string(t.text) + "`";
    case TokenKind::StringLiteral:
      return "string " + std::string(t.text);
    default:
      return "`" + std::string(t.text) + "`";
  }
}

Parser::Parser(const std::vector<Token>& tokens, std::string_view text, FileId file,
               DiagnosticList& diagnostics, Module* into, const std::vector<std::string_view>* imported_types)
    : diagnostics_(diagnostics),
      file_(file),
      text_(text),
      owned_(into ? nullptr : std::make_unique<Module>()),
      module_(into ? into : owned_.get()) {
  tokens_.reserve(tokens.size());
  for (const Token& t : tokens)
    if (t.kind != TokenKind::LineComment && t.kind != TokenKind::BlockComment && !is_stray_bytes(t))
      tokens_.push_back(t);
  if (tokens_.empty() || tokens_.back().kind != TokenKind::EndOfFile)
    tokens_.push_back(Token{TokenKind::EndOfFile, Span{file, 0, 0}, {}});
  // A `/*` without `*/` swallowed the rest of the file: the lexer said so, and whatever it left
  // open (`}`, `)`) is the same mistake, not another one.
  // A struct's name is a type name from its declaration on (as in GLSL), so the rest of the
  // grammar reads `Name x;` and `Name(a, b)` as it reads `LtVec3 x;` and `LtVec3(a, b, c)`.
  std::vector<std::string_view> struct_names;
  if (imported_types) struct_names = *imported_types;
  for (size_t i = 0; i < tokens_.size(); ++i) {
    Token& t = tokens_[i];
    if (t.kind == TokenKind::Keyword && t.text == "struct" && i + 1 < tokens_.size() &&
        tokens_[i + 1].kind == TokenKind::Identifier)
      struct_names.push_back(tokens_[i + 1].text);
    else if (t.kind == TokenKind::Identifier && !struct_names.empty() &&
             std::find(struct_names.begin(), struct_names.end(), t.text) != struct_names.end() &&
             !(i > 0 && tokens_[i - 1].kind == TokenKind::Punct && tokens_[i - 1].text == "."))
      t.kind = TokenKind::TypeName;
  }
  for (auto t = tokens.rbegin(); t != tokens.rend(); ++t) {
    if (t->kind == TokenKind::EndOfFile) continue;
    if (t->kind == TokenKind::BlockComment &&
        (t->text.size() < 4 || t->text.substr(t->text.size() - 2) != "*/"))
      reported_end_ = true;
    break;
  }
}

std::unique_ptr<Module> Parser::run() {
  while (!at_end()) {
    size_t before = pos_;
    parse_top_level();
    if (pos_ == before) advance();  // guarantees progress whatever went wrong
  }
  return std::move(owned_);
}

void Parser::error(std::string_view code, Span span, std::string message) {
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
bool Parser::expect_punct(std::string_view p, std::string_view context) {
  if (accept_punct(p)) return true;
  Span at = pos_ > 0 ? Span{file_, previous().span.end, previous().span.end} : peek().span;
  if (is_punct(";") || is_punct("}") || is_punct(")") || at_end() || p == ";") {
    error(codes::kExpected, at,
          "expected `" + std::string(p) + "` " + std::string(context) + ", found " + describe(peek()));
    // A `;` missing at the end of a line, before something that starts a statement on the next:
    // carry on as if it were there, so the next statement is still checked.
    if (p == ";" && newline_between(previous(), peek()) && starts_statement(peek())) panic_ = false;
  } else
    error(codes::kExpected, peek().span,
          "expected `" + std::string(p) + "` " + std::string(context) + ", found " + describe(peek()));
  return false;
}

bool Parser::newline_between(const Token& a, const Token& b) const {
  if (b.span.begin <= a.span.end || b.span.begin > text_.size()) return false;
  return text_.substr(a.span.end, b.span.begin - a.span.end).find('\n') != std::string_view::npos;
}

bool Parser::starts_statement(const Token& t) {
  if (t.kind == TokenKind::TypeName || t.kind == TokenKind::Identifier) return true;
  if (t.kind == TokenKind::Keyword)
    return t.text == "if" || t.text == "for" || t.text == "while" || t.text == "do" || t.text == "return" ||
           t.text == "break" || t.text == "continue" || t.text == "const";
  return t.kind == TokenKind::Punct && (t.text == "{" || t.text == "}");
}

// Skips to the end of the current statement: past a `;`, or up to a `}` closing the enclosing
// block, counting nested braces so a skipped block is skipped whole.
void Parser::synchronize_statement() {
  int depth = 0;
  while (!at_end()) {
    const Token& t = peek();
    if (t.kind == TokenKind::Punct) {
      if (t.text == "{")
        ++depth;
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
void Parser::skip_rest_of_statement() {
  int depth = 0;
  while (!at_end()) {
    if (is_punct("{"))
      ++depth;
    else if (is_punct("}")) {
      if (depth == 0) return;
      --depth;
    } else if (is_punct(";") && depth == 0)
      return;
    advance();
  }
}

// Skips a balanced `{ ... }` starting at the current `{`, iteratively.
void Parser::skip_balanced_braces() {
  int depth = 0;
  while (!at_end()) {
    if (is_punct("{"))
      ++depth;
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

void Parser::report_too_deep() {
  if (!reported_depth_) {
    reported_depth_ = true;
    panic_ = false;  // this error is always reported, whatever came before
    error(codes::kNestingTooDeep, peek().span,
          "nesting is deeper than " + std::to_string(limits::kMaxNestingDepth) + " levels");
  }
  panic_ = true;
}

std::unique_ptr<Module> parse(const std::vector<Token>& tokens, std::string_view text, FileId file,
                              DiagnosticList& diagnostics) {
  return Parser(tokens, text, file, diagnostics).run();
}

void parse_into(Module& module, const std::vector<Token>& tokens, std::string_view text, FileId file,
                const std::vector<std::string_view>& imported_types, DiagnosticList& diagnostics) {
  Parser(tokens, text, file, diagnostics, &module, &imported_types).run();
}

std::unique_ptr<Module> parse_one_body(const std::vector<Token>& tokens, std::string_view text, FileId file,
                                       uint32_t body_at, DiagnosticList& diagnostics) {
  Parser parser(tokens, text, file, diagnostics);
  parser.parse_only_body_at(body_at);
  return parser.run();
}

}  // namespace lightshop::compiler
