#pragma once
// Runtime failures that have no position in a source file (GL, I/O). Failures that do (a scene
// key, a shader line) are compiler::Diagnostics instead.
#include <stdexcept>
#include <string>

namespace lightshop::runtime {

class Error : public std::runtime_error {
 public:
  // `exit_code`: 1 for bad input or a failed render, 2 for usage and I/O errors (docs/cli.md).
  Error(std::string code, std::string message, int exit_code = 1)
      : std::runtime_error(message),
        code_(std::move(code)),
        message_(std::move(message)),
        exit_code_(exit_code) {}
  // A failure found while running a program, at a place in it (`FILE:LINE:COL`, a loop that did
  // not finish): what() is "LOCATION: MESSAGE", for callers that print one string.
  Error(std::string code, std::string location, std::string message)
      : std::runtime_error(location + ": " + message),
        code_(std::move(code)),
        location_(std::move(location)),
        message_(std::move(message)),
        exit_code_(1) {}
  const std::string& code() const { return code_; }
  const std::string& location() const { return location_; }  // empty when the failure has no place
  const std::string& message() const { return message_; }
  int exit_code() const { return exit_code_; }

 private:
  std::string code_;
  std::string location_;
  std::string message_;
  int exit_code_;
};

// Runtime diagnostic codes (R), expanded from the one registry,
// diagnostics/include/lightshop/diagnostics/codes.def, where each is declared with its meaning
// (docs/diagnostics.md lists them).
namespace codes {
#define LIGHTSHOP_RUNTIME_CODE(name, code, phase, meaning) inline constexpr const char* name = code;
#include "lightshop/diagnostics/codes.def"
}  // namespace codes

}  // namespace lightshop::runtime
