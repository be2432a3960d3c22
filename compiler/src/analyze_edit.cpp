// analyze_edit(): after an edit inside one function body, only that body is lexed, parsed and
// checked again (rust-analyzer and Carbon keep per-item results in the same spirit). Why the
// result equals analyze() of the new text:
//  - Lexing is left to right and a `{` or `}` token never looks at its neighbours, so the tokens
//    before the body's `{` and after its `}` are the previous ones (moved), provided the body
//    still lexes, alone, to a `{` ... `}` that ends where the body ends, without a diagnostic.
//  - The previous text parsed without a diagnostic, so each body was exactly its balanced
//    braces; the new token stream is parsed whole with every other body skipped over its braces,
//    and the item and body spans must come out as before (moved), again without a diagnostic.
//  - The checker collects the same declarations from the same tokens (the symbols declared
//    before any body come out the same), checks the edited body as the full check would, and
//    replays every other body's facts (checker.h's FunctionFacts) in source order, so the
//    diagnostics come in the full check's order, errors count toward the stored-error limit,
//    unused-variable warnings still depend on the errors before them, and the call graph and
//    `main`'s checks run over the same calls.
//  - The body's symbols, references and expression types are contiguous in the previous result
//    (locals are numbered body after body; the others are sorted by position) and are replaced
//    by the new ones; later symbol indices move by the change in the body's symbol count.
#include <algorithm>

#include "analyze_facts.h"
#include "ast.h"
#include "complexity.h"
#include "front_end_limits.h"

namespace lightshop::compiler {

TextEdit text_edit_between(std::string_view before, std::string_view after) {
  size_t prefix = 0, common = std::min(before.size(), after.size());
  while (prefix < common && before[prefix] == after[prefix]) ++prefix;
  size_t suffix = 0;
  while (suffix < common - prefix && before[before.size() - 1 - suffix] == after[after.size() - 1 - suffix])
    ++suffix;
  return TextEdit{uint32_t(prefix), uint32_t(before.size() - suffix),
                  uint32_t(after.size() - prefix - suffix)};
}

namespace {

bool same_span(const Span& a, const Span& b) {
  return a.file == b.file && a.begin == b.begin && a.end == b.end;
}

bool is_punct(const Token& t, std::string_view p) {
  return t.kind == TokenKind::Punct && t.text == p;
}

}  // namespace

Analysis analyze_edit(const SourceManager& sources, FileId file, const CompileOptions& options,
                      const Analysis& previous, const TextEdit& edit, std::string* full_because) {
  auto full = [&](const char* reason) {
    if (full_because) *full_because = reason;
    return analyze(sources, file, options);
  };
  if (full_because) full_because->clear();
  const AnalysisFacts* facts = previous.facts.get();
  if (!facts || facts->file != file) return full("there is no previous analysis of this file");
  if (!same_scene(facts->scene, options.scene)) return full("the scene changed");
  const SourceFile& source = sources.file(file);
  const std::string& text = source.text();
  const int64_t delta = int64_t(edit.inserted) - (int64_t(edit.end) - int64_t(edit.begin));
  if (edit.begin > edit.end || edit.end > facts->text_size ||
      int64_t(facts->text_size) + delta != int64_t(text.size()))
    return full("the edit does not lead from the previous text to this one");
  if (text.size() > limits::kMaxFileBytes) return full("the file is over the size limit");
  if (edit.begin == edit.end && edit.inserted == 0) {
    // The same text (changes that undid each other): the same analysis, its tokens viewing this
    // copy of the text.
    Analysis same = previous;
    for (Token& t : same.tokens)
      if (t.kind != TokenKind::EndOfFile)
        t.text = std::string_view(text).substr(t.span.begin, t.span.end - t.span.begin);
    return same;
  }
  if (!facts->front_end_clean) return full("the previous text did not lex and parse cleanly");
  if (facts->error_count >= limits::kMaxStoredErrors)
    return full("the previous text reached the error limit");

  // The body the edit lies inside, braces excluded.
  size_t k = facts->functions.size();
  for (size_t i = 0; i < facts->functions.size(); ++i) {
    const FunctionFacts& f = facts->functions[i];
    if (f.checked && f.body.begin < edit.begin && edit.end < f.body.end) {
      k = i;
      break;
    }
  }
  if (k == facts->functions.size()) return full("the edit is not inside one function body");
  const FunctionFacts& old_body = facts->functions[k];
  const uint32_t body_begin = old_body.body.begin;
  const uint32_t body_end = uint32_t(int64_t(old_body.body.end) + delta);
  BodyReplay replay{&facts->functions, k, file, edit.end, delta};

  // Tokens: the previous ones around the body, the body lexed again.
  DiagnosticList diagnostics;
  std::vector<Token> body_tokens = lex_range(source, file, body_begin, body_end, diagnostics);
  if (!diagnostics.all().empty()) return full("the body does not lex cleanly");
  if (body_tokens.size() < 3 || !is_punct(body_tokens.front(), "{") ||
      body_tokens.front().span.begin != body_begin || !is_punct(body_tokens[body_tokens.size() - 2], "}") ||
      body_tokens[body_tokens.size() - 2].span.end != body_end)
    return full("the body's braces changed");
  const std::vector<Token>& old_tokens = previous.tokens;
  auto at = [&](uint32_t offset) {
    return size_t(std::lower_bound(old_tokens.begin(), old_tokens.end(), offset,
                                   [](const Token& t, uint32_t o) { return t.span.begin < o; }) -
                  old_tokens.begin());
  };
  size_t open = at(old_body.body.begin), close = at(old_body.body.end - 1);
  if (open >= old_tokens.size() || close >= old_tokens.size() ||
      old_tokens[open].span.begin != old_body.body.begin || old_tokens[close].span.end != old_body.body.end)
    return full("the previous tokens do not match the previous body");
  Analysis a;
  std::string_view view(text);
  a.tokens.reserve(open + (body_tokens.size() - 1) + (old_tokens.size() - close - 1));
  for (size_t i = 0; i < open; ++i) {
    Token t = old_tokens[i];
    t.text = view.substr(t.span.begin, t.span.end - t.span.begin);
    a.tokens.push_back(t);
  }
  a.tokens.insert(a.tokens.end(), body_tokens.begin(), body_tokens.end() - 1);
  for (size_t i = close + 1; i < old_tokens.size(); ++i) {
    Token t = old_tokens[i];
    t.span = replay.shift(t.span);
    t.text = t.kind == TokenKind::EndOfFile ? std::string_view{}
                                            : view.substr(t.span.begin, t.span.end - t.span.begin);
    a.tokens.push_back(t);
  }

  // The declarations, and the one body, parsed; the items must be the previous ones, moved.
  std::unique_ptr<Module> module = parse_one_body(a.tokens, text, file, body_begin, diagnostics);
  if (!diagnostics.all().empty()) return full("the body does not parse cleanly");
  if (module->items.size() != facts->items.size()) return full("the top-level items changed");
  size_t function_item = 0;
  for (size_t i = 0; i < module->items.size(); ++i) {
    const TopLevel& item = module->items[i];
    if (!same_span(item.span, replay.shift(facts->items[i]))) return full("the top-level items changed");
    if (item.kind != TopLevel::Function) continue;
    if (function_item >= facts->functions.size()) return full("the top-level items changed");
    Span was = replay.shift(facts->functions[function_item].body);
    Span now = item.function->body ? item.function->body->span : Span{};
    if (!same_span(was, now) && !(was.begin == 0 && was.end == 0 && !item.function->body))
      return full("the function bodies changed");
    ++function_item;
  }
  if (function_item != facts->functions.size()) return full("the top-level items changed");

  auto next = std::make_shared<AnalysisFacts>();
  std::unique_ptr<CheckedProgram> program =
      check(*module, source, file, options, diagnostics, &next->functions, &replay);
  const CheckedProgram& p = *program;
  const uint32_t declared = facts->declared_symbols;
  if (p.symbols.size() < declared || next->functions.size() != facts->functions.size() ||
      !next->functions[k].checked)
    return full("the declarations changed");

  // Symbols: the body's block replaced, later ones moved by the change in its size.
  const uint32_t first = old_body.first_local, old_count = old_body.local_count;
  const uint32_t new_count = uint32_t(p.symbols.size()) - declared;
  const int64_t moved = int64_t(new_count) - int64_t(old_count);
  auto renumber_old = [&](int s) { return s >= int(first + old_count) ? int(s + moved) : s; };
  auto renumber_new = [&](int s) { return s >= int(declared) ? int(s - int(declared) + int(first)) : s; };
  auto shift_symbol = [&](Symbol s) {
    if (s.declared_at) s.declared_at = replay.shift(*s.declared_at);
    s.name_span = replay.shift(s.name_span);
    s.scope = replay.shift(s.scope);
    return s;
  };
  a.symbols.reserve(size_t(int64_t(previous.symbols.size()) + moved));
  for (uint32_t i = 0; i < first; ++i) a.symbols.push_back(shift_symbol(previous.symbols[i]));
  for (uint32_t i = declared; i < p.symbols.size(); ++i) a.symbols.push_back(tool_symbol(p.symbols[i]));
  for (size_t i = first + old_count; i < previous.symbols.size(); ++i)
    a.symbols.push_back(shift_symbol(previous.symbols[i]));

  // References and expression types: those inside the body replaced (both lists are sorted by
  // position; the new ones are put in the same order).
  auto inside = [&](const Span& s) { return s.file == file && s.begin >= body_begin && s.begin < body_end; };
  {
    auto by_begin = [](const Reference& r, uint32_t o) { return r.span.begin < o; };
    const auto& old = previous.references;
    auto lo = std::lower_bound(old.begin(), old.end(), old_body.body.begin, by_begin);
    auto hi = std::lower_bound(lo, old.end(), old_body.body.end, by_begin);
    std::vector<Reference> body;
    for (Reference r : p.references)
      if (inside(r.span) && r.symbol >= 0 && size_t(r.symbol) < p.symbols.size()) {
        r.symbol = renumber_new(r.symbol);
        body.push_back(r);
      }
    std::stable_sort(body.begin(), body.end(),
                     [](const Reference& x, const Reference& y) { return x.span.begin < y.span.begin; });
    a.references.reserve(size_t(old.end() - hi) + size_t(lo - old.begin()) + body.size());
    for (auto it = old.begin(); it != lo; ++it) {
      Reference r = *it;
      r.symbol = renumber_old(r.symbol);
      a.references.push_back(r);
    }
    a.references.insert(a.references.end(), body.begin(), body.end());
    for (auto it = hi; it != old.end(); ++it) {
      Reference r = *it;
      r.span = replay.shift(r.span);
      r.symbol = renumber_old(r.symbol);
      a.references.push_back(r);
    }
  }
  {
    auto by_begin = [](const ExpressionType& e, uint32_t o) { return e.span.begin < o; };
    const auto& old = previous.expression_types;
    auto lo = std::lower_bound(old.begin(), old.end(), old_body.body.begin, by_begin);
    auto hi = std::lower_bound(lo, old.end(), old_body.body.end, by_begin);
    std::vector<ExpressionType> body;
    for (const ExpressionType& e : p.expression_types)
      if (!e.type.empty() && inside(e.span)) body.push_back(e);
    std::stable_sort(body.begin(), body.end(), outer_first);
    a.expression_types.reserve(size_t(old.end() - hi) + size_t(lo - old.begin()) + body.size());
    a.expression_types.insert(a.expression_types.end(), old.begin(), lo);
    a.expression_types.insert(a.expression_types.end(), body.begin(), body.end());
    for (auto it = hi; it != old.end(); ++it)
      a.expression_types.push_back(ExpressionType{replay.shift(it->span), it->type});
  }
  // The budgets (E0500–E0503) follow calls through every body, which a one-body check does not
  // hold: for a program without errors they are applied to the whole tree, as analyze() and
  // compile() apply them (the cost of a whole front end; NEEDS.md, 4).
  if (!diagnostics.has_errors()) {
    DiagnosticList whole;
    std::vector<Token> tokens = lex(source, file, whole);
    std::unique_ptr<Module> tree = parse(tokens, text, file, whole);
    std::unique_ptr<CheckedProgram> checked = check(*tree, source, file, options, whole);
    if (!whole.has_errors()) {
      DiagnosticList budgets;
      check_budgets(*checked, options, budgets);
      diagnostics.append(budgets);
    }
  }
  a.diagnostics = std::move(diagnostics);

  // The facts for the next edit, in the new offsets and numbering.
  next->file = file;
  next->text_size = uint32_t(text.size());
  next->front_end_clean = true;
  next->error_count = a.diagnostics.error_count();
  next->scene = facts->scene;
  next->declared_symbols = declared;
  next->items.reserve(facts->items.size());
  for (const Span& s : facts->items) next->items.push_back(replay.shift(s));
  next->functions[k].first_local = first;
  for (size_t i = k + 1; i < next->functions.size(); ++i)
    if (next->functions[i].checked)
      next->functions[i].first_local = uint32_t(next->functions[i].first_local + moved);
  a.facts = std::move(next);
  return a;
}

}  // namespace lightshop::compiler
