#include "fly/flight_control.h"

#include <algorithm>
#include <cmath>

namespace swarmsim {
namespace {

Eigen::Vector3d eig(Vec3 v) { return {v.x, v.y, v.z}; }

// The reference governor: a drone far behind (or off) its reference slows the reference, and
// farther stops it, so a drone held back by wind or drag is waited for instead of cutting
// corners to catch up. Below governor_slow (every nominal flight measured) it changes nothing.
// It acts on what the drone knows of itself (the estimate). Returns the governed reference and
// in *pace the reference's pace: k in [0, 1] times catch_up (below; 1 but on a schedule).
ReferenceState governed_reference(const ReferenceState& ref, const BodyState& sensed,
                                  double corridor, double catch_up, double* pace) {
  const double lag = (sensed.position - eig(ref.position)).norm();  // (m)
  const double slow = std::max(0.25 * corridor, 1.0), stop = 2 * slow;
  // The catch-up only while the drone keeps within slow / 2 of its reference, fading to none at
  // slow, where the governor begins: a drone that cannot fly faster is not asked to.
  const double room = std::clamp((slow - lag) / (0.5 * slow), 0.0, 1.0);
  const double k = std::clamp((stop - lag) / (stop - slow), 0.0, 1.0) *
                   (1.0 + (catch_up - 1.0) * room);  // exactly k's first factor at catch_up 1
  *pace = k;
  ReferenceState governed = ref;
  governed.velocity = k * ref.velocity;
  governed.acceleration = (k * k) * ref.acceleration;
  return governed;
}

// On a schedule (deconfliction "time"), a reference the governor held back is behind the
// scheduled position, and at pace 1 it would stay behind for the rest of the flight (every gust
// adding to it). It catches up instead: pace 1 + gap / (v_cruise tau), at most kCatchUpMax, so
// each step closes at most dt / tau of the gap (it never passes the schedule) and the drone flies
// at most kCatchUpMax times the cruise speed meanwhile. 1 exactly when the reference is on the
// schedule (every flight the governor leaves alone).
constexpr double kCatchUpMax = 1.1;
constexpr double kCatchUpSeconds = 2.0;  // tau (s)
double catch_up_pace(const ReferenceState& schedule, const ReferenceState& reference,
                     double cruise_speed) {
  const double gap = distance(schedule.position, reference.position);
  if (!(gap > 0)) return 1.0;
  return std::min(kCatchUpMax, 1.0 + gap / (cruise_speed * kCatchUpSeconds));
}

// The drag on drone i in the coming step: its own in varying wind or air from altitude (updated
// to the wind at it and the air at height z, m), the shared one otherwise, none without drag.
const EllipsoidFluid* drag_of(const FlightInput& in, FlightDisturbance& fd, int i, Vec3 wind,
                              const Disturbances::Air& air) {
  if (fd.per_drone_drag) {
    EllipsoidFluid& f = fd.drags[i];
    f.wind[0] = wind.x, f.wind[1] = wind.y, f.wind[2] = wind.z;
    if (fd.model->air_from_altitude()) {
      f.density = air.density;
      f.viscosity = air.viscosity;
      prepare_ellipsoid_fluid(f);
    }
    return &f;
  }
  return in.settings.drag ? &fd.shared_drag : nullptr;
}

// Drone i's rotor thrusts u (N) into mjData: the per-rotor model's controls, or the motors
// (lag, scatter, air density) and the wrench with the drag at the wind (m/s) at it.
void apply_rotors(const FlightInput& in, FlightState& s, int i, const BodyState& truth, Vec3 wind,
                  const Eigen::Vector4d& u) {
  mjData* d = s.physics.data_of(i);
  const Airframe& a = s.drones.airframes[i];
  FlightDisturbance& fd = s.disturbance;
  Disturbances& dist = *fd.model;
  if (in.options.actuated) {
    for (int r = 0; r < 4; ++r) d->ctrl[a.actuator[r]] = u[r];
    return;
  }
  const Disturbances::Air air = dist.air(truth.position.z());
  const EllipsoidFluid* drag = drag_of(in, fd, i, wind, air);
  const Eigen::Vector4d thrust = dist.motors_ideal() ? u : dist.rotor_thrusts(i, u, air.density);
  apply_wrench(d, a, truth, thrust, drag);
}

}  // namespace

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

namespace {

// One drone's tracker step: the wind at it (advanced by one step), what its sensors tell, its
// governed reference and the tracker's rotor thrusts for it. Advances the drone's wind, pace
// and tracker state.
struct TrackerStep {
  BodyState truth, sensed;
  Vec3 wind;                  // (m/s)
  ReferenceState reference;   // As governed.
  Eigen::Vector4d rotors;     // (N)
};
TrackerStep tracker_step(const FlightInput& in, FlightState& s, int i) {
  const double dt = s.physics.dt, gravity = s.physics.gravity;
  FlightDrones& dr = s.drones;
  Disturbances& dist = *s.disturbance.model;
  const Airframe& a = dr.airframes[i];
  TrackerStep t;
  t.truth = body_state(s.physics.data_of(i), a);
  t.wind = dist.advance_wind(i, t.truth.position, t.truth.velocity, dt);
  t.sensed = dist.sensed(i, t.truth, s.disturbance.specific_force[i], gravity);
  const double catch_up = dr.schedules.empty() ? 1.0
                         : catch_up_pace(dr.schedule_state(i), dr.references[i].state(),
                                         in.settings.cruise_speed);
  t.reference = governed_reference(dr.references[i].state(), t.sensed, in.settings.corridor,
                                   catch_up, &dr.pace[i]);
  t.rotors = track(t.sensed, gravity, a, dr.gains[i], t.reference, dt, dr.tracker_states[i]);
  return t;
}

}  // namespace

// Reads physics, contacts.frozen, drones.references; writes drones (pace, tracker states),
// disturbance, d->qfrc_applied (or d->ctrl).
void control_drone(const FlightInput& in, FlightState& s, int i) {
  if (s.contacts.frozen[i]) return;  // hold_frozen() keeps it at rest with no force.
  const TrackerStep t = tracker_step(in, s, i);
  apply_rotors(in, s, i, t.truth, t.wind, t.rotors);
}

void control_drones(const FlightInput& in, FlightState& s) {
  for_drone_parts(s, in.drones, [&](int begin, int end) {
    for (int i = begin; i < end; ++i) control_drone(in, s, i);
  });
}

// Reads and writes what control_drones does; between the tracker and the motors, hands every
// drone's state, governed reference and tracker thrusts to options.external_control, and
// applies the rotor thrusts it leaves (clipped to the rotor's range, a non-finite one at its
// minimum).
void control_drones_external(const FlightInput& in, FlightState& s) {
  const int n = in.drones;
  ExternalControlStep& x = s.external.step;
  std::vector<Vec3>& winds = s.external.winds;
  x.time = s.physics.time();
  x.truth.resize(n), x.sensed.resize(n), x.reference.resize(n), x.rotors.resize(n), winds.resize(n);
  x.frozen.assign(n, 0);
  // 1 - What each drone knows and what the tracker would do.
  for (int i = 0; i < n; ++i) {
    x.frozen[i] = s.contacts.frozen[i];
    if (x.frozen[i]) continue;
    const TrackerStep t = tracker_step(in, s, i);
    x.truth[i] = t.truth, x.sensed[i] = t.sensed, winds[i] = t.wind;
    x.reference[i] = t.reference, x.rotors[i] = t.rotors;
  }
  // 2 - The controller's say, then its rotor thrusts applied.
  in.options.external_control(x);
  for (int i = 0; i < n; ++i) {
    if (x.frozen[i]) continue;
    const Airframe& a = s.drones.airframes[i];
    Eigen::Vector4d u = x.rotors[i];
    for (int r = 0; r < 4; ++r)
      u[r] = std::isfinite(u[r]) ? std::clamp(u[r], a.thrust_min, a.thrust_max) : a.thrust_min;
    apply_rotors(in, s, i, x.truth[i], winds[i], u);
  }
}

}  // namespace swarmsim
