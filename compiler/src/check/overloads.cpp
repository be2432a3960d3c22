// Calls: overload resolution for user and library functions (GLSL 4.x rules) and the report
// when no overload matches.
#include <algorithm>
#include <iterator>

#include "../diagnostic_codes.h"
#include "checker_impl.h"

namespace lightshop::compiler {

Checker::Candidate Checker::match(const std::vector<const Type*>& params, const ExprList& args) {
  Candidate c;
  if (params.size() != args.size()) return c;
  c.viable = true;
  for (size_t i = 0; i < args.size(); ++i) {
    const Type* at = args[i]->checked.type;
    if (at->is_error() || params[i]->is_error()) continue;
    if (at == params[i]) continue;
    if (convertible(at, params[i]))
      c.cost += 1;
    else {
      c.viable = false;
      return c;
    }
  }
  return c;
}

Checker::Selection Checker::select_overload(const std::vector<Overload>& overloads, const ExprList& args) {
  Selection s{-1, 1 << 30, 0};
  for (const Overload& o : overloads) {
    Candidate c = match(o.params, args);
    if (!c.viable) continue;
    if (c.cost < s.cost)
      s = Selection{o.id, c.cost, 1};
    else if (c.cost == s.cost)
      ++s.ties;
  }
  return s;
}

std::string Checker::arg_list(const ExprList& args) {
  std::string s = "(";
  for (size_t i = 0; i < args.size(); ++i) s += (i ? ", " : "") + args[i]->checked.type->name;
  return s + ")";
}

// The candidates are listed as notes where they were declared (user functions) or as help with
// their signature (library functions), at most eight.
void Checker::list_candidates(Diagnostic* d, const std::vector<Overload>& overloads,
                              const ExprList* viable_for) {
  std::vector<const Overload*> listed;
  for (const Overload& o : overloads)
    if (!viable_for || match(o.params, *viable_for).viable) listed.push_back(&o);
  for (size_t i = 0; i < listed.size(); ++i) {
    if (i == 8) {
      help(d, "and " + std::to_string(listed.size() - 8) + " more overloads");
      break;
    }
    if (listed[i]->declared_at.end > 0)
      note(d, listed[i]->declared_at, "candidate: " + listed[i]->signature);
    else
      help(d, "candidate: " + listed[i]->signature);
  }
}

// No overload fits. When every overload takes the same number of arguments and the call gives
// another number, that is the message; otherwise the argument types are.
void Checker::report_no_matching_overload(Expr* e, const std::vector<Overload>& overloads) {
  size_t arity = overloads.front().params.size();
  bool one_arity = true;
  for (const Overload& o : overloads) one_arity &= o.params.size() == arity;
  Diagnostic* d;
  if (one_arity && arity != e->operands.size())
    d = error(codes::kArgumentCount, e->span,
              q(e->text) + " takes " + count_of(arity, "argument") + " but " +
                  std::to_string(e->operands.size()) + (e->operands.size() == 1 ? " was" : " were") +
                  " given");
  else
    d = error(codes::kNoMatchingOverload, e->span,
              "no overload of " + q(e->text) + " takes " + arg_list(e->operands));
  list_candidates(d, overloads, nullptr);
}

void Checker::report_ambiguous_call(Expr* e, const std::vector<Overload>& overloads) {
  Diagnostic* d = error(codes::kAmbiguousCall, e->span,
                        "the call " + std::string(e->text) + arg_list(e->operands) + " is ambiguous");
  list_candidates(d, overloads, &e->operands);
}

const Type* Checker::check_call(Expr* e) {
  TypeTable& T = program_->types;
  bool any_error = false;
  for (Expr* a : e->operands)
    if (check_expr(a)->is_error()) any_error = true;
  // A local variable hides a function of the same name (as in GLSL).
  int local = lookup(e->text);
  if (local >= 0 && sym(local).kind != SymbolKind::Function) {
    error(codes::kUnknownFunction, e->name_span, q(e->text) + " is a variable, not a function");
    return set(e, T.error());
  }
  // User functions.
  auto [lo, hi] = functions_.equal_range(std::string(e->text));
  if (lo != hi) {
    std::vector<Overload> overloads;
    for (auto it = lo; it != hi; ++it)
      overloads.push_back(Overload{it->second, sym(it->second).param_types,
                                   function_signature(sym(it->second)), sym(it->second).declared_at});
    auto [best, best_cost, ties] = select_overload(overloads, e->operands);
    if (best < 0) {
      if (!any_error) report_no_matching_overload(e, overloads);
      return set(e, T.error());
    }
    if (ties > 1 && best_cost > 0) {
      report_ambiguous_call(e, overloads);
      return set(e, T.error());
    }
    SymbolInfo& f = sym(best);
    f.used = true;
    // A prototype without a definition has nothing to run: GLSL fails at link time, after the
    // compiler has passed the program on.
    if (!f.decl->body) {
      Diagnostic* d = error(codes::kUnknownFunction, e->name_span,
                            "function " + q(f.name) + " is declared but never defined");
      note(d, f.declared_at, "declared here, without a body");
    }
    for (size_t i = 0; i < e->operands.size(); ++i) {
      coerce(e->operands[i], f.param_types[i], "argument");
      if (f.param_qualifiers[i] != ParamQualifier::In) {
        e->operands[i]->checked.converted_to = nullptr;
        if (e->operands[i]->checked.type != f.param_types[i] && !e->operands[i]->checked.type->is_error()) {
          error(codes::kTypeMismatch, e->operands[i]->span,
                "an `out` argument must have exactly the parameter's type " + q(f.param_types[i]->name));
        } else {
          require_lvalue(e->operands[i], "cannot pass as an `out` argument");
        }
      }
    }
    e->checked.symbol = best;
    reference(e->name_span, best);
    if (current_function_ >= 0) calls_[current_function_].emplace_back(best, e->name_span);
    return set(e, f.type);
  }
  // Library functions.
  const Library& lib = program_->library;
  static const std::vector<int> kNone;
  const std::vector<int>* found = lib.find(e->text);
  const std::vector<int>& ids = found ? *found : kNone;
  if (ids.empty()) {
    Diagnostic* d = error(codes::kUnknownFunction, e->name_span, "unknown function " + q(e->text));
    // GLSL's sampling functions have no textures to read here: a program reads its light fields
    // through the library.
    static constexpr std::string_view kGlslSampling[] = {
        "texture",    "texture2D",        "texture3D",     "textureCube", "texture2DLod",
        "textureLod", "textureGrad",      "textureOffset", "textureProj", "textureGather",
        "texelFetch", "texelFetchOffset", "textureSize",   "shadow2D",    "textureQueryLod"};
    if (std::find(std::begin(kGlslSampling), std::end(kGlslSampling), e->text) != std::end(kGlslSampling)) {
      help(d,
           "a program has no GLSL textures to sample: it reads a light field with "
           "`LiSampleLF(lightField, ray)` (docs/language.md)");
      return set(e, T.error());
    }
    if (suggestions_left_ > 0) {
      --suggestions_left_;
      std::vector<std::string> names = lib.names;
      for (const auto& [n, i] : functions_) names.push_back(n);
      std::string m = closest_match(e->text, names);
      if (!m.empty()) suggest(d, e->name_span, m);
    }
    return set(e, T.error());
  }
  if (any_error) {
    // Still pick a result type when every overload agrees, so the caller type-checks.
    const Type* r = lib.overloads[size_t(ids[0])].result;
    for (int o : ids)
      if (lib.overloads[size_t(o)].result != r) r = T.error();
    return set(e, r);
  }
  std::vector<Overload> overloads;
  for (int o : ids) {
    std::vector<const Type*> params;
    for (const BuiltinParam& p : lib.overloads[size_t(o)].params) params.push_back(p.type);
    overloads.push_back(Overload{o, std::move(params), lib.overloads[size_t(o)].signature(), Span{}});
  }
  auto [best, best_cost, ties] = select_overload(overloads, e->operands);
  if (best < 0) {
    report_no_matching_overload(e, overloads);
    return set(e, T.error());
  }
  if (ties > 1 && best_cost > 0) {
    report_ambiguous_call(e, overloads);
    return set(e, T.error());
  }
  const BuiltinOverload& o = lib.overloads[size_t(best)];
  bool all_constant = true;
  for (size_t i = 0; i < e->operands.size(); ++i) {
    coerce(e->operands[i], o.params[i].type, "argument");
    all_constant &= e->operands[i]->checked.is_constant;
    check_scene_argument(e, o, i);
  }
  e->checked.builtin = best;
  if (!o.snippet.empty()) program_->snippets.insert(o.snippet);
  program_->used_builtins.insert(best);
  // GLSL math on constants is a constant expression; library calls never are, nor the math that
  // glslang cannot evaluate at compile time (library.def `fold=no`).
  mark_constant(e, all_constant && !o.is_library && o.foldable);
  return set(e, o.result);
}

std::string function_signature(const SymbolInfo& s) {
  std::vector<SignatureParam> params;
  for (size_t i = 0; i < s.param_types.size(); ++i) {
    std::string qualifier = s.param_qualifiers[i] == ParamQualifier::Out     ? "out"
                            : s.param_qualifiers[i] == ParamQualifier::InOut ? "inout"
                                                                             : "";
    const std::string& type = i < s.param_spellings.size() && !s.param_spellings[i].empty()
                                  ? s.param_spellings[i]
                                  : s.param_types[i]->name;
    params.push_back(SignatureParam{qualifier, type, s.param_names[i]});
  }
  return format_signature(!s.type_spelling.empty() ? s.type_spelling
                          : s.type                 ? s.type->name
                                                   : "",
                          s.name, params);
}

}  // namespace lightshop::compiler
