#pragma once
// What the importers share when they record a capture's geometry in a manifest's source notes.
#include <cstdio>
#include <string>

namespace lightshop::lightfield::import_detail {

inline constexpr double kPi = 3.14159265358979323846;

// A number as the source notes print it: six significant digits ("100", "0.035").
inline std::string num(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

}  // namespace lightshop::lightfield::import_detail
