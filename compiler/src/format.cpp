// The formatter: a single pass over the lexer's tokens that decides, for each pair of
// neighbouring tokens, whether a line break or a space goes between them. Decisions use only the
// tokens and where the original text had line breaks, and the output keeps those facts (a comment
// stays trailing or on its own line; a line break inside a statement stays one), which is what
// makes the formatter idempotent.
#include "lightshop/compiler/format.h"

#include <algorithm>
#include <string_view>
#include <vector>

#include "lightshop/compiler/tokens.h"

namespace lightshop::compiler {
namespace {

constexpr int kIndentWidth = 2;
// Extra indentation of a statement continued on the next line (twice a block's, as in GLSL
// code written by hand, so that it is not mistaken for a block).
constexpr int kContinuationWidth = 4;

bool is_comment(const Token& t) {
  return t.kind == TokenKind::LineComment || t.kind == TokenKind::BlockComment;
}

bool is_punct(const Token& t, std::string_view text) {
  return t.kind == TokenKind::Punct && t.text == text;
}

bool is_word(const Token& t) {
  return t.kind == TokenKind::Identifier || t.kind == TokenKind::Keyword ||
         t.kind == TokenKind::TypeName || t.kind == TokenKind::IntLiteral ||
         t.kind == TokenKind::FloatLiteral || t.kind == TokenKind::StringLiteral;
}

// Operators written with a space on both sides when binary.
bool is_binary_operator(std::string_view p) {
  static constexpr std::string_view kOps[] = {
      "=",  "+=", "-=", "*=", "/=", "%=", "&=", "|=", "^=", "<<=", ">>=", "==", "!=", "<",
      ">",  "<=", ">=", "&&", "||", "^^", "+",  "-",  "*",  "/",   "%",   "&",  "|",  "^",
      "<<", ">>", "?",  ":"};
  return std::find(std::begin(kOps), std::end(kOps), p) != std::end(kOps);
}

bool can_be_unary(std::string_view p) { return p == "-" || p == "+" || p == "!" || p == "~"; }

class Formatter {
 public:
  Formatter(std::string_view text, const std::vector<Token>& tokens)
      : text_(text), tokens_(tokens) {}

  std::string run() {
    for (size_t i = 0; i < tokens_.size(); ++i) {
      const Token& t = tokens_[i];
      if (t.kind == TokenKind::EndOfFile) break;
      breaks_before_ = i == 0 ? 0 : count_breaks(tokens_[i - 1].span.end, t.span.begin);
      next_ = i + 1 < tokens_.size() ? &tokens_[i + 1] : nullptr;
      if (is_comment(t)) {
        comment(t);
      } else {
        token(t);
      }
    }
    // Trailing whitespace and blank lines at the end go; one final line break stays.
    while (!out_.empty() && (out_.back() == ' ' || out_.back() == '\n')) out_.pop_back();
    if (!out_.empty()) out_.push_back('\n');
    return out_;
  }

 private:
  size_t count_breaks(uint32_t begin, uint32_t end) const {
    return static_cast<size_t>(
        std::count(text_.begin() + begin, text_.begin() + std::max(begin, end), '\n'));
  }

  void new_line(int extra_indent = 0, bool allow_blank = true) {
    while (!out_.empty() && out_.back() == ' ') out_.pop_back();
    if (!out_.empty()) {
      out_.push_back('\n');
      // One blank line survives where the original had one or more, except at the start of a
      // block, at its end, and at the start of the file.
      if (allow_blank && breaks_before_ >= 2 && !after_open_brace_) out_.push_back('\n');
    }
    out_.append(static_cast<size_t>(std::max(0, indent_ * kIndentWidth + extra_indent)), ' ');
    at_line_start_ = true;
  }

  void emit(std::string_view s) {
    out_.append(s);
    at_line_start_ = false;
  }

  void comment(const Token& t) {
    std::string_view s = t.text;
    if (t.kind == TokenKind::LineComment) {
      while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t'))
        s.remove_suffix(1);
    }
    if (out_.empty()) {
      emit(s);
    } else if (breaks_before_ == 0) {
      // A trailing comment stays on its line, after one space.
      if (!at_line_start_) emit(" ");
      emit(s);
    } else {
      new_line(continuation_ && !need_break_ ? kContinuationWidth : 0);
      emit(s);
      // What follows an own-line block comment on the same line stays beside it.
    }
    after_open_brace_ = false;
    if (t.kind == TokenKind::LineComment) {
      need_break_ = true;
      joined_close_ = false;
    } else {
      comment_gap_ = true;
    }
  }

  void token(const Token& t) {
    bool close_brace = is_punct(t, "}");
    if (close_brace) indent_ = std::max(0, indent_ - 1);

    bool joins_close = joined_close_ && (is_punct(t, ";") || is_punct(t, ",") || is_punct(t, ")") ||
                                         (t.kind == TokenKind::Keyword &&
                                          (t.text == "else" || t.text == "while")));
    if (joins_close) {
      if (t.kind == TokenKind::Keyword) emit(" ");
    } else if (close_brace || need_break_) {
      if (!at_line_start_ || out_.empty()) {
        new_line(0, !close_brace);
      } else if (!out_.empty()) {
        // Already on a fresh line (after a comment): re-indent it.
        while (!out_.empty() && out_.back() == ' ') out_.pop_back();
        out_.append(static_cast<size_t>(indent_ * kIndentWidth), ' ');
      }
      continuation_ = false;
    } else if (is_punct(t, "{") && indent_ == 0 && last_ && is_punct(*last_, ")")) {
      // A function's body opens on the line after its signature, as in every example.
      new_line(0, false);
    } else if (is_punct(t, "{")) {
      if (!at_line_start_) emit(" ");
    } else if (breaks_before_ > 0 && !out_.empty()) {
      // A line break inside a statement is kept, as a continuation line: indented by at least
      // kContinuationWidth, or as far as the original aligned it (a matrix's rows under its first).
      new_line(std::max(kContinuationWidth, original_column(t) - indent_ * kIndentWidth));
      continuation_ = true;
    } else if (space_before(t) || (comment_gap_ && !at_line_start_)) {
      emit(" ");
    }
    comment_gap_ = false;
    emit(t.text);

    need_break_ = false;
    joined_close_ = false;
    after_open_brace_ = false;
    bool unary = false;
    if (t.kind == TokenKind::Punct) {
      std::string_view p = t.text;
      if (p == "{") {
        ++indent_;
        need_break_ = true;
        after_open_brace_ = true;
        continuation_ = false;
      } else if (p == "}") {
        need_break_ = true;
        joined_close_ = true;
      } else if (p == ";") {
        if (!for_parens_.empty() && for_parens_.back()) {
          // `for (a; b; c)`: the semicolons stay on the line.
        } else {
          need_break_ = true;
          continuation_ = false;
        }
      } else if (p == "(") {
        for_parens_.push_back(last_ && last_->kind == TokenKind::Keyword && last_->text == "for");
      } else if (p == ")") {
        if (!for_parens_.empty()) for_parens_.pop_back();
      } else if (can_be_unary(p) && !ends_value(last_)) {
        unary = true;
      } else if ((p == "++" || p == "--") && !ends_value(last_)) {
        unary = true;
      }
    }
    if (joined_close_) need_break_ = true;
    last_unary_ = unary;
    last_ = &t;
  }

  // The column `t` starts at in the original text (0: the line's first).
  int original_column(const Token& t) const {
    size_t line = text_.rfind('\n', t.span.begin == 0 ? 0 : t.span.begin - 1);
    size_t start = line == std::string_view::npos ? 0 : line + 1;
    return static_cast<int>(t.span.begin - std::min<size_t>(start, t.span.begin));
  }

  // Whether the token before ends an operand (so that a following `-` is binary).
  static bool ends_value(const Token* t) {
    if (!t) return false;
    switch (t->kind) {
      case TokenKind::Identifier:
      case TokenKind::IntLiteral:
      case TokenKind::FloatLiteral:
      case TokenKind::StringLiteral:
        return true;
      case TokenKind::Keyword:
        return t->text == "true" || t->text == "false";
      case TokenKind::Punct:
        return t->text == ")" || t->text == "]" || t->text == "++" || t->text == "--";
      default:
        return false;
    }
  }

  bool space_before(const Token& t) const {
    if (!last_ || at_line_start_) return false;
    const Token& prev = *last_;
    std::string_view p = prev.kind == TokenKind::Punct ? prev.text : std::string_view();
    std::string_view c = t.kind == TokenKind::Punct ? t.text : std::string_view();
    if (last_unary_) return false;
    if (p == "(" || p == "[" || p == ".") return false;
    if (c == ")" || c == "]" || c == "," || c == ";" || c == ".") return false;
    // Metadata (`LtVec3(1, 1, 1) [[string widget = "color"]]`) stands apart from its declaration.
    if (c == "[" && next_ && next_->kind == TokenKind::Punct && next_->text == "[") return true;
    if (c == "(" || c == "[") {
      // Calls, constructors and indexing hug their operand; keywords (`if (`) do not.
      if (prev.kind == TokenKind::Identifier || prev.kind == TokenKind::TypeName) return false;
      if (p == ")" || p == "]") return false;
      return true;
    }
    if (c == "++" || c == "--") {
      // Postfix hugs its operand; prefix is spaced like any operand.
      if (ends_value(&prev)) return false;
      return is_binary_operator(p) || p == "," || p == ";" || prev.kind == TokenKind::Keyword;
    }
    if (p == "," || p == ";") return true;
    if ((p == ")" || p == "]") && is_word(t)) return true;
    if (!c.empty() && is_binary_operator(c)) {
      if (can_be_unary(c) && !ends_value(&prev)) {
        // A unary operator after a binary one or a keyword: `a * -b`, `return -x`.
        return !p.empty() ? is_binary_operator(p) : prev.kind == TokenKind::Keyword;
      }
      return true;
    }
    if (c == "!" || c == "~") return !p.empty() ? is_binary_operator(p) : is_word(prev);
    if (!p.empty() && is_binary_operator(p)) return true;
    if (is_word(prev) && is_word(t)) return true;
    if (c == "{") return true;
    if (p == "}") return true;
    if (c == "#" || c == "@") return !p.empty() || is_word(prev);
    return false;
  }

  std::string_view text_;
  const std::vector<Token>& tokens_;
  std::string out_;
  const Token* last_ = nullptr;      // the previous token that is not a comment
  const Token* next_ = nullptr;      // the token after the current one (a comment included)
  size_t breaks_before_ = 0;
  int indent_ = 0;
  bool at_line_start_ = true;
  bool need_break_ = false;
  bool joined_close_ = false;
  bool after_open_brace_ = false;
  bool continuation_ = false;
  bool comment_gap_ = false;
  bool last_unary_ = false;
  std::vector<bool> for_parens_;
};

}  // namespace

std::string format_source(const SourceFile& file, FileId id, DiagnosticList& diagnostics) {
  DiagnosticList lexical;
  std::vector<Token> tokens = lex(file, id, lexical);
  diagnostics.append(lexical);
  if (lexical.has_errors()) return file.text();
  return Formatter(file.text(), tokens).run();
}

}  // namespace lightshop::compiler
