// Numbers as the campaign's outputs write them: printf formats, with inf and nan spelt out the
// same way whatever the C library does.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace swarmsim {

// `v` in the printf format `format` (one double conversion); "inf", "-inf", "nan" as such.
inline std::string number_text(const char* format, double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (std::isnan(v)) return "nan";
  char b[64];
  std::snprintf(b, sizeof b, format, v);
  return b;
}
inline std::string g6(double v) { return number_text("%.6g", v); }  // 6 significant digits.
inline std::string f3(double v) { return number_text("%.3f", v); }  // 3 decimals.

}  // namespace swarmsim
