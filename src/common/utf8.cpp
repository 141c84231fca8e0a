#include "common/utf8.h"

namespace swarmsim {

Utf8Char decode_utf8(const std::string& s, std::size_t i) {
  const auto b0 = static_cast<unsigned char>(s[i]);
  Utf8Char u;
  if (b0 < 0xC0) return u.error = Utf8Error::kContinuation, u;
  if (b0 >= 0xF8) return u.error = Utf8Error::kNeverOccurs, u;
  const std::size_t length = b0 < 0xE0 ? 2 : b0 < 0xF0 ? 3 : 4;
  char32_t c = b0 & (0x7F >> length);
  for (std::size_t k = 1; k < length; ++k) {
    if (i + k >= s.size() || (static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80)
      return u.error = Utf8Error::kCutShort, u;
    c = (c << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
  }
  u.code_point = c;
  const char32_t shortest = length == 2 ? 0x80 : length == 3 ? 0x800 : 0x10000;
  if (c < shortest) u.error = Utf8Error::kOverlong;
  else if (c >= 0xD800 && c <= 0xDFFF) u.error = Utf8Error::kSurrogate;
  else if (c > 0x10FFFF) u.error = Utf8Error::kBeyond;
  else u.length = length;
  return u;
}

}  // namespace swarmsim
