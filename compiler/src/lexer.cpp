// The hand-written lexer. It never stops early: every byte becomes part of some token, bad bytes
// become Error tokens with one diagnostic per run, and the stream always ends with EndOfFile.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <string>
#include <unordered_map>
#include <vector>

#include "diagnostic_codes.h"
#include "front_end_limits.h"
#include "lightshop/compiler/tokens.h"
#include "lightshop/compiler/vocabulary.h"

namespace lightshop::compiler {
namespace {

bool is_ident_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_ident_char(char c) { return is_ident_start(c) || is_digit(c); }
bool is_hex(char c) { return is_digit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'); }

// Longest punctuators first so that maximal munch works by scanning this list in order.
constexpr std::array<std::string_view, 47> kPunct = {
    "<<=", ">>=", "++", "--", "+=", "-=", "*=", "/=", "%=", "&=", "|=", "^=", "==", "!=", "<=", ">=",
    "&&", "||", "^^", "<<", ">>", "(", ")", "[", "]", "{", "}", ",", ";", ".", "?", ":", "=", "+",
    "-", "*", "/", "%", "<", ">", "!", "~", "&", "|", "^", "#", "@"};

// Keywords and type names (vocabulary.def) in one hash table, built once.
TokenKind classify(std::string_view word) {
  static const std::unordered_map<std::string_view, TokenKind> table = [] {
    std::unordered_map<std::string_view, TokenKind> t;
    for (const std::string& k : keywords()) t.emplace(k, TokenKind::Keyword);
    for (const std::string& k : reserved_keywords()) t.emplace(k, TokenKind::Keyword);
    for (const std::string& k : lexer_type_names()) t.emplace(k, TokenKind::TypeName);
    return t;
  }();
  auto it = table.find(word);
  return it == table.end() ? TokenKind::Identifier : it->second;
}

// The punctuators that start with each byte, longest first (kPunct's order), so that maximal
// munch looks at a handful of candidates instead of all of them.
const std::array<std::vector<std::string_view>, 256>& punct_by_first_char() {
  static const std::array<std::vector<std::string_view>, 256> table = [] {
    std::array<std::vector<std::string_view>, 256> t;
    for (std::string_view p : kPunct) t[static_cast<unsigned char>(p[0])].push_back(p);
    return t;
  }();
  return table;
}

class Lexer {
 public:
  // Lexes `file`'s text from `begin` to `end` (the whole file by default), as if the text ended
  // there; spans and views stay those of the whole file.
  Lexer(const SourceFile& file, FileId id, DiagnosticList& diagnostics, size_t begin = 0,
        size_t end = std::string::npos)
      : text_(std::string_view(file.text()).substr(0, end)),
        id_(id),
        diagnostics_(diagnostics),
        pos_(begin) {}

  std::vector<Token> run() {
    std::vector<Token> tokens;
    if (pos_ == 0 && text_.size() > limits::kMaxFileBytes) {
      report_program_too_large(diagnostics_, id_, text_.size());
      tokens.push_back(Token{TokenKind::EndOfFile, Span{id_, 0, 0}, {}});
      return tokens;
    }
    // A UTF-8 byte order mark, which some editors write at the start of a file, is no character
    // of the program.
    if (pos_ == 0 && text_.starts_with("\xEF\xBB\xBF")) pos_ = 3;
    // A rough guess keeps reallocations down on large inputs.
    tokens.reserve((text_.size() - pos_) / 4 + 1);
    while (true) {
      skip_whitespace();
      if (pos_ >= text_.size()) break;
      tokens.push_back(next());
      if (bad_runs_ > kMaxBadRuns) {
        // A file this full of stray bytes is not a program (a binary, the wrong file): say so
        // once instead of once per byte run.
        diagnostics_.error(codes::kInvalidCharacter, tokens.back().span,
                           "too many unexpected characters; this does not look like a LightShop program");
        pos_ = text_.size();
        break;
      }
    }
    uint32_t end = static_cast<uint32_t>(text_.size());
    tokens.push_back(Token{TokenKind::EndOfFile, Span{id_, end, end}, {}});
    return tokens;
  }

 private:
  void skip_whitespace() {
    while (pos_ < text_.size()) {
      char c = text_[pos_];
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') ++pos_;
      else break;
    }
  }

  static bool is_non_ascii(char c) { return static_cast<unsigned char>(c) >= 0x80; }
  // A non-ASCII run glued to letters, digits or `_` (`éclat`), or one that begins with a letter
  // of another script (`é`, `λ`, `名`): a name with a bad character, lexed as a name so that the
  // parse goes on; not stray bytes between tokens (`1.0 × 2.0`).
  bool starts_non_ascii_word(size_t at) const {
    size_t end = at;
    while (end < text_.size() && is_non_ascii(text_[end])) ++end;
    return end > at && ((end < text_.size() && is_ident_char(text_[end])) || is_non_ascii_letter(at));
  }
  // Whether the UTF-8 character at `at` lies in a block of letters: Latin-1's and Latin Extended
  // (but `×` and `÷`), IPA, Greek to Greek Extended (the scripts of Europe, Asia and Africa),
  // Glagolitic to Coptic, kana to Hangul, compatibility ideographs, Arabic forms, the full-width
  // Latin letters, and the planes beyond the first. Punctuation, symbols, arrows and mathematical
  // operators (U+2000–U+2BFF, U+3000–U+303F) are not letters.
  bool is_non_ascii_letter(size_t at) const {
    const unsigned char b0 = static_cast<unsigned char>(text_[at]);
    const int length = b0 >= 0xF0 ? 4 : b0 >= 0xE0 ? 3 : b0 >= 0xC0 ? 2 : 0;
    if (length == 0 || at + size_t(length) > text_.size()) return false;
    uint32_t cp = b0 & (0x7F >> length);
    for (int k = 1; k < length; ++k) {
      const unsigned char b = static_cast<unsigned char>(text_[at + size_t(k)]);
      if ((b & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (b & 0x3F);
    }
    if (cp >= 0xC0 && cp <= 0x24F) return cp != 0xD7 && cp != 0xF7;
    return (cp >= 0x250 && cp <= 0x2AF) || (cp >= 0x370 && cp <= 0x1FFF) || (cp >= 0x2C00 && cp <= 0x2DFF) ||
           (cp >= 0x3040 && cp <= 0xD7FF) || (cp >= 0xF900 && cp <= 0xFDFF) ||
           (cp >= 0xFE70 && cp <= 0xFEFF) || (cp >= 0xFF21 && cp <= 0xFF3A) ||
           (cp >= 0xFF41 && cp <= 0xFF5A) || (cp >= 0x10000 && cp <= 0x10FFFF);
  }

  Token make(TokenKind kind, size_t begin) {
    return Token{kind, Span{id_, static_cast<uint32_t>(begin), static_cast<uint32_t>(pos_)},
                 text_.substr(begin, pos_ - begin)};
  }

  Token next() {
    size_t begin = pos_;
    char c = text_[pos_];
    if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '/') {
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      return make(TokenKind::LineComment, begin);
    }
    if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '*') {
      size_t close = text_.find("*/", pos_ + 2);
      if (close == std::string_view::npos) {
        pos_ = text_.size();
        diagnostics_.error(codes::kUnterminatedComment, Span{id_, static_cast<uint32_t>(begin), static_cast<uint32_t>(begin + 2)},
                           "unterminated block comment");
        return make(TokenKind::BlockComment, begin);
      }
      pos_ = close + 2;
      return make(TokenKind::BlockComment, begin);
    }
    if (is_ident_start(c) || starts_non_ascii_word(pos_)) {
      // Non-ASCII characters inside a word stay part of it, so `café` is one name with one
      // error, and its uses still resolve to the same declaration.
      size_t first_non_ascii = std::string::npos;
      while (pos_ < text_.size() && (is_ident_char(text_[pos_]) || is_non_ascii(text_[pos_]))) {
        if (is_non_ascii(text_[pos_]) && first_non_ascii == std::string::npos) first_non_ascii = pos_;
        ++pos_;
      }
      Token t = make(TokenKind::Identifier, begin);
      if (first_non_ascii != std::string::npos) {
        size_t end = first_non_ascii + 1;
        while (end < pos_ && (static_cast<unsigned char>(text_[end]) & 0xC0) == 0x80) ++end;
        ++bad_runs_;
        const std::string bad(text_.substr(first_non_ascii, end - first_non_ascii));
        diagnostics_.error(codes::kInvalidCharacter,
                           Span{id_, static_cast<uint32_t>(first_non_ascii), static_cast<uint32_t>(end)},
                           t.text == bad
                               ? "`" + bad + "` is not a name: names are ASCII letters, digits and `_`"
                               : "names are ASCII letters, digits and `_`: `" + std::string(t.text) +
                                     "` contains `" + bad + "`");
        return t;
      }
      if (t.text.size() > limits::kMaxIdentifierLength) {
        diagnostics_.error(codes::kIdentifierTooLong, t.span,
                           "identifier is " + std::to_string(t.text.size()) + " characters long; the limit is " +
                               std::to_string(limits::kMaxIdentifierLength));
        return t;  // still an identifier, so the parse goes on as the user meant it
      }
      t.kind = classify(t.text);
      return t;
    }
    if (is_digit(c) || (c == '.' && pos_ + 1 < text_.size() && is_digit(text_[pos_ + 1]))) return number(begin);
    if (c == '"') return string(begin);
    for (std::string_view p : punct_by_first_char()[static_cast<unsigned char>(c)]) {
      if (text_.substr(pos_, p.size()) == p) {
        pos_ += p.size();
        return make(TokenKind::Punct, begin);
      }
    }
    // A run of bytes that start no token: one diagnostic for the run.
    while (pos_ < text_.size()) {
      char b = text_[pos_];
      bool starts_token = is_ident_char(b) || b == ' ' || b == '\t' || b == '\n' || b == '\r' ||
                          std::any_of(kPunct.begin(), kPunct.end(), [&](std::string_view p) { return p[0] == b; });
      if (starts_token && pos_ > begin) break;
      ++pos_;
    }
    Token t = make(TokenKind::Error, begin);
    unsigned char first = static_cast<unsigned char>(t.text[0]);
    std::string what;
    if (first == 0) what = "NUL byte";
    else if (first >= 0x80) what = "non-ASCII character";
    else if (first < 0x20 || first == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "0x%02X", first);
      what = std::string("control character ") + buf;
    } else what = std::string("`") + static_cast<char>(first) + "`";
    if (++bad_runs_ <= kMaxBadRuns) diagnostics_.error(codes::kInvalidCharacter, t.span, "unexpected " + what + " in program text");
    return t;
  }

  // `"..."` on one line; `\"` and `\\` are the only escapes (a label needs no more).
  Token string(size_t begin) {
    ++pos_;
    while (pos_ < text_.size() && text_[pos_] != '"' && text_[pos_] != '\n' && text_[pos_] != '\r') {
      if (text_[pos_] == '\\' && pos_ + 1 < text_.size() && (text_[pos_ + 1] == '"' || text_[pos_ + 1] == '\\')) ++pos_;
      ++pos_;
    }
    if (pos_ >= text_.size() || text_[pos_] != '"') {
      diagnostics_.error(codes::kUnterminatedString, Span{id_, static_cast<uint32_t>(begin), static_cast<uint32_t>(begin + 1)},
                         "unterminated string: a string ends with `\"` on the line it starts");
      return make(TokenKind::StringLiteral, begin);
    }
    ++pos_;
    return make(TokenKind::StringLiteral, begin);
  }

  Token number(size_t begin) {
    bool is_float = false;
    bool bad = false;
    if (text_[pos_] == '0' && pos_ + 1 < text_.size() && (text_[pos_ + 1] == 'x' || text_[pos_ + 1] == 'X')) {
      pos_ += 2;
      size_t digits = pos_;
      while (pos_ < text_.size() && is_hex(text_[pos_])) ++pos_;
      if (pos_ == digits) bad = true;
    } else {
      while (pos_ < text_.size() && is_digit(text_[pos_])) ++pos_;
      if (pos_ < text_.size() && text_[pos_] == '.') {
        is_float = true;
        ++pos_;
        while (pos_ < text_.size() && is_digit(text_[pos_])) ++pos_;
      }
      if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
        is_float = true;
        ++pos_;
        if (pos_ < text_.size() && (text_[pos_] == '+' || text_[pos_] == '-')) ++pos_;
        size_t digits = pos_;
        while (pos_ < text_.size() && is_digit(text_[pos_])) ++pos_;
        if (pos_ == digits) bad = true;
      }
      if (pos_ < text_.size() && (text_[pos_] == 'f' || text_[pos_] == 'F')) {
        is_float = true;
        ++pos_;
      }
    }
    // Letters glued to a number (`12abc`, `1u`) make it malformed rather than two tokens.
    if (pos_ < text_.size() && is_ident_char(text_[pos_])) {
      while (pos_ < text_.size() && is_ident_char(text_[pos_])) ++pos_;
      bad = true;
    }
    Token t = make(is_float ? TokenKind::FloatLiteral : TokenKind::IntLiteral, begin);
    if (bad) {
      diagnostics_.error(codes::kInvalidNumber, t.span, "malformed number `" + std::string(t.text) + "`");
      t.kind = TokenKind::Error;
    } else if (t.text.size() > limits::kMaxLiteralLength) {
      diagnostics_.error(codes::kNumberTooLong, t.span,
                         "number literal is " + std::to_string(t.text.size()) + " characters long; the limit is " +
                             std::to_string(limits::kMaxLiteralLength));
      t.kind = TokenKind::Error;
    } else if (is_float && std::isinf(std::strtof(std::string(t.text).c_str(), nullptr))) {
      // GLSL would silently make it infinity; a literal is never meant to be.
      diagnostics_.error(codes::kFloatOutOfRange, t.span,
                         "float literal `" + std::string(t.text) + "` is beyond `LtFloat`'s range (about 3.4e38)");
      t.kind = TokenKind::Error;
    }
    return t;
  }

  // Runs of stray bytes reported before the lexer gives up on the file.
  static constexpr int kMaxBadRuns = 20;

  std::string_view text_;
  FileId id_;
  DiagnosticList& diagnostics_;
  size_t pos_ = 0;
  int bad_runs_ = 0;
};

}  // namespace

void report_program_too_large(DiagnosticList& diagnostics, FileId file, uintmax_t bytes) {
  diagnostics.error(codes::kFileTooLarge, Span{file, 0, 0},
                    "file is " + std::to_string(bytes) + " bytes; the limit is " +
                        std::to_string(limits::kMaxFileBytes));
}

std::vector<Token> lex(const SourceFile& file, FileId id, DiagnosticList& diagnostics) {
  return Lexer(file, id, diagnostics).run();
}

std::vector<Token> lex_range(const SourceFile& file, FileId id, uint32_t begin, uint32_t end,
                             DiagnosticList& diagnostics) {
  return Lexer(file, id, diagnostics, begin, end).run();
}

}  // namespace lightshop::compiler
