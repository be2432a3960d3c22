#include "lightshop/difftest/reduce.h"

#include <algorithm>
#include <set>
#include <sstream>
#include <vector>

#include "ast.h"
#include "lightshop/compiler/checked_tree.h"
#include "types.h"

namespace lightshop::difftest {

namespace {

using compiler::Expr;
using compiler::ExprKind;
using compiler::Stmt;
using compiler::StmtKind;
using compiler::TypeKind;

// A change to the text: bytes [begin, end) become `with`.
struct Edit {
  uint32_t begin = 0, end = 0;
  std::string with;
};

class Reducer {
 public:
  Reducer(const compiler::CompileOptions& options, const std::function<bool(const std::string&)>& interesting,
          ReduceStats& stats, int max_trials)
      : options_(options), interesting_(interesting), stats_(stats), max_trials_(max_trials) {}

  std::string run(std::string text) {
    for (bool shrunk = true; shrunk && budget_left();) {
      const size_t before = text.size();
      text = lines(std::move(text));
      text = edits(std::move(text),
                   [this](const compiler::CheckedTree& t, const std::string& s) { return statements(t, s); });
      text = edits(std::move(text), [this](const compiler::CheckedTree& t, const std::string& s) {
        return expressions(t, s);
      });
      shrunk = text.size() < before;
    }
    return text;
  }

 private:
  bool budget_left() const { return stats_.trials < max_trials_; }

  bool try_text(const std::string& candidate) {
    if (!budget_left() || !tried_.insert(candidate).second) return false;
    ++stats_.trials;
    if (!interesting_(candidate)) return false;
    ++stats_.accepted;
    return true;
  }

  // Pass 1: delta debugging over lines.
  std::string lines(std::string text) {
    std::vector<std::string> v;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) v.push_back(l);
    auto join = [](const std::vector<std::string>& lines) {
      std::string s;
      for (const auto& l : lines) s += l + "\n";
      return s;
    };
    for (size_t chunk = std::max<size_t>(1, v.size() / 2); budget_left(); chunk /= 2) {
      for (size_t at = 0; at < v.size() && budget_left();) {
        std::vector<std::string> trial;
        for (size_t i = 0; i < v.size(); ++i)
          if (i < at || i >= at + chunk) trial.push_back(v[i]);
        if (trial.size() < v.size() && try_text(join(trial)))
          v = std::move(trial);
        else
          at += chunk;
      }
      if (chunk <= 1) break;
    }
    return join(v);
  }

  // Passes 2 and 3: the candidate edits of the checked program, tried in order; after each one
  // kept the program is checked again (the spans moved) and the pass goes on from there.
  template <typename Candidates>
  std::string edits(std::string text, Candidates candidates) {
    for (bool kept = true; kept && budget_left();) {
      kept = false;
      SourceManager sources;
      FileId file = sources.add("reduce.lsl", text);
      DiagnosticList diagnostics;
      std::unique_ptr<compiler::CheckedTree> tree =
          compiler::check_tree(sources, file, options_, diagnostics);
      if (!tree) return text;
      for (const Edit& e : candidates(*tree, text)) {
        std::string candidate = text.substr(0, e.begin) + e.with + text.substr(e.end);
        if (candidate.size() >= text.size()) continue;
        if (try_text(candidate)) {
          text = std::move(candidate);
          kept = true;
          break;
        }
        if (!budget_left()) break;
      }
    }
    return text;
  }

  static std::string slice(const std::string& text, Span s) { return text.substr(s.begin, s.end - s.begin); }

  std::vector<Edit> statements(const compiler::CheckedTree& tree, const std::string& text) {
    std::vector<Edit> out;
    std::set<const Stmt*> function_bodies;
    for (const compiler::TopLevel& item : tree.module->items)
      if (item.kind == compiler::TopLevel::Function && item.function)
        function_bodies.insert(item.function->body);
    for (const Stmt& s : tree.module->stmts) {
      if (s.span.end <= s.span.begin || s.kind == StmtKind::Empty || s.kind == StmtKind::Error) continue;
      out.push_back({s.span.begin, s.span.end, ";"});
      if (s.kind == StmtKind::Block && !function_bodies.count(&s)) {
        // A nested block by one of its statements (what is left of a loop once its body is all).
        for (const Stmt* child : s.body)
          if (child && child->span.end > child->span.begin)
            out.push_back({s.span.begin, s.span.end, slice(text, child->span)});
      } else if (s.kind == StmtKind::If) {
        if (s.then_branch) out.push_back({s.span.begin, s.span.end, slice(text, s.then_branch->span)});
        if (s.else_branch) out.push_back({s.span.begin, s.span.end, slice(text, s.else_branch->span)});
      } else if ((s.kind == StmtKind::For || s.kind == StmtKind::While || s.kind == StmtKind::DoWhile) &&
                 s.then_branch) {
        std::string body = slice(text, s.then_branch->span);
        if (s.kind == StmtKind::For && s.init) body = "{ " + slice(text, s.init->span) + " " + body + " }";
        out.push_back({s.span.begin, s.span.end, body});
      }
    }
    // Largest first: removing an outer statement removes everything inside it in one trial.
    std::stable_sort(out.begin(), out.end(),
                     [](const Edit& a, const Edit& b) { return a.end - a.begin > b.end - b.begin; });
    return out;
  }

  // A constant of type `t` that keeps partial functions defined, or "" where there is none.
  static std::string constant(const compiler::Type* t) {
    if (!t || t->is_error()) return "";
    switch (t->kind) {
      case TypeKind::Float:
        return "1.0";
      case TypeKind::Int:
        return "1";
      case TypeKind::Bool:
        return "true";
      case TypeKind::Vector:
        return t->name + (t->scalar == TypeKind::Bool ? "(true)" : "(1)");
      case TypeKind::Matrix:
        return t->name + "(1)";
      default:
        return "";
    }
  }

  std::vector<Edit> expressions(const compiler::CheckedTree& tree, const std::string& text) {
    std::vector<Edit> out;
    for (const Expr& e : tree.module->exprs) {
      if (e.span.end <= e.span.begin || !e.checked.type) continue;
      const compiler::Type* type = e.checked.type;
      const std::string here = slice(text, e.span);
      for (const Expr* operand : e.operands)
        if (operand && operand->checked.type == type && operand->span.end > operand->span.begin)
          out.push_back({e.span.begin, e.span.end, "(" + slice(text, operand->span) + ")"});
      if (e.kind == ExprKind::IntLiteral || e.kind == ExprKind::FloatLiteral ||
          e.kind == ExprKind::BoolLiteral)
        continue;
      for (std::string c :
           {constant(type), type && type->kind == TypeKind::Bool ? std::string("false") : std::string()})
        if (!c.empty() && c.size() < here.size()) out.push_back({e.span.begin, e.span.end, c});
    }
    std::stable_sort(out.begin(), out.end(),
                     [](const Edit& a, const Edit& b) { return a.end - a.begin > b.end - b.begin; });
    return out;
  }

  const compiler::CompileOptions& options_;
  const std::function<bool(const std::string&)>& interesting_;
  ReduceStats& stats_;
  int max_trials_;
  std::set<std::string> tried_;
};

}  // namespace

std::string reduce_program(const std::string& text, const compiler::CompileOptions& options,
                           const std::function<bool(const std::string&)>& interesting, ReduceStats* stats,
                           int max_trials) {
  ReduceStats local;
  Reducer r(options, interesting, stats ? *stats : local, max_trials);
  return r.run(text);
}

}  // namespace lightshop::difftest
