#pragma once
// The syntax tree. It stays syntax: the parser fills only what it read. The checker writes its
// results into the `checked` slots of expressions (a resolved type, symbol and conversion), which
// the parser leaves empty; nothing else of the tree changes after parsing.
#include <deque>
#include <memory>
#include <memory_resource>
#include <string_view>
#include <vector>

#include "lightshop/compiler/tokens.h"
#include "lightshop/diagnostics/diagnostics.h"
#include "lightshop/diagnostics/source.h"
#include "operators.h"
#include "types.h"

namespace lightshop::compiler {

struct Expr;
struct Stmt;
struct SymbolInfo;  // checker.h

struct TypeSyntax {
  Span span;
  std::string_view name;       // empty for an error
  Expr* array_size = nullptr;  // `LtFloat[4]`
  bool is_array = false;
};

enum class ExprKind {
  Error,
  IntLiteral,
  FloatLiteral,
  BoolLiteral,
  Name,
  Unary,
  Binary,
  Assign,
  Ternary,
  Call,       // name(args)
  Construct,  // Type(args), Type[N](args)
  Member,     // base.name (fields, swizzles, .length)
  Index,      // base[index]
  PostIncrement,
  PreIncrement,  // op is Increment or Decrement
  ArrayLength    // base.length()
};

// Nodes live in their Module's arena (a monotonic buffer): allocating is a pointer bump and
// freeing the whole tree is one release, which matters to the language server that re-parses a
// large document on every keystroke.
using ExprList = std::pmr::vector<Expr*>;

struct Expr {
  explicit Expr(std::pmr::memory_resource* arena) : operands(arena) {}
  ExprKind kind = ExprKind::Error;
  Span span;
  std::string_view text;  // literal text, name, operator, member name
  // Unary, Binary, the increments: the operator; Assign: the compound's operator (`+=` is Add),
  // Op::None for a plain `=`.
  Op op = Op::None;
  Span name_span;  // Call/Member: the identifier
  ExprList operands;
  TypeSyntax construct_type;  // Construct
  // Levels of the tree below and including this node; the parser bounds it
  // (limits::kMaxExpressionDepth) so that nothing recursing over expressions can overflow.
  int height = 1;

  // Filled by the checker.
  struct Checked {
    const Type* type = nullptr;
    const Type* converted_to = nullptr;  // implicit conversion applied where the value is used
    int symbol = -1;                     // Name: the variable; Call: the user function
    int builtin = -1;                    // Call: the library overload
    bool is_constant = false;            // a GLSL constant expression
    bool has_value = false;              // a scalar whose value is known
    double constant_value = 0;           // scalar constants (ints exactly representable)
    bool is_lvalue = false;
    bool swizzle = false;
    int field = -1;  // Member of a struct: the field's index
  } checked;
};

enum class StmtKind {
  Error,
  Block,
  Declaration,
  Expression,
  If,
  For,
  While,
  DoWhile,
  Break,
  Continue,
  Return,
  Empty
};

// Design metadata after a uniform's declarator, OSL's parameter metadata:
// `[[ float min = 0, float max = 4, string label = "Focus" ]]`. The parser keeps what is written;
// the checker (metadata.cpp) says what it means.
struct MetadataEntry {
  std::string_view type;  // `float`, `int`, `string` or `bool` as written (the checker validates)
  Span type_span;
  std::string_view name;
  Span name_span;
  enum class Value { Number, String, Bool, Missing } value_kind = Value::Missing;
  double number = 0;  // Number (a leading `-` applied); Bool: 1 or 0
  bool is_integer = false;
  std::string text;  // String: the contents, escapes resolved
  Span value_span;
};

struct Metadata {
  Span span;  // `[[` to `]]`
  std::vector<MetadataEntry> entries;
};

struct Declarator {
  std::string_view name;
  Span name_span;
  Expr* array_size = nullptr;  // `a[4]`
  bool is_array = false;
  Expr* init = nullptr;
  const Metadata* metadata = nullptr;  // `[[ ... ]]` after the declarator
  int symbol = -1;                     // checker
};

struct Stmt {
  explicit Stmt(std::pmr::memory_resource* arena) : body(arena), declarators(arena) {}
  StmtKind kind = StmtKind::Error;
  Span span;
  std::pmr::vector<Stmt*> body;  // Block
  // Declaration
  bool is_const = false;
  TypeSyntax type;
  std::pmr::vector<Declarator> declarators;
  // Expression / Return / conditions
  Expr* expr = nullptr;         // Expression, Return value, If/While/DoWhile/For condition
  Stmt* init = nullptr;         // For
  Expr* step = nullptr;         // For
  Stmt* then_branch = nullptr;  // If; loop bodies
  Stmt* else_branch = nullptr;
};

// A statement no pass has anything to do with: none (an absent `for` initialiser or `else`), one
// the parser already reported, or `;`. Each pass over statements skips these first, in one way.
inline bool does_nothing(const Stmt* s) {
  return s == nullptr || s->kind == StmtKind::Error || s->kind == StmtKind::Empty;
}

enum class ParamQualifier { In, Out, InOut };

struct Param {
  TypeSyntax type;
  std::string_view name;
  Span name_span;
  Span span;
  ParamQualifier qualifier = ParamQualifier::In;
  bool is_const = false;
  int symbol = -1;
};

struct FunctionDecl {
  TypeSyntax return_type;
  std::string_view name;
  Span name_span;
  Span span;
  std::vector<Param> params;
  Stmt* body = nullptr;  // nullptr: a prototype
  int symbol = -1;
};

// `struct Name { LtFloat a; LtVec3 b[2]; };` at file scope.
struct FieldDecl {
  TypeSyntax type;
  std::string_view name;
  Span name_span;
  Expr* array_size = nullptr;  // `b[2]`
  bool is_array = false;
};

struct StructDecl {
  std::string_view name;
  Span name_span;
  Span span;
  std::vector<FieldDecl> fields;
  bool malformed = false;      // the parser reported an error inside it (the checker adds none)
  const Type* type = nullptr;  // checker: the declared type (nullptr when refused)
};

enum class GlobalKind { Variable, Constant, Uniform };

struct GlobalDecl {
  GlobalKind kind = GlobalKind::Variable;
  Stmt* declaration = nullptr;  // a Declaration statement
};

struct TopLevel {
  enum Kind { Function, Global, Struct, Error } kind = Error;
  FunctionDecl* function = nullptr;
  GlobalDecl* global = nullptr;
  Span span;
  StructDecl* structure = nullptr;
};

struct Module {
  Module() = default;
  Module(const Module&) = delete;
  Module& operator=(const Module&) = delete;
  std::pmr::monotonic_buffer_resource arena;  // declared first: everything below uses it
  std::vector<TopLevel> items;
  // Storage for the nodes; deques keep addresses stable.
  std::pmr::deque<Expr> exprs{&arena};
  std::pmr::deque<Stmt> stmts{&arena};
  std::deque<FunctionDecl> functions;
  std::deque<GlobalDecl> globals;
  std::deque<StructDecl> structs;
  std::deque<Metadata> metadata;
  Expr* new_expr(ExprKind kind, Span span) {
    exprs.emplace_back(&arena);
    exprs.back().kind = kind;
    exprs.back().span = span;
    return &exprs.back();
  }
  Stmt* new_stmt(StmtKind kind, Span span) {
    stmts.emplace_back(&arena);
    stmts.back().kind = kind;
    stmts.back().span = span;
    return &stmts.back();
  }
};

// Parses the tokens (comments are skipped). Always returns a module; errors are diagnosed.

// `text` is the file's text (the parser looks at line breaks when it recovers).
std::unique_ptr<Module> parse(const std::vector<Token>& tokens, std::string_view text, FileId file,
                              DiagnosticList& diagnostics);
// Appends the file's declarations to `module`, which holds the files of one program (each file's
// spans carry its id); `imported_types` are the struct names declared by the files it imports.
void parse_into(Module& module, const std::vector<Token>& tokens, std::string_view text, FileId file,
                const std::vector<std::string_view>& imported_types, DiagnosticList& diagnostics);
// The same, parsing only the function body whose `{` is at offset `body_at`: the others are
// empty blocks over their balanced braces (the declarations a body is checked against).
std::unique_ptr<Module> parse_one_body(const std::vector<Token>& tokens, std::string_view text, FileId file,
                                       uint32_t body_at, DiagnosticList& diagnostics);

}  // namespace lightshop::compiler
