#include "fly/flight_setup.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/error.h"
#include "common/numbering.h"
#include "fly/airframe_limits.h"
#include "fly/flight_parts.h"
#include "plan/feasibility.h"
#include "plan/paths_io.h"
#include "plan/schedule.h"

namespace swarmsim {
namespace {

// With ISA air the rotors lose thrust with height: refuse paths whose highest point leaves them
// less than the airframe needs there.
void check_thrust_at_altitude(const FlightInput& in) {
  double top = in.scene.lower.z;
  for (const Path& p : in.paths)
    for (const Vec3& w : p) top = std::max(top, w.z);
  check_thrust_at_height(in.scene, top, "the paths' highest point");
}

// The paths: one a drone, each with at least one waypoint, every waypoint finite.
void check_paths(const FlightInput& in) {
  const Scene& scene = in.scene;
  if (static_cast<int>(in.paths.size()) != in.drones)
    throw InputError(scene.source, "drones", "the paths give " + std::to_string(in.paths.size()) +
                                                 " drones, the scene has " +
                                                 std::to_string(in.drones));
  for (int i = 0; i < in.drones; ++i) {
    if (in.paths[i].empty())
      throw InputError(scene.source, "drone " + std::to_string(number_of(i)) + " waypoints",
                       "needs at least one waypoint");
    for (const Vec3& w : in.paths[i])
      if (!std::isfinite(w.x) || !std::isfinite(w.y) || !std::isfinite(w.z))
        throw InputError(scene.source, "drone " + std::to_string(number_of(i)) + " waypoints",
                         "must be finite");
  }
  const std::vector<double>& dep = in.options.departures;
  if (!dep.empty() && static_cast<int>(dep.size()) != in.drones)
    throw InputError("options", "departures", "gives " + std::to_string(dep.size()) +
                                                  " departures, the scene has " +
                                                  std::to_string(in.drones) + " drones");
  for (std::size_t i = 0; i < dep.size(); ++i)
    if (!(dep[i] >= 0 && dep[i] <= kMaxDeparture))
      throw InputError("options", "drone " + std::to_string(number_of(i)) + " departure",
                       "must be in [0, 1e7] s");
}

}  // namespace

// Reads in; writes nothing.
void check_flight_input(const FlightInput& in) {
  check_paths(in);
  if (!(in.options.log_interval > 0)) throw InputError("options", "log_interval", "must be > 0");
  if (!(in.options.threads >= 1 && in.options.threads <= 256))
    throw InputError("options", "threads", "must be in [1, 256]");
  check_airframe_can_fly(in.scene);
  // The per-rotor model flies what MuJoCo's own actuators and drag can model.
  const DisturbanceSettings& ds = in.scene.disturbance;
  if (in.options.actuated && (ds.random() || ds.motor_time_constant > 0 || ds.isa_density))
    throw InputError(in.scene.source, "disturbance",
                     "the per-rotor (actuated) model flies the mean wind only: turbulence, "
                     "gusts, motor lag, scatter, sensor noise and ISA air need the wrench model");
  if (in.options.actuated && in.settings.drag && !in.settings.added_mass_moment)
    throw InputError(in.scene.source, "flight.added_mass_moment",
                     "must be true for the per-rotor (actuated) model: MuJoCo's own drag always "
                     "applies the added-mass moment");
  if (ds.isa_density) check_thrust_at_altitude(in);
}

// Reads in; writes physics, result.mjcf.
// scene.xml (result.mjcf) has every marker and the motors; the model flown leaves out the plan's
// markers (same physics, faster) and, unless `actuated`, the motors and MuJoCo's drag: the rotor
// and drag wrench are applied by the control stage, O(1) a drone. A shared model (validate) is
// copied: the flight writes into its own. A large swarm flies in parts (fly/flight_parts.h).
void load_flight_model(const FlightInput& in, FlightState& s) {
  if (in.options.keep_mjcf) s.result.mjcf = scene_mjcf(in.scene, in.paths);
  load_parts(in, s);
}

// Reads in, physics; writes drones, contacts, physics.parts' roles.
void set_up_drones(const FlightInput& in, FlightState& s) {
  FlightDrones& dr = s.drones;
  ContactState& c = s.contacts;
  const int n = in.drones;
  const double tau = in.scene.disturbance.motor_time_constant;
  for (PhysicsPart& part : s.physics.parts) assign_roles(in.scene, part);
  // Airframe, gains and reference of each drone; its hull is a drone geom.
  for (int i = 0; i < n; ++i) {
    const mjModel* m = s.physics.model_of(i);
    dr.airframes.push_back(read_airframe(m, i));
    if (in.options.actuated && dr.airframes.back().actuator[0] < 0)
      throw std::logic_error("the actuated model has no thrust actuators");
    dr.gains.push_back(tracker_gains(dr.airframes.back(), in.settings, tau));
    dr.references.emplace_back(in.paths[i], reference_limits(in.settings));
    c.hull_geom.push_back(hull_geom(m, i));
  }
  dr.tracker_states.resize(n);
  dr.pace.assign(n, 1.0);
  // No drone touches anything yet.
  c.contact_since.assign(n, -1.0);
  c.contact_steps.assign(n, 0);
  c.frozen.assign(n, false);
  c.frozen_qpos.resize(n);
  // Bounding radius of the hull (m): clearance is measured from this sphere.
  dr.radius = s.physics.model_of(0)->geom_rbound[c.hull_geom[0]];
}

// Reads in, physics.dt, drones.references; writes schedule (under deconfliction "time": the 4-D
// certificate of the paths and departures flown), clock.
// Unless given: the latest of each drone's departure plus its reference's duration, a quarter
// more for the governor to wait on a drone held back and as much more as a headwind of the mean
// wind's speed slows it, plus a minute to arrive and settle.
void set_time_limit(const FlightInput& in, FlightState& s) {
  const FlightSettings& fs = in.settings;
  const double dt = s.physics.dt;
  if (in.scene.planner.deconfliction == Deconfliction::kTime)
    s.schedule = check_schedule(in.scene, in.paths, in.options.departures);
  FlightClock& clock = s.clock;
  clock.max_time = in.options.max_time > 0 ? in.options.max_time : fs.max_time;
  if (!(clock.max_time > 0)) {
    const double v = fs.cruise_speed, w = norm(in.scene.disturbance.wind);
    const double headwind = w > 0 ? v / std::max(v - w, 0.2 * v) : 1.0;
    // Each reference's duration: stepped here, or under a schedule its certificate's arrival
    // less its departure (the same stepping, done once for both).
    double latest = 0;
    for (int i = 0; i < in.drones; ++i) {
      const double duration = s.schedule ? s.schedule->drones[i].arrival - in.options.departure(i)
                                         : s.drones.references[i].duration(dt);
      latest = std::max(latest, in.options.departure(i) + 1.25 * duration * headwind);
    }
    clock.max_time = latest + 60;
  }
  clock.max_steps = static_cast<long long>(std::ceil(clock.max_time / dt - 1e-9));
  clock.log_every = std::max(1LL, std::llround(in.options.log_interval / dt));
}

// Reads in, physics, drones.airframes, clock.max_time; writes disturbance, the drones' masses in
// physics' models.
void set_up_disturbances(const FlightInput& in, FlightState& s) {
  const DisturbanceSettings& ds = in.scene.disturbance;
  FlightPhysics& ph = s.physics;
  FlightDisturbance& fd = s.disturbance;
  const std::vector<Airframe>& airframes = s.drones.airframes;
  const int n = in.drones;
  // The random parts, from the flight's seed and every drone's state at t = 0.
  fd.seed = in.options.disturbance_seed ? *in.options.disturbance_seed : ds.seed;
  std::vector<BodyState> initial;
  for (int i = 0; i < n; ++i) initial.push_back(body_state(ph.data_of(i), airframes[i]));
  const Airframe& a = airframes[0];
  fd.model = std::make_unique<Disturbances>(in.scene, ph.dt, s.clock.max_time, fd.seed, initial,
                                            a.mass * ph.gravity / 4);
  if (ds.mass_scatter > 0)
    for (int i = 0; i < n; ++i)
      ph.model_of(i)->body_mass[airframes[i].body] = airframes[i].mass * fd.model->mass_factor(i);
  // Drag: one shared model in steady, constant air, else one a drone.
  fd.shared_drag = template_drag(in.settings, ds.wind);
  fd.per_drone_drag = in.settings.drag && !in.options.actuated &&
                      (fd.model->varying_wind() || fd.model->air_from_altitude());
  if (fd.per_drone_drag) fd.drags.assign(n, fd.shared_drag);
  fd.specific_force.assign(n, Eigen::Vector3d(0, 0, ph.gravity));
}

// Reads in, physics, drones, clock, schedule, disturbance.seed; writes result.summary (settings, limits,
// certificate, per drone its start), result.log's capacity, monitor.
void set_up_summary(const FlightInput& in, FlightState& s) {
  const FlightSettings& fs = in.settings;
  const int n = in.drones;
  FlightSummary& sum = s.result.summary;
  // The flight's settings and the verdict's limits.
  sum.scene = in.scene.name;
  sum.goal_tolerance = fs.goal_tolerance;
  sum.timestep = s.physics.dt;
  sum.control_interval = s.physics.dt;
  sum.drag = fs.drag;
  sum.drone_radius = s.drones.radius;
  sum.force_model = in.options.actuated ? "actuators" : "wrench";
  sum.disturbed = in.scene.disturbance.any();
  sum.disturbance_seed = s.disturbance.seed;
  sum.disturbance = describe(in.scene.disturbance);
  VerdictLimits& lim = sum.limits;
  lim.corridor = fs.corridor;
  lim.tilt_limit_deg = fs.tilt_limit_deg;
  lim.space_lower = in.scene.lower - Vec3{fs.corridor, fs.corridor, fs.corridor};
  lim.space_upper = in.scene.upper + Vec3{fs.corridor, fs.corridor, fs.corridor};
  s.monitor.cos_tilt_limit = std::cos(fs.tilt_limit_deg * M_PI / 180);
  // The certificate of the paths flown, and every drone's statistics at their start.
  // Under deconfliction "time" its separation rule is the schedule's (plan/schedule.h).
  std::vector<DroneFeasibility> feasibility = check_feasibility(in.scene, in.paths);
  if (in.scene.planner.deconfliction == Deconfliction::kTime) {
    use_schedule(feasibility, *s.schedule);
    const ScheduleRules rules = schedule_rules(in.scene);
    lim.scheduled = true;
    lim.schedule_allowance = rules.allowance;
    lim.schedule_separation = rules.separation - 2 * rules.allowance;
    s.drones.schedules = s.drones.references;
    s.drones.schedule_shared.assign(n, 1);
  }
  sum.certificate = certificate_rules(in.scene);
  sum.all_certified = true;
  sum.drones.resize(n);
  s.monitor.tally.resize(n);
  for (int i = 0; i < n; ++i) {
    DroneSummary& d = sum.drones[i];
    d.min_clearance = d.min_separation = d.min_ground_clearance = kInfinity;
    d.certified = feasibility[i].certified;
    d.uncertified_because = feasibility[i].why;
    d.departure = in.options.departure(i);
    sum.all_certified &= d.certified;
    for (std::size_t j = 0; j + 1 < in.paths[i].size(); ++j)
      d.planned_length += distance(in.paths[i][j], in.paths[i][j + 1]);
    s.monitor.tally[i].last = drone_position(s.physics.data_of(i), s.drones.airframes[i]);
    if (in.options.profile_bins > 0) d.cross_track_profile.assign(in.options.profile_bins, 0.0);
  }
  // Room for the rows (at most 2 million).
  const FlightClock& clock = s.clock;
  if (in.options.keep_log)
    s.result.log.reserve(static_cast<std::size_t>(
        std::min<long long>(clock.max_steps / clock.log_every + 2, 2000000 / std::max(1, n)) * n));
  s.monitor.positions.resize(n);
}

}  // namespace swarmsim
