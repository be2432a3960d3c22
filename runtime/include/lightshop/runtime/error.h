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
      : std::runtime_error(message), code_(std::move(code)), message_(std::move(message)), exit_code_(exit_code) {}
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

// Runtime diagnostic codes (docs/glsl-interface.md lists them with the scene's S-codes).
namespace codes {
inline constexpr const char* context = "R0001";        // no GL context on the backend
inline constexpr const char* gl = "R0002";             // a GL call failed (names the call)
inline constexpr const char* driver = "R0003";         // the driver rejected the generated GLSL
inline constexpr const char* lightfield = "R0004";     // a light field does not load
inline constexpr const char* gl_limit = "R0005";       // a light field exceeds a GL limit
inline constexpr const char* loop_limit = "R0006";     // a loop did not finish within its iteration limit
inline constexpr const char* driver_limit = "R0007";   // the driver's compile went past its memory or time bound
inline constexpr const char* unknown_uniform = "R0101";// a value for a uniform the program lacks
inline constexpr const char* uniform_value = "R0102";  // a value that does not fit the uniform
inline constexpr const char* set_syntax = "R0103";     // --set NAME=VALUE malformed
inline constexpr const char* camera = "R0104";         // --camera names no camera
inline constexpr const char* camera_attribute = "R0105";  // --set CAMERA.ATTRIBUTE: no such attribute, or a bad value
inline constexpr const char* trace_pixel = "R0106";    // a pixel to trace outside the output
inline constexpr const char* image_write = "R0201";    // the output image cannot be written
inline constexpr const char* io = "R0202";             // an input file cannot be read
}  // namespace codes

}  // namespace lightshop::runtime
