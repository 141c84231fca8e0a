// Scene files: TOML read with toml++ (through the ASCII lexer, scene/toml_lexer.h), every key
// checked (type, range, unknown keys rejected with a suggestion), every error one line naming
// file, line, field and rule. The [planner] keys come from their table
// (scene/planner_settings.h); the scene's rules across fields are validate_scene's.
#include "scene/scene_reader.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

#include <toml++/toml.h>

#include "common/error.h"
#include "common/numbering.h"
#include "common/text_file.h"
#include "scene/scene_validation.h"
#include "scene/toml_reader.h"

namespace swarmsim {
namespace {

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
  f.max_tilt_rate_deg = r.number_or("max_tilt_rate_deg", f.max_tilt_rate_deg);
  f.reference_smoothing = r.number_or("reference_smoothing", f.reference_smoothing);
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

}  // namespace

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
    read_planner_settings(r, s.planner);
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
  return parse_scene(read_input_file(path, "scene"), path);
}

}  // namespace swarmsim
