#pragma once
// Errors of the light-field library. Every failure is one exception carrying a diagnostic in the
// project's format (`FILE:LINE:COL: error[CODE]: message`, or `FILE: error[CODE]: message` where
// no position applies) and the exit status a tool should use for it.

#include <stdexcept>
#include <string>

namespace lightshop::lightfield {

enum class ErrorKind {
  data = 1,  // the input is malformed: exit status 1
  io = 2,    // a file is missing or unreadable, or the command line is wrong: exit status 2
};

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, std::string code, std::string file, std::string message, int line = 0,
        int column = 0);

  ErrorKind kind() const { return kind_; }
  int exit_code() const { return static_cast<int>(kind_); }
  const std::string& code() const { return code_; }
  const std::string& file() const { return file_; }
  const std::string& message() const { return message_; }
  int line() const { return line_; }
  int column() const { return column_; }

 private:
  ErrorKind kind_;
  std::string code_;
  std::string file_;
  std::string message_;
  int line_;
  int column_;
};

// Diagnostic codes (LF), expanded from the one registry,
// diagnostics/include/lightshop/diagnostics/codes.def, where each is declared with its meaning
// (docs/diagnostics.md lists them). Stable: scripts and tests match on them.
namespace codes {
#define LIGHTSHOP_LIGHTFIELD_CODE(name, code, phase, meaning) inline constexpr const char* name = code;
#include "lightshop/diagnostics/codes.def"
}  // namespace codes

}  // namespace lightshop::lightfield
