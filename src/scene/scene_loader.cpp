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

#include <toml++/toml.h>

#include "common/error.h"
#include "scene/scene.h"

namespace swarmsim {
namespace {

// Edit distance, for "did you mean" suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1] ? 1u : 0u)});
      diag = up;
    }
  }
  return row[b.size()];
}

int line_of(const toml::node& n) { return static_cast<int>(n.source().begin.line); }

// Reads the keys of one TOML table, remembering which were asked for, so that the rest can be
// rejected as unknown.
class TableReader {
 public:
  TableReader(const toml::table& table, std::string path, std::string file)
      : table_(table), path_(std::move(path)), file_(std::move(file)) {}

  const std::string& file() const { return file_; }
  std::string field(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }
  [[noreturn]] void fail(const std::string& key, const std::string& rule,
                         const toml::node* n = nullptr) const {
    int line = n ? line_of(*n) : line_of(table_);
    throw InputError(file_, field(key), rule, line);
  }

  const toml::node* find(const std::string& key) {
    known_.insert(key);
    return table_.get(key);
  }
  const toml::node& require(const std::string& key) {
    const toml::node* n = find(key);
    if (!n) {
      // A near-miss spelling among the table's keys is the likely cause: name it.
      for (const auto& [k, v] : table_) {
        const std::string other(k.str());
        if (other != key && edit_distance(other, key) <= 2)
          throw InputError(file_, field(other), "unknown key (did you mean '" + field(key) +
                                                    "'?)", line_of(v));
      }
      fail(key, "is missing (required)");
    }
    return *n;
  }

  double number(const std::string& key, const toml::node& n) const {
    double v;
    if (n.is_integer()) {
      v = static_cast<double>(n.as_integer()->get());
    } else if (n.is_floating_point()) {
      v = n.as_floating_point()->get();
    } else {
      fail(key, std::string("must be a number, got ") + type_name(n), &n);
    }
    if (!std::isfinite(v)) fail(key, "must be a finite number", &n);
    if (std::fabs(v) > 1e12) fail(key, "must be at most 1e12 in magnitude", &n);
    return v;
  }
  double number(const std::string& key) { return number(key, require(key)); }
  double number_or(const std::string& key, double fallback) {
    const toml::node* n = find(key);
    return n ? number(key, *n) : fallback;
  }
  long long integer(const std::string& key, const toml::node& n) const {
    if (!n.is_integer()) fail(key, std::string("must be an integer, got ") + type_name(n), &n);
    return n.as_integer()->get();
  }
  long long integer(const std::string& key) { return integer(key, require(key)); }
  long long integer_or(const std::string& key, long long fallback) {
    const toml::node* n = find(key);
    return n ? integer(key, *n) : fallback;
  }
  bool boolean_or(const std::string& key, bool fallback) {
    const toml::node* n = find(key);
    if (!n) return fallback;
    if (!n->is_boolean()) fail(key, std::string("must be true or false, got ") + type_name(*n), n);
    return n->as_boolean()->get();
  }
  std::string string(const std::string& key) {
    const toml::node& n = require(key);
    if (!n.is_string()) fail(key, std::string("must be a string, got ") + type_name(n), &n);
    return n.as_string()->get();
  }
  std::string string_or(const std::string& key, const std::string& fallback) {
    const toml::node* n = find(key);
    if (!n) return fallback;
    if (!n->is_string()) fail(key, std::string("must be a string, got ") + type_name(*n), n);
    return n->as_string()->get();
  }
  Vec3 vec3(const std::string& key) {
    const toml::node& n = require(key);
    const toml::array* a = n.as_array();
    if (!a || a->size() != 3) fail(key, "must be an array of 3 numbers [x, y, z]", &n);
    Vec3 v;
    for (int i = 0; i < 3; ++i) v[i] = number(key + "[" + std::to_string(i) + "]", *a->get(i));
    return v;
  }
  Vec3 vec3_or(const std::string& key, Vec3 fallback) { return find(key) ? vec3(key) : fallback; }
  const toml::table* subtable(const std::string& key, bool required) {
    const toml::node* n = required ? &require(key) : find(key);
    if (!n) return nullptr;
    if (!n->is_table()) fail(key, "must be a table [" + field(key) + "]", n);
    return n->as_table();
  }
  const toml::array* array_of_tables(const std::string& key, bool required) {
    const toml::node* n = required ? &require(key) : find(key);
    if (!n) return nullptr;
    if (!n->is_array_of_tables() && !(n->is_array() && n->as_array()->empty()))
      fail(key, "must be an array of tables [[" + field(key) + "]]", n);
    return n->as_array();
  }

  // Rejects every key that was never asked for, suggesting the nearest known one.
  void reject_unknown() const {
    for (const auto& [k, v] : table_) {
      const std::string key(k.str());
      if (known_.count(key)) continue;
      std::string best;
      std::size_t best_d = std::numeric_limits<std::size_t>::max();
      for (const auto& cand : known_) {
        const std::size_t d = edit_distance(key, cand);
        if (d < best_d) best_d = d, best = cand;
      }
      std::string rule = "unknown key";
      if (!best.empty() && best_d <= std::max<std::size_t>(2, key.size() / 3))
        rule += " (did you mean '" + field(best) + "'?)";
      throw InputError(file_, field(key), rule, line_of(v));
    }
  }

 private:
  static const char* type_name(const toml::node& n) {
    switch (n.type()) {
      case toml::node_type::string: return "a string";
      case toml::node_type::integer: return "an integer";
      case toml::node_type::floating_point: return "a float";
      case toml::node_type::boolean: return "a boolean";
      case toml::node_type::array: return "an array";
      case toml::node_type::table: return "a table";
      default: return "a date/time";
    }
  }
  const toml::table& table_;
  std::string path_, file_;
  std::set<std::string> known_;
};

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

// toml++ 3.3 reaches an unreachable branch (undefined behaviour) when it tests some non-ASCII
// characters for whitespace (found by fuzz/scene_fuzzer.cpp; its is_non_ascii_horizontal_
// whitespace() lacks cases for them). Those code points are rejected, anywhere in the file,
// before the text reaches the parser: U+00A1-U+0499, U+2C5E-U+3057 except U+3000, and
// U+FB26-U+FEFE. Other UTF-8 (and these characters' neighbours) is left to toml++.
void reject_code_points_the_parser_mishandles(const std::string& text, const std::string& source) {
  int line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto b0 = static_cast<unsigned char>(text[i]);
    if (b0 == '\n') ++line;
    if (b0 < 0x80) continue;
    // Decode one UTF-8 sequence (invalid sequences are left to toml++, which rejects them).
    const int extra = b0 >= 0xF0 ? 3 : b0 >= 0xE0 ? 2 : b0 >= 0xC0 ? 1 : 0;
    if (extra == 0 || i + extra >= text.size()) continue;
    char32_t c = b0 & (0x3F >> extra);
    bool valid = true;
    for (int k = 1; k <= extra; ++k) {
      const auto b = static_cast<unsigned char>(text[i + k]);
      valid &= (b & 0xC0) == 0x80;
      c = (c << 6) | (b & 0x3F);
    }
    if (!valid) continue;
    const bool bad = (c >= 0xA1 && c <= 0x499) || (c >= 0x2C5E && c <= 0x3057 && c != 0x3000) ||
                     (c >= 0xFB26 && c <= 0xFEFE);
    if (bad) {
      char hex[16];
      std::snprintf(hex, sizeof hex, "U+%04X", static_cast<unsigned>(c));
      throw InputError(source, "", std::string("character ") + hex +
                                       " is not supported in scene files (the TOML library "
                                       "mishandles it; docs/robustness.md)", line);
    }
    i += extra;
  }
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& source) {
  if (text.find('\0') != std::string::npos)
    throw InputError(source, "", "not a text file (contains NUL bytes)");
  reject_code_points_the_parser_mishandles(text, source);
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::string what(e.description());
    std::replace(what.begin(), what.end(), '\n', ' ');
    throw InputError(source, "", "TOML syntax: " + what,
                     static_cast<int>(e.source().begin.line));
  }
  if (root.empty())
    throw InputError(source, "", "empty scene (needs [space] and at least one [[drone]])");

  Scene s;
  s.source = source;
  TableReader top(root, "", source);
  // The name defaults to the file's stem ("own.toml" -> "own").
  std::string stem = std::filesystem::path(source).stem().string();
  s.name = top.string_or("name", stem.empty() ? "scene" : stem);
  if (s.name.empty()) top.fail("name", "must not be empty");

  TableReader space(*top.subtable("space", true), "space", source);
  s.lower = space.vec3("lower");
  s.upper = space.vec3("upper");
  space.reject_unknown();

  if (const toml::array* obs = top.array_of_tables("obstacle", false)) {
    for (std::size_t i = 0; i < obs->size(); ++i) {
      TableReader o(*obs->get(i)->as_table(), "obstacle[" + std::to_string(i) + "]", source);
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
    TableReader d(*drones->get(i)->as_table(), "drone[" + std::to_string(i) + "]", source);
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
      throw InputError(f, "obstacle[" + std::to_string(i) + "].radius", "must be > 0");
  for (std::size_t i = 0; i < s.drones.size(); ++i) {
    const std::string d = "drone[" + std::to_string(i) + "]";
    const Drone& dr = s.drones[i];
    for (const auto& [name, p] : {std::pair{"start", dr.start}, std::pair{"goal", dr.goal}}) {
      if (!inside(p)) throw InputError(f, d + "." + name, "must lie inside the space bounds");
      for (std::size_t k = 0; k < s.obstacles.size(); ++k)
        if (distance(p, s.obstacles[k].center) <= s.obstacles[k].radius)
          throw InputError(f, d + "." + name,
                           "lies inside obstacle[" + std::to_string(k) + "]");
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
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-';
    out += ok ? c : '_';
  }
  if (!out.empty() && out[0] == '.') out[0] = '_';
  return out.empty() ? "scene" : out;
}

const char* to_string(BoundaryHandling b) {
  return b == BoundaryHandling::kClamp ? "clamp" : "reflect";
}
const char* to_string(CostModel c) { return c == CostModel::kPaper ? "paper" : "segment"; }

}  // namespace swarmsim
