#include "fly/airframe_limits.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/error.h"
#include "common/number_format.h"
#include "fly/atmosphere.h"
#include "fly/tracker.h"
#include "fly/turbulence.h"
#include "model/mjcf.h"
#include "scene/scene_validation.h"

namespace swarmsim {

EllipsoidFluid template_drag(const FlightSettings& fs, Vec3 mean_wind) {
  const mjModel* t = quadrotor_template_model();
  const int g = mj_name2id(t, mjOBJ_GEOM, "drone_drag");
  if (g < 0) throw std::runtime_error("models/quadrotor.xml has no geom 'drone_drag'");
  const double* pos = t->geom_pos + 3 * g;
  const double* quat = t->geom_quat + 4 * g;
  const double* ipos = t->body_ipos + 3 * t->geom_bodyid[g];
  if (pos[0] != 0 || pos[1] != 0 || pos[2] != 0 || quat[0] != 1 || ipos[0] != 0 || ipos[1] != 0 ||
      ipos[2] != 0)
    throw std::runtime_error(
        "models/quadrotor.xml: 'drone_drag' must sit at the body origin, the centre of mass, "
        "with the body's axes");
  const double wind[3] = {mean_wind.x, mean_wind.y, mean_wind.z};
  EllipsoidFluid f =
      read_ellipsoid_fluid(t, g, fs.drag ? kAirDensity : 0, fs.drag ? kAirViscosity : 0, wind);
  f.added_mass_moment = fs.added_mass_moment;
  return f;
}

void check_thrust_at_height(const Scene& scene, double z, const char* where) {
  const DisturbanceSettings& ds = scene.disturbance;
  if (!ds.isa_density) return;
  const double altitude = ds.ground_altitude + z - scene.lower.z;
  if (altitude > 20000)
    throw InputError(scene.source, "disturbance.air_density",
                     std::string("\"isa\" covers altitudes up to 20000 m; ") + where +
                         format_doubles(" is at %.0f m", altitude));
  const mjModel* tm = quadrotor_template_model();
  const Airframe a = read_airframe(tm, -1);
  const double ratio = isa_atmosphere(altitude).density / kAirDensity;
  const double gravity = -tm->opt.gravity[2];
  const double need = a.mass * std::hypot(gravity, scene.flight.max_accel);  // (N)
  if (4 * a.thrust_max * ratio < need / 0.8)
    throw InputError(scene.source, "disturbance.air_density",
                     std::string("at ") + where +
                         format_doubles(" (%.0f m above sea level) the ISA density %.3f kg/m^3 leaves the "
                             "rotors ",
                             altitude, ratio * kAirDensity) +
                         format_doubles("%.1f N, less than the %.1f N the airframe needs there (weight and "
                             "max_accel, with 20 %% in hand)",
                             4 * a.thrust_max * ratio, need / 0.8));
}

namespace {

// The largest airspeed V >= 0 (m/s) at which beyond(V) is false, for a beyond false up to some
// speed and true past it: doubled from 16 m/s until beyond, then bisected 60 times. Infinite
// when nothing up to 1e4 m/s is beyond.
template <class Beyond>
double largest_airspeed_before(Beyond beyond) {
  double lo = 0, hi = 16;
  while (!beyond(hi)) {
    lo = hi, hi *= 2;
    if (hi > 1e4) return INFINITY;
  }
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (beyond(mid) ? hi : lo) = mid;
  }
  return lo;
}

// The airframe rule's budget (m/s^2): 80 % of g tan(the tracker's tilt limit).
double acceleration_budget(const FlightSettings& fs) {
  const mjModel* tm = quadrotor_template_model();
  return 0.8 * -tm->opt.gravity[2] * tracker_gains(read_airframe(tm, -1), fs).tan_max_tilt;
}

// Level drag over mass (m/s^2) at an airspeed in still air, the body level (0 without drag);
// the airframe and its drag read once.
class LevelDrag {
 public:
  explicit LevelDrag(const FlightSettings& fs)
      : mass_(read_airframe(quadrotor_template_model(), -1).mass), still_(template_drag(fs, {})) {}
  double operator()(double V) const {
    const double R[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, v[3] = {V, 0, 0}, w[3] = {0, 0, 0};
    double f[3], t[3];
    ellipsoid_fluid_wrench(still_, R, v, w, f, t);
    return std::fabs(f[0]) / mass_;
  }

 private:
  double mass_;
  EllipsoidFluid still_;
};

// The strongest sigma_u (m/s) at any start or goal (low down it grows as the height falls), and
// that height above the ground (m) when `height` is given.
double strongest_sigma_u(const Scene& scene, double* height = nullptr) {
  const DisturbanceSettings& ds = scene.disturbance;
  double sigma = 0, at_most = 0;
  if (ds.turbulence_w20 > 0)
    for (const Drone& d : scene.drones)
      for (const double z : {d.start.z, d.goal.z}) {
        const double at = std::max(0.0, z - scene.lower.z);
        const double s = dryden_parameters(at, ds.turbulence_w20).sigma_u;
        if (s > sigma) sigma = s, at_most = at;
      }
  if (height) *height = at_most;
  return sigma;
}

bool lowers_schedule_speed(const Scene& scene) {
  const DisturbanceSettings& ds = scene.disturbance;
  return scene.planner.deconfliction == Deconfliction::kTime &&
         scene.planner.schedule_headroom > 0 && scene.flight.drag &&
         (ds.turbulence_w20 > 0 || norm(ds.wind) > 0);
}

}  // namespace

double max_level_airspeed(const FlightSettings& fs) {
  if (!fs.drag) return INFINITY;
  const mjModel* tm = quadrotor_template_model();
  const Airframe a = read_airframe(tm, -1);
  const double weight = a.mass * -tm->opt.gravity[2];
  const EllipsoidFluid still = template_drag(fs, {});
  // The pitch (rad) that holds airspeed V level: tan p = drag along / (weight - drag up), the
  // drag taken with the body pitched by p (a fixed point, a few rounds), and the thrust it needs.
  auto trim = [&](double V, double* thrust) {
    double p = 0, f[3], t[3];
    const double v[3] = {V, 0, 0}, w[3] = {0, 0, 0};
    for (int round = 0; round < 50; ++round) {
      const double c = std::cos(p), s = std::sin(p);
      const double R[9] = {c, 0, s, 0, 1, 0, -s, 0, c};  // Body z tilted towards +x.
      ellipsoid_fluid_wrench(still, R, v, w, f, t);
      const double next = std::atan2(-f[0], weight - f[2]);
      if (std::fabs(next - p) < 1e-12) break;
      p = next;
    }
    *thrust = std::hypot(f[0], weight - f[2]);
    return p;
  };
  const double max_tilt = std::atan(tracker_gains(a, fs).tan_max_tilt);
  const double max_thrust = 4 * a.thrust_max;
  return largest_airspeed_before([&](double V) {
    double thrust = 0;
    const double p = trim(V, &thrust);
    return p >= max_tilt || thrust >= max_thrust;
  });
}

double headwind_headroom(const Scene& scene) {
  return max_level_airspeed(scene.flight) - scene.flight.cruise_speed;
}

double max_rule_airspeed(const FlightSettings& fs) {
  if (!fs.drag) return INFINITY;
  const double room = acceleration_budget(fs) - fs.max_accel;
  if (!(room > 0)) return 0;
  const LevelDrag drag(fs);
  return largest_airspeed_before([&](double V) { return drag(V) > room; });
}

void apply_schedule_speed(Scene& scene) {
  FlightSettings& fs = scene.flight;
  if (fs.asked_cruise_speed > 0) fs.cruise_speed = fs.asked_cruise_speed, fs.asked_cruise_speed = 0;
  if (!lowers_schedule_speed(scene)) return;
  const double sigma = strongest_sigma_u(scene);
  const double wind = norm(scene.disturbance.wind);
  const double k = scene.planner.schedule_headroom;
  // The airframe rule in the mean wind, then the gusts' headroom beyond it.
  const double rule = max_rule_airspeed(fs);
  if (!(fs.cruise_speed <= rule)) return;  // check_airframe_can_fly says why it cannot fly.
  if (!(rule - wind >= 0.5))
    throw InputError(scene.source, "disturbance.wind",
                     format_doubles("a schedule in a mean wind of %.2f m/s leaves no speed: the "
                                    "airframe rule (drag + flight.max_accel at most 80 %% of g "
                                    "tan(max tilt)) holds up to %.2f m/s of airspeed",
                                    wind, rule) +
                         " (at least 0.5 m/s must remain; planner.schedule_headroom = 0 for none)");
  const double limit = max_level_airspeed(fs);
  const double gusts = limit - wind - k * sigma;
  if (sigma > 0 && !(gusts >= 0.5))
    throw InputError(scene.source, "planner.schedule_headroom",
                     format_doubles("%g sigma_u of headwind in hand leaves no speed to schedule: the "
                                    "airframe holds %.2f m/s of airspeed level, ",
                                    k, limit) +
                         format_doubles("the mean wind takes %.2f m/s and %g sigma_u of this turbulence %.2f m/s "
                                        "(at least 0.5 m/s must remain; lower it, or 0 for none)",
                                        wind, k, k * sigma));
  const double speed = std::min(rule - wind, sigma > 0 ? gusts : INFINITY);
  if (speed >= fs.cruise_speed) return;
  fs.asked_cruise_speed = fs.cruise_speed;
  fs.cruise_speed = speed;
}

std::string headroom_note(const Scene& scene) {
  const DisturbanceSettings& ds = scene.disturbance;
  const FlightSettings& fs = scene.flight;
  const double wind = norm(ds.wind);
  const double h = headwind_headroom(scene);
  double height = 0;
  const double sigma = strongest_sigma_u(scene, &height);
  const std::string beyond_wind =
      wind > 0 ? format_text(" beyond the mean wind's %.2f m/s", wind) : std::string();
  const std::string turbulence =
      format_text("sigma_u %.2f m/s at %.0f m", sigma, height) + beyond_wind;
  if (fs.asked_cruise_speed > 0) {
    // Which rule set it: the airframe rule at the mean wind's airspeed, or the gusts' headroom.
    const bool by_wind = std::fabs(fs.cruise_speed - (max_rule_airspeed(fs) - wind)) <= 1e-9;
    const std::string why =
        by_wind ? format_text("the airframe rule (drag + flight.max_accel within 80 %% of g tan(max "
                              "tilt)) at its airspeed in the mean wind of %.2f m/s",
                              wind)
                : format_text("planner.schedule_headroom = %g sigma_u of headwind in hand (%s)",
                              scene.planner.schedule_headroom, turbulence.c_str());
    return format_text("cruise %.4g m/s instead of flight.cruise_speed %.4g, keeping %s: %.2f m/s "
                       "of headwind before the tilt limit (docs/schedule.md)",
                       fs.cruise_speed, fs.asked_cruise_speed, why.c_str(), h);
  }
  if (sigma <= 0) return "";
  return format_text("at %.4g m/s a drone meets at most %.2f m/s of headwind before its tilt "
                     "limit, %.1f sigma_u of this turbulence (%s): a gust beyond it holds a drone "
                     "off its schedule (docs/schedule.md)",
                     fs.cruise_speed, h, (h - wind) / sigma, turbulence.c_str());
}

void check_airframe_can_fly(const Scene& scene) {
  check_air_needs_drag(scene);  // --no-drag and --turbulence come after the scene's own checks.
  const FlightSettings& fs = scene.flight;
  // Level drag at cruise speed in still air.
  const double drag_accel = LevelDrag(fs)(fs.cruise_speed);  // (m/s^2; 0 without drag)
  const double available = acceleration_budget(fs);
  // Thrust at the highest start or goal, then the acceleration budget.
  double top = scene.lower.z;
  for (const Drone& d : scene.drones) top = std::max({top, d.start.z, d.goal.z});
  check_thrust_at_height(scene, top, "the highest start or goal");
  if (fs.max_accel > available)
    throw InputError(scene.source, "flight.max_accel",
                     format_doubles("%.3g m/s^2 asks more than the airframe gives: at most %.2f m/s^2 (80 %% "
                         "of g tan(max tilt)), less the drag at cruise",
                         fs.max_accel, available));
  if (drag_accel + fs.max_accel > available)
    throw InputError(scene.source, "flight.cruise_speed",
                     format_doubles("with flight.max_accel %.3g m/s^2 asks more than the airframe gives: drag "
                         "at %.3g m/s is ",
                         fs.max_accel, fs.cruise_speed) +
                         format_doubles("%.2f m/s^2, drag + max_accel must be at most %.2f m/s^2 (80 %% of "
                             "g tan(max tilt))",
                             drag_accel, available));
}

}  // namespace swarmsim
