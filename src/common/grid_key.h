// The key of a cell of a uniform 3-D grid in a hash map: 21 bits an axis. Cells 2^21 apart on an
// axis share a key, so a lookup may return more entries than the cell holds, never fewer.
#pragma once

#include <cstdint>

namespace swarmsim {

inline std::uint64_t grid_key(long x, long y, long z) {
  const auto u = [](long v) { return static_cast<std::uint64_t>(v + (1L << 20)) & 0x1FFFFF; };
  return u(x) | (u(y) << 21) | (u(z) << 42);
}

}  // namespace swarmsim
