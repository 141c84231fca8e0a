// Scene files: TOML read with toml++, every key checked (type, range, unknown keys rejected with
// a suggestion), every error one line naming file, line, field and rule.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <utility>

#include <toml++/toml.h>

#include "common/error.h"
#include "common/numbering.h"
#include "scene/scene.h"
#include "scene/toml_reader.h"

namespace swarmsim {
namespace {

int checked_int(TableReader& r, const std::string& key, long long v, long long lo, long long hi) {
  if (v < lo || v > hi)
    r.fail(key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                    std::to_string(v), r.find(key));
  return static_cast<int>(v);
}

void read_planner(TableReader& r, PlannerSettings& p) {
  // Every key has a default (scene/scene.h: the paper's values, stated or reconstructed).
  p.waypoints = checked_int(r, "waypoints", r.integer_or("waypoints", p.waypoints), 3, 1000);
  p.alpha = r.number_or("alpha", p.alpha);
  p.safety_distance = r.number_or("safety_distance", p.safety_distance);
  p.population = checked_int(r, "population", r.integer_or("population", p.population), 2, 1000000);
  p.iterations = checked_int(r, "iterations", r.integer_or("iterations", p.iterations), 1, 1000000);
  p.beta = r.number_or("beta", p.beta);
  p.gamma = r.number_or("gamma", p.gamma);
  p.mu = r.number_or("mu", p.mu);
  p.failure_threshold = r.number_or("failure_threshold", p.failure_threshold);
  const long long seed = r.integer_or("seed", static_cast<long long>(p.seed));
  if (seed < 0) r.fail("seed", "must be >= 0", r.find("seed"));
  p.seed = static_cast<std::uint64_t>(seed);

  p.drone_radius = r.number_or("drone_radius", p.drone_radius);
  p.clearance_margin = r.number_or("clearance_margin", p.clearance_margin);
  const std::string boundary = r.string_or("boundary", "clamp");
  if (boundary == "clamp") p.boundary = BoundaryHandling::kClamp;
  else if (boundary == "reflect") p.boundary = BoundaryHandling::kReflect;
  else r.fail("boundary", "must be \"clamp\" or \"reflect\", got \"" + boundary + "\"",
              r.find("boundary"));
  const std::string cost = r.string_or("cost", "paper");
  if (cost == "paper") p.cost = CostModel::kPaper;
  else if (cost == "segment") p.cost = CostModel::kSegment;
  else r.fail("cost", "must be \"paper\" or \"segment\", got \"" + cost + "\"", r.find("cost"));

  p.pso_w_start = r.number_or("pso_w_start", p.pso_w_start);
  p.pso_w_end = r.number_or("pso_w_end", p.pso_w_end);
  p.pso_c1 = r.number_or("pso_c1", p.pso_c1);
  p.pso_c2 = r.number_or("pso_c2", p.pso_c2);
  p.pso_vmax = r.number_or("pso_vmax", p.pso_vmax);
  p.ipso_w_start = r.number_or("ipso_w_start", p.ipso_w_start);
  p.ipso_w_end = r.number_or("ipso_w_end", p.ipso_w_end);
  p.ipso_c1 = r.number_or("ipso_c1", p.ipso_c1);
  p.ipso_c2 = r.number_or("ipso_c2", p.ipso_c2);
  p.ipso_mutation_start = r.number_or("ipso_mutation_start", p.ipso_mutation_start);
  p.ipso_mutation_end = r.number_or("ipso_mutation_end", p.ipso_mutation_end);
  p.ipso_vmax = r.number_or("ipso_vmax", p.ipso_vmax);
  p.abc_limit = checked_int(r, "abc_limit", r.integer_or("abc_limit", p.abc_limit), 0, 100000000);
  p.ompl_seconds = r.number_or("ompl_seconds", p.ompl_seconds);
  p.ompl_iterations = checked_int(r, "ompl_iterations", r.integer_or("ompl_iterations", p.ompl_iterations), 0, 100000000);
  p.recommended_population = checked_int(r, "recommended_population",
                                         r.integer_or("recommended_population", p.recommended_population), 5, 1000000);
  p.recommended_iterations = checked_int(r, "recommended_iterations",
                                         r.integer_or("recommended_iterations", p.recommended_iterations), 2, 1000000);
  r.reject_unknown();
}

void read_flight(TableReader& r, FlightSettings& f) {
  f.cruise_speed = r.number_or("cruise_speed", f.cruise_speed);
  f.goal_tolerance = r.number_or("goal_tolerance", f.goal_tolerance);
  f.drag = r.boolean_or("drag", f.drag);
  f.added_mass_moment = r.boolean_or("added_mass_moment", f.added_mass_moment);
  f.timestep = r.number_or("timestep", f.timestep);
  f.max_accel = r.number_or("max_accel", f.max_accel);
  f.position_bandwidth = r.number_or("position_bandwidth", f.position_bandwidth);
  f.check_gains = r.boolean_or("check_gains", f.check_gains);
  f.attitude_bandwidth = r.number_or("attitude_bandwidth", f.attitude_bandwidth);
  f.max_time = r.number_or("max_time", f.max_time);
  f.corridor = r.number_or("corridor", f.corridor);
  f.max_climb_rate = r.number_or("max_climb_rate", f.max_climb_rate);
  f.max_descent_rate = r.number_or("max_descent_rate", f.max_descent_rate);
  f.tilt_limit_deg = r.number_or("tilt_limit_deg", f.tilt_limit_deg);
  if (const toml::node* n = r.find("wind"))
    r.fail("wind", "has moved to [disturbance] wind (docs/disturbance.md)", n);
  r.reject_unknown();
}

// A number that must be >= 0 (and at most `hi`): noise levels, time constants, scatters.
double nonnegative_or(TableReader& r, const std::string& key, double fallback, double hi,
                      const char* unit) {
  const double v = r.number_or(key, fallback);
  if (!(v >= 0 && v <= hi)) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "must be in [0, %g]%s%s", hi, *unit ? " " : "", unit);
    r.fail(key, buf, r.find(key));
  }
  return v;
}

void read_sensor_noise(TableReader& r, SensorNoiseSettings& s) {
  s.position = nonnegative_or(r, "position", s.position, 100, "m");
  s.velocity = nonnegative_or(r, "velocity", s.velocity, 10, "m/s");
  s.position_bias_walk = nonnegative_or(r, "position_bias_walk", s.position_bias_walk, 10, "m/sqrt(s)");
  s.gnss_rate = r.number_or("gnss_rate", s.gnss_rate);
  if (!(s.gnss_rate >= 0.1 && s.gnss_rate <= 1000))
    r.fail("gnss_rate", "must be in [0.1, 1000] Hz", r.find("gnss_rate"));
  s.accel = nonnegative_or(r, "accel", s.accel, 10, "m/s^2/sqrt(Hz)");
  s.rate = nonnegative_or(r, "rate", s.rate, 1, "rad/s/sqrt(Hz)");
  s.rate_bias_walk = nonnegative_or(r, "rate_bias_walk", s.rate_bias_walk, 1, "rad/s/sqrt(s)");
  s.rate_bias_turn_on = nonnegative_or(r, "rate_bias_turn_on", s.rate_bias_turn_on, 1, "rad/s");
  s.attitude = nonnegative_or(r, "attitude", s.attitude, 0.5, "rad");
  r.reject_unknown();
}

void read_gust(TableReader& r, GustSettings& g) {
  g.amplitude = nonnegative_or(r, "amplitude", g.amplitude, 30, "m/s");
  g.length = r.number_or("length", g.length);
  if (!(g.length >= 1 && g.length <= 10000)) r.fail("length", "must be in [1, 10000] m", r.find("length"));
  if (const toml::node* n = r.find("times")) {
    const toml::array* a = n->as_array();
    if (!a) r.fail("times", "must be an array of start times (s)", n);
    for (std::size_t k = 0; k < a->size(); ++k) {
      const std::string key = "times[" + std::to_string(k) + "]";
      const double t = r.number(key, *a->get(k));
      if (!(t >= 0)) r.fail(key, "must be >= 0 s", a->get(k));
      g.times.push_back(t);
    }
    std::sort(g.times.begin(), g.times.end());
  }
  g.rate = nonnegative_or(r, "rate", g.rate, 10, "gusts/s");
  if (g.rate > 0 && !g.times.empty())
    r.fail("rate", "give either times or rate, not both", r.find("rate"));
  if (g.amplitude > 0 && g.rate == 0 && g.times.empty())
    r.fail("amplitude", "needs times = [...] or rate > 0 (when the gusts come)", r.find("amplitude"));
  if (g.amplitude == 0 && (g.rate > 0 || !g.times.empty()))
    r.fail("amplitude", "must be > 0 when times or rate are given (0 = no gusts)", r.find("amplitude"));
  g.direction = r.vec3_or("direction", g.direction);
  r.reject_unknown();
}

void read_disturbance(TableReader& r, DisturbanceSettings& d) {
  d.wind = r.vec3_or("wind", d.wind);
  if (!(norm(d.wind) <= 30)) r.fail("wind", "must be at most 30 m/s in magnitude", r.find("wind"));
  const toml::node* level = r.find("turbulence");
  const toml::node* w20 = r.find("turbulence_w20");
  if (level && w20) r.fail("turbulence_w20", "give either turbulence or turbulence_w20, not both", w20);
  if (level) {
    const std::string name = r.string_or("turbulence", "none");
    if (!set_turbulence_level(name, d))
      r.fail("turbulence", "must be \"none\", \"light\", \"moderate\" or \"severe\", got \"" +
                               name + "\"", level);
  }
  if (w20) {
    d.turbulence_w20 = nonnegative_or(r, "turbulence_w20", 0, 40, "m/s (wind at 20 ft)");
    d.turbulence = d.turbulence_w20 > 0 ? "w20" : "none";
  }
  d.turbulence_min_airspeed = r.number_or("turbulence_min_airspeed", d.turbulence_min_airspeed);
  if (!(d.turbulence_min_airspeed >= 0.1 && d.turbulence_min_airspeed <= 50))
    r.fail("turbulence_min_airspeed", "must be in [0.1, 50] m/s", r.find("turbulence_min_airspeed"));
  if (const toml::table* g = r.subtable("gust", false)) {
    TableReader gr(*g, r.field("gust"), r.file());
    read_gust(gr, d.gust);
  }
  d.motor_time_constant = nonnegative_or(r, "motor_time_constant", d.motor_time_constant, 0.5, "s");
  d.thrust_scatter = nonnegative_or(r, "thrust_scatter", d.thrust_scatter, 0.2, "(fraction)");
  d.mass_scatter = nonnegative_or(r, "mass_scatter", d.mass_scatter, 0.3, "(fraction)");
  if (const toml::table* sn = r.subtable("sensor_noise", false)) {
    TableReader sr(*sn, r.field("sensor_noise"), r.file());
    read_sensor_noise(sr, d.sensor_noise);
  }
  const std::string density = r.string_or("air_density", "constant");
  if (density == "isa") d.isa_density = true;
  else if (density != "constant")
    r.fail("air_density", "must be \"constant\" (1.204 kg/m^3) or \"isa\", got \"" + density + "\"",
           r.find("air_density"));
  d.ground_altitude = r.number_or("ground_altitude", d.ground_altitude);
  if (!(d.ground_altitude >= -500 && d.ground_altitude <= 9000))
    r.fail("ground_altitude", "must be in [-500, 9000] m above sea level", r.find("ground_altitude"));
  const long long seed = r.integer_or("seed", static_cast<long long>(d.seed));
  if (seed < 0) r.fail("seed", "must be >= 0", r.find("seed"));
  d.seed = static_cast<std::uint64_t>(seed);
  r.reject_unknown();
}

// One UTF-8 sequence of s at i (s[i] >= 0x80): its code point and length in bytes, or what makes
// it not UTF-8 (anything but the shortest encoding of a Unicode scalar value). The scene lexer
// refuses such bytes; file_safe replaces them.
enum class Utf8Error { kNone, kContinuation, kNeverOccurs, kCutShort, kOverlong, kSurrogate, kBeyond };
struct Utf8Char {
  char32_t code_point = 0;
  std::size_t length = 1;
  Utf8Error error = Utf8Error::kNone;
};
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

void read_planner_settings(TableReader& r, PlannerSettings& p) { read_planner(r, p); }

Scene parse_scene(const std::string& text, const std::string& source) {
  toml::table root = parse_toml(text, source);
  if (root.empty())
    throw InputError(source, "", "empty scene (needs [space] and at least one [[drone]])");

  Scene s;
  s.source = source;
  TableReader top(root, "", source);
  // The name defaults to the file's stem ("own.toml" -> "own").
  std::string stem = std::filesystem::path(source).stem().string();
  s.name = top.string_or("name", stem.empty() ? "scene" : stem);
  if (s.name.empty()) top.fail("name", "must not be empty");
  // Names go into XML (scene.xml), where control characters are not allowed even escaped.
  for (unsigned char c : s.name)
    if (c < 0x20 && c != '\t' && c != '\n' && c != '\r')
      top.fail("name", "must not hold control characters (U+0000 to U+001F but tab and line breaks)",
               top.find("name"));

  TableReader space(*top.subtable("space", true), "space", source);
  s.lower = space.vec3("lower");
  s.upper = space.vec3("upper");
  space.reject_unknown();

  if (const toml::array* obs = top.array_of_tables("obstacle", false)) {
    for (std::size_t i = 0; i < obs->size(); ++i) {
      TableReader o(*obs->get(i)->as_table(), "obstacle[" + std::to_string(number_of(i)) + "]", source);
      Obstacle ob{o.vec3("center"), o.number("radius")};
      if (!(ob.radius > 0)) o.fail("radius", "must be > 0", o.find("radius"));
      o.reject_unknown();
      s.obstacles.push_back(ob);
    }
  }
  const toml::array* drones = top.array_of_tables("drone", true);
  if (drones->empty()) top.fail("drone", "at least one [[drone]] is required");
  if (drones->size() > 1000) top.fail("drone", "at most 1000 drones are supported, got " +
                                                   std::to_string(drones->size()));
  for (std::size_t i = 0; i < drones->size(); ++i) {
    TableReader d(*drones->get(i)->as_table(), "drone[" + std::to_string(number_of(i)) + "]", source);
    s.drones.push_back({d.vec3("start"), d.vec3("goal")});
    d.reject_unknown();
  }
  if (const toml::table* planner = top.subtable("planner", false)) {
    TableReader r(*planner, "planner", source);
    read_planner(r, s.planner);
  }
  if (const toml::table* flight = top.subtable("flight", false)) {
    TableReader f(*flight, "flight", source);
    read_flight(f, s.flight);
  }
  if (const toml::table* dist = top.subtable("disturbance", false)) {
    TableReader r(*dist, "disturbance", source);
    read_disturbance(r, s.disturbance);
  }
  top.reject_unknown();
  validate_scene(s);
  return s;
}

Scene load_scene(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open scene file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_scene(ss.str(), path);
}

void validate_scene(const Scene& s) {
  const std::string& f = s.source;
  const char* axis[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a)
    if (!(s.lower[a] < s.upper[a]))
      throw InputError(f, std::string("space.upper[") + std::to_string(a) + "]",
                       std::string("must be greater than space.lower on ") + axis[a]);
  auto inside = [&](Vec3 p) {
    for (int a = 0; a < 3; ++a)
      if (p[a] < s.lower[a] || p[a] > s.upper[a]) return false;
    return true;
  };
  for (std::size_t i = 0; i < s.obstacles.size(); ++i)
    if (!(s.obstacles[i].radius > 0))
      throw InputError(f, "obstacle[" + std::to_string(number_of(i)) + "].radius", "must be > 0");
  for (std::size_t i = 0; i < s.drones.size(); ++i) {
    const std::string d = "drone[" + std::to_string(number_of(i)) + "]";
    const Drone& dr = s.drones[i];
    for (const auto& [name, p] : {std::pair{"start", dr.start}, std::pair{"goal", dr.goal}}) {
      if (!inside(p)) throw InputError(f, d + "." + name, "must lie inside the space bounds");
      for (std::size_t k = 0; k < s.obstacles.size(); ++k)
        if (distance(p, s.obstacles[k].center) <= s.obstacles[k].radius)
          throw InputError(f, d + "." + name,
                           "lies inside obstacle[" + std::to_string(number_of(k)) + "]");
    }
    if (dr.start == dr.goal)
      throw InputError(f, d + ".goal", "must differ from the start (path length ratio undefined)");
  }
  const PlannerSettings& p = s.planner;
  auto rule = [&](bool ok, const char* field, const char* what) {
    if (!ok) throw InputError(f, std::string("planner.") + field, what);
  };
  rule(p.waypoints >= 3, "waypoints", "must be >= 3 (start, goal and one free waypoint)");
  rule(p.population >= 2, "population", "must be >= 2");
  rule(p.iterations >= 1, "iterations", "must be >= 1");
  rule(p.alpha > 0 && p.alpha <= 1, "alpha", "must be in (0, 1]");
  rule(p.safety_distance > 0, "safety_distance", "must be > 0");
  rule(p.drone_radius >= 0, "drone_radius", "must be >= 0");
  rule(p.clearance_margin >= 0 && p.clearance_margin <= 1e6, "clearance_margin",
       "must be in [0, 1e6] m");
  rule(p.ompl_seconds > 0 && p.ompl_seconds <= 3600, "ompl_seconds", "must be in (0, 3600] s");
  rule(p.beta > 0, "beta", "must be > 0");
  rule(p.gamma > 0, "gamma", "must be > 0");
  rule(p.mu >= 3.57 && p.mu <= 4, "mu", "must be in [3.57, 4] (chaotic regime of eq. 20)");
  rule(p.failure_threshold > 1, "failure_threshold", "must be > 1 (F_pl alone is >= 1)");
  rule(p.pso_vmax > 0 && p.ipso_vmax > 0, "pso_vmax", "velocity limits must be > 0");
  rule(p.ipso_mutation_start >= 0 && p.ipso_mutation_start <= 1 && p.ipso_mutation_end >= 0 &&
           p.ipso_mutation_end <= 1,
       "ipso_mutation_start", "mutation rates must be in [0, 1]");
  if (!(s.flight.cruise_speed >= 0.5 && s.flight.cruise_speed <= 50))
    throw InputError(f, "flight.cruise_speed", "must be in [0.5, 50] m/s");
  if (!(s.flight.goal_tolerance > 0)) throw InputError(f, "flight.goal_tolerance", "must be > 0");
  const FlightSettings& fl = s.flight;
  if (!(fl.timestep > 0 && fl.timestep <= 1))
    throw InputError(f, "flight.timestep", "must be in (0, 1] s");
  if (fl.check_gains && !(fl.timestep >= 0.001 && fl.timestep <= 0.01))
    throw InputError(f, "flight.timestep", "must be in [0.001, 0.01] s");
  if (!(fl.max_accel > 0 && fl.max_accel <= 20))
    throw InputError(f, "flight.max_accel", "must be in (0, 20] m/s^2");
  if (!(fl.position_bandwidth > 0 && fl.attitude_bandwidth > 0))
    throw InputError(f, "flight.position_bandwidth", "bandwidths must be > 0");
  if (fl.check_gains && !(fl.position_bandwidth * 5 <= fl.attitude_bandwidth))
    throw InputError(f, "flight.position_bandwidth",
                     "must be > 0 and at most a fifth of flight.attitude_bandwidth");
  if (fl.check_gains && !(fl.attitude_bandwidth * fl.timestep <= 0.5))
    throw InputError(f, "flight.attitude_bandwidth",
                     "times flight.timestep must be at most 0.5 (stable explicit stepping)");
  if (!(fl.max_time >= 0)) throw InputError(f, "flight.max_time", "must be >= 0 (0 = automatic)");
  if (!(fl.corridor > 0 && std::isfinite(fl.corridor)))
    throw InputError(f, "flight.corridor", "must be > 0 m and finite");
  if (!(fl.max_climb_rate >= 0.1 && fl.max_climb_rate <= 50))
    throw InputError(f, "flight.max_climb_rate", "must be in [0.1, 50] m/s");
  if (!(fl.max_descent_rate >= 0.1 && fl.max_descent_rate <= 11))
    throw InputError(f, "flight.max_descent_rate",
                     "must be in [0.1, 11] m/s (drag and the 0.5 g thrust floor cap the descent)");
  const DisturbanceSettings& ds = s.disturbance;
  if (!(norm(ds.wind) <= 30))
    throw InputError(f, "disturbance.wind", "must be at most 30 m/s in magnitude");
  if (ds.isa_density && !(ds.ground_altitude + s.upper.z - s.lower.z <= 20000))
    throw InputError(f, "disturbance.air_density",
                     "\"isa\" covers altitudes up to 20000 m; ground_altitude plus the space's "
                     "height goes beyond");
  if (ds.sensor_noise.any() && !(ds.sensor_noise.gnss_rate * fl.timestep <= 1 + 1e-12))
    throw InputError(f, "disturbance.sensor_noise.gnss_rate",
                     "must be at most one sample per physics step (1 / flight.timestep)");
  if (!(fl.tilt_limit_deg > 0 && fl.tilt_limit_deg <= 180))
    throw InputError(f, "flight.tilt_limit_deg", "must be in (0, 180] degrees");
}

Scene translated(const Scene& scene, Vec3 shift) {
  Scene s = scene;
  s.lower = s.lower + shift;
  s.upper = s.upper + shift;
  for (auto& o : s.obstacles) o.center = o.center + shift;
  for (auto& d : s.drones) d.start = d.start + shift, d.goal = d.goal + shift;
  return s;
}

bool set_turbulence_level(const std::string& level, DisturbanceSettings& d) {
  const double kt = 0.514444;  // m/s per knot
  double w20;
  if (level == "none") w20 = 0;
  else if (level == "light") w20 = 15 * kt;
  else if (level == "moderate") w20 = 30 * kt;
  else if (level == "severe") w20 = 45 * kt;
  else return false;
  d.turbulence = level;
  d.turbulence_w20 = w20;
  return true;
}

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

const char* to_string(BoundaryHandling b) {
  return b == BoundaryHandling::kClamp ? "clamp" : "reflect";
}
const char* to_string(CostModel c) { return c == CostModel::kPaper ? "paper" : "segment"; }

}  // namespace swarmsim
