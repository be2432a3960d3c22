#pragma once
// The lexer's output. Comments are kept as tokens (the formatter and the language server need
// them); the parser skips them.
#include <cstdint>
#include <string_view>
#include <vector>

#include "lightshop/diagnostics/diagnostics.h"
#include "lightshop/diagnostics/source.h"

namespace lightshop::compiler {

enum class TokenKind {
  EndOfFile,
  Error,         // a byte sequence that is no token (already diagnosed)
  LineComment,   // `// ...`
  BlockComment,  // `/* ... */`
  Identifier,
  Keyword,        // keywords() and reserved_keywords() (vocabulary.h)
  TypeName,       // lexer_type_names(): LtFloat LtVec3 ..., GLSL spellings float vec3 ..., uint ...
  IntLiteral,
  FloatLiteral,
  StringLiteral,  // `"..."`, quotes included: only design metadata on uniforms uses strings
  Punct,          // operators and punctuation
};

struct Token {
  TokenKind kind = TokenKind::EndOfFile;
  Span span;
  std::string_view text;  // view into the SourceFile's text
};

// A program file over the size limit (16 MiB): E0005 at its start, as the lexer reports it.
// Readers that refuse such a file before reading it (lsc, lsrender) report it so.
void report_program_too_large(DiagnosticList& diagnostics, FileId file, uintmax_t bytes);

// Lexes the whole file, a UTF-8 byte order mark at its start skipped. Errors (bad characters, unterminated comments, over-long identifiers,
// oversized files) are added to `diagnostics`; lexing always reaches EndOfFile.
std::vector<Token> lex(const SourceFile& file, FileId id, DiagnosticList& diagnostics);
// Lexes only [begin, end) of the file, as if the text ended at `end` (the file-size limit is the
// caller's to check); ends with an EndOfFile token at `end`. Re-lexes one function body after an
// edit (analyze_edit).
std::vector<Token> lex_range(const SourceFile& file, FileId id, uint32_t begin, uint32_t end,
                             DiagnosticList& diagnostics);

}  // namespace lightshop::compiler
