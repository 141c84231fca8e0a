#include "fly/flight_log.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <type_traits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/numbering.h"

namespace swarmsim {
namespace {

// JSON has no infinity: null stands for "none" (no obstacle, no other drone).
nlohmann::ordered_json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}
nlohmann::ordered_json vec(Vec3 v) { return {v.x, v.y, v.z}; }
// Simulated times to the microsecond (MuJoCo's clock adds up steps in floating point).
double us(double t) { return std::round(t * 1e6) / 1e6; }
// The number of a drone or obstacle index as summary.json writes it, null for none (-1).
nlohmann::ordered_json number_or_null(int index) {
  return index >= 0 ? nlohmann::ordered_json(number_of(index)) : nlohmann::ordered_json(nullptr);
}
nlohmann::ordered_json counts(const ContactCounts& c) {
  return {{"drone_obstacle", c.drone_obstacle}, {"drone_drone", c.drone_drone},
          {"drone_ground", c.drone_ground}};
}

// The flight's settings, its verdict's limits and the certificate of its paths, into j.
void settings_json(const FlightSummary& s, nlohmann::ordered_json& j) {
  j["timestep"] = s.timestep;
  j["control_interval"] = s.control_interval;
  j["drag"] = s.drag;
  j["goal_tolerance"] = s.goal_tolerance;
  j["drone_radius"] = s.drone_radius;
  j["force_model"] = s.force_model;
  j["disturbance"] = {{"on", s.disturbed},
                      {"seed", seed_text(s.disturbance_seed)},
                      {"what", s.disturbance}};
  j["verdict_limits"] = {{"corridor", s.limits.corridor},
                         {"tilt_limit_deg", s.limits.tilt_limit_deg},
                         {"space_lower", vec(s.limits.space_lower)},
                         {"space_upper", vec(s.limits.space_upper)}};
  const CertificateRules& c = s.certificate;
  j["certificate"] = {{"all_certified", s.all_certified},
                      {"rules",
                       {{"drone_radius", c.drone_radius},
                        {"corridor", c.corridor},
                        {"clearance_margin", c.clearance_margin},
                        {"obstacle_margin", c.obstacle_margin},
                        {"ground_margin", c.ground_margin},
                        {"separation", c.separation},
                        {"inside_space", true}}}};
}

// Drone index i's summary.
nlohmann::ordered_json drone_json(const DroneSummary& d, std::size_t i, bool scheduled) {
  nlohmann::ordered_json dj;
  dj["drone"] = number_of(i);
  dj["certified"] = d.certified;
  dj["uncertified_because"] = d.certified ? nlohmann::ordered_json(nullptr)
                                          : nlohmann::ordered_json(d.uncertified_because);
  dj["reached_goal"] = d.reached_goal;
  dj["departure"] = us(d.departure);
  dj["arrival_time"] = d.reached_goal ? nlohmann::ordered_json(us(d.arrival_time)) : nullptr;
  dj["closest_goal_distance"] = d.closest_goal_distance;
  dj["final_goal_distance"] = d.final_goal_distance;
  dj["crash_time"] = d.crash_time >= 0 ? nlohmann::ordered_json(us(d.crash_time)) : nlohmann::ordered_json(nullptr);
  dj["flown_length"] = d.flown_length;
  dj["planned_length"] = d.planned_length;
  dj["tracking_error"] = {{"max", d.max_tracking}, {"rms", d.rms_tracking}};
  dj["cross_track_error"] = {{"max", d.max_cross_track}, {"rms", d.rms_cross_track}};
  dj["min_clearance"] = {{"value", finite_or_null(d.min_clearance)},
                         {"time", d.min_clearance_obstacle >= 0
                                      ? nlohmann::ordered_json(us(d.min_clearance_time))
                                      : nullptr},
                         {"position", d.min_clearance_obstacle >= 0
                                          ? vec(d.min_clearance_position)
                                          : nlohmann::ordered_json(nullptr)},
                         {"obstacle", number_or_null(d.min_clearance_obstacle)}};
  dj["min_separation"] = {{"value", finite_or_null(d.min_separation)},
                          {"time", d.min_separation_drone >= 0
                                       ? nlohmann::ordered_json(us(d.min_separation_time))
                                       : nullptr},
                          {"drone", number_or_null(d.min_separation_drone)}};
  dj["contacts"] = counts(d.contacts);
  dj["contacts"]["first_obstacle"] = number_or_null(d.first_contact_obstacle);
  dj["contacts"]["first_drone"] = number_or_null(d.first_contact_drone);
  auto time_or_null = [](double t) {
    return t >= 0 ? nlohmann::ordered_json(us(t)) : nlohmann::ordered_json(nullptr);
  };
  dj["min_ground_clearance"] = {{"value", d.min_ground_clearance},
                                {"time", us(d.min_ground_clearance_time)}};
  dj["max_tilt_deg"] = {{"value", d.max_tilt_deg}, {"time", us(d.max_tilt_time)}};
  dj["corridor_exit"] = d.corridor_exit_time >= 0
                            ? nlohmann::ordered_json{{"time", us(d.corridor_exit_time)},
                                                     {"cross_track", d.corridor_exit_distance}}
                            : nlohmann::ordered_json(nullptr);
  dj["flip_time"] = time_or_null(d.flip_time);
  dj["space_exit"] = d.space_exit_time >= 0
                         ? nlohmann::ordered_json{{"time", us(d.space_exit_time)},
                                                  {"position", vec(d.space_exit_position)}}
                         : nlohmann::ordered_json(nullptr);
  if (scheduled)
    dj["schedule_slip"] = {{"value", d.max_schedule_slip},
                           {"time", us(d.max_schedule_slip_time)},
                           {"lost", time_or_null(d.schedule_loss_time)}};
  return dj;
}

}  // namespace

std::string flight_csv(const FlightLog& log) {
  std::string out =
      "time,drone,x,y,z,vx,vy,vz,ref_x,ref_y,ref_z,tracking_error,cross_track,clearance,"
      "separation,nearest_drone,ground_clearance,tilt_deg,wind_x,wind_y,wind_z,estimate_error,"
      "waiting,schedule_slip\n";
  out.reserve(out.size() + log.size() * 160);
  char buf[512], nearest[16], slip[32];
  for (const LogRow& r : log) {
    // Drones by their numbers (from 1); no nearest drone (alone): empty; no schedule: empty.
    nearest[0] = '\0';
    if (r.nearest_drone >= 0) std::snprintf(nearest, sizeof nearest, "%d", number_of(r.nearest_drone));
    slip[0] = '\0';
    if (!std::isnan(r.schedule_slip)) std::snprintf(slip, sizeof slip, "%.4f", r.schedule_slip);
    std::snprintf(buf, sizeof buf,
                  "%.3f,%d,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%s,%.4f,%.3f,"
                  "%.4f,%.4f,%.4f,%.4f,%d,%s\n",
                  r.time, number_of(r.drone), r.position.x, r.position.y, r.position.z, r.velocity.x,
                  r.velocity.y, r.velocity.z, r.reference.x, r.reference.y, r.reference.z,
                  r.tracking_error, r.cross_track, r.clearance, r.separation, nearest,
                  r.ground_clearance, r.tilt_deg, r.wind.x, r.wind.y, r.wind.z,
                  r.estimate_error, r.waiting ? 1 : 0, slip);
    out += buf;
  }
  return out;
}

const std::vector<std::string>& log_fields() {
  static const std::vector<std::string> f = {
      "time", "x", "y", "z", "vx", "vy", "vz", "ref_x", "ref_y", "ref_z", "tracking_error",
      "cross_track", "clearance", "separation", "nearest_drone", "ground_clearance",
      "tilt_deg", "wind_x", "wind_y", "wind_z", "estimate_error", "waiting", "schedule_slip"};
  return f;
}

std::array<double, kLogFields> log_values(const LogRow& r) {
  return {r.time, r.position.x, r.position.y, r.position.z, r.velocity.x,
          r.velocity.y, r.velocity.z, r.reference.x, r.reference.y, r.reference.z,
          r.tracking_error, r.cross_track, r.clearance, r.separation,
          r.nearest_drone >= 0 ? static_cast<double>(number_of(r.nearest_drone)) : NAN,
          r.ground_clearance, r.tilt_deg,
          r.wind.x, r.wind.y, r.wind.z, r.estimate_error, r.waiting ? 1.0 : 0.0, r.schedule_slip};
}

namespace {

// Little-endian bytes of a value, whatever the machine's order.
template <class T>
void put(std::string& out, T v) {
  static_assert(sizeof(T) == 4 || sizeof(T) == 8);
  using U = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
  U u;
  std::memcpy(&u, &v, sizeof u);
  for (std::size_t b = 0; b < sizeof u; ++b) out.push_back(static_cast<char>((u >> (8 * b)) & 0xff));
}

}  // namespace

std::string flight_bin(const FlightLog& log, int drones) {
  // Header: magic, version, drones, fields after time, the names' length, the names.
  std::string names;
  for (std::size_t k = 1; k < log_fields().size(); ++k) names += (k > 1 ? "," : "") + log_fields()[k];
  const int fields = kLogFields - 1;
  std::string out = "SWSMLOG1";
  put<std::uint32_t>(out, 1);
  put<std::uint32_t>(out, static_cast<std::uint32_t>(drones));
  put<std::uint32_t>(out, static_cast<std::uint32_t>(fields));
  put<std::uint32_t>(out, static_cast<std::uint32_t>(names.size()));
  out += names;
  const std::size_t instants = drones > 0 ? log.size() / drones : 0;
  out.reserve(out.size() + instants * (8 + 4 * fields * static_cast<std::size_t>(drones)));
  for (std::size_t t = 0; t < instants; ++t) {
    put<double>(out, log[t * drones].time);
    for (int i = 0; i < drones; ++i) {
      const std::array<double, kLogFields> v = log_values(log[t * drones + i]);
      for (int k = 1; k < kLogFields; ++k) put<float>(out, static_cast<float>(v[k]));
    }
  }
  return out;
}

std::string summary_json(const FlightSummary& s) {
  nlohmann::ordered_json j;
  // The scene, the plan, the verdict and how the flight ended.
  j["scene"] = s.scene;
  // The paths flown: the file, and the algorithm and seed it names (seed as a "0x..." string).
  j["plan"] = {{"paths", s.plan.paths_file.empty() ? nlohmann::ordered_json(nullptr)
                                                   : nlohmann::ordered_json(s.plan.paths_file)},
               {"algorithm", s.plan.algorithm.empty() ? nlohmann::ordered_json(nullptr)
                                                      : nlohmann::ordered_json(s.plan.algorithm)},
               {"seed", s.plan.has_seed ? nlohmann::ordered_json(seed_text(s.plan.seed))
                                        : nlohmann::ordered_json(nullptr)}};
  j["verdict"] = s.pass ? "pass" : "fail";
  j["complete"] = s.error.empty();  // false: the flight stopped early (see "error").
  j["reasons"] = s.reasons;
  j["error"] = s.error.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(s.error);
  j["ended"] = s.ended;
  j["sim_time"] = us(s.sim_time);
  j["wall_seconds"] = s.wall_seconds;
  j["real_time_factor"] = s.wall_seconds > 0 ? s.sim_time / s.wall_seconds : 0.0;
  settings_json(s, j);
  // The contacts, then every drone.
  j["contacts"] = counts(s.contacts);
  auto& events = j["contact_events"] = nlohmann::ordered_json::array();
  for (const ContactEvent& e : s.contact_events)
    events.push_back({{"time", us(e.time)}, {"drone", number_of(e.drone)}, {"with", e.other}});
  auto& drones = j["drones"] = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < s.drones.size(); ++i) drones.push_back(drone_json(s.drones[i], i, s.limits.scheduled));
  return j.dump(2) + "\n";
}

std::string summary_text(const FlightSummary& s) {
  std::ostringstream out;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "  drone  cert  goal  arrival(s)  flown(m)  track max/rms(m)  cross max/rms(m)  "
                "tilt(deg)  ground(m)  clearance(m)  separation(m)\n");
  out << buf;
  // A large swarm's table: the first kTableDrones drones, then those of the rest that are
  // uncertified or not at their goal, up to as many again; summary.json has every drone.
  constexpr std::size_t kTableDrones = 25;
  std::size_t shown = 0, left_out = 0;
  for (std::size_t i = 0; i < s.drones.size(); ++i) {
    const DroneSummary& d = s.drones[i];
    const bool notable = !d.certified || !d.reached_goal;
    if (i >= kTableDrones && (!notable || shown >= 2 * kTableDrones)) {
      ++left_out;
      continue;
    }
    ++shown;
    char arrival[32] = "-", clear[32] = "-", sep[48] = "-";
    if (d.reached_goal) std::snprintf(arrival, sizeof arrival, "%.1f", d.arrival_time);
    if (std::isfinite(d.min_clearance))
      std::snprintf(clear, sizeof clear, "%.2f (obs %d)", d.min_clearance,
                    number_of(d.min_clearance_obstacle));
    if (std::isfinite(d.min_separation))
      std::snprintf(sep, sizeof sep, "%.1f (drone %d)", d.min_separation,
                    number_of(d.min_separation_drone));
    std::snprintf(buf, sizeof buf,
                  "  %5d  %4s  %4s  %10s  %8.1f  %7.2f / %-6.2f  %7.2f / %-6.2f  %9.1f  %9.2f  %12s  %s\n",
                  number_of(i), d.certified ? "yes" : "no", d.reached_goal ? "yes" : "NO", arrival,
                  d.flown_length, d.max_tracking, d.rms_tracking, d.max_cross_track,
                  d.rms_cross_track, d.max_tilt_deg, d.min_ground_clearance, clear, sep);
    out << buf;
  }
  if (left_out > 0)
    out << "  ... " << left_out << " more drones (every drone is in summary.json)\n";
  std::snprintf(buf, sizeof buf,
                "  contacts: drone-obstacle %d, drone-drone %d, drone-ground %d\n",
                s.contacts.drone_obstacle, s.contacts.drone_drone, s.contacts.drone_ground);
  out << buf;
  out << "  verdict: " << (s.pass ? "pass" : "FAIL") << "\n";
  constexpr std::size_t kReasons = 40;  // Then a count: summary.json has them all.
  for (std::size_t k = 0; k < s.reasons.size() && k < kReasons; ++k) out << "    - " << s.reasons[k] << "\n";
  if (s.reasons.size() > kReasons)
    out << "    ... " << s.reasons.size() - kReasons << " more reasons (every one is in summary.json)\n";
  return out.str();
}

}  // namespace swarmsim
