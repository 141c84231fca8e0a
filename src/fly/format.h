// The texts the flight writes (verdict sentences, errors, the disturbance line) put numbers into
// words with printf formats; this is the one helper src/fly/ uses for it.
#pragma once

#include <cstdio>
#include <string>

namespace swarmsim {

// `format` (printf) with up to three numbers, as a string of at most 255 characters.
inline std::string fmt(const char* format, double a, double b = 0, double c = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, format, a, b, c);
  return buf;
}

}  // namespace swarmsim
