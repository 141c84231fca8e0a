#include "fly/flight.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <utility>

#include "common/error.h"
#include "fly/fluid_drag.h"
#include "fly/metrics.h"
#include "fly/reference.h"
#include "fly/tracker.h"
#include "model/mjcf.h"
#include "plan/feasibility.h"

namespace swarmsim {
namespace {

// MuJoCo's last warning text while a flight runs (it prints to a log file otherwise).
std::string g_warning_text;
void keep_warning(const char* msg) { g_warning_text = msg; }

// Installs keep_warning for the scope of a flight.
class WarningCapture {
 public:
  WarningCapture() : previous_(mju_user_warning) {
    g_warning_text.clear();
    mju_user_warning = keep_warning;
  }
  ~WarningCapture() { mju_user_warning = previous_; }

 private:
  void (*previous_)(const char*);
};

Vec3 vec(const double* v) { return {v[0], v[1], v[2]}; }

// Running statistics of one drone.
struct Tally {
  double sum_tracking2 = 0, sum_cross2 = 0;
  long long samples = 0;
  double closest_goal = kInfinity;
  double min_cos_tilt = 2;  // Of the largest tilt so far.
  Vec3 last;
};

// What a geom is: a drone's hull, an obstacle, the ground, or nothing that collides.
struct GeomRole {
  enum Kind { kOther, kDrone, kObstacle, kGround } kind = kOther;
  int index = -1;
};

// Writes drone a's rotor and drag wrench into its free joint's generalised applied force: the
// free joint's first three dofs are the body origin's world translation, the last three its
// rotation about body axes, so a force F (world) at the centre of mass (the body origin) and a
// torque T (world) give qfrc = [F, R^T T]. O(1) a drone, where MuJoCo's site actuators and
// mj_applyFT cost O(nv) each.
void apply_wrench(mjData* d, const Airframe& a, const BodyState& body, const Eigen::Vector4d& u,
                  const EllipsoidFluid* drag) {
  const Eigen::Matrix3d& R = body.R;
  const Eigen::Vector4d w = rotor_wrench(a, u);  // [thrust along body z; body torque]
  Eigen::Vector3d force = R.col(2) * w[0];
  Eigen::Vector3d torque_body = w.tail<3>();
  if (drag) {
    // The drag geom's frame is the body frame and its centre the body origin (checked on load).
    const Eigen::Vector3d& v = body.velocity;
    const Eigen::Vector3d omega = R * body.omega;
    Eigen::Matrix<double, 3, 3, Eigen::RowMajor> Rrow = R;
    double f[3], t[3];
    ellipsoid_fluid_wrench(*drag, Rrow.data(), v.data(), omega.data(), f, t);
    force += Eigen::Vector3d(f[0], f[1], f[2]);
    torque_body += R.transpose() * Eigen::Vector3d(t[0], t[1], t[2]);
  }
  double* q = d->qfrc_applied + a.qvel;
  for (int k = 0; k < 3; ++k) q[k] = force[k], q[3 + k] = torque_body[k];
}

// The drag of the template's drag geom, as MuJoCo would apply it with air (or none without
// drag). Throws when the geom is not at the body origin in the body frame.
EllipsoidFluid template_drag(const FlightSettings& fs) {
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
  const double wind[3] = {fs.wind.x, fs.wind.y, fs.wind.z};
  return read_ellipsoid_fluid(t, g, fs.drag ? kAirDensity : 0, fs.drag ? kAirViscosity : 0, wind);
}

std::string fmt(const char* format, double a, double b = 0, double c = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, format, a, b, c);
  return buf;
}

}  // namespace

void check_airframe_can_fly(const Scene& scene) {
  const FlightSettings& fs = scene.flight;
  const mjModel* tm = quadrotor_template_model();
  const Airframe a = read_airframe(tm, -1);
  const TrackerGains g = tracker_gains(a, fs);
  const double gravity = -tm->opt.gravity[2];  // (m/s^2)
  FlightSettings calm = fs;
  calm.wind = {};
  const EllipsoidFluid still = template_drag(calm);
  const double R[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, v[3] = {fs.cruise_speed, 0, 0}, w[3] = {0, 0, 0};
  double f[3], t[3];
  ellipsoid_fluid_wrench(still, R, v, w, f, t);
  const double drag_accel = std::fabs(f[0]) / a.mass;  // (m/s^2; 0 without drag)
  const double available = 0.8 * gravity * g.tan_max_tilt;
  if (fs.max_accel > available)
    throw InputError(scene.source, "flight.max_accel",
                     fmt("%.3g m/s^2 asks more than the airframe gives: at most %.2f m/s^2 (80 %% "
                         "of g tan(max tilt)), less the drag at cruise",
                         fs.max_accel, available));
  if (drag_accel + fs.max_accel > available)
    throw InputError(scene.source, "flight.cruise_speed",
                     fmt("with flight.max_accel %.3g m/s^2 asks more than the airframe gives: drag "
                         "at %.3g m/s is ",
                         fs.max_accel, fs.cruise_speed) +
                         fmt("%.2f m/s^2, drag + max_accel must be at most %.2f m/s^2 (80 %% of "
                             "g tan(max tilt))",
                             drag_accel, available));
}

FlightResult fly(const Scene& scene, const std::vector<Path>& paths, const FlightOptions& options) {
  const FlightSettings& fs = scene.flight;
  const int n = static_cast<int>(scene.drones.size());
  // 1 - Check the input.
  if (static_cast<int>(paths.size()) != n)
    throw InputError(scene.source, "drones", "the paths give " + std::to_string(paths.size()) +
                                                 " drones, the scene has " + std::to_string(n));
  for (int i = 0; i < n; ++i) {
    if (paths[i].empty())
      throw InputError(scene.source, "drones[" + std::to_string(i) + "].waypoints",
                       "needs at least one waypoint");
    for (const Vec3& w : paths[i])
      if (!std::isfinite(w.x) || !std::isfinite(w.y) || !std::isfinite(w.z))
        throw InputError(scene.source, "drones[" + std::to_string(i) + "].waypoints",
                         "must be finite");
  }
  if (!(options.log_interval > 0)) throw InputError("options", "log_interval", "must be > 0");
  check_airframe_can_fly(scene);

  // 2 - The model and its data.
  FlightResult result;
  // scene.xml has every marker and the motors; the model flown leaves out the plan's markers
  // (same physics, faster) and, unless `actuated`, the motors and MuJoCo's drag: the rotor and
  // drag wrench are applied here, O(1) a drone.
  result.mjcf = scene_mjcf(scene, paths);
  const ModelPtr model = compile_mjcf(
      scene_mjcf(scene, paths, options.actuated ? MjcfKind::kFlownActuated : MjcfKind::kFlown));
  const mjModel* m = model.get();
  const DataPtr data(mj_makeData(m));
  mjData* d = data.get();
  const double dt = m->opt.timestep;  // (s)
  const double gravity = -m->opt.gravity[2];  // (m/s^2)
  const EllipsoidFluid drag = template_drag(fs);
  const EllipsoidFluid* drag_used = options.actuated || !fs.drag ? nullptr : &drag;

  std::vector<Airframe> airframes;
  std::vector<TrackerGains> gains;
  std::vector<Reference> references;
  std::vector<TrackerState> tracker_states(n);
  std::vector<GeomRole> roles(m->ngeom);
  const ReferenceLimits limits = reference_limits(fs);
  // The governor slows a reference that a drone trails by more than a quarter of the corridor,
  // at least 1 m (so that in a narrow corridor it does not act on the tracker's normal lag),
  // and holds it at twice that.
  const double governor_slow = std::max(0.25 * fs.corridor, 1.0), governor_stop = 2 * governor_slow;
  std::vector<double> pace(n, 1.0);  // Reference time per simulated time, in [0, 1].
  for (int i = 0; i < n; ++i) {
    airframes.push_back(read_airframe(m, i));
    if (options.actuated && airframes.back().actuator[0] < 0)
      throw std::logic_error("the actuated model has no thrust actuators");
    gains.push_back(tracker_gains(airframes.back(), fs));
    references.emplace_back(paths[i], limits);
    const int hull = mj_name2id(m, mjOBJ_GEOM, ("drone" + std::to_string(i) + "_hull").c_str());
    roles[hull] = {GeomRole::kDrone, i};
  }
  for (std::size_t k = 0; k < scene.obstacles.size(); ++k)
    roles[mj_name2id(m, mjOBJ_GEOM, ("obstacle" + std::to_string(k)).c_str())] = {
        GeomRole::kObstacle, static_cast<int>(k)};
  roles[mj_name2id(m, mjOBJ_GEOM, "ground")] = {GeomRole::kGround, 0};
  // Bounding radius of the hull (m): clearance is measured from this sphere.
  const double drone_radius = m->geom_rbound[mj_name2id(m, mjOBJ_GEOM, "drone0_hull")];

  // 3 - Time limit: the slowest reference, a quarter more for the governor to wait on a drone
  // held back, plus a minute to arrive and settle, unless given.
  double max_time = options.max_time > 0 ? options.max_time : fs.max_time;
  if (!(max_time > 0)) {
    double longest = 0;
    for (const Reference& r : references) longest = std::max(longest, r.duration(dt));
    max_time = 1.25 * longest + 60;
  }
  const long long max_steps = static_cast<long long>(std::ceil(max_time / dt - 1e-9));
  const long long log_every = std::max(1LL, std::llround(options.log_interval / dt));
  const bool frames = options.frame_interval > 0 && static_cast<bool>(options.on_frame);

  // 4 - Summary set-up: the verdict's limits and the certificate of the paths flown.
  FlightSummary& sum = result.summary;
  sum.scene = scene.name;
  sum.goal_tolerance = fs.goal_tolerance;
  sum.timestep = dt;
  sum.control_interval = dt;
  sum.drag = fs.drag;
  sum.drone_radius = drone_radius;
  sum.force_model = options.actuated ? "actuators" : "wrench";
  VerdictLimits& lim = sum.limits;
  lim.corridor = fs.corridor;
  lim.tilt_limit_deg = fs.tilt_limit_deg;
  lim.space_lower = scene.lower - Vec3{fs.corridor, fs.corridor, fs.corridor};
  lim.space_upper = scene.upper + Vec3{fs.corridor, fs.corridor, fs.corridor};
  const double cos_tilt_limit = std::cos(fs.tilt_limit_deg * M_PI / 180);
  const std::vector<DroneFeasibility> feasibility = check_feasibility(scene, paths);
  sum.certificate = certificate_rules(scene);
  sum.all_certified = true;
  sum.drones.resize(n);
  std::vector<Tally> tally(n);
  for (int i = 0; i < n; ++i) {
    DroneSummary& s = sum.drones[i];
    s.min_clearance = s.min_separation = s.min_ground_clearance = kInfinity;
    s.certified = feasibility[i].certified;
    s.uncertified_because = feasibility[i].why;
    sum.all_certified &= s.certified;
    for (std::size_t j = 0; j + 1 < paths[i].size(); ++j)
      s.planned_length += distance(paths[i][j], paths[i][j + 1]);
    tally[i].last = vec(d->qpos + airframes[i].qpos);
  }
  std::set<std::pair<int, int>> touching, touching_now;  // (geom, geom) pairs in contact.
  result.log.reserve(static_cast<std::size_t>(
      std::min<long long>(max_steps / log_every + 2, 2000000 / std::max(1, n)) * n));

  // Measurements of every drone: statistics when `stats` is set, a row when `log` is.
  std::vector<Vec3> pos(n);
  NearestDrones nearest;
  auto measure = [&](bool stats, bool log) {
    const double t = d->time;
    for (int i = 0; i < n; ++i) pos[i] = vec(d->qpos + airframes[i].qpos);
    nearest.update(pos);
    for (int i = 0; i < n; ++i) {
      DroneSummary& s = sum.drones[i];
      Tally& ty = tally[i];
      const Vec3 p = pos[i];
      const ReferenceState& ref = references[i].state();
      const double tracking = distance(p, ref.position);
      const double cross = polyline_distance(p, paths[i]);
      int obstacle = -1;
      const double clearance = obstacle_clearance(p, drone_radius, scene.obstacles, &obstacle);
      const double ground = p.z - scene.lower.z - drone_radius;
      const double* q = d->qpos + airframes[i].qpos + 3;  // (w, x, y, z)
      const double cos_tilt =
          1 - 2 * (q[1] * q[1] + q[2] * q[2]) / (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
      auto degrees = [](double c) { return std::acos(std::clamp(c, -1.0, 1.0)) * 180 / M_PI; };
      const double separation = nearest.distance()[i];
      const int other = nearest.drone()[i];
      if (stats) {
        s.flown_length += distance(p, ty.last);
        ty.last = p;
        s.max_tracking = std::max(s.max_tracking, tracking);
        s.max_cross_track = std::max(s.max_cross_track, cross);
        ty.sum_tracking2 += tracking * tracking;
        ty.sum_cross2 += cross * cross;
        ++ty.samples;
        if (clearance < s.min_clearance) {
          s.min_clearance = clearance;
          s.min_clearance_time = t;
          s.min_clearance_position = p;
          s.min_clearance_obstacle = obstacle;
        }
        if (ground < s.min_ground_clearance) s.min_ground_clearance = ground, s.min_ground_clearance_time = t;
        if (cos_tilt < ty.min_cos_tilt)
          ty.min_cos_tilt = cos_tilt, s.max_tilt_deg = degrees(cos_tilt), s.max_tilt_time = t;
        if (s.flip_time < 0 && cos_tilt < cos_tilt_limit) s.flip_time = t;
        if (s.corridor_exit_time < 0 && cross > fs.corridor)
          s.corridor_exit_time = t, s.corridor_exit_distance = cross;
        bool inside = true;
        for (int a = 0; a < 3; ++a) inside &= p[a] >= lim.space_lower[a] && p[a] <= lim.space_upper[a];
        if (s.space_exit_time < 0 && !inside) s.space_exit_time = t, s.space_exit_position = p;
        if (separation < s.min_separation) {
          s.min_separation = separation;
          s.min_separation_time = t;
          s.min_separation_drone = other;
        }
        const double to_goal = distance(p, scene.drones[i].goal);
        ty.closest_goal = std::min(ty.closest_goal, to_goal);
        if (!s.reached_goal && to_goal <= fs.goal_tolerance) {
          s.reached_goal = true;
          s.arrival_time = t;
        }
      }
      if (log) {
        LogRow row;
        row.time = t;
        row.drone = i;
        row.position = p;
        row.velocity = vec(d->qvel + airframes[i].qvel);
        row.reference = ref.position;
        row.tracking_error = tracking;
        row.cross_track = cross;
        row.clearance = clearance;
        row.separation = separation;
        row.nearest_drone = other;
        row.ground_clearance = ground;
        row.tilt_deg = degrees(cos_tilt);
        result.log.push_back(row);
      }
    }
  };

  // Contacts MuJoCo reported in this step: a pair counts once per episode of touching.
  auto record_contacts = [&]() {
    touching_now.clear();
    for (int c = 0; c < d->ncon; ++c) {
      int g1 = d->contact[c].geom1, g2 = d->contact[c].geom2;
      if (g1 > g2) std::swap(g1, g2);
      touching_now.insert({g1, g2});
    }
    for (const auto& pair : touching_now) {
      if (touching.count(pair)) continue;
      GeomRole a = roles[pair.first], b = roles[pair.second];
      if (a.kind != GeomRole::kDrone) std::swap(a, b);
      if (a.kind != GeomRole::kDrone) continue;
      ContactEvent ev{d->time, a.index, ""};
      DroneSummary& da = sum.drones[a.index];
      auto first = [&](double& when) {
        if (when < 0) when = d->time;
      };
      if (b.kind == GeomRole::kDrone) {
        ++sum.contacts.drone_drone;
        ++da.contacts.drone_drone;
        ++sum.drones[b.index].contacts.drone_drone;
        first(da.first_drone_contact);
        first(sum.drones[b.index].first_drone_contact);
        ev.other = "drone" + std::to_string(b.index);
      } else if (b.kind == GeomRole::kObstacle) {
        ++sum.contacts.drone_obstacle;
        ++da.contacts.drone_obstacle;
        first(da.first_obstacle_contact);
        ev.other = "obstacle" + std::to_string(b.index);
      } else if (b.kind == GeomRole::kGround) {
        ++sum.contacts.drone_ground;
        ++da.contacts.drone_ground;
        first(da.first_ground_contact);
        ev.other = "ground";
      } else {
        continue;
      }
      if (sum.contact_events.size() < 100) sum.contact_events.push_back(ev);
    }
    std::swap(touching, touching_now);
  };

  // A MuJoCo warning or a non-finite drone state: the flight stops here. t is the simulated time
  // of the step (s): on a bad-qacc warning MuJoCo resets mjData, so d->time no longer says it.
  auto check_state = [&](double t) -> bool {
    static const std::pair<int, const char*> kChecked[] = {
        {mjWARN_BADQACC, "bad qacc"}, {mjWARN_BADQPOS, "bad qpos"}, {mjWARN_BADQVEL, "bad qvel"},
        {mjWARN_BADCTRL, "bad ctrl"}};
    for (const auto& [w, what] : kChecked) {
      if (d->warning[w].number == 0) continue;
      const int info = d->warning[w].lastinfo;  // dof, qpos or actuator index.
      int drone = -1;
      for (int i = 0; i < n; ++i) {
        const int lo = w == mjWARN_BADQPOS ? airframes[i].qpos
                       : w == mjWARN_BADCTRL ? airframes[i].actuator[0] : airframes[i].qvel;
        const int width = w == mjWARN_BADQPOS ? 7 : w == mjWARN_BADCTRL ? 4 : 6;
        if (info >= lo && info < lo + width) drone = i;
      }
      result.error = fmt("flight stopped at t = %.3f s: MuJoCo warning '", t) + what +
                     "' on drone " + (drone >= 0 ? std::to_string(drone) : "?") +
                     (g_warning_text.empty() ? "" : " (" + g_warning_text + ")");
      return false;
    }
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < 7; ++k)
        if (!std::isfinite(d->qpos[airframes[i].qpos + k])) {
          result.error = fmt("flight stopped at t = %.3f s: non-finite state of drone ", t) +
                         std::to_string(i);
          return false;
        }
    return true;
  };

  // 5 - The loop: control, step, check, measure; frames for the recorder.
  const WarningCapture capture;
  mj_forward(m, d);
  measure(true, true);
  if (frames) options.on_frame(m, d, d->time);
  double next_frame = options.frame_interval;
  const auto wall_start = std::chrono::steady_clock::now();
  long long step = 0;
  bool logged_last = true;
  while (step < max_steps) {
    for (int i = 0; i < n; ++i) {
      const BodyState body = body_state(d, airframes[i]);
      // The reference governor: a drone far behind (or off) its reference slows the reference,
      // and farther stops it, so a drone held back by wind or drag is waited for instead of
      // cutting corners to catch up. Below governor_slow (every nominal flight measured) it
      // changes nothing.
      const ReferenceState& ref = references[i].state();
      const double lag = (body.position - Eigen::Vector3d(ref.position.x, ref.position.y,
                                                          ref.position.z)).norm();
      const double k = std::clamp((governor_stop - lag) / (governor_stop - governor_slow), 0.0, 1.0);
      pace[i] = k;
      ReferenceState governed = ref;
      governed.velocity = k * ref.velocity;
      governed.acceleration = (k * k) * ref.acceleration;
      const Eigen::Vector4d u =
          track(body, gravity, airframes[i], gains[i], governed, dt, tracker_states[i]);
      if (options.actuated) {
        for (int r = 0; r < 4; ++r) d->ctrl[airframes[i].actuator[r]] = u[r];
      } else {
        apply_wrench(d, airframes[i], body, u, drag_used);
      }
    }
    mj_step(m, d);
    ++step;
    if (options.on_progress && step % 2000 == 0) options.on_progress(d->time, max_time);
    if (!check_state(step * dt)) break;
    for (int i = 0; i < n; ++i) references[i].advance(pace[i] * dt);
    record_contacts();
    logged_last = step % log_every == 0;
    measure(true, logged_last);
    if (frames && d->time >= next_frame - 1e-9) {
      options.on_frame(m, d, d->time);
      next_frame += options.frame_interval;
    }
    // Done when every drone's reference has stopped and the drone rests within tolerance.
    bool settled = true;
    for (int i = 0; i < n && settled; ++i)
      settled = references[i].state().done &&
                distance(pos[i], scene.drones[i].goal) <= fs.goal_tolerance &&
                norm(vec(d->qvel + airframes[i].qvel)) < 0.5;
    if (settled) break;
  }
  const auto wall_end = std::chrono::steady_clock::now();
  if (!logged_last && result.error.empty()) measure(false, true);  // The final state is a row.
  const bool stopped = !result.error.empty();
  if (frames && !stopped) options.on_frame(m, d, d->time);

  // 6 - Totals and the verdict (after a stop, the time of the last good step).
  result.sim_time = sum.sim_time = stopped ? (step - 1) * dt : d->time;
  result.steps = step;
  result.wall_seconds = sum.wall_seconds =
      std::chrono::duration<double>(wall_end - wall_start).count();
  sum.error = result.error;
  for (int i = 0; i < n; ++i) {
    DroneSummary& s = sum.drones[i];
    const Tally& ty = tally[i];
    s.rms_tracking = std::sqrt(ty.sum_tracking2 / std::max(1LL, ty.samples));
    s.rms_cross_track = std::sqrt(ty.sum_cross2 / std::max(1LL, ty.samples));
    s.closest_goal_distance = ty.closest_goal;
    const std::string who = "drone " + std::to_string(i);
    std::vector<std::string>& why = sum.reasons;
    if (s.contacts.drone_obstacle > 0)
      why.push_back(who + fmt(" touched an obstacle at t = %.2f s", s.first_obstacle_contact) +
                    " (" + std::to_string(s.contacts.drone_obstacle) + " contact episode(s))");
    if (s.contacts.drone_ground > 0)
      why.push_back(who + fmt(" touched the ground at t = %.2f s", s.first_ground_contact) + " (" +
                    std::to_string(s.contacts.drone_ground) + " contact episode(s))");
    if (s.contacts.drone_drone > 0)
      why.push_back(who + fmt(" touched another drone at t = %.2f s", s.first_drone_contact) +
                    " (" + std::to_string(s.contacts.drone_drone) + " contact episode(s))");
    if (s.min_clearance < 0)
      why.push_back(who + fmt(" clearance %.2f m < 0 at t = %.2f s", s.min_clearance,
                              s.min_clearance_time) +
                    " (obstacle " + std::to_string(s.min_clearance_obstacle) + ")");
    if (s.min_ground_clearance < 0)
      why.push_back(who + fmt(" ground clearance %.2f m < 0 at t = %.2f s",
                              s.min_ground_clearance, s.min_ground_clearance_time));
    if (s.flip_time >= 0)
      why.push_back(who + fmt(" tilted beyond %.0f degrees at t = %.2f s (at most %.1f degrees)",
                              fs.tilt_limit_deg, s.flip_time, s.max_tilt_deg));
    if (s.corridor_exit_time >= 0)
      why.push_back(who + fmt(" left its %.2f m corridor at t = %.2f s", fs.corridor,
                              s.corridor_exit_time) +
                    fmt(" (cross-track %.2f m, at most %.2f m)", s.corridor_exit_distance,
                        s.max_cross_track));
    if (s.space_exit_time >= 0)
      why.push_back(who + fmt(" left the flying space at t = %.2f s", s.space_exit_time) +
                    fmt(" at (%.1f, %.1f, ", s.space_exit_position.x, s.space_exit_position.y) +
                    fmt("%.1f) m", s.space_exit_position.z));
    if (s.min_separation_drone > i && s.min_separation < 2 * drone_radius)
      why.push_back(who + " and drone " + std::to_string(s.min_separation_drone) +
                    fmt(" came %.2f m apart (< %.2f m, two drone radii) at t = %.2f s",
                        s.min_separation, 2 * drone_radius, s.min_separation_time));
    if (!s.reached_goal)
      why.push_back(who + fmt(" did not reach its goal by t = %.1f s (closest %.2f m, tolerance ",
                              sum.sim_time, ty.closest_goal) +
                    fmt("%.2f m)", fs.goal_tolerance));
  }
  if (!result.error.empty()) sum.reasons.insert(sum.reasons.begin(), result.error);
  sum.pass = sum.reasons.empty();
  return result;
}

}  // namespace swarmsim
