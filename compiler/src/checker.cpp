// The checker's entry point: the order of the passes. Each concern is checked in its own file
// under check/ (checker_impl.h lists them).
#include "checker.h"

#include "check/checker_impl.h"

namespace lightshop::compiler {

std::unique_ptr<CheckedProgram> Checker::run() {
  scopes_.emplace_back();  // global scope
  declare_scene_and_library();
  // Signatures and globals in source order (a parameter's array size may name a constant
  // declared above it), then every body, so functions may be called before their definition.
  for (TopLevel& item : module_.items) {
    if (item.kind == TopLevel::Global)
      check_global(*item.global);
    else if (item.kind == TopLevel::Function)
      collect_function(*item.function);
    else if (item.kind == TopLevel::Struct)
      check_struct(*item.structure);
  }
  size_t function_item = 0;
  for (TopLevel& item : module_.items) {
    if (item.kind != TopLevel::Function) continue;
    size_t index = function_item++;
    if (replay_ && index != replay_->checked_item) {
      replay_function((*replay_->facts)[index]);
      continue;
    }
    if (facts_) facts_->emplace_back();
    check_function(*item.function);
  }
  check_main();
  if (visibility_) check_imported_names();
  check_recursion_and_order();
  check_evaluation_order();
  finish_scene_counts();
  return std::move(program_);
}

// A body not checked again: what it reported and called, moved to the new text's offsets, in the
// place the full check would have put it (an error still counts toward the stored-error limit,
// and its unused-variable warnings still depend on the errors before them).
void Checker::replay_function(const FunctionFacts& previous) {
  if (facts_) facts_->emplace_back();
  FunctionFacts moved;
  FunctionFacts& f = facts_ ? facts_->back() : moved;
  f.checked = previous.checked;
  f.body = replay_->shift(previous.body);
  f.symbol = previous.symbol;
  f.first_local = previous.first_local;
  f.local_count = previous.local_count;
  for (const Diagnostic& d : previous.diagnostics) {
    f.diagnostics.push_back(replay_->shift(d));
    if (d.severity != Severity::Error || diagnostics_.error_count() < limits::kMaxStoredErrors)
      diagnostics_.add(f.diagnostics.back());
  }
  for (const auto& [callee, at] : previous.calls) f.calls.emplace_back(callee, replay_->shift(at));
  if (f.checked && f.symbol >= 0) {
    auto& calls = calls_[f.symbol];
    calls.insert(calls.end(), f.calls.begin(), f.calls.end());
    replay_evaluation_order(f.symbol, previous.order);
  }
  for (const Diagnostic& d : previous.unused) f.unused.push_back(replay_->shift(d));
  if (!diagnostics_.has_errors())
    for (const Diagnostic& d : f.unused) diagnostics_.add(d);
}

Span BodyReplay::shift(Span s) const {
  if (s.file != file) return s;
  if (s.begin >= edit_end) s.begin = uint32_t(int64_t(s.begin) + delta);
  if (s.end >= edit_end) s.end = uint32_t(int64_t(s.end) + delta);
  return s;
}

Diagnostic BodyReplay::shift(Diagnostic d) const {
  d.span = shift(d.span);
  for (DiagnosticNote& n : d.notes)
    if (n.has_span) n.span = shift(n.span);
  for (DiagnosticFix& x : d.fixes) x.span = shift(x.span);
  return d;
}

std::unique_ptr<CheckedProgram> check(Module& module, const SourceFile& file, FileId id,
                                      const CompileOptions& options, DiagnosticList& diagnostics,
                                      std::vector<FunctionFacts>* facts, const BodyReplay* replay,
                                      const FileVisibility* visibility) {
  Checker checker(module, file, id, options, diagnostics);
  checker.record_facts(facts, replay);
  checker.set_visibility(visibility);
  return checker.run();
}

}  // namespace lightshop::compiler
