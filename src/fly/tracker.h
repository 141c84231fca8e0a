// The cascade tracker of one drone (after Lee, Leok, McClamroch, "Geometric tracking control of a
// quadrotor UAV on SE(3)", CDC 2010):
//   position PD with velocity and acceleration feed-forward, plus a bounded integral trim for
//   steady forces (drag, attitude bias) -> desired thrust vector
//   -> desired attitude (thrust axis along it, yaw held at 0) -> attitude cascade, tilt first:
//   a rate set-point from the tilt (capped) and the yaw left after it (capped on its own), then a
//   rate loop -> body torques; the collective never below a quarter of the weight while armed
//   -> 4-rotor mixer: the collective is never raised above what was asked, and is
//   lowered when that keeps the roll and pitch torque; roll and pitch are scaled down together
//   (the torque keeps its direction) only when nothing else fits; yaw gets what is left.
// Gains from bandwidths: the position loop's three poles all at -w_p, (s + w_p)^3, so
// k_d = 3 w_p (1/s), k_p = 3 w_p^2 (1/s^2), k_i = w_p^3 (1/s^3); the attitude loop critically
// damped at w_a: rate gain k_w = 2 J w_a (N m s/rad) and attitude gain w_a / 2 (1/s), whose
// linear law is the PD on SO(3) with k_R = J w_a^2 (N m/rad), for roll and pitch, and at w_a / 5
// for yaw (the rotors' drag moments give yaw little authority). docs/flight.md derives the
// rate cap, overshoot and tilt bounds.
#pragma once

#include <cmath>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <mujoco/mujoco.h>

#include "plan/reference.h"
#include "scene/scene.h"

namespace swarmsim {

// The airframe as the tracker knows it: the body from the model flown, the rotors from the
// template models/quadrotor.xml (the model flown applies their wrench itself and has no
// actuators; scene.xml and the legacy model have them).
struct Airframe {
  int body = -1;               // Body id of "drone<i>".
  int qpos = 0, qvel = 0;      // Addresses of its free joint in qpos / qvel.
  int actuator[4] = {-1, -1, -1, -1};  // Ids of "drone<i>_thrust<r>", -1 when the model has none.
  double mass = 0;             // (kg)
  Eigen::Vector3d inertia;     // Principal moments about the centre of mass (kg m^2).
  double thrust_min = 0, thrust_max = 0;  // Per rotor (N).
  Eigen::Matrix4d mix;         // [total thrust; torque x, y, z] = mix * rotor thrusts.
  Eigen::Matrix4d unmix;       // Its inverse.
};

// Reads drone index i's airframe (body drone_name(i), "drone<i + 1>"; with i < 0 the template's
// own "drone"). Throws
// std::runtime_error when the model lacks a part.
Airframe read_airframe(const mjModel* m, int drone);

// The template models/quadrotor.xml compiled (once, on first use; thread-safe).
const mjModel* quadrotor_template_model();

struct TrackerGains {
  double kp = 0, kd = 0, ki = 0;  // Position loop (1/s^2, 1/s, 1/s^3).
  // Bound on k_i times the integral (m/s^2): above the 5.65 m/s^2 of drag at 15 m/s cruise
  // (docs/flight.md), with room for wind.
  double max_integral_accel = 8;
  // Attitude: a cascade, rate set-point w_sp = attitude_p * error (tilt first, then yaw), each
  // capped, then the rate loop tau = kw (w_sp - w) + w x J w. Its linear law is the PD
  // tau = kr e - kw w with kr = kw * attitude_p (N m/rad, N m s/rad, 1/s).
  Eigen::Vector3d kr, kw, attitude_p;
  double max_tilt_rate = 220 * M_PI / 180;  // Cap of the roll and pitch rate set-point (rad/s):
                                            // [flight] max_tilt_rate_deg.
  double max_yaw_rate = 200 * M_PI / 180;   // Cap of the yaw rate set-point (rad/s).
  // Least collective while armed, as a part of the weight: a drone turned away from the force
  // asked (the force's projection on its axis small or negative) keeps rotor torque to turn back.
  double min_collective = 0.25;
  double max_tilt = 0.9;        // Largest commanded tilt of the thrust axis (rad), ~52 deg.
  double tan_max_tilt = std::tan(0.9);
  double max_position_error = 20;  // Position error used is clipped to this (m).
  double max_velocity_error = 20;  // Velocity error used is clipped to this (m/s).
};

// Gains from the settings' bandwidths. With a rotor lag of time constant motor_time_constant
// (s) the attitude bandwidth is lowered to keep the margins of tracker_margins (docs/
// disturbance.md), and the position bandwidth to at most a fifth of it.
TrackerGains tracker_gains(const Airframe& airframe, const FlightSettings& settings,
                           double motor_time_constant = 0);

// Stability margins of the tracker's loops, from their linearised frequency responses at hover:
// the attitude loop J s^2 against k_R + k_w s through the rotor lag 1 / (tau s + 1) and the
// half-step delay e^{-s dt/2} of a command held over a step; the position loop
// (k_i + k_p s + k_d s^2) / s^3 through the closed attitude loop.
struct LoopMargins {
  double phase_margin_deg = 0;  // 180 + phase at the gain crossover (degrees).
  double gain_margin_db = 0;    // -20 log10 |L| at the phase crossover (dB); +inf when none.
  double crossover = 0;         // Gain crossover frequency (rad/s).
};
struct TrackerMargins {
  LoopMargins attitude, position;
  double attitude_bandwidth = 0, position_bandwidth = 0;  // As used (rad/s).
};
TrackerMargins tracker_margins(double attitude_bandwidth, double position_bandwidth,
                               double motor_time_constant, double dt);

// What the tracker remembers between updates.
struct TrackerState {
  Eigen::Vector3d integral = Eigen::Vector3d::Zero();  // Integral of the position error (m s).
  bool saturated = false;  // The last command was limited (tilt, thrust floor or rotors): the
                           // integral holds still while it is (no wind-up).
};

// A drone's state, read once a step from its free joint.
struct BodyState {
  Eigen::Vector3d position, velocity;  // Centre of mass, world frame (m, m/s).
  Eigen::Vector3d omega;               // Angular velocity, body frame (rad/s).
  Eigen::Matrix3d R;                   // Body -> world rotation.
};
BodyState body_state(const mjData* d, const Airframe& airframe);

// The attitude rate set-point (rad/s, body frame) that turns body rotation R towards body z axis
// b3d and then body x axis b1d (unit, b1d orthogonal to b3d): the tilt (the shortest rotation of
// the body z axis onto b3d, of any size up to upside down) times attitude_p, capped at
// max_tilt_rate as a whole; the yaw left once tilted times attitude_p.z(), capped at
// max_yaw_rate.
Eigen::Vector3d attitude_rate_setpoint(const Eigen::Matrix3d& R, const Eigen::Vector3d& b3d,
                                       const Eigen::Vector3d& b1d, const TrackerGains& gains);

// The drone's four rotor thrusts (N, each within [thrust_min, thrust_max]) for the reference; dt
// is the time since the last update (s), gravity the acceleration of gravity (m/s^2, > 0).
// Finite for every finite state and reference.
Eigen::Vector4d track(const BodyState& body, double gravity, const Airframe& airframe,
                      const TrackerGains& gains, const ReferenceState& reference, double dt,
                      TrackerState& state);

// How the mixer met its limits.
struct MixReport {
  double attitude_scale = 1;  // Part of the roll and pitch torque kept, in [0, 1].
  double yaw_scale = 1;       // Part of the yaw torque kept, in [0, 1].
  bool collective_limited = false;  // The collective was moved into the range that fits.
  double collective_raised = 0;     // By the bounded airmode (N).
  bool saturated() const { return attitude_scale < 1 || yaw_scale < 1 || collective_limited; }
};

// Rotor thrusts (N) in [thrust_min, thrust_max] for total thrust f (N) and body torque tau
// (N m): the largest part s of the roll and pitch torque for which a collective no larger than f
// fits (all of it when possible), the largest such collective, then the largest part of the yaw
// torque that fits. Unasked thrust is never added (it would climb the drone: docs/flight.md).
// With max_raise > 0 (N), a collective f too low for the whole roll and pitch torque is first
// raised towards the lowest that gives it, by at most max_raise (a bounded "airmode").
Eigen::Vector4d mix_rotors(const Airframe& airframe, double f, const Eigen::Vector3d& tau,
                           MixReport* report = nullptr, double max_raise = 0);

// Body-frame force along z (N) and torque (N m) of rotor thrusts u: the mix of the airframe.
Eigen::Vector4d rotor_wrench(const Airframe& airframe, const Eigen::Vector4d& u);

}  // namespace swarmsim
