// How drones, obstacles, trials and seeds are written in every output (docs/formats.md).
//
// Numbers: drone 1 is the scene file's first [[drone]], obstacle 1 its first [[obstacle]], trial
// 1 a validation's first flight. Every terminal line, CSV and JSON file, verdict reason, error
// message and MJCF name numbers them from 1, so one drone has one number everywhere. C++ indices
// stay 0-based; they become numbers here, at the output boundary, and nowhere else.
//
// Seeds: 64-bit unsigned, written as the string "0x" followed by lowercase hex digits (no leading
// zeros, "0x0" for zero) in CSV and JSON files and on the terminal. A spreadsheet, JavaScript or
// a double-precision reader keeps that text as it is, where a bare decimal above 2^53 would come
// back rounded and replay nothing. Seeds are read back in that form or as plain decimal.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace swarmsim {

// The number printed for 0-based index i (drone, obstacle, trial, waypoint): i + 1.
inline int number_of(std::size_t index) { return static_cast<int>(index) + 1; }

// A seed as written in outputs: "0x" and lowercase hex, e.g. "0xffffffffffffffff".
inline std::string seed_text(std::uint64_t seed) {
  static const char* digits = "0123456789abcdef";
  std::string hex;
  do {
    hex.insert(hex.begin(), digits[seed & 15]);
    seed >>= 4;
  } while (seed != 0);
  return "0x" + hex;
}

// A seed read back: "0x" (or "0X") and 1 to 16 hex digits, or 1 to 20 decimal digits up to
// 2^64 - 1. Nothing else (no sign, space or suffix); nullopt when the text is not a seed.
inline std::optional<std::uint64_t> parse_seed_text(const std::string& text) {
  const bool hex = text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X');
  const std::size_t first = hex ? 2 : 0;
  if (text.size() <= first || text.size() - first > (hex ? 16u : 20u)) return std::nullopt;
  std::uint64_t v = 0;
  for (std::size_t i = first; i < text.size(); ++i) {
    const char c = text[i];
    int digit = -1;
    if (c >= '0' && c <= '9') digit = c - '0';
    else if (hex && c >= 'a' && c <= 'f') digit = c - 'a' + 10;
    else if (hex && c >= 'A' && c <= 'F') digit = c - 'A' + 10;
    if (digit < 0) return std::nullopt;
    if (hex) {
      v = (v << 4) | static_cast<std::uint64_t>(digit);
    } else {
      // Decimal: refuse what does not fit in 64 bits.
      if (v > (UINT64_MAX - static_cast<std::uint64_t>(digit)) / 10) return std::nullopt;
      v = v * 10 + static_cast<std::uint64_t>(digit);
    }
  }
  return v;
}

}  // namespace swarmsim
