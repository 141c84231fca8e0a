// Numbers as the overlays of videos and posters write them.
#pragma once

#include <cstdio>
#include <string>

namespace swarmsim {

// v with `decimals` digits after the point ("12.3").
inline std::string fixed(double v, int decimals) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

}  // namespace swarmsim
