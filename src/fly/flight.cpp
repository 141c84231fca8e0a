#include "fly/flight.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <mutex>
#include <optional>
#include <utility>

#include "common/error.h"
#include "fly/atmosphere.h"
#include "fly/disturbance.h"
#include "fly/external_control.h"
#include "fly/fluid_drag.h"
#include "fly/metrics.h"
#include "fly/reference.h"
#include "fly/tracker.h"
#include "model/mjcf.h"
#include "plan/feasibility.h"

namespace swarmsim {
namespace {

// MuJoCo's last warning text in this thread while a flight runs (flights run in parallel in
// `validate`: the handler is installed once for the process and writes to the calling thread's
// own text; d->warning, which the flight checks, is per mjData anyway).
thread_local std::string g_warning_text;
void keep_warning(const char* msg) { g_warning_text = msg; }

void capture_warnings() {
  static std::once_flag once;
  std::call_once(once, [] { mju_user_warning = keep_warning; });
  g_warning_text.clear();
}

Vec3 vec(const double* v) { return {v[0], v[1], v[2]}; }

Eigen::Vector3d eig(Vec3 v) { return {v.x, v.y, v.z}; }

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

std::string fmt(const char* format, double a, double b = 0, double c = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, format, a, b, c);
  return buf;
}

}  // namespace

void check_thrust_at_height(const Scene& scene, double z, const char* where) {
  const DisturbanceSettings& ds = scene.disturbance;
  if (!ds.isa_density) return;
  const double altitude = ds.ground_altitude + z - scene.lower.z;
  if (altitude > 20000)
    throw InputError(scene.source, "disturbance.air_density",
                     std::string("\"isa\" covers altitudes up to 20000 m; ") + where +
                         fmt(" is at %.0f m", altitude));
  const mjModel* tm = quadrotor_template_model();
  const Airframe a = read_airframe(tm, -1);
  const double ratio = isa_atmosphere(altitude).density / kAirDensity;
  const double gravity = -tm->opt.gravity[2];
  const double need = a.mass * std::hypot(gravity, scene.flight.max_accel);  // (N)
  if (4 * a.thrust_max * ratio < need / 0.8)
    throw InputError(scene.source, "disturbance.air_density",
                     std::string("at ") + where +
                         fmt(" (%.0f m above sea level) the ISA density %.3f kg/m^3 leaves the "
                             "rotors ",
                             altitude, ratio * kAirDensity) +
                         fmt("%.1f N, less than the %.1f N the airframe needs there (weight and "
                             "max_accel, with 20 %% in hand)",
                             4 * a.thrust_max * ratio, need / 0.8));
}

void check_airframe_can_fly(const Scene& scene) {
  const FlightSettings& fs = scene.flight;
  const mjModel* tm = quadrotor_template_model();
  const Airframe a = read_airframe(tm, -1);
  const TrackerGains g = tracker_gains(a, fs);
  const double gravity = -tm->opt.gravity[2];  // (m/s^2)
  const EllipsoidFluid still = template_drag(fs, {});
  const double R[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, v[3] = {fs.cruise_speed, 0, 0}, w[3] = {0, 0, 0};
  double f[3], t[3];
  ellipsoid_fluid_wrench(still, R, v, w, f, t);
  const double drag_accel = std::fabs(f[0]) / a.mass;  // (m/s^2; 0 without drag)
  const double available = 0.8 * gravity * g.tan_max_tilt;
  double top = scene.lower.z;
  for (const Drone& d : scene.drones) top = std::max({top, d.start.z, d.goal.z});
  check_thrust_at_height(scene, top, "the highest start or goal");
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

namespace {

// One flight, in the steps it takes: check the input, set up the drones, the time limit and the
// summary, then control, step, check and measure until every drone has settled, then the
// verdict.
class Flight {
 public:
  Flight(const Scene& scene, const std::vector<Path>& paths, const FlightOptions& options)
      : scene_(scene), fs_(scene.flight), paths_(paths), options_(options),
        n_(static_cast<int>(scene.drones.size())) {}

  FlightResult run() {
    check_input();
    load_model();
    set_up_drones();
    set_time_limit();
    set_up_disturbances();
    set_up_summary();
    fly_loop();
    conclude();
    return std::move(result_);
  }

 private:
  // 1 - The paths must fit the scene, the settings the airframe.
  void check_input() const {
    if (static_cast<int>(paths_.size()) != n_)
      throw InputError(scene_.source, "drones", "the paths give " + std::to_string(paths_.size()) +
                                                    " drones, the scene has " + std::to_string(n_));
    for (int i = 0; i < n_; ++i) {
      if (paths_[i].empty())
        throw InputError(scene_.source, "drone " + std::to_string(number_of(i)) + " waypoints",
                         "needs at least one waypoint");
      for (const Vec3& w : paths_[i])
        if (!std::isfinite(w.x) || !std::isfinite(w.y) || !std::isfinite(w.z))
          throw InputError(scene_.source, "drone " + std::to_string(number_of(i)) + " waypoints",
                           "must be finite");
    }
    if (!(options_.log_interval > 0)) throw InputError("options", "log_interval", "must be > 0");
    check_airframe_can_fly(scene_);
    const DisturbanceSettings& ds = scene_.disturbance;
    if (options_.actuated && (ds.random() || ds.motor_time_constant > 0 || ds.isa_density))
      throw InputError(scene_.source, "disturbance",
                       "the per-rotor (actuated) model flies the mean wind only: turbulence, "
                       "gusts, motor lag, scatter, sensor noise and ISA air need the wrench model");
    if (options_.actuated && fs_.drag && !fs_.added_mass_moment)
      throw InputError(scene_.source, "flight.added_mass_moment",
                       "must be true for the per-rotor (actuated) model: MuJoCo's own drag always "
                       "applies the added-mass moment");
    if (ds.isa_density) check_thrust_at_altitude();
  }

  // With ISA air the rotors lose thrust with height: refuse paths whose highest point leaves
  // them less than the airframe needs there.
  void check_thrust_at_altitude() const {
    double top = scene_.lower.z;
    for (const Path& p : paths_)
      for (const Vec3& w : p) top = std::max(top, w.z);
    check_thrust_at_height(scene_, top, "the paths' highest point");
  }

  // 2 - The model flown and its data. scene.xml (result.mjcf) has every marker and the motors;
  // the model flown leaves out the plan's markers (same physics, faster) and, unless
  // `actuated`, the motors and MuJoCo's drag: the rotor and drag wrench are applied here, O(1)
  // a drone. A shared model (validate) is used as given, or copied when the drones' masses
  // are scattered.
  void load_model() {
    if (options_.keep_mjcf) result_.mjcf = scene_mjcf(scene_, paths_);
    if (!options_.model) {
      owned_model_ = compile_flight_model(scene_, paths_, options_.actuated);
      model_ = owned_model_.get();
    } else {
      model_ = options_.model;
    }
    // The flight's own copy: collision detection is switched per step (contact_guard), and
    // scattered masses are written into it.
    if (!owned_model_) {
      owned_model_.reset(mj_copyModel(nullptr, options_.model));
      model_ = owned_model_.get();
    }
    data_.reset(mj_makeData(model_));
    d_ = data_.get();
    dt_ = model_->opt.timestep;
    gravity_ = -model_->opt.gravity[2];
  }

  // 3 - Each drone's airframe as the tracker knows it, gains, reference, and collision role.
  void set_up_drones() {
    const mjModel* m = model_;
    roles_.resize(m->ngeom);
    const double tau = scene_.disturbance.motor_time_constant;
    for (int i = 0; i < n_; ++i) {
      airframes_.push_back(read_airframe(m, i));
      if (options_.actuated && airframes_.back().actuator[0] < 0)
        throw std::logic_error("the actuated model has no thrust actuators");
      gains_.push_back(tracker_gains(airframes_.back(), fs_, tau));
      references_.emplace_back(paths_[i], reference_limits(fs_));
      const int hull = mj_name2id(m, mjOBJ_GEOM, (drone_name(i) + "_hull").c_str());
      roles_[hull] = {GeomRole::kDrone, i};
      hull_geom_.push_back(hull);
    }
    tracker_states_.resize(n_);
    pace_.assign(n_, 1.0);
    contact_since_.assign(n_, -1.0);
    contact_steps_.assign(n_, 0);
    frozen_.assign(n_, false);
    frozen_qpos_.resize(n_);
    for (std::size_t k = 0; k < scene_.obstacles.size(); ++k)
      roles_[mj_name2id(m, mjOBJ_GEOM, obstacle_name(k).c_str())] = {
          GeomRole::kObstacle, static_cast<int>(k)};
    roles_[mj_name2id(m, mjOBJ_GEOM, "ground")] = {GeomRole::kGround, 0};
    // Bounding radius of the hull (m): clearance is measured from this sphere.
    drone_radius_ = m->geom_rbound[hull_geom_[0]];
  }

  // 4 - Time limit: the slowest reference, a quarter more for the governor to wait on a drone
  // held back, as much more as a headwind of the mean wind's speed slows it, plus a minute to
  // arrive and settle, unless given.
  void set_time_limit() {
    max_time_ = options_.max_time > 0 ? options_.max_time : fs_.max_time;
    if (!(max_time_ > 0)) {
      double longest = 0;
      for (const Reference& r : references_) longest = std::max(longest, r.duration(dt_));
      const double v = fs_.cruise_speed, w = norm(scene_.disturbance.wind);
      const double headwind = w > 0 ? v / std::max(v - w, 0.2 * v) : 1.0;
      max_time_ = 1.25 * longest * headwind + 60;
    }
    max_steps_ = static_cast<long long>(std::ceil(max_time_ / dt_ - 1e-9));
    log_every_ = std::max(1LL, std::llround(options_.log_interval / dt_));
  }

  // 5 - Disturbances from the scene's [disturbance] and the flight's seed; the drag of each
  // drone (one shared model in steady, constant air).
  void set_up_disturbances() {
    const DisturbanceSettings& ds = scene_.disturbance;
    seed_ = options_.disturbance_seed ? *options_.disturbance_seed : ds.seed;
    std::vector<BodyState> initial;
    for (int i = 0; i < n_; ++i) initial.push_back(body_state(d_, airframes_[i]));
    const Airframe& a = airframes_[0];
    disturbances_ = std::make_unique<Disturbances>(scene_, dt_, max_time_, seed_, initial,
                                                    a.mass * gravity_ / 4);
    if (ds.mass_scatter > 0)
      for (int i = 0; i < n_; ++i)
        owned_model_->body_mass[airframes_[i].body] =
            airframes_[i].mass * disturbances_->mass_factor(i);
    shared_drag_ = template_drag(fs_, ds.wind);
    per_drone_drag_ = fs_.drag && !options_.actuated &&
                      (disturbances_->varying_wind() || disturbances_->air_from_altitude());
    if (per_drone_drag_) drags_.assign(n_, shared_drag_);
    specific_force_.assign(n_, Eigen::Vector3d(0, 0, gravity_));
  }

  // 6 - Summary set-up: the verdict's limits and the certificate of the paths flown.
  void set_up_summary() {
    FlightSummary& sum = result_.summary;
    sum.scene = scene_.name;
    sum.goal_tolerance = fs_.goal_tolerance;
    sum.timestep = dt_;
    sum.control_interval = dt_;
    sum.drag = fs_.drag;
    sum.drone_radius = drone_radius_;
    sum.force_model = options_.actuated ? "actuators" : "wrench";
    sum.disturbed = scene_.disturbance.any();
    sum.disturbance_seed = seed_;
    sum.disturbance = describe(scene_.disturbance);
    VerdictLimits& lim = sum.limits;
    lim.corridor = fs_.corridor;
    lim.tilt_limit_deg = fs_.tilt_limit_deg;
    lim.space_lower = scene_.lower - Vec3{fs_.corridor, fs_.corridor, fs_.corridor};
    lim.space_upper = scene_.upper + Vec3{fs_.corridor, fs_.corridor, fs_.corridor};
    cos_tilt_limit_ = std::cos(fs_.tilt_limit_deg * M_PI / 180);
    const std::vector<DroneFeasibility> feasibility = check_feasibility(scene_, paths_);
    sum.certificate = certificate_rules(scene_);
    sum.all_certified = true;
    sum.drones.resize(n_);
    tally_.resize(n_);
    for (int i = 0; i < n_; ++i) {
      DroneSummary& s = sum.drones[i];
      s.min_clearance = s.min_separation = s.min_ground_clearance = kInfinity;
      s.certified = feasibility[i].certified;
      s.uncertified_because = feasibility[i].why;
      sum.all_certified &= s.certified;
      for (std::size_t j = 0; j + 1 < paths_[i].size(); ++j)
        s.planned_length += distance(paths_[i][j], paths_[i][j + 1]);
      tally_[i].last = vec(d_->qpos + airframes_[i].qpos);
      if (options_.profile_bins > 0) s.cross_track_profile.assign(options_.profile_bins, 0.0);
    }
    if (options_.keep_log)
      result_.log.reserve(static_cast<std::size_t>(
          std::min<long long>(max_steps_ / log_every_ + 2, 2000000 / std::max(1, n_)) * n_));
    pos_.resize(n_);
  }

  // 7 - Every drone's command for the coming step: wind at it, what its sensors tell the
  // tracker, the reference governor, the tracker, the motors, and the wrench.
  void control() {
    for (int i = 0; i < n_; ++i) {
      if (frozen_[i]) continue;  // hold() keeps it at rest with no force.
      const Airframe& a = airframes_[i];
      const BodyState truth = body_state(d_, a);
      const Vec3 wind = disturbances_->advance_wind(i, truth.position, truth.velocity, dt_);
      const BodyState& body = disturbances_->sensed(i, truth, specific_force_[i], gravity_);
      // The reference governor: a drone far behind (or off) its reference slows the reference,
      // and farther stops it, so a drone held back by wind or drag is waited for instead of
      // cutting corners to catch up. Below governor_slow (every nominal flight measured) it
      // changes nothing. It acts on what the drone knows of itself (the estimate).
      const ReferenceState& ref = references_[i].state();
      const double lag = (body.position - eig(ref.position)).norm();
      const double slow = std::max(0.25 * fs_.corridor, 1.0), stop = 2 * slow;
      const double k = std::clamp((stop - lag) / (stop - slow), 0.0, 1.0);
      pace_[i] = k;
      ReferenceState governed = ref;
      governed.velocity = k * ref.velocity;
      governed.acceleration = (k * k) * ref.acceleration;
      const Eigen::Vector4d u = track(body, gravity_, a, gains_[i], governed, dt_, tracker_states_[i]);
      if (options_.actuated) {
        for (int r = 0; r < 4; ++r) d_->ctrl[a.actuator[r]] = u[r];
        continue;
      }
      const Disturbances::Air air = disturbances_->air(truth.position.z());
      const EllipsoidFluid* drag = nullptr;
      if (per_drone_drag_) {
        EllipsoidFluid& f = drags_[i];
        f.wind[0] = wind.x, f.wind[1] = wind.y, f.wind[2] = wind.z;
        if (disturbances_->air_from_altitude()) {
          f.density = air.density;
          f.viscosity = air.viscosity;
          prepare_ellipsoid_fluid(f);
        }
        drag = &f;
      } else if (fs_.drag) {
        drag = &shared_drag_;
      }
      const Eigen::Vector4d thrust = disturbances_->motors_ideal()
                                         ? u
                                         : disturbances_->rotor_thrusts(i, u, air.density);
      apply_wrench(d_, a, truth, thrust, drag);
    }
  }

  // control() with an external controller (FlightOptions::external_control): the same wind,
  // sensors, governor and tracker for every drone first, then the controller's say on the rotor
  // thrusts, then the motors and the wrench of what it left.
  void control_external() {
    ExternalControlStep& x = external_;
    x.time = d_->time;
    x.truth.resize(n_), x.sensed.resize(n_), x.reference.resize(n_), x.rotors.resize(n_);
    x.frozen.assign(n_, 0);
    std::vector<Vec3>& winds = external_winds_;
    winds.resize(n_);
    for (int i = 0; i < n_; ++i) {
      x.frozen[i] = frozen_[i];
      if (frozen_[i]) continue;
      const Airframe& a = airframes_[i];
      x.truth[i] = body_state(d_, a);
      winds[i] = disturbances_->advance_wind(i, x.truth[i].position, x.truth[i].velocity, dt_);
      x.sensed[i] = disturbances_->sensed(i, x.truth[i], specific_force_[i], gravity_);
      const ReferenceState& ref = references_[i].state();
      const double lag = (x.sensed[i].position - eig(ref.position)).norm();
      const double slow = std::max(0.25 * fs_.corridor, 1.0), stop = 2 * slow;
      const double k = std::clamp((stop - lag) / (stop - slow), 0.0, 1.0);
      pace_[i] = k;
      ReferenceState governed = ref;
      governed.velocity = k * ref.velocity;
      governed.acceleration = (k * k) * ref.acceleration;
      x.reference[i] = governed;
      x.rotors[i] = track(x.sensed[i], gravity_, a, gains_[i], governed, dt_, tracker_states_[i]);
    }
    options_.external_control(x);
    for (int i = 0; i < n_; ++i) {
      if (frozen_[i]) continue;
      const Airframe& a = airframes_[i];
      Eigen::Vector4d u = x.rotors[i];
      for (int r = 0; r < 4; ++r)
        u[r] = std::isfinite(u[r]) ? std::clamp(u[r], a.thrust_min, a.thrust_max) : a.thrust_min;
      if (options_.actuated) {
        for (int r = 0; r < 4; ++r) d_->ctrl[a.actuator[r]] = u[r];
        continue;
      }
      const Disturbances::Air air = disturbances_->air(x.truth[i].position.z());
      const EllipsoidFluid* drag = nullptr;
      if (per_drone_drag_) {
        EllipsoidFluid& f = drags_[i];
        f.wind[0] = winds[i].x, f.wind[1] = winds[i].y, f.wind[2] = winds[i].z;
        if (disturbances_->air_from_altitude()) {
          f.density = air.density;
          f.viscosity = air.viscosity;
          prepare_ellipsoid_fluid(f);
        }
        drag = &f;
      } else if (fs_.drag) {
        drag = &shared_drag_;
      }
      const Eigen::Vector4d thrust = disturbances_->motors_ideal()
                                         ? u
                                         : disturbances_->rotor_thrusts(i, u, air.density);
      apply_wrench(d_, a, x.truth[i], thrust, drag);
    }
  }

  // Measurements of every drone: statistics when `stats` is set, a row when `log` is.
  void measure(bool stats, bool log) {
    const double t = d_->time;
    FlightSummary& sum = result_.summary;
    for (int i = 0; i < n_; ++i) pos_[i] = vec(d_->qpos + airframes_[i].qpos);
    nearest_.update(pos_);
    // Whether any hull could touch anything in the coming step: its bounding sphere within the
    // guard of an obstacle, the ground, or another drone's sphere. The guard covers the fastest
    // drone's travel in a step three times over, and 0.5 m more.
    double fastest = 0;
    for (int i = 0; i < n_; ++i) fastest = std::max(fastest, norm(vec(d_->qvel + airframes_[i].qvel)));
    const double guard = 0.5 + 3 * fastest * dt_;
    contact_possible_ = false;
    for (int i = 0; i < n_; ++i) {
      DroneSummary& s = sum.drones[i];
      Tally& ty = tally_[i];
      const Vec3 p = pos_[i];
      const ReferenceState& ref = references_[i].state();
      const double tracking = distance(p, ref.position);
      double along = 0;  // Arc length to the nearest point of the path (m), for the profile.
      const double cross = options_.profile_bins > 0 ? polyline_distance(p, paths_[i], &along)
                                                     : polyline_distance(p, paths_[i]);
      int obstacle = -1;
      const double clearance = obstacle_clearance(p, drone_radius_, scene_.obstacles, &obstacle);
      const double ground = p.z - scene_.lower.z - drone_radius_;
      const double cos_tilt = this->cos_tilt(i);
      auto degrees = [](double c) { return std::acos(std::clamp(c, -1.0, 1.0)) * 180 / M_PI; };
      const double separation = nearest_.distance()[i];
      const int other = nearest_.drone()[i];
      contact_possible_ |=
          clearance < guard || ground < guard || separation - 2 * drone_radius_ < 2 * guard;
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
        if (s.flip_time < 0 && cos_tilt < cos_tilt_limit_) s.flip_time = t;
        if (s.corridor_exit_time < 0 && cross > fs_.corridor)
          s.corridor_exit_time = t, s.corridor_exit_distance = cross;
        if (options_.profile_bins > 0) {
          const double part = along / std::max(s.planned_length, 1e-9);
          const int bin = std::clamp(static_cast<int>(part * options_.profile_bins), 0,
                                     options_.profile_bins - 1);
          s.cross_track_profile[bin] = std::max(s.cross_track_profile[bin], cross);
        }
        bool inside = true;
        for (int a = 0; a < 3; ++a)
          inside &= p[a] >= sum.limits.space_lower[a] && p[a] <= sum.limits.space_upper[a];
        if (s.space_exit_time < 0 && !inside) s.space_exit_time = t, s.space_exit_position = p;
        if (separation < s.min_separation) {
          s.min_separation = separation;
          s.min_separation_time = t;
          s.min_separation_drone = other;
        }
        const double to_goal = distance(p, scene_.drones[i].goal);
        ty.closest_goal = std::min(ty.closest_goal, to_goal);
        // Arrival counts once the reference has come to the goal (a path that loops back near
        // its start is not "arrived" at t = 0); the verdict also asks the drone to be there at
        // the end (conclude()).
        if (!s.reached_goal && to_goal <= fs_.goal_tolerance && ref.done) {
          s.reached_goal = true;
          s.arrival_time = t;
        }
      }
      if (log && options_.keep_log) {
        LogRow row;
        row.time = t;
        row.drone = i;
        row.position = p;
        row.velocity = vec(d_->qvel + airframes_[i].qvel);
        row.reference = ref.position;
        row.tracking_error = tracking;
        row.cross_track = cross;
        row.clearance = clearance;
        row.separation = separation;
        row.nearest_drone = other;
        row.ground_clearance = ground;
        row.tilt_deg = degrees(cos_tilt);
        row.wind = disturbances_->wind(i);
        row.estimate_error = disturbances_->position_estimate_error(i);
        result_.log.push_back(row);
      }
    }
  }

  // Contacts MuJoCo reported in this step: a pair counts once per episode of touching.
  void record_contacts() {
    FlightSummary& sum = result_.summary;
    touching_now_.clear();
    for (int c = 0; c < d_->ncon; ++c) {
      int g1 = d_->contact[c].geom1, g2 = d_->contact[c].geom2;
      if (g1 > g2) std::swap(g1, g2);
      touching_now_.insert({g1, g2});
    }
    for (const auto& pair : touching_now_) {
      if (touching_.count(pair)) continue;
      GeomRole a = roles_[pair.first], b = roles_[pair.second];
      if (a.kind != GeomRole::kDrone) std::swap(a, b);
      if (a.kind != GeomRole::kDrone) continue;
      ContactEvent ev{d_->time, a.index, ""};
      DroneSummary& da = sum.drones[a.index];
      auto first = [&](double& when) {
        if (when < 0) when = d_->time;
      };
      if (b.kind == GeomRole::kDrone) {
        ++sum.contacts.drone_drone;
        ++da.contacts.drone_drone;
        ++sum.drones[b.index].contacts.drone_drone;
        DroneSummary& db = sum.drones[b.index];
        if (da.first_drone_contact < 0) da.first_contact_drone = b.index;
        if (db.first_drone_contact < 0) db.first_contact_drone = a.index;
        first(da.first_drone_contact);
        first(db.first_drone_contact);
        ev.other = drone_name(b.index);
      } else if (b.kind == GeomRole::kObstacle) {
        ++sum.contacts.drone_obstacle;
        ++da.contacts.drone_obstacle;
        if (da.first_obstacle_contact < 0) da.first_contact_obstacle = b.index;
        first(da.first_obstacle_contact);
        ev.other = obstacle_name(b.index);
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
    std::swap(touching_, touching_now_);
  }

  // A MuJoCo warning or a non-finite drone state: the flight stops here. t is the simulated time
  // of the step (s): on a bad-qacc warning MuJoCo resets mjData, so d->time no longer says it.
  bool check_state(double t) {
    static const std::pair<int, const char*> kChecked[] = {
        {mjWARN_BADQACC, "bad qacc"}, {mjWARN_BADQPOS, "bad qpos"}, {mjWARN_BADQVEL, "bad qvel"},
        {mjWARN_BADCTRL, "bad ctrl"}};
    for (const auto& [w, what] : kChecked) {
      if (d_->warning[w].number == 0) continue;
      const int info = d_->warning[w].lastinfo;  // dof, qpos or actuator index.
      int drone = -1;
      for (int i = 0; i < n_; ++i) {
        const int lo = w == mjWARN_BADQPOS ? airframes_[i].qpos
                       : w == mjWARN_BADCTRL ? airframes_[i].actuator[0] : airframes_[i].qvel;
        const int width = w == mjWARN_BADQPOS ? 7 : w == mjWARN_BADCTRL ? 4 : 6;
        if (info >= lo && info < lo + width) drone = i;
      }
      result_.error = fmt("flight stopped at t = %.3f s: MuJoCo warning '", t) + what +
                      "' on drone " + (drone >= 0 ? std::to_string(number_of(drone)) : "?") +
                      (g_warning_text.empty() ? "" : " (" + g_warning_text + ")");
      return false;
    }
    for (int i = 0; i < n_; ++i)
      for (int k = 0; k < 7; ++k)
        if (!std::isfinite(d_->qpos[airframes_[i].qpos + k])) {
          result_.error = fmt("flight stopped at t = %.3f s: non-finite state of drone ", t) +
                          std::to_string(number_of(i));
          return false;
        }
    return true;
  }

  // A drone has crashed when it has touched the ground or an obstacle without a break for
  // kCrashSeconds, and at least kCrashSteps steps (to tell a crash from a touch). It has failed
  // the verdict already (a contact), and from then on it is frozen where it is: disarmed, its
  // hull taken out of the collisions, its state held. A wreck wedged against an obstacle with
  // its rotors pushing once made MuJoCo diverge, stopping every other drone's flight with it,
  // and wrecks cost contact solving to the time limit. The frozen drone still counts for the
  // other drones' separation rule, and its logs go on at the place it came to rest.
  // A drone that has touched the ground or an obstacle and is then upside down (tilted beyond
  // 90 degrees) has crashed too, whether or not it is still touching: a wreck bouncing along an
  // obstacle, upside down between touches, never touched for 1 s on end and once made MuJoCo
  // diverge after 28 s of it (docs/flight.md).
  static constexpr double kCrashSeconds = 1;
  static constexpr int kCrashSteps = 20;
  void update_crashes() {
    for (int i = 0; i < n_; ++i) {
      if (frozen_[i]) continue;
      const DroneSummary& s = result_.summary.drones[i];
      if ((s.first_obstacle_contact >= 0 || s.first_ground_contact >= 0) && cos_tilt(i) < 0) {
        freeze(i);
        continue;
      }
      bool touching = false;
      for (const auto& pair : touching_) {
        GeomRole a = roles_[pair.first], b = roles_[pair.second];
        if (a.kind != GeomRole::kDrone || a.index != i) std::swap(a, b);
        touching |= a.kind == GeomRole::kDrone && a.index == i &&
                    (b.kind == GeomRole::kGround || b.kind == GeomRole::kObstacle);
      }
      if (!touching) {
        contact_since_[i] = -1, contact_steps_[i] = 0;
        continue;
      }
      if (contact_since_[i] < 0) contact_since_[i] = d_->time;
      ++contact_steps_[i];
      if (d_->time - contact_since_[i] >= kCrashSeconds - 1e-9 && contact_steps_[i] >= kCrashSteps)
        freeze(i);
    }
  }
  // Cosine of drone i's tilt, the angle of its body z axis from the vertical.
  double cos_tilt(int i) const {
    const double* q = d_->qpos + airframes_[i].qpos + 3;  // (w, x, y, z)
    return 1 - 2 * (q[1] * q[1] + q[2] * q[2]) / (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  }
  void freeze(int i) {
    frozen_[i] = true;
    result_.summary.drones[i].crash_time = d_->time;
    const Airframe& a = airframes_[i];
    std::copy(d_->qpos + a.qpos, d_->qpos + a.qpos + 7, frozen_qpos_[i].begin());
    owned_model_->geom_contype[hull_geom_[i]] = 0;
    owned_model_->geom_conaffinity[hull_geom_[i]] = 0;
    hold(i);
  }
  // Puts a frozen drone back where it froze, at rest, with no force on it.
  void hold(int i) {
    const Airframe& a = airframes_[i];
    std::copy(frozen_qpos_[i].begin(), frozen_qpos_[i].end(), d_->qpos + a.qpos);
    std::fill(d_->qvel + a.qvel, d_->qvel + a.qvel + 6, 0.0);
    std::fill(d_->qfrc_applied + a.qvel, d_->qfrc_applied + a.qvel + 6, 0.0);
    if (a.actuator[0] >= 0)
      for (int r = 0; r < 4; ++r) d_->ctrl[a.actuator[r]] = 0;
  }

  // Done when every drone's reference has stopped and the drone rests within tolerance, or has
  // crashed (then nothing can change any more).
  bool settled() {
    bool all_home = true;
    for (int i = 0; i < n_; ++i) {
      const bool home = references_[i].state().done &&
                        distance(pos_[i], scene_.drones[i].goal) <= fs_.goal_tolerance &&
                        norm(vec(d_->qvel + airframes_[i].qvel)) < 0.5;
      all_home &= home;
      if (!home && !frozen_[i]) return false;
    }
    result_.summary.ended = all_home ? "settled" : "every drone not at its goal has crashed";
    return true;
  }

  // 8 - The loop: control, step, check, measure; frames for the recorder.
  void fly_loop() {
    const bool frames = options_.frame_interval > 0 && static_cast<bool>(options_.on_frame);
    capture_warnings();
    mj_forward(model_, d_);
    measure(true, true);
    if (frames) options_.on_frame(model_, d_, d_->time);
    double next_frame = options_.frame_interval;
    const auto wall_start = std::chrono::steady_clock::now();
    long long step = 0;
    bool logged_last = true;
    while (step < max_steps_) {
      if (options_.cancel && options_.cancel->load(std::memory_order_relaxed)) {
        result_.error = fmt("flight cancelled at t = %.3f s", d_->time);
        break;
      }
      if (options_.external_control) control_external();
      else control();
      // Collision detection only where a contact can happen: with every hull's bounding sphere
      // clear by more than a step's travel, MuJoCo's collision stage would find nothing, and
      // skipping it (a third of a step) changes no number.
      if (contact_possible_ || !options_.gate_collisions)
        owned_model_->opt.disableflags &= ~mjDSBL_CONTACT;
      else owned_model_->opt.disableflags |= mjDSBL_CONTACT;
      mj_step(model_, d_);
      ++step;
      for (int i = 0; i < n_; ++i)
        if (frozen_[i]) hold(i);
      // What each drone's accelerometer felt over the step: its acceleration less gravity
      // (the free joint's linear dofs are the centre of mass's, in the world frame), contacts
      // included.
      if (!disturbances_->sensors_ideal())
        for (int i = 0; i < n_; ++i) {
          const double* acc = d_->qacc + airframes_[i].qvel;
          specific_force_[i] = Eigen::Vector3d(acc[0], acc[1], acc[2] + gravity_);
        }
      if (options_.on_progress && step % 2000 == 0) options_.on_progress(d_->time, max_time_);
      if (!check_state(step * dt_)) break;
      for (int i = 0; i < n_; ++i) references_[i].advance(pace_[i] * dt_);
      record_contacts();
      update_crashes();
      logged_last = step % log_every_ == 0;
      measure(true, logged_last);
      if (frames && d_->time >= next_frame - 1e-9) {
        options_.on_frame(model_, d_, d_->time);
        next_frame += options_.frame_interval;
      }
      if (settled()) break;
    }
    const auto wall_end = std::chrono::steady_clock::now();
    if (!logged_last && result_.error.empty()) measure(false, true);  // The final state is a row.
    stopped_ = !result_.error.empty();
    if (stopped_) result_.summary.ended = "stopped (error)";
    else if (result_.summary.ended.empty()) result_.summary.ended = "time limit";
    if (frames && !stopped_) options_.on_frame(model_, d_, d_->time);
    steps_ = step;
    wall_seconds_ = std::chrono::duration<double>(wall_end - wall_start).count();
  }

  // 9 - Totals and the verdict (after a stop, the time of the last good step).
  void conclude() {
    FlightSummary& sum = result_.summary;
    result_.sim_time = sum.sim_time = stopped_ ? (steps_ - 1) * dt_ : d_->time;
    result_.steps = steps_;
    result_.wall_seconds = sum.wall_seconds = wall_seconds_;
    sum.error = result_.error;
    for (int i = 0; i < n_; ++i) {
      DroneSummary& s = sum.drones[i];
      const Tally& ty = tally_[i];
      s.rms_tracking = std::sqrt(ty.sum_tracking2 / std::max(1LL, ty.samples));
      s.rms_cross_track = std::sqrt(ty.sum_cross2 / std::max(1LL, ty.samples));
      s.closest_goal_distance = ty.closest_goal;
      s.final_goal_distance = distance(pos_[i], scene_.drones[i].goal);
      // Arrived, then left (blown or fallen away): not at the goal at the end.
      if (s.reached_goal && s.final_goal_distance > fs_.goal_tolerance) s.reached_goal = false;
      verdict_reasons(i, s, sum.reasons);
    }
    if (!result_.error.empty()) sum.reasons.insert(sum.reasons.begin(), result_.error);
    sum.pass = sum.reasons.empty();
  }

  // The verdict's reasons for drone index i (text, appended to `why`, drones and obstacles by
  // their numbers) and its failure codes.
  void verdict_reasons(int i, DroneSummary& s, std::vector<std::string>& why) const {
    const std::string who = "drone " + std::to_string(number_of(i));
    auto code = [&](const char* c) { s.failures.push_back(c); };
    if (s.contacts.drone_obstacle > 0)
      code("obstacle_contact"), why.push_back(who + " hit obstacle " + std::to_string(number_of(s.first_contact_obstacle)) +
                    fmt(" at t = %.2f s", s.first_obstacle_contact) +
                    " (" + std::to_string(s.contacts.drone_obstacle) + " contact episode(s))");
    if (s.contacts.drone_ground > 0)
      code("ground_contact"), why.push_back(who + fmt(" touched the ground at t = %.2f s", s.first_ground_contact) + " (" +
                    std::to_string(s.contacts.drone_ground) + " contact episode(s))");
    if (s.contacts.drone_drone > 0)
      code("drone_contact"), why.push_back(who + " touched drone " + std::to_string(number_of(s.first_contact_drone)) +
                    fmt(" at t = %.2f s", s.first_drone_contact) +
                    " (" + std::to_string(s.contacts.drone_drone) + " contact episode(s))");
    if (s.min_clearance < 0)
      code("clearance"), why.push_back(who + fmt(" clearance %.2f m < 0 at t = %.2f s", s.min_clearance,
                              s.min_clearance_time) +
                    " (obstacle " + std::to_string(number_of(s.min_clearance_obstacle)) + ")");
    if (s.min_ground_clearance < 0)
      code("ground_clearance"), why.push_back(who + fmt(" ground clearance %.2f m < 0 at t = %.2f s",
                              s.min_ground_clearance, s.min_ground_clearance_time));
    if (s.flip_time >= 0)
      code("tilt"), why.push_back(who + fmt(" tilted beyond %.0f degrees at t = %.2f s (at most %.1f degrees)",
                              fs_.tilt_limit_deg, s.flip_time, s.max_tilt_deg));
    if (s.corridor_exit_time >= 0)
      code("corridor"), why.push_back(who + fmt(" left its %.2f m corridor at t = %.2f s", fs_.corridor,
                              s.corridor_exit_time) +
                    fmt(" (cross-track %.2f m, at most %.2f m)", s.corridor_exit_distance,
                        s.max_cross_track));
    if (s.space_exit_time >= 0)
      code("space"), why.push_back(who + fmt(" left the flying space at t = %.2f s", s.space_exit_time) +
                    fmt(" at (%.1f, %.1f, ", s.space_exit_position.x, s.space_exit_position.y) +
                    fmt("%.1f) m", s.space_exit_position.z));
    if (s.min_separation < 2 * drone_radius_) code("separation");
    if (s.min_separation_drone > i && s.min_separation < 2 * drone_radius_)
      why.push_back(who + " and drone " + std::to_string(number_of(s.min_separation_drone)) +
                    fmt(" came %.2f m apart (< %.2f m, two drone radii) at t = %.2f s",
                        s.min_separation, 2 * drone_radius_, s.min_separation_time));
    if (!s.reached_goal)
      code("not_arrived"),
          why.push_back(who + fmt(" is not at its goal at the end, t = %.1f s (%.2f m from it, ",
                                  result_.summary.sim_time, s.final_goal_distance) +
                        fmt("closest %.2f m, tolerance %.2f m)", s.closest_goal_distance,
                            fs_.goal_tolerance));
  }

  const Scene& scene_;
  const FlightSettings& fs_;
  const std::vector<Path>& paths_;
  const FlightOptions& options_;
  const int n_;
  FlightResult result_;

  ModelPtr owned_model_;
  const mjModel* model_ = nullptr;
  DataPtr data_;
  mjData* d_ = nullptr;
  double dt_ = 0, gravity_ = 0;  // (s, m/s^2)

  std::vector<Airframe> airframes_;
  std::vector<TrackerGains> gains_;
  std::vector<Reference> references_;
  std::vector<TrackerState> tracker_states_;
  std::vector<double> pace_;  // Reference time per simulated time, in [0, 1].
  std::vector<int> hull_geom_;         // Each drone's hull geom id.
  std::vector<double> contact_since_;  // Start of a drone's unbroken ground or obstacle contact (s), or -1.
  std::vector<int> contact_steps_;     // Its length in steps.
  std::vector<bool> frozen_;           // Crashed and frozen (update_crashes).
  std::vector<std::array<double, 7>> frozen_qpos_;
  std::vector<GeomRole> roles_;
  double drone_radius_ = 0;

  double max_time_ = 0;
  long long max_steps_ = 0, log_every_ = 1, steps_ = 0;
  double wall_seconds_ = 0;
  bool stopped_ = false;

  std::uint64_t seed_ = 0;
  std::unique_ptr<Disturbances> disturbances_;
  EllipsoidFluid shared_drag_;
  bool per_drone_drag_ = false;
  std::vector<EllipsoidFluid> drags_;
  std::vector<Eigen::Vector3d> specific_force_;  // Of the last step (m/s^2, world).

  double cos_tilt_limit_ = -1;
  std::vector<Tally> tally_;
  std::vector<Vec3> pos_;
  bool contact_possible_ = true;  // Some hull may touch something in the coming step.
  NearestDrones nearest_;
  std::set<std::pair<int, int>> touching_, touching_now_;  // (geom, geom) pairs in contact.
  ExternalControlStep external_;       // control_external()'s step, reused.
  std::vector<Vec3> external_winds_;   // Its winds at the drones.
};

}  // namespace

ModelPtr compile_flight_model(const Scene& scene, const std::vector<Path>& paths, bool actuated) {
  return compile_mjcf(
      scene_mjcf(scene, paths, actuated ? MjcfKind::kFlownActuated : MjcfKind::kFlown));
}

FlightResult fly(const Scene& scene, const std::vector<Path>& paths, const FlightOptions& options) {
  return Flight(scene, paths, options).run();
}

std::string describe(const DisturbanceSettings& d) {
  std::string out;
  auto add = [&](const std::string& part) { out += (out.empty() ? "" : ", ") + part; };
  if (norm(d.wind) > 0)
    add(fmt("mean wind (%.3g, %.3g, ", d.wind.x, d.wind.y) + fmt("%.3g) m/s", d.wind.z));
  if (d.turbulence_w20 > 0)
    add((d.turbulence == "w20" ? std::string("Dryden turbulence") : d.turbulence + " Dryden turbulence") +
        fmt(" (W20 %.3g m/s)", d.turbulence_w20));
  if (d.gust.amplitude > 0)
    add(fmt("1-cosine gusts of %.3g m/s over %.3g m", d.gust.amplitude, d.gust.length) +
        (d.gust.rate > 0 ? fmt(" at %.3g per s", d.gust.rate)
                         : " at " + std::to_string(d.gust.times.size()) + " time(s)"));
  if (d.motor_time_constant > 0) add(fmt("motor lag %.3g s", d.motor_time_constant));
  if (d.thrust_scatter > 0) add(fmt("thrust scatter %.3g", d.thrust_scatter));
  if (d.mass_scatter > 0) add(fmt("mass scatter %.3g", d.mass_scatter));
  if (d.sensor_noise.any()) add("sensor noise");
  if (d.isa_density) add(fmt("ISA air from %.0f m", d.ground_altitude));
  return out.empty() ? "none" : out;
}

}  // namespace swarmsim
