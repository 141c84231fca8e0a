// UTF-8 decoding of one character, for the scene lexer (which refuses bytes that are not UTF-8)
// and file_safe (which replaces them).
#pragma once

#include <cstddef>
#include <string>

namespace swarmsim {

// What makes a byte sequence not UTF-8: anything but the shortest encoding of a Unicode scalar
// value.
enum class Utf8Error { kNone, kContinuation, kNeverOccurs, kCutShort, kOverlong, kSurrogate, kBeyond };
struct Utf8Char {
  char32_t code_point = 0;
  std::size_t length = 1;
  Utf8Error error = Utf8Error::kNone;
};
// One UTF-8 sequence of s at i (s[i] >= 0x80): its code point and length in bytes, or what
// makes it not UTF-8 (then length 1).
Utf8Char decode_utf8(const std::string& s, std::size_t i);

}  // namespace swarmsim
