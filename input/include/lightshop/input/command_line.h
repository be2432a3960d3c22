#pragma once
// The command line as the tools read it: each argument in turn, and an option's value either in
// the argument after it (`--scene FILE`) or, where a tool allows it, after `=` (`--scene=FILE`).
// One walker for every executable, so that a missing value is found the same way everywhere.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lightshop::input {

class CommandLine {
 public:
  CommandLine(int argc, char** argv);

  // Moves to the next argument; false when none is left.
  bool next();
  // The argument `next()` moved to.
  const std::string& current() const { return arguments_[position_]; }

  // Takes the argument after the current one as its value; false (and `out` untouched) when the
  // current argument is the last.
  bool take_value(std::string& out);
  // The argument after the current one, if there is one, without taking it.
  const std::string* peek() const;

  // Whether the current argument is the option `name`, alone or as `name=VALUE`.
  bool is(std::string_view name) const;
  // The value of the option `name` (see `is`): after `=`, else taken from the next argument;
  // nothing when the option is the last argument.
  std::optional<std::string> value(std::string_view name);

 private:
  std::vector<std::string> arguments_;
  size_t position_ = 0;  // arguments_[0] is the program's name
};

}  // namespace lightshop::input
