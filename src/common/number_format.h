// Numbers as text: the few printf formats the project's outputs use, in one place. Every output
// file is compared byte for byte by the golden tests, so each format below is a plain printf
// conversion (the same characters on every platform the project builds on), named by what it
// is for; the comments say who uses which and why.
#pragma once

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <string>
#include <utility>

namespace swarmsim {

// `format` (printf) with up to three numbers, every conversion a double one (%f, %g, %e, ...;
// the arguments are doubles even when the caller passes an integer). The sentences of
// src/fly/ (verdict reasons, errors, the disturbance line), validate's text and figure data and
// the bench tables' cells: numbers put into words, each at the precision its sentence needs.
inline std::string format_doubles(const char* format, double a, double b = 0, double c = 0) {
  const int n = std::snprintf(nullptr, 0, format, a, b, c);
  std::string out(n > 0 ? static_cast<std::size_t>(n) : 0, '\0');
  std::snprintf(out.data(), out.size() + 1, format, a, b, c);
  return out;
}

// `format` (printf) with arguments of any kind (integers, C strings and doubles in one line):
// the bench's tables.md and the scene generator's comments and messages, whose lines mix counts,
// names and lengths.
inline std::string format_text(const char* format, ...) {
  va_list ap, again;
  va_start(ap, format);
  va_copy(again, ap);
  const int n = std::vsnprintf(nullptr, 0, format, ap);
  va_end(ap);
  std::string out(n > 0 ? static_cast<std::size_t>(n) : 0, '\0');
  std::vsnprintf(out.data(), out.size() + 1, format, again);
  va_end(again);
  return out;
}

// `v` with `digits` significant digits, trailing zeros dropped (%.*g): 10 in the MJCF files
// (src/model/mjcf.cpp) and the bench's gnuplot scripts and data (src/experiment/figures.cpp),
// exact to better than a millimetre at the scale of a 16 km scene; 15 in validate's
// trials.csv, full precision for a reader that recomputes; 6 (plain %g) in validate's figure
// scripts and on the video labels (src/record/recorder.cpp), where a reader wants "30" and "2.5".
inline std::string significant(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

// `v` with `decimals` digits after the point (%.*f, "12.3"): the numbers on the video overlays
// and posters (src/record/), which line up in columns.
inline std::string fixed(double v, int decimals) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

// `v` with at most `decimals` decimals, trailing zeros and a trailing point dropped, and "-0"
// written "0" ("160", "64.5"): the generated scene files (src/scene/generate.cpp), whose
// coordinates are rounded to the centimetre and written as a person would.
inline std::string trimmed_fixed(double v, int decimals) {
  std::string s = fixed(v, decimals);
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

// `v` in the printf format `format` (one double conversion), with inf, -inf and nan spelt so
// whatever the C library does: the campaign's outputs (results.csv, summary.md, figures), where
// a missing measure is infinite or NaN and must read the same on every machine.
inline std::string number_text(const char* format, double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (std::isnan(v)) return "nan";
  char b[64];
  std::snprintf(b, sizeof b, format, v);
  return b;
}
inline std::string g6(double v) { return number_text("%.6g", v); }  // 6 significant digits.
inline std::string f3(double v) { return number_text("%.3f", v); }  // 3 decimals.

// A figure that breaks a rule and the rule's limit (v < limit), both with two decimals, or with
// as many more (up to nine) as it takes for them to read apart: "lowest 5.4999999 m" against
// "within 5.5000000 m", never "5.50" against "5.50". The certificate's reasons.
inline std::pair<std::string, std::string> apart(double v, double limit) {
  for (int d = 2;; ++d) {
    std::string a = format_text("%.*f", d, v), b = format_text("%.*f", d, limit);
    if (a != b || d == 9) return {a, b};
  }
}

}  // namespace swarmsim
