// Parsing types and top-level declarations: globals, uniforms, functions and the design metadata
// `[[ ... ]]` on uniforms.
#include <cstdlib>
#include <string>

#include "parser_impl.h"

namespace lightshop::compiler {
namespace {

// Whether a string token ends with its closing quote (not an escaped one).
bool is_terminated_string(std::string_view text) {
  if (text.size() < 2 || text.back() != '"') return false;
  size_t backslashes = 0;
  for (size_t i = text.size() - 1; i > 1 && text[i - 1] == '\\'; --i) ++backslashes;
  return backslashes % 2 == 0;
}

}  // namespace

TypeSyntax Parser::parse_type() {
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

void Parser::parse_top_level() {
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
    if (k == "struct") {
      parse_struct();
      return;
    }
    if (k == "precision" || k == "layout" || k == "attribute" || k == "varying" || k == "in" || k == "out" ||
        k == "highp" || k == "mediump" || k == "lowp") {
      error(codes::kUnsupported, first.span,
            "`" + std::string(k) + "` declarations are not part of LightShop; see docs/language.md");
      synchronize_top_level();
      return;
    }
  }
  if (first.kind == TokenKind::Identifier && first.text == "import") {
    parse_import();
    return;
  }
  if (is_punct("#")) {
    error(codes::kUnsupported, first.span, "preprocessor directives are not supported");
    // A directive runs to the end of its line.
    advance();
    while (!at_end() && !newline_between(previous(), peek())) advance();
    panic_ = false;
    return;
  }
  if (first.kind == TokenKind::TypeName ||
      (first.kind == TokenKind::Identifier && peek(1).kind == TokenKind::Identifier)) {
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

// The front end (imports.cpp) finds the same directives in the tokens and loads their files;
// here they are only read past, and a malformed one is reported.
void Parser::parse_import() {
  advance();  // `import`
  if (peek().kind != TokenKind::StringLiteral) {
    error(codes::kImportNotAtFileScope, peek().span,
          "expected the imported file's name in quotes after `import` (`import \"focus.lsl\";`), found " +
              describe(peek()));
    synchronize_top_level();
    return;
  }
  advance();
  if (!is_punct(";")) {
    error(codes::kImportNotAtFileScope, Span{file_, previous().span.end, previous().span.end},
          "expected `;` after the imported file's name, found " + describe(peek()));
    synchronize_top_level();
    return;
  }
  advance();
}

void Parser::synchronize_top_level() {
  while (!at_end()) {
    if (is_punct("{")) {
      skip_balanced_braces();  // a whole block, with what is inside it
      break;
    }
    if (is_punct("}") || is_punct(";")) {
      advance();
      break;
    }
    if ((peek().kind == TokenKind::TypeName || is_keyword("uniform") || is_keyword("const") ||
         is_keyword("struct")) &&
        pos_ > 0)
      break;
    advance();
  }
  panic_ = false;
}

void Parser::parse_global(GlobalKind kind, const Token& first) {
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

void Parser::parse_function() {
  const Token& first = peek();
  module_->functions.emplace_back();
  FunctionDecl* f = &module_->functions.back();
  f->return_type = parse_type();
  const Token& name = advance();
  f->name = name.text;
  f->name_span = name.span;
  advance();  // (
  if (is_keyword("void") || (peek().kind == TokenKind::TypeName &&
                             (peek().text == "void" || peek().text == "LtVoid") && is_punct(")", 1)))
    advance();
  if (!is_punct(")")) {
    while (true) {
      Param p;
      const Token& pfirst = peek();
      while (true) {
        if (is_keyword("const"))
          p.is_const = true;
        else if (is_keyword("in"))
          p.qualifier = ParamQualifier::In;
        else if (is_keyword("out"))
          p.qualifier = ParamQualifier::Out;
        else if (is_keyword("inout"))
          p.qualifier = ParamQualifier::InOut;
        else
          break;
        advance();
      }
      if (peek().kind == TokenKind::TypeName ||
          (peek().kind == TokenKind::Identifier && peek(1).kind == TokenKind::Identifier)) {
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
  if (only_body_at_ && peek().span.begin != *only_body_at_) {
    const Token& open = peek();
    skip_balanced_braces();
    f->body = module_->new_stmt(StmtKind::Block, span_from(open));
  } else {
    f->body = parse_block();
  }
  f->span = span_from(first);
  module_->items.push_back(TopLevel{TopLevel::Function, f, nullptr, f->span});
}

// `struct Name { TYPE field; TYPE field[N]; ... };`: kept as written; the checker resolves the
// field types and applies the struct rules.
void Parser::parse_struct() {
  const Token& first = advance();  // struct
  module_->structs.emplace_back();
  StructDecl* sd = &module_->structs.back();
  const size_t errors_before = diagnostics_.error_count();
  auto skip_field = [&] {
    while (!at_end() && !is_punct(";") && !is_punct("}")) advance();
    accept_punct(";");
    panic_ = false;
  };
  const Token& name = peek();
  if (name.kind != TokenKind::Identifier && name.kind != TokenKind::TypeName) {
    error(codes::kExpected, name.span, "expected the struct's name after `struct`, found " + describe(name));
    synchronize_top_level();
    return;
  }
  advance();
  sd->name = name.text;
  sd->name_span = name.span;
  if (!expect_punct("{", "to open the struct's fields")) {
    sd->malformed = true;
    module_->items.push_back(TopLevel{TopLevel::Struct, nullptr, nullptr, span_from(first), sd});
    synchronize_top_level();
    return;
  }
  while (!at_end() && !is_punct("}")) {
    if (!(peek().kind == TokenKind::TypeName ||
          (peek().kind == TokenKind::Identifier && peek(1).kind == TokenKind::Identifier))) {
      error(codes::kExpected, peek().span,
            "expected a field such as `LtFloat weight;`, found " + describe(peek()));
      skip_field();
      continue;
    }
    FieldDecl f;
    f.type = parse_type();
    if (peek().kind != TokenKind::Identifier) {
      error(codes::kExpected, peek().span, "expected the field's name, found " + describe(peek()));
      skip_field();
      continue;
    }
    const Token& fname = advance();
    f.name = fname.text;
    f.name_span = fname.span;
    if (accept_punct("[")) {
      f.is_array = true;
      if (!is_punct("]")) f.array_size = parse_expression();
      expect_punct("]", "to close the array size");
    }
    sd->fields.push_back(f);
    if (!expect_punct(";", "after the field")) skip_field();
  }
  if (expect_punct("}", "to close the struct")) {
    // A missing `;` after the `}` is reported, and what follows parses afresh: it starts the
    // next declaration.
    expect_punct(";", "after the struct's `}`");
    panic_ = false;
  }
  sd->malformed = diagnostics_.error_count() != errors_before;
  sd->span = span_from(first);
  module_->items.push_back(TopLevel{TopLevel::Struct, nullptr, nullptr, sd->span, sd});
  if (panic_) synchronize_top_level();
}

// `[[ TYPE NAME = VALUE, ... ]]`: kept as written; metadata.cpp checks the names and types.
const Metadata* Parser::parse_metadata() {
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
            "expected a metadata entry such as `float min = 0` or `string label = \"...\"`, found " +
                describe(type));
      skip_to_close();
      break;
    }
    advance();
    e.type = type.text;
    e.type_span = type.span;
    if (peek().kind != TokenKind::Identifier && peek().kind != TokenKind::Keyword) {
      error(codes::kExpected, peek().span,
            "expected the metadata name after `" + std::string(type.text) + "`, found " + describe(peek()));
      skip_to_close();
      break;
    }
    const Token& name = advance();
    e.name = name.text;
    e.name_span = name.span;
    if (!accept_punct("=")) {
      error(codes::kExpected, peek().span,
            "expected `=` and a value after `" + std::string(name.text) + "`, found " + describe(peek()));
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
      std::string_view body =
          v.text.substr(1, is_terminated_string(v.text) ? v.text.size() - 2 : v.text.size() - 1);
      for (size_t i = 0; i < body.size(); ++i) {
        if (body[i] == '\\' && i + 1 < body.size() && (body[i + 1] == '"' || body[i + 1] == '\\')) ++i;
        e.text += body[i];
      }
    } else if (!negative && v.kind == TokenKind::Keyword && (v.text == "true" || v.text == "false")) {
      advance();
      e.value_kind = MetadataEntry::Value::Bool;
      e.number = v.text == "true" ? 1 : 0;
    } else {
      error(codes::kExpected, v.span,
            "expected a number, a string or `true`/`false` as the value of `" + std::string(name.text) +
                "`, found " + describe(v));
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

}  // namespace lightshop::compiler
