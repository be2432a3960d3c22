// The call graph: recursion is an error, and its post-order is the emission order.
#include <algorithm>
#include <functional>

#include "../diagnostic_codes.h"
#include "checker_impl.h"

namespace lightshop::compiler {

void Checker::check_recursion_and_order() {
  // Depth-first over the call graph: a back edge is recursion; the post-order is the emission
  // order (callees first), deterministic because calls are visited in source order.
  std::vector<int> state(program_->symbols.size(), 0);
  std::vector<int> stack;
  std::function<void(int)> visit = [&](int f) {
    state[size_t(f)] = 1;
    stack.push_back(f);
    for (auto& [callee, span] : calls_[f]) {
      if (state[size_t(callee)] == 1) {
        if (!reported_recursion_.count(callee)) {
          reported_recursion_.insert(callee);
          std::string chain;
          auto it = std::find(stack.begin(), stack.end(), callee);
          for (; it != stack.end(); ++it) chain += q(sym(*it).name) + " calls ";
          chain += q(sym(callee).name);
          Diagnostic* d =
              error(codes::kRecursion, span,
                    callee == f ? "function " + q(sym(f).name) + " calls itself; recursion is not allowed"
                                : "recursion is not allowed: " + chain);
          help(d, "GLSL has no recursion; rewrite it as a loop");
        }
        continue;
      }
      if (state[size_t(callee)] == 0) visit(callee);
    }
    stack.pop_back();
    state[size_t(f)] = 2;
    program_->function_order.push_back(f);
  };
  for (TopLevel& item : module_.items)
    if (item.kind == TopLevel::Function && item.function->symbol >= 0 && item.function->body &&
        sym(item.function->symbol).decl == item.function && state[size_t(item.function->symbol)] == 0)
      visit(item.function->symbol);
}

}  // namespace lightshop::compiler
