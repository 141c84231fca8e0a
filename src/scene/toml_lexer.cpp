// The ASCII lexer in front of toml++: TOML text rewritten as pure ASCII of the same meaning on
// the same lines, then parsed (ascii_toml in scene/toml_lexer.h, parse_toml in
// scene/toml_reader.h).
#include "scene/toml_lexer.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <utility>

#include <toml++/toml.h>

#include "common/error.h"
#include "common/utf8.h"
#include "scene/toml_reader.h"

namespace swarmsim {
namespace {

// The text of a TOML file rewritten so that toml++ never reads a byte above 0x7F. toml++ 3.3
// tests some non-ASCII code points for whitespace with a function that lacks cases for them and
// reaches an unreachable branch (undefined behaviour; found by fuzz/scene_fuzzer.cpp, inputs in
// tests/fuzz_regressions/). Where it runs that test depends on how it tokenises malformed input
// (it scans past a quote inside a malformed token), so no rule about where those code points are
// safe holds. This lexer knows comments, basic and literal strings (single- and multi-line) and
// so quoted keys, and writes ASCII of the same meaning on the same lines (no newline added or
// removed, so the parser's errors name the right line):
// - in a comment each non-ASCII code point becomes '?' (the comment is dropped anyway);
// - in a basic string each becomes its escape \uXXXX or \UXXXXXXXX, which toml++ decodes back
//   to the same UTF-8;
// - a literal string that holds one becomes the basic string of the same value (backslash and
//   double quote escaped too, single quotes kept);
// - anywhere else (bare keys, values, malformed tokens, after a backslash) it is refused with
//   its line and column; invalid UTF-8 is refused anywhere; a leading byte order mark is
//   dropped (toml++ skips it too).
// Whatever the lexer decides on malformed input, the parser then sees pure ASCII and reports
// the syntax error itself. Closing quotes are counted as toml++ counts them: in a multi-line
// string a run of 3 to 5 quotes closes it, the ones beyond 3 belonging to the string.
class AsciiLexer {
 public:
  AsciiLexer(const std::string& text, const std::string& source) : text_(text), source_(source) {}

  std::string run() {
    out_.reserve(text_.size() + text_.size() / 4);
    if (text_.compare(0, 3, "\xEF\xBB\xBF") == 0) i_ = 3;
    while (i_ < text_.size()) {
      const char c = text_[i_];
      if (c == '#') comment();
      else if (c == '"') basic_string();
      else if (c == '\'') literal_string();
      else if (is_ascii(c)) out_ += c, ++i_;
      else refuse(i_, code_point_name(decode().first) +
                          " is not allowed here: non-ASCII only in comments and strings");
    }
    return std::move(out_);
  }

 private:
  static bool is_ascii(char c) { return static_cast<unsigned char>(c) < 0x80; }

  // How many copies of `quote` start at i_, at most 5 (a run toml++ reads as one closing).
  std::size_t quote_run(char quote) const {
    std::size_t n = 0;
    while (n < 5 && i_ + n < text_.size() && text_[i_ + n] == quote) ++n;
    return n;
  }

  // The code point of the UTF-8 sequence at i_ (text_[i_] >= 0x80) and its length in bytes;
  // anything but the shortest encoding of a Unicode scalar value is refused.
  std::pair<char32_t, std::size_t> decode() const {
    const Utf8Char u = decode_utf8(text_, i_);
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(text_[i_]));
    const char32_t c = u.code_point;
    switch (u.error) {
      case Utf8Error::kNone: break;
      case Utf8Error::kContinuation:
        refuse(i_, std::string("invalid UTF-8: continuation byte ") + hex + " without a lead byte");
      case Utf8Error::kNeverOccurs:
        refuse(i_, std::string("invalid UTF-8: byte ") + hex + " never occurs in UTF-8");
      case Utf8Error::kCutShort:
        refuse(i_, "invalid UTF-8: a sequence cut short (lead byte " + std::string(hex) + ")");
      case Utf8Error::kOverlong: refuse(i_, "invalid UTF-8: overlong encoding of " + code_point_name(c));
      case Utf8Error::kSurrogate: refuse(i_, "invalid UTF-8: surrogate " + code_point_name(c));
      case Utf8Error::kBeyond:
        refuse(i_, "invalid UTF-8: " + code_point_name(c) + " is beyond U+10FFFF");
    }
    return {c, u.length};
  }

  static std::string code_point_name(char32_t c) {
    char name[24];
    std::snprintf(name, sizeof name, "character U+%04X", static_cast<unsigned>(c));
    return name;
  }

  // The TOML escape of a code point: \uXXXX, or \UXXXXXXXX beyond U+FFFF.
  static std::string escape(char32_t c) {
    char e[16];
    if (c <= 0xFFFF) std::snprintf(e, sizeof e, "\\u%04X", static_cast<unsigned>(c));
    else std::snprintf(e, sizeof e, "\\U%08X", static_cast<unsigned>(c));
    return e;
  }

  // Refuses the text at byte `at`: its line, and its column in code points (1-based).
  [[noreturn]] void refuse(std::size_t at, const std::string& rule) const {
    std::size_t from = at;
    while (from > 0 && text_[from - 1] != '\n') --from;
    std::size_t column = 1;
    for (std::size_t k = from; k < at; ++k)
      column += (static_cast<unsigned char>(text_[k]) & 0xC0) != 0x80;
    if (from == 0 && text_.compare(0, 3, "\xEF\xBB\xBF") == 0 && at >= 3) --column;
    const int line = 1 + static_cast<int>(std::count(text_.begin(), text_.begin() + at, '\n'));
    throw InputError(source_, "", rule + " (column " + std::to_string(column) + ")", line);
  }

  // '#' to the end of the line.
  void comment() {
    for (; i_ < text_.size() && text_[i_] != '\n';) {
      if (is_ascii(text_[i_])) {
        out_ += text_[i_++];
      } else {
        out_ += '?';
        i_ += decode().second;
      }
    }
  }

  // "..." or """...""": non-ASCII as escapes, everything else as it is. An unterminated string
  // (the line's or the text's end) is left for the parser to report.
  void basic_string() {
    const bool multi = text_.compare(i_, 3, "\"\"\"") == 0;
    out_.append(multi ? "\"\"\"" : "\"");
    i_ += multi ? 3 : 1;
    while (i_ < text_.size()) {
      const char c = text_[i_];
      if (c == '\n' && !multi) return;
      if (c == '\\') {
        // An escape (or a line-ending backslash): the next byte is not the closing quote.
        out_ += c;
        if (++i_ == text_.size()) return;
        if (!is_ascii(text_[i_]))
          refuse(i_, code_point_name(decode().first) + " after a backslash is not an escape");
        out_ += text_[i_++];
      } else if (c == '"') {
        const std::size_t run = multi ? quote_run('"') : 1;
        out_.append(run, '"');
        i_ += run;
        if (!multi || run >= 3) return;
      } else if (is_ascii(c)) {
        out_ += c;
        ++i_;
      } else {
        const auto [code_point, length] = decode();
        out_ += escape(code_point);
        i_ += length;
      }
    }
  }

  // '...' or '''...''': kept as it is when ASCII, else written as the basic string of the same
  // value.
  void literal_string() {
    const std::size_t start = i_;
    const bool multi = text_.compare(i_, 3, "'''") == 0;
    std::string basic = multi ? "\"\"\"" : "\"";
    bool ascii = true;
    i_ += multi ? 3 : 1;
    while (i_ < text_.size()) {
      const char c = text_[i_];
      if (c == '\n' && !multi) break;
      if (c == '\'') {
        const std::size_t run = multi ? quote_run('\'') : 1;
        i_ += run;
        if (!multi) {
          basic += '"';
          break;
        }
        if (run >= 3) {
          basic.append(run - 3, '\'');
          basic += "\"\"\"";
          break;
        }
        basic.append(run, '\'');
      } else if (c == '\\' || c == '"') {
        basic += '\\';
        basic += c;
        ++i_;
      } else if (is_ascii(c)) {
        basic += c;
        ++i_;
      } else {
        const auto [code_point, length] = decode();
        basic += escape(code_point);
        ascii = false;
        i_ += length;
      }
    }
    if (ascii) out_.append(text_, start, i_ - start);
    else out_ += basic;
  }

  const std::string& text_;
  const std::string& source_;
  std::string out_;
  std::size_t i_ = 0;  // Next byte of text_ to read.
};

}  // namespace

std::string ascii_toml(const std::string& text, const std::string& source) {
  return AsciiLexer(text, source).run();
}

toml::table parse_toml(const std::string& text, const std::string& source) {
  if (text.find('\0') != std::string::npos)
    throw InputError(source, "", "not a text file (contains NUL bytes)");
  const std::string ascii = ascii_toml(text, source);
  try {
    return toml::parse(ascii, source);
  } catch (const toml::parse_error& e) {
    std::string what(e.description());
    std::replace(what.begin(), what.end(), '\n', ' ');
    throw InputError(source, "", "TOML syntax: " + what,
                     static_cast<int>(e.source().begin.line));
  }
}

}  // namespace swarmsim
