#include "plan/paths_io.h"

#include <cmath>
#include <optional>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/error.h"
#include "common/number_format.h"
#include "common/numbering.h"
#include "common/text_file.h"
#include "plan/schedule.h"

namespace swarmsim {

std::string paths_json(const SwarmPlan& plan, const Scene& scene) {
  nlohmann::ordered_json j;
  j["scene"] = plan.scene;
  j["algorithm"] = plan.algorithm;
  j["seed"] = seed_text(plan.seed);  // A string: survives readers that hold numbers as doubles.
  j["cost_model"] = to_string(scene.planner.cost);
  j["failure_threshold"] = scene.planner.failure_threshold;
  j["evaluations"] = plan.evaluations();
  int certified = 0;
  for (const DroneFeasibility& f : plan.feasibility) certified += f.certified;
  j["certified_drones"] = certified;
  if (plan.scheduled) {
    // The schedule (docs/schedule.md): its rule and what deconfliction cost.
    const ScheduleReport& r = plan.schedule;
    j["schedule"] = {{"deconfliction", to_string(scene.planner.deconfliction)},
                     {"cruise_speed", scene.flight.cruise_speed},
                     {"max_accel", scene.flight.max_accel},
                     {"max_climb_rate", scene.flight.max_climb_rate},
                     {"max_descent_rate", scene.flight.max_descent_rate},
                     {"reference_smoothing", scene.flight.reference_smoothing},
                     {"separation", r.rules.separation},
                     {"allowance", r.rules.allowance},
                     {"knot", r.rules.knot},
                     {"certified_drones", r.certified},
                     {"unresolved_drones", r.unresolved},
                     {"moved_aside_drones", r.offset},
                     {"makespan", r.makespan},
                     {"undelayed_makespan", r.undelayed_makespan},
                     {"total_delay", r.total_delay},
                     {"max_delay", r.max_delay}};
  }
  j["drones"] = nlohmann::ordered_json::array();
  for (std::size_t d = 0; d < plan.drones.size(); ++d) {
    const DronePlan& dp = plan.drones[d];
    const DroneFeasibility& f = plan.feasibility.at(d);
    nlohmann::ordered_json dj;
    dj["drone"] = number_of(d);
    // The certificate first: whether the flight can fly it; the paper's FV criterion after.
    dj["certified"] = f.certified;
    auto& wps = dj["waypoints"] = nlohmann::ordered_json::array();
    for (const Vec3& w : dp.path) wps.push_back({w.x, w.y, w.z});
    auto number_or_null = [](int index) {
      return index >= 0 ? nlohmann::ordered_json(number_of(index)) : nlohmann::ordered_json();
    };
    auto finite_or_null = [](double v) {
      return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json();
    };
    // F_oc, F_mc and F are null where they were not computed (planner.paper_cost = "skip").
    dj["cost"] = {{"pl", dp.cost.pl},
                  {"oc", finite_or_null(dp.cost.oc)},
                  {"mc", finite_or_null(dp.cost.mc)},
                  {"total", finite_or_null(dp.cost.total)}};
    dj["evaluations"] = dp.evaluations;
    // The paper's criterion (FV < planner.failure_threshold, 1.13 in the paper): meaningful on
    // the paper's scene only. Earlier files called it "success".
    dj["paper_fv_below_threshold"] =
        std::isnan(dp.cost.total)
            ? nlohmann::ordered_json()
            : nlohmann::ordered_json(dp.cost.total < scene.planner.failure_threshold);
    dj["feasibility"] = {{"certified", f.certified},
                         {"why", f.certified ? nlohmann::ordered_json() : nlohmann::ordered_json(f.why)},
                         {"obstacle_crossings", f.obstacle_crossings},
                         {"min_clearance", finite_or_null(f.min_clearance)},
                         {"closest_obstacle", number_or_null(f.clearance_obstacle)},
                         {"ground_crossings", f.ground_crossings},
                         {"min_ground_clearance", finite_or_null(f.min_ground_clearance)},
                         {"outside_space", f.outside_space},
                         {"min_separation", finite_or_null(f.min_separation)},
                         {"closest_drone", number_or_null(f.separation_drone)}};
    if (plan.scheduled) {
      const DroneSchedule& s = plan.schedule.drones.at(d);
      dj["departure"] = s.departure;
      dj["schedule"] = {{"delay", s.delay},
                        {"arrival", s.arrival},
                        {"certified", s.certified},
                        {"min_separation", s.min_separation},
                        {"closest_drone", number_or_null(s.neighbour)},
                        {"time", s.time},
                        {"moved_aside", *s.offset ? nlohmann::ordered_json(s.offset) : nlohmann::ordered_json()}};
    }
    j["drones"].push_back(dj);
  }
  return j.dump(2) + "\n";
}

std::string convergence_csv(const SwarmPlan& plan) {
  std::ostringstream out;
  out.precision(17);
  out << "drone,iteration,best_fv\n";
  for (std::size_t d = 0; d < plan.drones.size(); ++d)
    for (std::size_t t = 0; t < plan.drones[d].curve.size(); ++t)
      out << number_of(d) << ',' << t << ',' << plan.drones[d].curve[t] << '\n';
  return out.str();
}

std::vector<Path> parse_paths(const std::string& text, const std::string& source,
                              const Scene& scene, PathsFileInfo* info) {
  nlohmann::json j;
  // JSON allows a key twice in an object and the parser keeps the last: refuse it instead (a
  // second "drones" would silently replace the first). And where the parser is, as a field
  // name, for a number it cannot hold (1e999: a non-finite value) or a syntax error.
  struct Frame {
    bool array = false;
    long index = -1;  // The element being read, in an array.
    std::string key;  // The key being read, in an object.
    std::set<std::string> keys;
  };
  std::vector<Frame> frames;
  std::string duplicate;
  auto watch = [&](int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    const bool starts_element =
        event == Event::object_start || event == Event::array_start || event == Event::value;
    if (starts_element && !frames.empty() && frames.back().array) ++frames.back().index;
    if (event == Event::object_start || event == Event::array_start) {
      frames.emplace_back();
      frames.back().array = event == Event::array_start;
    }
    if ((event == Event::object_end || event == Event::array_end) && !frames.empty()) frames.pop_back();
    if (event == Event::key && !frames.empty()) {
      Frame& f = frames.back();
      f.key = parsed.get<std::string>();
      if (!f.keys.insert(f.key).second && duplicate.empty()) duplicate = f.key;
    }
    return true;
  };
  // The field being read: drone[n] for the n-th entry of "drones" (from 1), as below.
  auto where = [&]() {
    std::string field;
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const Frame& f = frames[k];
      if (!f.array) {
        if (!f.key.empty()) field += (field.empty() ? "" : ".") + f.key;
        continue;
      }
      // The element under way: the one after the last finished, in the innermost array.
      const long i = f.index + (k + 1 == frames.size() ? 1 : 0);
      if (k == 1 && field == "drones") field = "drone[" + std::to_string(i + 1) + "]";
      else field += "[" + std::to_string(i) + "]";
    }
    return field;
  };
  try {
    j = nlohmann::json::parse(text, watch);
  } catch (const nlohmann::json::out_of_range& e) {
    // A number beyond double (found by fuzz/paths_fuzzer.cpp): not finite.
    throw InputError(source, where(), std::string("must be a finite number (") + e.what() + ")");
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source, where(), std::string("malformed JSON: ") + e.what());
  }
  auto fail = [&](const std::string& field, const std::string& rule) -> void {
    throw InputError(source, field, rule);
  };
  auto seconds = [&](const nlohmann::json& v, const std::string& field) {
    if (!v.is_number()) fail(field, "must be a number of seconds");
    return v.get<double>();
  };
  if (!duplicate.empty()) fail(duplicate, "appears twice in one object (duplicate key)");
  if (!j.is_object()) fail("", "must be a JSON object with a \"drones\" array");
  if (!j.contains("drones") || !j["drones"].is_array()) fail("drones", "must be an array");
  // The seed: "0x..." or decimal text, or a plain integer (files of earlier versions).
  PathsFileInfo found;
  if (j.contains("algorithm") && j["algorithm"].is_string()) found.algorithm = j["algorithm"];
  if (j.contains("seed") && !j["seed"].is_null()) {
    const auto& sj = j["seed"];
    std::optional<std::uint64_t> seed;
    if (sj.is_string()) seed = parse_seed_text(sj.get<std::string>());
    if (sj.is_number_unsigned()) seed = sj.get<std::uint64_t>();
    if (!seed)
      fail("seed", "must be a seed: \"0x\" and up to 16 hex digits, or decimal up to "
                   "18446744073709551615");
    found.has_seed = true, found.seed = *seed;
  }
  // The schedule's rule, when the file has one: the scene must fly it under the same rule (a plan
  // separated in time is not separated in space, and the other way round).
  bool timed = false;
  if (j.contains("schedule")) {
    const auto& sj = j["schedule"];
    if (!sj.is_object() || !sj.contains("deconfliction") || !sj["deconfliction"].is_string())
      fail("schedule", "must be an object with \"deconfliction\": \"space\" or \"time\"");
    const std::string rule = sj["deconfliction"];
    if (rule != "space" && rule != "time")
      fail("schedule.deconfliction", "must be \"space\" or \"time\"");
    if (rule != to_string(scene.planner.deconfliction))
      fail("schedule.deconfliction",
           "is \"" + rule + "\" but the scene's planner.deconfliction is \"" +
               to_string(scene.planner.deconfliction) +
               "\" (fly a plan with the scene, or the setting, it was planned with)");
    timed = rule == "time";
    // The speed the schedule runs at (files before it was written: the scene's).
    if (sj.contains("cruise_speed")) {
      const auto& v = sj["cruise_speed"];
      if (!v.is_number() || !std::isfinite(v.get<double>()) || !(v.get<double>() > 0))
        fail("schedule.cruise_speed", "must be a finite speed above 0 m/s");
      found.schedule_speed = v.get<double>();
      if (const std::string rule = schedule_speed_rule(scene, found.schedule_speed); !rule.empty())
        fail("schedule.cruise_speed", rule);
    }
    // The certificate's rules and the reference's speed law it was made under, when given,
    // must be this scene's: the same law on the same clock is what puts a drone where its
    // schedule says.
    if (timed) {
      const ScheduleRules rules = schedule_rules(scene);
      const FlightSettings& fl = scene.flight;
      struct Given {
        const char* key;
        double ours;
        const char* from;  // The scene's setting it comes from.
      };
      const Given given[] = {
          {"separation", rules.separation, "its planner and flight settings"},
          {"allowance", rules.allowance, "planner.schedule_allowance or flight.corridor"},
          {"knot", rules.knot, "flight.timestep"},
          {"max_accel", fl.max_accel, "flight.max_accel"},
          {"max_climb_rate", fl.max_climb_rate, "flight.max_climb_rate"},
          {"max_descent_rate", fl.max_descent_rate, "flight.max_descent_rate"},
          {"reference_smoothing", fl.reference_smoothing, "flight.reference_smoothing"}};
      for (const Given& g : given) {
        if (!sj.contains(g.key)) continue;
        const std::string field = std::string("schedule.") + g.key;
        const auto& v = sj[g.key];
        if (!v.is_number() || !std::isfinite(v.get<double>()))
          fail(field, "must be a finite number");
        if (std::fabs(v.get<double>() - g.ours) > 1e-9 * std::max(1.0, std::fabs(g.ours)))
          fail(field, format_doubles("is %.6g but this scene's is %.6g", v.get<double>(), g.ours) +
                          " (" + g.from + "): fly a schedule with the scene it was made for");
      }
    }
  }
  const auto& drones = j["drones"];
  if (drones.size() != scene.drones.size())
    fail("drones", "has " + std::to_string(drones.size()) + " paths, the scene has " +
                       std::to_string(scene.drones.size()) + " drones");
  std::vector<Path> paths;
  for (std::size_t d = 0; d < drones.size(); ++d) {
    // drone[n]: the n-th entry of "drones", drone n of the scene; waypoints[k] is the k-th
    // [x, y, z] of its array (from 0, the start).
    const std::string who = "drone " + std::to_string(number_of(d));
    const std::string f = "drone[" + std::to_string(number_of(d)) + "].waypoints";
    if (!drones[d].is_object() || !drones[d].contains("waypoints") ||
        !drones[d]["waypoints"].is_array())
      fail(f, "must be an array of [x, y, z]");
    const auto& wps = drones[d]["waypoints"];
    if (wps.size() < 2) fail(f, "needs at least two waypoints (start and goal)");
    if (wps.size() > 100000) fail(f, "has more than 100000 waypoints");
    Path p;
    for (std::size_t k = 0; k < wps.size(); ++k) {
      const std::string fk = f + "[" + std::to_string(k) + "]";
      if (!wps[k].is_array() || wps[k].size() != 3) fail(fk, "must be [x, y, z]");
      Vec3 w;
      for (int a = 0; a < 3; ++a) {
        if (!wps[k][a].is_number()) fail(fk, "coordinates must be numbers");
        w[a] = wps[k][a].get<double>();
        if (!std::isfinite(w[a])) fail(fk, "coordinates must be finite");
        if (w[a] < scene.lower[a] || w[a] > scene.upper[a])
          fail(fk, "lies outside the scene's space bounds");
      }
      p.push_back(w);
    }
    if (distance(p.front(), scene.drones[d].start) > 1e-6)
      fail(f + "[0]", "must equal " + who + "'s start in the scene");
    if (distance(p.back(), scene.drones[d].goal) > 1e-6)
      fail(f + "[" + std::to_string(p.size() - 1) + "]",
           "must equal " + who + "'s goal in the scene");
    paths.push_back(std::move(p));
    double departure = 0;
    const std::string fd = "drone[" + std::to_string(number_of(d)) + "].departure";
    if (drones[d].contains("departure")) {
      departure = seconds(drones[d]["departure"], fd);
      if (!(departure >= 0 && departure <= kMaxDeparture)) fail(fd, "must be in [0, 1e7] s");
    } else if (timed) {
      fail(fd, "is missing: a plan separated in time gives every drone its departure");
    }
    found.departures.push_back(departure);
    // The drone's schedule, when given: its delay within its departure, and an arrival after
    // it, no sooner than the straight line from start to goal flown at cruise speed allows.
    if (drones[d].contains("schedule")) {
      const std::string fs = "drone[" + std::to_string(number_of(d)) + "].schedule";
      const auto& sj = drones[d]["schedule"];
      if (!sj.is_object()) fail(fs, "must be an object");
      if (sj.contains("delay")) {
        const double delay = seconds(sj["delay"], fs + ".delay");
        if (!(delay >= 0 && delay <= departure))
          fail(fs + ".delay", format_doubles("must be in [0, %.6g] s (0 to the departure)", departure));
      }
      if (sj.contains("arrival")) {
        const double arrival = seconds(sj["arrival"], fs + ".arrival");
        const double soonest =
            departure + distance(paths.back().front(), paths.back().back()) / scene.flight.cruise_speed;
        if (!(arrival >= soonest - 1e-6))
          fail(fs + ".arrival",
               format_doubles("is %.6g s, before %.6g s, the soonest a drone can reach its goal "
                              "from its departure at cruise speed (not this path's schedule)",
                              arrival, soonest));
      }
    }
  }
  if (info) *info = found;
  return paths;
}

std::string schedule_speed_rule(const Scene& scene, double speed) {
  const FlightSettings& fs = scene.flight;
  if (std::fabs(speed - fs.cruise_speed) <= 1e-9 * fs.cruise_speed) return "";
  std::string why = format_doubles("is %.6g m/s but this flight's cruise speed is %.6g m/s", speed,
                                   fs.cruise_speed);
  if (fs.asked_cruise_speed > 0)
    why += format_doubles(" (flight.cruise_speed %.6g lowered for this wind and "
                          "turbulence, planner.schedule_headroom)",
                          fs.asked_cruise_speed);
  return why + ": a schedule holds only at the speed it was made for (plan again with the "
               "wind and turbulence it is flown in)";
}

std::vector<Path> read_paths(const std::string& file, const Scene& scene, PathsFileInfo* info) {
  return parse_paths(read_input_file(file, "paths"), file, scene, info);
}

}  // namespace swarmsim
