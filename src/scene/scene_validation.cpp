// The scene's rules, for scenes read from a file and scenes built in code alike.
#include "scene/scene_validation.h"

#include <cmath>
#include <string>
#include <utility>

#include "common/error.h"
#include "common/number_format.h"
#include "common/numbering.h"

namespace swarmsim {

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
  validate_planner_settings(s.planner, f);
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
  if (!(fl.max_tilt_rate_deg > 0 && std::isfinite(fl.max_tilt_rate_deg)) ||
      (fl.check_gains && !(fl.max_tilt_rate_deg >= 30 && fl.max_tilt_rate_deg <= 1000)))
    throw InputError(f, "flight.max_tilt_rate_deg", "must be in [30, 1000] degrees/s");
  if (!(fl.reference_smoothing >= 0 && fl.reference_smoothing <= 5))
    throw InputError(f, "flight.reference_smoothing", "must be in [0, 5] s (0 = no smoothing)");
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
  check_air_needs_drag(s);
  const double half_corridor = 0.5 * fl.corridor;
  if (s.planner.schedule_allowance != 0 && s.planner.schedule_allowance < half_corridor)
    throw InputError(f, "planner.schedule_allowance",
                     format_doubles("must be 0 (half of flight.corridor) or at least half of "
                                    "flight.corridor (%g m): a drone may be that far across its path",
                                    half_corridor));
}

void check_air_needs_drag(const Scene& s) {
  if (s.flight.drag) return;
  const DisturbanceSettings& ds = s.disturbance;
  const char* field = norm(ds.wind) > 0          ? "disturbance.wind"
                      : ds.turbulence_w20 > 0     ? "disturbance.turbulence"
                      : ds.gust.amplitude > 0     ? "disturbance.gust.amplitude"
                                                  : nullptr;
  if (field)
    throw InputError(s.source, field,
                     "acts on the drones only through the drag model, which is off "
                     "(flight.drag = false or --no-drag): turn drag on or leave it out");
}

}  // namespace swarmsim
