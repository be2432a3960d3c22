#pragma once
// Limits of the front end, each with the reason it exists. They are checked before memory is
// spent, and each has its own diagnostic.
#include <cstddef>

namespace lightshop::compiler::limits {

// A ray-shading program is a page or two; 16 MiB is far beyond any real one and keeps spans in
// 32 bits with room to spare.
constexpr size_t kMaxFileBytes = 16u << 20;
// GLSL drivers accept at least 1024-character names; 255 keeps renamed names under that.
constexpr size_t kMaxIdentifierLength = 255;
// The parser recurses per nesting level; 256 levels keep the stack far below its limit on every
// platform (including WebAssembly's small default stack) while no real program comes close.
constexpr int kMaxNestingDepth = 256;
// `if … else if …` chains are not nesting, but the checker, the writer and glslang recurse along
// them; 1024 arms open at once keep that within the expression-depth budget below.
constexpr int kMaxElseIfArms = 1024;
// Expression trees: the checker and the writer recurse once per level, and the GLSL written for
// `a + b + c` is parenthesised per operator, which glslang's parser (a 10 000-entry stack) takes
// up to about 5 000 levels. Loops make chains (`1.0 + 1.0 + ...`, `v.xyzw.xyzw...`) without
// recursing in the parser, so the tree's height is bounded on its own: 1024 levels.
constexpr int kMaxExpressionDepth = 1024;
// Number literals: glslang refuses tokens over 1024 characters, and no float needs more than a
// few dozen digits (LtFloat holds about 9 significant).
constexpr size_t kMaxLiteralLength = 256;
// Array sizes: GLSL implementations reject huge local arrays; this keeps constant folding cheap.
// What the variables of a pixel hold in all is bounded by kVariableScalarLimit (E0503, compiler.h),
// which a big array meets first.
constexpr long long kMaxArraySize = 65536;
// Structs (E0321): fields in one struct, and structs nested in structs (a struct holding no
// struct is at depth 1). Both keep every walk over a struct value short; what a struct holds in
// all is bounded, as for arrays, by kVariableScalarLimit where it is stored.
constexpr size_t kMaxStructFields = 64;
constexpr int kMaxStructDepth = 8;
// After this many errors the checker stops adding more (they would only be cascades).
constexpr size_t kMaxStoredErrors = 1000;
// Comparisons of accesses the evaluation-order check makes in one expression (check/
// evaluation_order.cpp); past it the expression is refused (E0320), not left unchecked. Programs
// people write need a few hundred; a balanced sum of about 2 000 distinct variables reaches it.
constexpr size_t kMaxOrderComparisons = size_t(1) << 20;

}  // namespace lightshop::compiler::limits
