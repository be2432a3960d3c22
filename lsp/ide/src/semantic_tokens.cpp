// Semantic tokens: each token classified by what the checker resolved it to, so that a local,
// a parameter, a uniform, a library function and a scene name each get their own colour.
#include "lightshop/ide/ide.h"

namespace lightshop::ide {

std::vector<SemanticToken> semantic_tokens(const Analysis& analysis) {
  using compiler::SymbolKind;
  using compiler::TokenKind;
  std::vector<SemanticToken> out;
  out.reserve(analysis.tokens.size());
  const auto& refs = analysis.references;
  size_t r = 0;
  const compiler::Token* previous = nullptr;
  for (const compiler::Token& t : analysis.tokens) {
    SemanticToken st{t.span, TokenType::Variable, 0};
    bool emit = true;
    switch (t.kind) {
      case TokenKind::Keyword:
        st.type = TokenType::Keyword;
        break;
      case TokenKind::TypeName:
        st.type = TokenType::Type;
        st.modifiers = kDefaultLibrary;
        break;
      case TokenKind::IntLiteral:
      case TokenKind::FloatLiteral:
        st.type = TokenType::Number;
        break;
      case TokenKind::StringLiteral:
        st.type = TokenType::String;
        break;
      case TokenKind::LineComment:
      case TokenKind::BlockComment:
        st.type = TokenType::Comment;
        break;
      case TokenKind::Identifier: {
        while (r < refs.size() && refs[r].span.begin < t.span.begin) ++r;
        const compiler::Reference* ref =
            r < refs.size() && refs[r].span.begin == t.span.begin ? &refs[r] : nullptr;
        if (!ref || ref->symbol < 0 || ref->symbol >= static_cast<int>(analysis.symbols.size())) {
          // Unresolved: after `.` it is a swizzle or a field; otherwise leave it to the grammar.
          if (previous && previous->kind == TokenKind::Punct && previous->text == ".") {
            st.type = TokenType::Property;
          } else if (const compiler::BuiltinInfo* b = find_builtin(t.text)) {
            st.type = b->is_constant ? TokenType::EnumMember : TokenType::Function;
            st.modifiers = kDefaultLibrary | (b->is_constant ? kReadonly : 0u);
          } else {
            emit = false;
          }
          break;
        }
        const compiler::Symbol& s = analysis.symbols[static_cast<size_t>(ref->symbol)];
        if (ref->is_declaration) st.modifiers |= kDeclaration;
        switch (s.kind) {
          case SymbolKind::Variable:
            st.type = TokenType::Variable;
            break;
          case SymbolKind::Constant:
            st.type = TokenType::Variable;
            st.modifiers |= kReadonly;
            break;
          case SymbolKind::Uniform:
            st.type = TokenType::Variable;
            st.modifiers |= kReadonly;
            break;
          case SymbolKind::Parameter:
            st.type = TokenType::Parameter;
            break;
          case SymbolKind::Function:
            st.type = TokenType::Function;
            break;
          case SymbolKind::BuiltinFunction:
            st.type = TokenType::Function;
            st.modifiers |= kDefaultLibrary;
            break;
          case SymbolKind::BuiltinConstant:
            st.type = TokenType::EnumMember;
            st.modifiers |= kDefaultLibrary | kReadonly;
            break;
          case SymbolKind::SceneCamera:
          case SymbolKind::SceneLightField:
            st.type = TokenType::EnumMember;
            st.modifiers |= kReadonly;
            break;
        }
        break;
      }
      default:
        emit = false;
        break;
    }
    if (t.kind != TokenKind::LineComment && t.kind != TokenKind::BlockComment) previous = &t;
    if (emit && t.span.end > t.span.begin) out.push_back(st);
  }
  return out;
}

}  // namespace lightshop::ide
