#pragma once
// The registry of diagnostic codes, by phase. Codes are stable: tools and tests match them.
// docs/diagnostics.md lists them with examples; tests/compiler checks that every code here is
// produced by at least one failing test.
#include <string_view>

namespace lightshop::compiler::codes {

// E00xx: lexing
constexpr std::string_view kInvalidCharacter = "E0001";
constexpr std::string_view kUnterminatedComment = "E0002";
constexpr std::string_view kInvalidNumber = "E0003";
constexpr std::string_view kIdentifierTooLong = "E0004";
constexpr std::string_view kFileTooLarge = "E0005";
constexpr std::string_view kUnterminatedString = "E0006";
constexpr std::string_view kNumberTooLong = "E0007";
constexpr std::string_view kFloatOutOfRange = "E0008";

// E01xx: parsing
constexpr std::string_view kExpected = "E0100";
constexpr std::string_view kNestingTooDeep = "E0101";
constexpr std::string_view kUnsupported = "E0102";
constexpr std::string_view kIntegerTooLarge = "E0103";

// E02xx: names
constexpr std::string_view kUnknownName = "E0200";
constexpr std::string_view kUnknownFunction = "E0201";
constexpr std::string_view kUnknownType = "E0202";
constexpr std::string_view kUnknownField = "E0203";
constexpr std::string_view kRedeclared = "E0204";
constexpr std::string_view kReservedName = "E0205";

// E03xx: types and semantics
constexpr std::string_view kTypeMismatch = "E0300";
constexpr std::string_view kNoMatchingOverload = "E0301";
constexpr std::string_view kAmbiguousCall = "E0302";
constexpr std::string_view kInvalidOperands = "E0303";
constexpr std::string_view kNotAssignable = "E0304";
constexpr std::string_view kArgumentCount = "E0305";
constexpr std::string_view kConditionNotBool = "E0306";
constexpr std::string_view kInvalidConstructor = "E0307";
constexpr std::string_view kInvalidArraySize = "E0308";
constexpr std::string_view kIndexOutOfRange = "E0309";
constexpr std::string_view kNotIndexable = "E0310";
constexpr std::string_view kReturnMismatch = "E0311";
constexpr std::string_view kMissingReturn = "E0312";
constexpr std::string_view kRecursion = "E0313";
constexpr std::string_view kBadMain = "E0314";
constexpr std::string_view kBreakOutsideLoop = "E0315";
constexpr std::string_view kNotConstant = "E0316";
constexpr std::string_view kVoidValue = "E0317";
constexpr std::string_view kInvalidUniform = "E0318";
constexpr std::string_view kInvalidMetadata = "E0319";

// E04xx: the scene
constexpr std::string_view kNoSuchSceneObject = "E0400";
constexpr std::string_view kWrongSceneKind = "E0401";

// E05xx: budgets
constexpr std::string_view kTooComplex = "E0500";

// W0xxx: warnings
constexpr std::string_view kUnusedVariable = "W0001";
constexpr std::string_view kDefaultOutsideRange = "W0002";

// E9xxx: internal errors (a bug in LightShop, never the program's fault)
constexpr std::string_view kInternalGlslRejected = "E9000";
constexpr std::string_view kDriverRejected = "E9001";

struct CodeInfo {
  std::string_view code;
  std::string_view phase;
  std::string_view summary;
};

inline constexpr CodeInfo kAllCodes[] = {
    {kInvalidCharacter, "lexing", "a byte that starts no token"},
    {kUnterminatedComment, "lexing", "a `/*` comment without `*/`"},
    {kInvalidNumber, "lexing", "a malformed number literal"},
    {kIdentifierTooLong, "lexing", "an identifier over the length limit"},
    {kFileTooLarge, "lexing", "a source file over the size limit"},
    {kUnterminatedString, "lexing", "a `\"` string without its closing `\"` on the same line"},
    {kNumberTooLong, "lexing", "a number literal over the length limit"},
    {kFloatOutOfRange, "lexing", "a float literal beyond `LtFloat`'s range"},
    {kExpected, "parsing", "the parser expected something else here"},
    {kNestingTooDeep, "parsing", "expressions or blocks nested beyond the limit, or an expression chain too long"},
    {kUnsupported, "parsing", "a GLSL construct LightShop does not have"},
    {kIntegerTooLarge, "parsing", "an integer literal that does not fit 32 bits"},
    {kUnknownName, "names", "a variable or constant that is not declared"},
    {kUnknownFunction, "names", "a call to a function that does not exist"},
    {kUnknownType, "names", "a type name that does not exist"},
    {kUnknownField, "names", "a field or swizzle the value does not have"},
    {kRedeclared, "names", "a name declared twice in one scope"},
    {kReservedName, "names", "a name reserved for the library or GLSL"},
    {kTypeMismatch, "types", "a value of the wrong type"},
    {kNoMatchingOverload, "types", "no overload of a function takes these arguments"},
    {kAmbiguousCall, "types", "several overloads match equally well"},
    {kInvalidOperands, "types", "an operator applied to operands it does not take"},
    {kNotAssignable, "types", "assignment to something read-only"},
    {kArgumentCount, "types", "a call with the wrong number of arguments"},
    {kConditionNotBool, "types", "a condition that is not an `LtBool`"},
    {kInvalidConstructor, "types", "a constructor with the wrong components"},
    {kInvalidArraySize, "types", "an array size that is not a positive constant"},
    {kIndexOutOfRange, "types", "a constant index outside the array or vector"},
    {kNotIndexable, "types", "indexing a value that is not an array, vector or matrix"},
    {kReturnMismatch, "types", "a `return` that does not fit the function"},
    {kMissingReturn, "types", "a function that can end without returning a value"},
    {kRecursion, "types", "a function that calls itself, directly or not"},
    {kBadMain, "types", "`main` missing or with the wrong signature"},
    {kBreakOutsideLoop, "types", "`break` or `continue` outside a loop"},
    {kNotConstant, "types", "a value that must be constant but is not"},
    {kVoidValue, "types", "the result of a `void` function used as a value"},
    {kInvalidUniform, "types", "a `uniform` of a type that cannot be a parameter"},
    {kInvalidMetadata, "types", "design metadata (`[[ ... ]]`) that is unknown, mistyped or contradictory"},
    {kNoSuchSceneObject, "scene", "a camera or light-field id the scene lacks"},
    {kWrongSceneKind, "scene", "a camera where a light field is expected, or the reverse"},
    {kTooComplex, "budgets", "a program too large for a GL driver to compile (the complexity budget)"},
    {kUnusedVariable, "warnings", "a local variable that is never read"},
    {kDefaultOutsideRange, "warnings", "a uniform's default outside the `min`/`max` its metadata declares"},
    {kInternalGlslRejected, "internal", "glslang rejected the generated GLSL (a LightShop bug)"},
    {kDriverRejected, "internal", "the GL driver rejected a program glslang accepted (reported at the LightShop line)"},
};

// Codes that no input can produce: they report a LightShop bug, and the coverage test checks
// that nothing produces them rather than that something does.
inline constexpr std::string_view kNoInputProduces[] = {kInternalGlslRejected};

constexpr bool no_input_produces(std::string_view code) {
  for (std::string_view c : kNoInputProduces)
    if (c == code) return true;
  return false;
}

}  // namespace lightshop::compiler::codes
