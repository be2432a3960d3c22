#pragma once
// Emscripten 3.1.6's libc++ (LLVM 14) has no floating-point std::to_chars, which the light-field
// manifest writer uses. This build-only shim (force-included by web/wasm/CMakeLists.txt) gives the
// same shortest round-trip text, found by trying precisions in turn.
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace std {
inline to_chars_result to_chars(char* first, char* last, double value) {
  char buf[40];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, value);
    if (precision == 17 || std::strtod(buf, nullptr) == value) break;
  }
  size_t n = std::strlen(buf);
  if (static_cast<size_t>(last - first) < n) return {last, errc::value_too_large};
  std::memcpy(first, buf, n);
  return {first + n, errc()};
}
}  // namespace std
