#include "common/file_safe.h"

#include "common/utf8.h"

namespace swarmsim {

std::string file_safe(const std::string& name) {
  std::string out;
  for (std::size_t i = 0; i < name.size();) {
    const unsigned char c = static_cast<unsigned char>(name[i]);
    if (c < 0x80) {
      const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '.' || c == '_' || c == '-';
      out += ok ? static_cast<char>(c) : '_';
      ++i;
      continue;
    }
    // A character beyond ASCII is kept whole when it is well-formed UTF-8 and printable (not a
    // C1 control or a no-break space, U+0080-U+00A0); anything else becomes one '_' (bytes that
    // are not UTF-8 one each).
    const Utf8Char u = decode_utf8(name, i);
    if (u.error == Utf8Error::kNone && u.code_point > 0xA0) out.append(name, i, u.length);
    else out += '_';
    i += u.length;
  }
  if (!out.empty() && out[0] == '.') out[0] = '_';
  return out.empty() ? "scene" : out;
}

}  // namespace swarmsim
