// analyze(): the semantic facts of one file for tools, from the same front end as compile().
// It also keeps each function body's facts for analyze_edit (analyze_edit.cpp).
#include <algorithm>
#include <cctype>
#include <sstream>

#include "analyze_facts.h"
#include "ast.h"
#include "checker.h"
#include "complexity.h"
#include "lightshop/compiler/analysis.h"
#include "program_files.h"

namespace lightshop::compiler {

std::vector<int> Analysis::visible_at(uint32_t offset) const {
  std::vector<int> out;
  for (size_t i = 0; i < symbols.size(); ++i) {
    const Symbol& s = symbols[i];
    bool global = s.kind == SymbolKind::Function || s.kind == SymbolKind::BuiltinFunction ||
                  s.kind == SymbolKind::BuiltinConstant || s.kind == SymbolKind::SceneCamera ||
                  s.kind == SymbolKind::SceneLightField;
    if (global || (offset >= s.scope.begin && offset <= s.scope.end)) out.push_back(int(i));
  }
  return out;
}

const Reference* Analysis::reference_at(uint32_t offset) const {
  for (const Reference& r : references)
    if (offset >= r.span.begin && offset <= r.span.end) return &r;
  return nullptr;
}

namespace {

// Library functions as symbols too (one per name), so hover and completion see them.
void add_library_symbols(Analysis& a) {
  for (const BuiltinInfo& b : builtin_info()) {
    if (b.is_constant) continue;
    Symbol s;
    s.name = b.name;
    s.kind = SymbolKind::BuiltinFunction;
    s.type = b.signatures.empty() ? "" : b.signatures.front();
    s.detail = b.doc;
    a.symbols.push_back(s);
  }
}

// A uniform's metadata as hover text: "**Focus**: Plane in focus. Range 0 to 4, step 0.01."
std::string describe_metadata(const UniformMetadata& m, bool is_color) {
  std::ostringstream out;
  if (!m.label.empty()) out << "**" << m.label << "**";
  if (!m.help.empty()) out << (m.label.empty() ? "" : ": ") << m.help;
  std::ostringstream facts;
  if (m.min && m.max)
    facts << "range " << *m.min << " to " << *m.max;
  else if (m.min)
    facts << "at least " << *m.min;
  else if (m.max)
    facts << "at most " << *m.max;
  if (m.step) facts << (facts.tellp() > 0 ? ", " : "") << "step " << *m.step;
  if (!m.widget.empty() && m.widget != "color")
    facts << (facts.tellp() > 0 ? ", " : "") << "shown as a " << m.widget;
  if (is_color) facts << (facts.tellp() > 0 ? ", " : "") << "shown as a colour";
  std::string f = facts.str();
  if (!f.empty()) {
    f[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(f[0])));
    out << (out.tellp() > 0 ? "\n\n" : "") << f << ".";
  }
  return out.str();
}

}  // namespace

bool outer_first(const ExpressionType& x, const ExpressionType& y) {
  return x.span.begin != y.span.begin ? x.span.begin < y.span.begin : x.span.end > y.span.end;
}

Symbol tool_symbol(const SymbolInfo& s) {
  Symbol out;
  out.name = s.name;
  out.kind = s.kind;
  out.type = !s.type_spelling.empty() ? s.type_spelling : s.type ? s.type->name : "";
  if (s.kind == SymbolKind::Function) out.type = function_signature(s);
  if (s.declared_at.end > 0 || s.declared_at.begin > 0) out.declared_at = s.declared_at;
  out.name_span = s.declared_at;
  if (s.kind == SymbolKind::Uniform) out.detail = describe_metadata(s.metadata, s.is_color);
  out.scope = s.scope;
  out.parent = s.function;
  return out;
}

bool same_scene(const std::optional<SceneSymbols>& a, const SceneSymbols* b) {
  if (!a || !b) return !a && !b;
  auto same_span = [](const std::optional<Span>& x, const std::optional<Span>& y) {
    if (!x || !y) return !x && !y;
    return x->file == y->file && x->begin == y->begin && x->end == y->end;
  };
  if (a->camera_count != b->camera_count || a->lightfield_count != b->lightfield_count ||
      a->objects.size() != b->objects.size())
    return false;
  for (size_t i = 0; i < a->objects.size(); ++i) {
    const SceneObject &x = a->objects[i], &y = b->objects[i];
    if (x.name != y.name || x.kind != y.kind || x.id != y.id || x.content != y.content ||
        !same_span(x.declared_at, y.declared_at))
      return false;
  }
  return true;
}

namespace {

// A program of several files, for tools: the file's own tokens, references and types (tools
// place them in its text), every symbol (a definition may be in an imported file), and each
// diagnostic of an imported file shown at the import it comes through, its own place a note.
Analysis analyze_program(SourceManager& sources, FileId file, const CompileOptions& options) {
  Analysis a;
  DiagnosticList all;
  ProgramFiles program = load_program(sources, file, options.imports, all);
  a.files = program.ids();
  a.tokens = program.files.front().tokens;
  std::unique_ptr<CheckedProgram> checked;
  if (!program.imports_failed) {
    const FileVisibility visibility = program.visibility();
    checked = check(*program.module, sources.file(file), file, options, all, nullptr, nullptr,
                    visibility.empty() ? nullptr : &visibility);
    if (!all.has_errors()) check_budgets(*checked, options, all);
  }
  const std::vector<ImportDirective>& own = program.files.front().imports;
  for (const Diagnostic& d : all.all()) {
    if (d.span.file == file || d.span.file >= sources.size() ||
        std::find(a.files.begin(), a.files.end(), d.span.file) == a.files.end()) {
      a.diagnostics.add(d);
      continue;
    }
    const ImportDirective* through = nullptr;
    for (const ImportDirective& i : own)
      if (i.target >= 0 && program.files[size_t(i.target)].visible.count(d.span.file)) {
        through = &i;
        break;
      }
    if (!through) {
      a.diagnostics.add(d);
      continue;
    }
    const SourceFile& there = sources.file(d.span.file);
    LineColumn at = there.position(d.span.begin);
    Diagnostic shown = d;
    shown.span = through->span;
    shown.message = "in `" + there.path() + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) +
                    "`: " + d.message;
    shown.notes.insert(shown.notes.begin(), DiagnosticNote{d.span, true, "here"});
    shown.fixes.clear();  // they edit the other file
    a.diagnostics.add(shown);
  }
  if (!checked) return a;
  CheckedProgram& p = *checked;
  a.symbols.reserve(p.symbols.size() + builtin_info().size());
  for (const SymbolInfo& s : p.symbols) a.symbols.push_back(tool_symbol(s));
  for (const Reference& r : p.references)
    if (r.symbol >= 0 && size_t(r.symbol) < p.symbols.size() && r.span.file == file)
      a.references.push_back(r);
  add_library_symbols(a);
  auto by_position = [](const Reference& x, const Reference& y) { return x.span.begin < y.span.begin; };
  std::stable_sort(a.references.begin(), a.references.end(), by_position);
  for (ExpressionType& t : p.expression_types)
    if (!t.type.empty() && t.span.file == file) a.expression_types.push_back(std::move(t));
  std::stable_sort(a.expression_types.begin(), a.expression_types.end(), outer_first);
  return a;
}

}  // namespace

Analysis analyze(SourceManager& sources, FileId file, const CompileOptions& options) {
  if (options.imports) {
    DiagnosticList ignored;
    std::vector<Token> tokens = lex(sources.file(file), file, ignored);
    if (!find_imports(tokens).empty()) return analyze_program(sources, file, options);
  }
  return analyze(static_cast<const SourceManager&>(sources), file, options);
}

Analysis analyze(const SourceManager& sources, FileId file, const CompileOptions& options) {
  Analysis a;
  const SourceFile& source = sources.file(file);
  a.tokens = lex(source, file, a.diagnostics);
  std::unique_ptr<Module> module = parse(a.tokens, source.text(), file, a.diagnostics);
  auto facts = std::make_shared<AnalysisFacts>();
  facts->file = file;
  facts->text_size = uint32_t(source.text().size());
  facts->front_end_clean = a.diagnostics.all().empty();
  if (options.scene) facts->scene = *options.scene;
  std::unique_ptr<CheckedProgram> program =
      check(*module, source, file, options, a.diagnostics, &facts->functions);
  CheckedProgram& p = *program;
  // The budgets compile() applies (E0500–E0503), so that an editor shows what lsc and every
  // backend refuse.
  if (!a.diagnostics.has_errors()) check_budgets(p, options, a.diagnostics);
  facts->error_count = a.diagnostics.error_count();
  facts->declared_symbols = uint32_t(p.symbols.size());
  size_t function_item = 0;
  for (const TopLevel& item : module->items) {
    facts->items.push_back(item.span);
    if (item.kind != TopLevel::Function) continue;
    FunctionFacts& f = facts->functions[function_item++];
    if (item.function->body) f.body = item.function->body->span;
    if (f.checked) facts->declared_symbols = std::min(facts->declared_symbols, f.first_local);
  }
  a.facts = std::move(facts);
  a.symbols.reserve(p.symbols.size() + builtin_info().size());
  for (const SymbolInfo& s : p.symbols) a.symbols.push_back(tool_symbol(s));
  for (const Reference& r : p.references)
    if (r.symbol >= 0 && size_t(r.symbol) < p.symbols.size()) a.references.push_back(r);
  add_library_symbols(a);
  auto by_position = [](const Reference& x, const Reference& y) { return x.span.begin < y.span.begin; };
  if (!std::is_sorted(a.references.begin(), a.references.end(), by_position))
    std::stable_sort(a.references.begin(), a.references.end(), by_position);
  // The checker records them in pre-order: by position, the outermost first among those that
  // start at one place. Error-typed expressions left an empty slot.
  a.expression_types = std::move(p.expression_types);
  std::erase_if(a.expression_types, [](const ExpressionType& x) { return x.type.empty(); });
  if (!std::is_sorted(a.expression_types.begin(), a.expression_types.end(), outer_first))
    std::stable_sort(a.expression_types.begin(), a.expression_types.end(), outer_first);
  return a;
}

const std::vector<BuiltinInfo>& builtin_info() {
  static const std::vector<BuiltinInfo> info = [] {
    const Library& lib = standard_library();
    std::vector<BuiltinInfo> out;
    for (const BuiltinOverload& o : lib.overloads) {
      if (out.empty() || out.back().name != o.name) {
        BuiltinInfo b;
        b.name = o.name;
        b.doc = o.doc;
        out.push_back(b);
      }
      out.back().signatures.push_back(o.signature());
    }
    for (const BuiltinConstant& c : lib.constants) {
      BuiltinInfo b;
      b.name = c.name;
      b.is_constant = true;
      b.value = c.value;
      b.doc = c.doc;
      b.signatures.push_back("const " + c.type->name + " " + c.name);
      out.push_back(b);
    }
    return out;
  }();
  return info;
}

}  // namespace lightshop::compiler
