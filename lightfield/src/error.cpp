#include "lightshop/lightfield/error.h"

namespace lightshop::lightfield {
namespace {
std::string format(const std::string& code, const std::string& file, const std::string& message, int line,
                   int column) {
  // Built with append(): g++ 12 reports a false -Wrestrict for `"x" + std::string` here.
  std::string out = file.empty() ? std::string("lsfield") : file;
  if (line > 0) {
    out.append(":").append(std::to_string(line));
    out.append(":").append(std::to_string(column > 0 ? column : 1));
  }
  out.append(": error[").append(code).append("]: ").append(message);
  return out;
}
}  // namespace

Error::Error(ErrorKind kind, std::string code, std::string file, std::string message, int line, int column)
    : std::runtime_error(format(code, file, message, line, column)),
      kind_(kind),
      code_(std::move(code)),
      file_(std::move(file)),
      message_(std::move(message)),
      line_(line),
      column_(column) {}

}  // namespace lightshop::lightfield
