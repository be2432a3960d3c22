#include "lightshop/input/command_line.h"

namespace lightshop::input {

CommandLine::CommandLine(int argc, char** argv) : arguments_(argv, argv + (argc > 0 ? argc : 0)) {
  if (arguments_.empty()) arguments_.emplace_back();
}

bool CommandLine::next() {
  if (position_ + 1 >= arguments_.size()) return false;
  ++position_;
  return true;
}

bool CommandLine::take_value(std::string& out) {
  if (position_ + 1 >= arguments_.size()) return false;
  out = arguments_[++position_];
  return true;
}

const std::string* CommandLine::peek() const {
  return position_ + 1 < arguments_.size() ? &arguments_[position_ + 1] : nullptr;
}

bool CommandLine::is(std::string_view name) const {
  const std::string& a = current();
  return a == name ||
         (a.size() > name.size() && a.compare(0, name.size(), name) == 0 && a[name.size()] == '=');
}

std::optional<std::string> CommandLine::value(std::string_view name) {
  const std::string& a = current();
  if (a.size() > name.size() && a.compare(0, name.size(), name) == 0 && a[name.size()] == '=')
    return a.substr(name.size() + 1);
  std::string out;
  if (a == name && take_value(out)) return out;
  return std::nullopt;
}

}  // namespace lightshop::input
