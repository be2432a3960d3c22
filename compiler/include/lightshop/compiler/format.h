#pragma once
// The formatter behind `lsc --format` and the language server's formatting: one canonical layout
// (GLSL/C style: 2-space indentation, K&R braces, one space around binary operators), computed
// from the lexer's tokens, so that it keeps every comment and never changes what a program means.
// format_source(format_source(x)) == format_source(x).
#include <string>

#include "lightshop/diagnostics/diagnostics.h"
#include "lightshop/diagnostics/source.h"

namespace lightshop::compiler {

// Returns the formatted text. A file with lexical errors is returned unchanged (its errors are
// added to `diagnostics`): layout is decided from tokens, and a file that does not lex has none.
// Syntax errors do not stop it: half-written code is laid out as well as its tokens allow.
std::string format_source(const SourceFile& file, FileId id, DiagnosticList& diagnostics);

}  // namespace lightshop::compiler
