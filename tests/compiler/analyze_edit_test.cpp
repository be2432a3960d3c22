// analyze_edit() equals analyze() of the edited text, field by field: tokens, symbols,
// references, expression types, diagnostics with their spans, notes and fixes. Each program of
// the language server's robustness corpus (tests/lsp/robustness, examples/, the paper's programs)
// goes through chains of random edits inside function bodies (characters inserted and deleted,
// names broken and fixed, calls that make a function recursive, loops that change a body's cost,
// unused variables, edits undone) and a few outside them; each step's incremental result is the
// next step's previous analysis, so what it keeps for the next edit is checked too.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <random>
#include <sstream>

#include "lightshop/compiler/analysis.h"
#include "lightshop/scene/scene.h"
#include "support.h"

namespace lightshop::compiler {
namespace {

namespace fs = std::filesystem;
using testing::read_file;

std::string show(const Span& s) {
  return std::to_string(s.file) + ":" + std::to_string(s.begin) + "-" + std::to_string(s.end);
}
bool same(const Span& a, const Span& b) {
  return a.file == b.file && a.begin == b.begin && a.end == b.end;
}

// The first difference between two analyses, or empty.
std::string difference(const Analysis& x, const Analysis& y) {
  std::ostringstream out;
  if (x.tokens.size() != y.tokens.size())
    return "token count " + std::to_string(x.tokens.size()) + " vs " + std::to_string(y.tokens.size());
  for (size_t i = 0; i < x.tokens.size(); ++i) {
    const Token &a = x.tokens[i], &b = y.tokens[i];
    if (a.kind != b.kind || !same(a.span, b.span) || a.text != b.text)
      return "token " + std::to_string(i) + " `" + std::string(a.text) + "`@" + show(a.span) + " vs `" +
             std::string(b.text) + "`@" + show(b.span);
  }
  if (x.symbols.size() != y.symbols.size())
    return "symbol count " + std::to_string(x.symbols.size()) + " vs " + std::to_string(y.symbols.size());
  for (size_t i = 0; i < x.symbols.size(); ++i) {
    const Symbol &a = x.symbols[i], &b = y.symbols[i];
    bool declared_same = a.declared_at.has_value() == b.declared_at.has_value() &&
                         (!a.declared_at || same(*a.declared_at, *b.declared_at));
    if (a.name != b.name || a.kind != b.kind || a.type != b.type || a.detail != b.detail || !declared_same ||
        !same(a.name_span, b.name_span) || !same(a.scope, b.scope) || a.parent != b.parent)
      return "symbol " + std::to_string(i) + " " + a.name + " " + a.type + " @" + show(a.name_span) +
             " scope " + show(a.scope) + " parent " + std::to_string(a.parent) + " vs " + b.name + " " +
             b.type + " @" + show(b.name_span) + " scope " + show(b.scope) + " parent " +
             std::to_string(b.parent);
  }
  if (x.references.size() != y.references.size())
    return "reference count " + std::to_string(x.references.size()) + " vs " +
           std::to_string(y.references.size());
  for (size_t i = 0; i < x.references.size(); ++i) {
    const Reference &a = x.references[i], &b = y.references[i];
    if (!same(a.span, b.span) || a.symbol != b.symbol || a.is_declaration != b.is_declaration)
      return "reference " + std::to_string(i) + " @" + show(a.span) + " -> " + std::to_string(a.symbol) +
             " vs @" + show(b.span) + " -> " + std::to_string(b.symbol);
  }
  if (x.expression_types.size() != y.expression_types.size())
    return "expression type count " + std::to_string(x.expression_types.size()) + " vs " +
           std::to_string(y.expression_types.size());
  for (size_t i = 0; i < x.expression_types.size(); ++i) {
    const ExpressionType &a = x.expression_types[i], &b = y.expression_types[i];
    if (!same(a.span, b.span) || a.type != b.type)
      return "expression type " + std::to_string(i) + " " + a.type + "@" + show(a.span) + " vs " + b.type +
             "@" + show(b.span);
  }
  const auto &dx = x.diagnostics.all(), &dy = y.diagnostics.all();
  if (dx.size() != dy.size()) {
    out << "diagnostic count " << dx.size() << " vs " << dy.size() << ":";
    for (const Diagnostic& d : dx)
      out << "\n  incremental " << d.code << "@" << show(d.span) << " " << d.message;
    for (const Diagnostic& d : dy)
      out << "\n  full        " << d.code << "@" << show(d.span) << " " << d.message;
    return out.str();
  }
  for (size_t i = 0; i < dx.size(); ++i) {
    const Diagnostic &a = dx[i], &b = dy[i];
    bool ok = a.severity == b.severity && a.code == b.code && same(a.span, b.span) &&
              a.message == b.message && a.notes.size() == b.notes.size() && a.fixes.size() == b.fixes.size();
    for (size_t n = 0; ok && n < a.notes.size(); ++n)
      ok = a.notes[n].has_span == b.notes[n].has_span && same(a.notes[n].span, b.notes[n].span) &&
           a.notes[n].message == b.notes[n].message;
    for (size_t n = 0; ok && n < a.fixes.size(); ++n)
      ok = same(a.fixes[n].span, b.fixes[n].span) && a.fixes[n].replacement == b.fixes[n].replacement;
    if (!ok)
      return "diagnostic " + std::to_string(i) + " " + a.code + "@" + show(a.span) + " " + a.message +
             " vs " + b.code + "@" + show(b.span) + " " + b.message;
  }
  return "";
}

// The function bodies of a text: the offsets of each top-level `{` and its `}`.
std::vector<std::pair<uint32_t, uint32_t>> bodies(const Analysis& a) {
  std::vector<std::pair<uint32_t, uint32_t>> out;
  int depth = 0;
  uint32_t open = 0;
  for (const Token& t : a.tokens) {
    if (t.kind != TokenKind::Punct) continue;
    if (t.text == "{" && depth++ == 0) open = t.span.begin;
    if (t.text == "}" && depth > 0 && --depth == 0) out.emplace_back(open, t.span.begin);
  }
  return out;
}

// A call of function symbol `s` with plain arguments, or empty when a parameter has no simple
// value (`out` parameters, rays).
std::string call_of(const Symbol& s) {
  std::string sig = s.type;
  size_t open = sig.find('('), close = sig.rfind(')');
  if (open == std::string::npos || close == std::string::npos) return "";
  std::string params = sig.substr(open + 1, close - open - 1), args;
  std::istringstream in(params);
  std::string param;
  while (std::getline(in, param, ',')) {
    std::istringstream words(param);
    std::string type;
    words >> type;
    if (type == "in" || type == "const") words >> type;
    std::string value;
    if (type == "LtFloat")
      value = "0.5";
    else if (type == "LtInt")
      value = "1";
    else if (type == "LtBool")
      value = "true";
    else if (type.rfind("LtVec", 0) == 0 || type == "LtColor" || type.rfind("LtMat", 0) == 0)
      value = type + "(0.5)";
    else if (type.empty())
      continue;
    else
      return "";
    args += (args.empty() ? "" : ", ") + value;
  }
  return s.name + "(" + args + ")";
}

struct Edit {
  uint32_t begin, end;
  std::string text;
};

Edit random_edit(std::mt19937& rng, const std::string& text, const Analysis& a) {
  auto pick = [&](size_t n) { return size_t(std::uniform_int_distribution<size_t>(0, n - 1)(rng)); };
  std::vector<std::pair<uint32_t, uint32_t>> b = bodies(a);
  if (b.empty() || pick(20) == 0) {  // anywhere: the whole-file path
    uint32_t at = uint32_t(pick(text.size() + 1));
    return Edit{at, at, pick(2) ? " " : "x"};
  }
  auto [open, close] = b[pick(b.size())];
  uint32_t at = open + 1 + uint32_t(pick(close - open));  // inside the braces, up to before `}`
  // A statement boundary inside the body: just after a `;` or the `{`.
  uint32_t statement = open + 1;
  for (uint32_t i = at; i > open; --i)
    if (text[i - 1] == ';') {
      statement = i;
      break;
    }
  std::vector<const Token*> names;
  for (const Token& t : a.tokens)
    if (t.kind == TokenKind::Identifier && t.span.begin > open && t.span.end <= close) names.push_back(&t);
  std::vector<const Symbol*> functions;
  for (const Symbol& s : a.symbols)
    if (s.kind == SymbolKind::Function && s.name != "main" && !call_of(s).empty()) functions.push_back(&s);
  switch (pick(10)) {
    case 0: {
      static const char kChars[] = "ax1 ;(){}+*/.\"_=,\n";
      return Edit{at, at, std::string(1, kChars[pick(sizeof kChars - 1)])};
    }
    case 1: {
      uint32_t n = std::min<uint32_t>(uint32_t(1 + pick(3)), close - at);
      return Edit{at, at + n, ""};
    }
    case 2:
    case 3:
      if (!names.empty()) {  // a name broken, or a typo fixed into another name
        const Token* t = names[pick(names.size())];
        return Edit{t->span.end - 1, t->span.end, pick(2) ? "q" : ""};
      }
      return Edit{at, at, "z"};
    case 4:
      if (!functions.empty()) {  // a call that may make the function (mutually) recursive
        const Symbol* f = functions[pick(functions.size())];
        return Edit{statement, statement, " " + call_of(*f) + ";"};
      }
      return Edit{statement, statement, " ;"};
    case 5:
      return Edit{statement, statement, " for (LtInt i_ = 0; i_ < 64; ++i_) { }"};
    case 6:
      return Edit{statement, statement, " LtFloat spare_ = 1.0;"};
    case 7:
      return Edit{statement, statement, " unknownName_ = 2;"};
    case 8:
      return Edit{statement, statement, " return;"};
    default:
      return Edit{statement, statement, " // a comment\n"};
  }
}

struct Program {
  fs::path path;
  std::string text;
  fs::path scene;
};

std::vector<Program> corpus() {
  std::vector<Program> out;
  fs::path root = fs::path(LIGHTSHOP_COMPILER_TEST_DIR).parent_path().parent_path();
  for (fs::path folder : {root / "tests/lsp/robustness", root / "examples", root / "tests/compiler/paper"}) {
    std::vector<fs::path> files;
    for (const auto& e : fs::recursive_directory_iterator(folder))
      if (e.path().extension() == ".lsl") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
      std::string text = read_file(f);
      out.push_back(Program{f, text, testing::scene_directive(f, text)});
    }
  }
  return out;
}

// A text with its scene in one SourceManager, as the language server checks it.
struct Checked {
  SourceManager sources;
  FileId file = 0;
  std::optional<SceneSymbols> scene;
  CompileOptions options;
};
std::unique_ptr<Checked> checked(const std::string& text, const fs::path& scene_path) {
  auto c = std::make_unique<Checked>();
  c->file = c->sources.add("edited.lsl", text);
  c->options.check_only = true;
  c->options.validate = false;
  if (!scene_path.empty()) {
    FileId sid = c->sources.add(scene_path.string(), read_file(scene_path));
    DiagnosticList ignored;
    if (auto parsed = scene::parse_scene(c->sources, sid, scene_path, ignored))
      c->scene = scene::symbols(*parsed);
    if (c->scene) c->options.scene = &*c->scene;
  }
  return c;
}

TEST(AnalyzeEdit, EqualsAFullAnalysisAfterRandomEdits) {
  std::vector<Program> programs = corpus();
  ASSERT_GE(programs.size(), 16u);
  size_t incremental = 0, total = 0;
  std::mt19937 rng(20261215);
  for (const Program& program : programs) {
    SCOPED_TRACE(program.path.string());
    for (int chain = 0; chain < 4; ++chain) {
      std::string text = program.text;
      std::unique_ptr<Checked> current = checked(text, program.scene);
      Analysis previous = analyze(current->sources, current->file, current->options);
      std::vector<Edit> undo;
      bool broken = false;
      for (int step = 0; step < 40; ++step) {
        Edit e;
        // A syntax error is mostly fixed soon, as when typing (and the whole file is analysed
        // until it is).
        int undo_one_in = broken ? 1 : 4;
        if (!undo.empty() &&
            std::uniform_int_distribution<int>(0, undo_one_in * 5 - 1)(rng) < 5 - (broken ? 1 : 0)) {
          e = undo.back();  // the edit undone: the text as it was
          undo.pop_back();
        } else {
          e = random_edit(rng, text, previous);
          undo.push_back(
              Edit{e.begin, uint32_t(e.begin + e.text.size()), text.substr(e.begin, e.end - e.begin)});
        }
        std::string next = text.substr(0, e.begin) + e.text + text.substr(e.end);
        std::unique_ptr<Checked> after = checked(next, program.scene);
        std::string why;
        TextEdit edit{e.begin, e.end, uint32_t(e.text.size())};
        Analysis fast = analyze_edit(after->sources, after->file, after->options, previous, edit, &why);
        Analysis full = analyze(after->sources, after->file, after->options);
        ++total;
        if (why.empty()) ++incremental;
        broken = why.find("lex") != std::string::npos || why.find("parse") != std::string::npos;
        if (std::getenv("ANALYZE_EDIT_REASONS"))
          std::cout << "reason: " << (why.empty() ? "incremental" : why) << "\n";
        std::string d = difference(fast, full);
        ASSERT_EQ(d, "") << "after replacing [" << e.begin << ", " << e.end << ") with `" << e.text << "` ("
                         << (why.empty() ? "one body re-checked" : why) << ")\n--- text:\n"
                         << next;
        // The minimal edit between the texts leads to the same result.
        if (step % 8 == 0) {
          Analysis again = analyze_edit(after->sources, after->file, after->options, previous,
                                        text_edit_between(text, next));
          ASSERT_EQ(difference(again, full), "");
        }
        text = std::move(next);
        current = std::move(after);
        previous = std::move(fast);
      }
    }
  }
  // Most edits took the one-body path, so the comparison above is about it.
  EXPECT_GT(incremental * 3, total) << incremental << " of " << total << " edits re-checked one body";
  std::cout << incremental << " of " << total << " edits re-checked one body\n";
}

// The one-body path is taken where it should be, and not where it must not.
TEST(AnalyzeEdit, ReChecksOneBodyOnlyForAnEditInsideIt) {
  const std::string text =
      "LtFloat f(LtFloat x) {\n  return x * 2.0;\n}\n"
      "LtColor main(LtVec2 currentPixel) {\n  return LtColor(f(currentPixel.x));\n}\n";
  SourceManager sources;
  FileId file = sources.add("t.lsl", text);
  CompileOptions options;
  options.check_only = true;
  options.validate = false;
  Analysis previous = analyze(sources, file, options);
  auto try_edit = [&](const std::string& from, const std::string& to) {
    std::string next = text;
    next.replace(next.find(from), from.size(), to);
    SourceManager s;
    FileId id = s.add("t.lsl", next);
    std::string why;
    Analysis a = analyze_edit(s, id, options, previous, text_edit_between(text, next), &why);
    EXPECT_EQ(difference(a, analyze(s, id, options)), "") << next;
    return why;
  };
  EXPECT_EQ(try_edit("x * 2.0", "x * 3.0"), "");
  EXPECT_EQ(try_edit("x * 2.0", "x * 2.0"), "");               // changes that undid each other
  EXPECT_EQ(try_edit("return x * 2.0;", "return f(x);"), "");  // recursion, found from the facts
  EXPECT_EQ(try_edit("f(currentPixel.x)", "g(currentPixel.x)"), "");
  EXPECT_NE(try_edit("LtFloat x)", "LtFloat y)"), "");                            // a signature
  EXPECT_NE(try_edit("x * 2.0;", "x * 2.0"), "");                                 // a syntax error
  EXPECT_NE(try_edit("}\nLtColor", "\nLtColor"), "");                             // the structure
  EXPECT_NE(try_edit("x * 2.0;\n}", "x * 2.0;\n}\nconst LtFloat k = 1.0;"), "");  // a new global
}

// The evaluation-order check decides from the whole program's calls: an edit in one body changes
// the errors of another, and the one-body path, which replays that other body, must agree.
TEST(AnalyzeEdit, ReplaysTheEvaluationOrderOfBodiesNotCheckedAgain) {
  const std::string text =
      "LtFloat g = 1.0;\n"
      "LtFloat f0() {\n  g = 2.0;\n  return 1.0;\n}\n"
      "LtFloat f1() {\n  return f0();\n}\n"
      "LtColor main(LtVec2 currentPixel) {\n  LtFloat x = g + f1();\n  return LtVec4(x);\n}\n";
  CompileOptions options;
  options.check_only = true;
  options.validate = false;
  SourceManager sources;
  FileId file = sources.add("t.lsl", text);
  Analysis previous = analyze(sources, file, options);
  ASSERT_EQ(previous.diagnostics.all().size(), 1u);
  EXPECT_EQ(previous.diagnostics.all()[0].code, "E0320");
  auto edited = [&](const std::string& from, const std::string& to, size_t errors) {
    std::string next = text;
    next.replace(next.find(from), from.size(), to);
    SourceManager s;
    FileId id = s.add("t.lsl", next);
    std::string why;
    Analysis a = analyze_edit(s, id, options, previous, text_edit_between(text, next), &why);
    EXPECT_EQ(why, "") << next;
    EXPECT_EQ(difference(a, analyze(s, id, options)), "") << next;
    EXPECT_EQ(a.diagnostics.error_count(), errors) << next;
  };
  edited("g = 2.0;", "LtFloat l = g;", 0);                      // f0 no longer writes g
  edited("g = 2.0;", "LtFloat local = 2.0;\n  g = local;", 1);  // the write moves
  edited("return f0();", "return 1.0;", 0);                     // f1 no longer calls f0
  edited("g + f1()", "g + f1() + f1()", 1);                     // main, replaying f0 and f1
  edited("g + f1()", "f1()", 0);
}

}  // namespace
}  // namespace lightshop::compiler
