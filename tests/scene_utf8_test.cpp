// UTF-8 in scene files: it reads in comments and strings (the loaded bytes are the file's),
// is refused with line and column anywhere else, invalid UTF-8 is refused anywhere, and the TOML
// parser never sees a byte above 0x7F (toml++ 3.3 mishandles some code points; see ascii_toml in
// src/scene/toml_lexer.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "common/error.h"
#include "common/rng.h"
#include "scene/scene.h"
#include "test_util.h"

namespace swarmsim {
namespace {

std::string error_of(const std::string& text) { return testing::scene_error_of(text, "u.toml"); }

void expect_rejected(const std::string& text, const std::string& piece) {
  testing::expect_scene_rejected(text, "u.toml", piece);
}

// The small test scene with its name line replaced by `name_line`.
std::string with_name(const std::string& name_line) {
  std::string s = testing::small_scene();
  const std::string from = "name = \"small\"";
  return s.replace(s.find(from), from.size(), name_line);
}

std::string name_of(const std::string& name_line) {
  return parse_scene(with_name(name_line), "u.toml").name;
}

// The UTF-8 encoding of one code point.
std::string utf8(char32_t c) {
  std::string s;
  if (c < 0x80) {
    s += static_cast<char>(c);
  } else if (c < 0x800) {
    s += static_cast<char>(0xC0 | (c >> 6));
    s += static_cast<char>(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    s += static_cast<char>(0xE0 | (c >> 12));
    s += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    s += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    s += static_cast<char>(0xF0 | (c >> 18));
    s += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    s += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    s += static_cast<char>(0x80 | (c & 0x3F));
  }
  return s;
}

bool is_ascii(const std::string& s) {
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return static_cast<unsigned char>(c) < 0x80; });
}

// Written out as bytes so that the test checks the encoding, not the compiler's.
const std::string kZurich = "Z\xC3\xBCrich";              // Zurich with u-umlaut
const std::string kChinese = "\xE4\xB8\xAD\xE6\x96\x87";  // U+4E2D U+6587
const std::string kHelicopter = "\xF0\x9F\x9A\x81";       // U+1F681
const std::string kCyrillicTe = "\xD0\xA2";               // U+0422
const std::string kArabicLigature = "\xEF\xBB\xB6";       // U+FEF6

// The code points toml++ 3.3's whitespace test has no case for (is_non_ascii_horizontal_
// whitespace reaches TOML_UNREACHABLE): U+00A1-U+0499, U+2C5E-U+3057 but U+3000, U+FB26-U+FEFE.
std::vector<char32_t> mishandled_code_points() {
  std::vector<char32_t> cps;
  for (char32_t c = 0xA1; c <= 0x499; ++c) cps.push_back(c);
  for (char32_t c = 0x2C5E; c <= 0x3057; ++c)
    if (c != 0x3000) cps.push_back(c);
  for (char32_t c = 0xFB26; c <= 0xFEFE; ++c) cps.push_back(c);
  return cps;
}

TEST(SceneUtf8Test, CommentsRead) {
  const std::string comments = "# near " + kZurich + " " + kChinese + " " + kHelicopter + "\n";
  const Scene s = parse_scene(comments + testing::small_scene() + "# " + kArabicLigature +
                                  kCyrillicTe + "\n#" + kHelicopter,
                              "u.toml");
  EXPECT_EQ(s.name, "small");
  EXPECT_EQ(s.drones.size(), 1u);
  // After a trailing comment too, and every code point toml++ mishandles, in one comment.
  std::string all = "# ";
  for (const char32_t c : mishandled_code_points()) all += utf8(c);
  EXPECT_EQ(error_of(all + "\n" + with_name("name = \"x\" # " + kZurich)), "");
}

// A name goes into scene.xml, where XML 1.0 allows no control character but tab and line
// breaks, not even escaped.
TEST(SceneUtf8Test, ControlCharactersInNamesAreRefused) {
  EXPECT_NE(error_of(with_name("name = \"a\\u0001b\"")).find("field 'name': must not hold control characters"),
            std::string::npos);
  EXPECT_NE(error_of(with_name("name = \"a\\u001bb\"")).find("control characters"), std::string::npos);
  EXPECT_EQ(error_of(with_name("name = \"a\\tb\\nc\"")), "");  // XML allows tab and line breaks
}

TEST(SceneUtf8Test, LinesOfLaterErrorsUnchanged) {
  // The rewrite keeps every newline: an error after UTF-8 comments and strings names its line.
  const std::string text = "# " + kZurich + "\nname = '''" + kChinese + "\n" + kZurich +
                           "'''\n[space]\nlower = [0, 0, 0]\nupper = \"x\"\n";
  expect_rejected(text, "u.toml:6: field 'space.upper': must be an array");
  // The same for toml++'s own syntax errors.
  expect_rejected("# " + kHelicopter + "\nname = \"" + kZurich + "\"\nx = 1e\n",
                  "u.toml:3: TOML syntax");
}

TEST(SceneUtf8Test, BasicStringsRoundTrip) {
  const std::string name = kZurich + " " + kChinese + " " + kHelicopter;
  EXPECT_EQ(name_of("name = \"" + name + "\""), name);
  // Escapes beside raw UTF-8 keep their meaning; a quote and a backslash stay themselves.
  EXPECT_EQ(name_of("name = \"\\u00FC" + kZurich + "\\\"\\\\" + kCyrillicTe + "\\t\""),
            "\xC3\xBC" + kZurich + "\"\\" + kCyrillicTe + "\t");
  // A '#' inside a string is not a comment.
  EXPECT_EQ(name_of("name = \"#" + kZurich + "\" # " + kChinese), "#" + kZurich);
}

TEST(SceneUtf8Test, LiteralStringsRoundTrip) {
  // No escapes in a literal string: a backslash and a double quote are themselves.
  EXPECT_EQ(name_of("name = '" + kZurich + " \\u00FC \\ \"q\" " + kHelicopter + "'"),
            kZurich + " \\u00FC \\ \"q\" " + kHelicopter);
  // A literal string without non-ASCII is left as it is.
  EXPECT_EQ(ascii_toml("a = 'x\\y\"z'\n", "u.toml"), "a = 'x\\y\"z'\n");
}

TEST(SceneUtf8Test, MultiLineStringsRoundTrip) {
  // Basic: the newline after the opening quotes is dropped, a line-ending backslash trims, one
  // or two quotes before the closing ones belong to the string.
  EXPECT_EQ(name_of("name = \"\"\"\n" + kZurich + "\n  " + kChinese + " \\\n   " + kHelicopter +
                    "\"\"\"\"\""),
            kZurich + "\n  " + kChinese + " " + kHelicopter + "\"\"");
  EXPECT_EQ(name_of("name = \"\"\"\"" + kZurich + "\"\" \"\"\"\""), "\"" + kZurich + "\"\" \"");
  // Literal: the same delimiters, no escapes.
  EXPECT_EQ(name_of("name = '''\n" + kZurich + " \\ \"\"\"\n'" + kChinese + "'' x'''''"),
            kZurich + " \\ \"\"\"\n'" + kChinese + "'' x''");
  EXPECT_EQ(name_of("name = '''" + kHelicopter + "''''"), kHelicopter + "'");
  // CRLF line ends read as LF, in the rewritten string as in the original.
  EXPECT_EQ(name_of("name = '''" + kZurich + "\r\nb'''"), kZurich + "\nb");
}

TEST(SceneUtf8Test, QuotedKeysKeepTheirBytes) {
  // A quoted key with non-ASCII is read (and then, unknown, named in the error as written).
  expect_rejected(testing::small_scene() + "\"" + kZurich + "\" = 1\n",
                  "field 'planner." + kZurich + "': unknown key");
  expect_rejected(testing::small_scene() + "'" + kChinese + "\\' = 1\n",
                  "field 'planner." + kChinese + "\\': unknown key");
  expect_rejected("[\"" + kZurich + "\"]\n" + testing::small_scene(), "field '" + kZurich + "'");
}

TEST(SceneUtf8Test, EveryMishandledCodePointRoundTrips) {
  // Each code point toml++ mishandles, in all four string forms, reads back as its UTF-8.
  for (const char32_t c : mishandled_code_points()) {
    const std::string u = utf8(c);
    for (const std::string& q : {"\"", "'", "\"\"\"", "'''"}) {
      const std::string line = "name = " + q + "a" + u + "b" + q;
      ASSERT_EQ(name_of(line), "a" + u + "b") << line;
    }
  }
}

TEST(SceneUtf8Test, RandomStringsRoundTripInEveryForm) {
  // Random strings of code points from ASCII, the mishandled ranges, CJK and emoji, written in
  // each string form the TOML way; the name read back is the string.
  Rng rng(7);
  const std::vector<std::pair<char32_t, char32_t>> ranges = {
      {0x20, 0x7E},       {0x80, 0x9F},        {0xA0, 0x499},    {0x2000, 0x2FFF},
      {0x2C5E, 0x3057},   {0x4E00, 0x9FFF},    {0xFB26, 0xFEFF}, {0xE000, 0xFFFD},
      {0x1F300, 0x1F6FF}, {0x10FFF0, 0x10FFFF}};
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<char32_t> cps(1 + rng.below(12));
    for (char32_t& c : cps) {
      const auto& r = ranges[rng.below(ranges.size())];
      c = r.first + static_cast<char32_t>(rng.below(r.second - r.first + 1));
    }
    const int form = trial % 4;
    std::string value, written;
    for (const char32_t c : cps) {
      // A literal string cannot hold its own quote (a multi-line one not at its end either).
      if (c == '\'' && form != 0) continue;
      value += utf8(c);
      written += (form == 0 || form == 2) && (c == '"' || c == '\\') ? "\\" + utf8(c) : utf8(c);
    }
    if (value.empty()) continue;
    const char* quote[] = {"\"", "'", "\"\"\"", "'''"};
    const std::string line = std::string("name = ") + quote[form] + written + quote[form];
    ASSERT_EQ(name_of(line), value) << line;
  }
}

TEST(SceneUtf8Test, RefusedOutsideCommentsAndStrings) {
  // In a bare key, a value, a table header: refused with line and column (in code points).
  expect_rejected(testing::small_scene() + kZurich + " = 1\n",
                  "u.toml:21: character U+00FC is not allowed here: non-ASCII only in comments "
                  "and strings (column 2)");
  std::string s = testing::small_scene();
  s.replace(s.find("lower = [0, 0, 0]"), 17, "lower = [0, 0, " + kCyrillicTe + "]");
  expect_rejected(s, "u.toml:3: character U+0422");
  expect_rejected(s, "(column 16)");
  // Columns count code points, a string's UTF-8 included.
  expect_rejected(with_name("name = \"" + kZurich + "\" " + kCyrillicTe),
                  "u.toml:1: character U+0422 is not allowed here: non-ASCII only in comments and "
                  "strings (column 17)");
  expect_rejected("[" + kChinese + "]\n" + testing::small_scene(), "u.toml:1: character U+4E2D");
  // Non-ASCII whitespace is no TOML whitespace: U+3000 and U+00A0 between tokens are refused.
  expect_rejected(with_name("name =\xE3\x80\x80\"x\""), "character U+3000");
  expect_rejected(with_name("name =\xC2\xA0\"x\""), "character U+00A0");
  // After a backslash in a basic string a code point is no escape (nor a line-ending
  // backslash's whitespace).
  expect_rejected(with_name("name = \"a\\" + kZurich.substr(1) + "\""),
                  "character U+00FC after a backslash is not an escape (column 11)");
  expect_rejected(with_name("name = \"\"\"a\\\xE3\x80\x80\n\"\"\""),
                  "character U+3000 after a backslash");
}

TEST(SceneUtf8Test, InvalidUtf8RefusedAnywhere) {
  struct Case {
    std::string bytes, piece;
  };
  const std::vector<Case> cases = {
      {"\xC0\xAF", "overlong encoding of character U+002F"},
      {"\xE0\x80\xAF", "overlong encoding of character U+002F"},
      {"\xF0\x80\x80\xAF", "overlong encoding of character U+002F"},
      {"\xC1\xBF", "overlong encoding of character U+007F"},
      {"\xED\xA0\x80", "surrogate character U+D800"},
      {"\xED\xBF\xBF", "surrogate character U+DFFF"},
      {"\xF4\x90\x80\x80", "character U+110000 is beyond U+10FFFF"},
      {"\xF5\x80\x80\x80", "character U+140000 is beyond U+10FFFF"},
      {"\xFF", "byte 0xFF never occurs in UTF-8"},
      {"\x80", "continuation byte 0x80 without a lead byte"},
      {std::string("\xC3") + "a", "a sequence cut short (lead byte 0xC3)"},
      {"\xE4\xB8", "a sequence cut short (lead byte 0xE4)"},
  };
  for (const Case& c : cases) {
    // In a comment, each string form, and where a value belongs; at the end of the text too.
    expect_rejected("# " + c.bytes + "\n" + testing::small_scene(),
                    "u.toml:1: invalid UTF-8: " + c.piece);
    expect_rejected(with_name("name = \"" + c.bytes + "\""), "(column 9)");
    expect_rejected(with_name("name = '" + c.bytes + "'"), c.piece);
    expect_rejected(with_name("name = \"\"\"\n" + c.bytes + "\"\"\""),
                    "u.toml:2: invalid UTF-8: " + c.piece);
    expect_rejected(with_name("name = '''" + c.bytes + "'''"), c.piece);
    expect_rejected(with_name("name = " + c.bytes), c.piece);
    expect_rejected(testing::small_scene() + "# " + c.bytes,
                    "u.toml:21: invalid UTF-8: " + c.piece);
  }
  // A truncated sequence at the very end of the text.
  expect_rejected(testing::small_scene() + "# x\xF0\x9F\x9A",
                  "u.toml:21: invalid UTF-8: a sequence cut short");
}

TEST(SceneUtf8Test, ByteOrderMarkDropped) {
  EXPECT_EQ(parse_scene("\xEF\xBB\xBF" + with_name("name = '" + kZurich + "'"), "u.toml").name,
            kZurich);
  // Columns on the first line do not count it.
  expect_rejected("\xEF\xBB\xBF" + kZurich.substr(1) + "\n",
                  "u.toml:1: character U+00FC is not allowed here: "
                  "non-ASCII only in comments and strings (column 1)");
  // Elsewhere U+FEFF is an ordinary code point: refused between tokens.
  expect_rejected(with_name("name = \"x\"\xEF\xBB\xBF"), "character U+FEFF");
}

TEST(SceneUtf8Test, QuoteInsideMalformedTokenRefusedCleanly) {
  // The fuzzer's input (toml++ scanned past the quote inside "1ear'Zurich" and tested the
  // Cyrillic letter for whitespace: undefined behaviour), and variants: a quote of each kind
  // inside a malformed token, followed by each code point toml++ mishandles. Each is one clean
  // error line, and what the parser is given is ASCII with the same lines.
  const std::string regression = testing::read_text(
      testing::source_path("tests/fuzz_regressions/scene_quote_inside_token_non_ascii.toml"));
  ASSERT_FALSE(regression.empty());
  expect_rejected(regression, "u.toml:");
  const std::vector<std::string> templates = {"start = [200, 1ear'@ T]\n",
                                              "x = 1e'@\n",
                                              "x = 1e\"@\n",
                                              "x = 1e'@'\n",
                                              "x = tru'@'\n",
                                              "x = 1'''@'''\n",
                                              "x = 1\"\"\"@\n\"\"\"\n",
                                              "x = [1, 2'@, 3]\n",
                                              "x = 1979-05'@\n",
                                              "x = {a = 1'@}\n",
                                              "x = 0x'@\n",
                                              "'a'b'@' = 1\n",
                                              "x = 1 '@ \n",
                                              "x = '@'@\n",
                                              "[a'@']\n",
                                              "x = \"\"\"a\\ '@\n\"\"\"\n"};
  const std::vector<char32_t> cps = mishandled_code_points();
  int rejected = 0;
  for (const std::string& t : templates) {
    for (std::size_t k = 0; k < cps.size(); k += 7) {
      std::string text = t;
      const std::string u = utf8(cps[k]);
      for (std::size_t at; (at = text.find('@')) != std::string::npos;) text.replace(at, 1, u);
      for (std::size_t at; (at = text.find('T')) != std::string::npos;)
        text.replace(at, 1, kCyrillicTe);
      text = "# " + u + "\n" + text + testing::small_scene();
      const std::string msg = error_of(text);
      ASSERT_FALSE(msg.empty()) << text;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
      rejected += msg.find("u.toml:2: ") == 0;
      try {
        const std::string ascii = ascii_toml(text, "u.toml");
        EXPECT_TRUE(is_ascii(ascii)) << text;
        EXPECT_EQ(std::count(ascii.begin(), ascii.end(), '\n'),
                  std::count(text.begin(), text.end(), '\n'));
      } catch (const InputError&) {
      }
    }
  }
  // Every one names the malformed line (ours or the parser's error).
  EXPECT_EQ(rejected, static_cast<int>(templates.size() * ((cps.size() + 6) / 7)));
}

TEST(SceneUtf8Test, RewriteIsAsciiOnTheSameLines) {
  // Random texts from TOML's delimiters, escapes, newlines and UTF-8: whatever the lexer makes
  // of them, it refuses them or gives the parser ASCII with the same newlines; pure ASCII it
  // leaves as it is.
  const std::vector<std::string> pieces = {
      "'",         "\"",           "'''",  "\"\"\"", "#",         "\\",
      "\n",        "\r\n",         " ",    "=",      "[",         "]",
      "x",         "1e",           ",",    kZurich,  kCyrillicTe, kArabicLigature,
      kHelicopter, "\xE3\x80\x80", "\xC3", "\x80"};
  Rng rng(11);
  int ascii_out = 0, refused = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    std::string text;
    const std::size_t n = 1 + rng.below(24);
    for (std::size_t k = 0; k < n; ++k) text += pieces[rng.below(pieces.size())];
    try {
      const std::string ascii = ascii_toml(text, "r.toml");
      ++ascii_out;
      ASSERT_TRUE(is_ascii(ascii)) << text;
      ASSERT_EQ(std::count(ascii.begin(), ascii.end(), '\n'),
                std::count(text.begin(), text.end(), '\n'));
      if (is_ascii(text)) ASSERT_EQ(ascii, text);
      // The real reader gives one clean line or a scene, never anything else.
      const std::string msg = error_of(text);
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    } catch (const InputError& e) {
      ++refused;
      EXPECT_EQ(std::string(e.what()).rfind("r.toml:", 0), 0u) << e.what();
    }
  }
  // Both outcomes are exercised.
  EXPECT_GT(ascii_out, 1000);
  EXPECT_GT(refused, 1000);
}

TEST(SceneUtf8Test, NamesReachPlanAndFlightOutputs) {
  // A UTF-8 name with XML's special characters: paths.json holds its exact bytes, scene.xml
  // escapes it and MuJoCo loads it (the flight passes), the folder name is made safe.
  const std::string dir = testing::temp_dir("utf8_names");
  const std::string name = kZurich + " <" + kChinese + "> & \"" + kHelicopter + "\"";
  const std::string body = "# " + kZurich + "\nname = '" + name + R"('
[space]
lower = [0, 0, 0]
upper = [4000, 4000, 1000]
[[obstacle]]
center = [2000, 2000, 300]
radius = 200
[[drone]]
start = [200, 2000, 300]
goal = [3800, 2000, 300]
)";
  testing::write_text(dir + "/z.toml", body);
  auto r = testing::run_swarmsim("plan " + dir + "/z.toml --algo recommended --out " + dir + "/p");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string json = testing::read_text(dir + "/p/paths.json");
  EXPECT_NE(
      json.find("\"scene\": \"" + kZurich + " <" + kChinese + "> & \\\"" + kHelicopter + "\\\"\""),
      std::string::npos)
      << json.substr(0, 200);
  r = testing::run_swarmsim("fly " + dir + "/z.toml --paths " + dir + "/p/paths.json --out " + dir +
                            "/f");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("verdict: pass"), std::string::npos) << r.output;
  const std::string xml = testing::read_text(dir + "/f/scene.xml");
  EXPECT_NE(xml.find("model=\"swarmsim " + kZurich + " &lt;" + kChinese + "&gt; &amp; &quot;" +
                     kHelicopter + "&quot;\""),
            std::string::npos);
  // In a file name the printable characters beyond ASCII stay whole; the space, '<', '>', '&'
  // and '"' become '_' each.
  EXPECT_EQ(file_safe(name), kZurich + "__" + kChinese + "_____" + kHelicopter + "_");
}

}  // namespace
}  // namespace swarmsim
