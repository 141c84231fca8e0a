#include "fly/tracker.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>
#include <limits>
#include <stdexcept>
#include <string>

#include "model/mjcf.h"
#include "model/quadrotor_template.h"

namespace swarmsim {
namespace {

int id_of(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw std::runtime_error("model has no '" + name + "'");
  return id;
}

constexpr double kUnbounded = std::numeric_limits<double>::infinity();

// The mixer may raise a collective too low for the roll and pitch torque by up to this part of
// the weight (docs/flight.md, "Mixer").
constexpr double kAirmodeRaise = 0.3;

Eigen::Vector3d clipped(const Eigen::Vector3d& v, double limit) {
  const double n = v.norm();
  return n > limit ? Eigen::Vector3d(v * (limit / n)) : v;
}

}  // namespace

const mjModel* quadrotor_template_model() {
  static const ModelPtr model = compile_mjcf(quadrotor_template(), "quadrotor.xml");
  return model.get();
}

Airframe read_airframe(const mjModel* m, int drone) {
  const std::string name = drone < 0 ? "drone" : drone_name(drone);
  Airframe a;
  a.body = id_of(m, mjOBJ_BODY, name);
  const int joint = id_of(m, mjOBJ_JOINT, name + "_joint");
  a.qpos = m->jnt_qposadr[joint];
  a.qvel = m->jnt_dofadr[joint];
  a.mass = m->body_mass[a.body];
  a.inertia = Eigen::Vector3d(m->body_inertia + 3 * a.body);
  // Rotors: from the template (the same for every drone), and the model's own actuators when
  // it has them.
  const mjModel* t = quadrotor_template_model();
  const int tbody = id_of(t, mjOBJ_BODY, "drone");
  for (int r = 0; r < 4; ++r) {
    const std::string thrust = "_thrust" + std::to_string(r);
    a.actuator[r] = mj_name2id(m, mjOBJ_ACTUATOR, (name + thrust).c_str());
    const int act = id_of(t, mjOBJ_ACTUATOR, "drone" + thrust);
    const int site = t->actuator_trnid[2 * act];
    // Site position relative to the centre of mass, in the body frame (m).
    const double x = t->site_pos[3 * site] - t->body_ipos[3 * tbody];
    const double y = t->site_pos[3 * site + 1] - t->body_ipos[3 * tbody + 1];
    const double* gear = t->actuator_gear + 6 * act;  // Force along site z, torque about it.
    // Thrust f along body z at (x, y) gives torque (y f, -x f, 0); the yaw moment is gear[5] f.
    a.mix.col(r) << gear[2], y * gear[2], -x * gear[2], gear[5];
    a.thrust_min = t->actuator_ctrlrange[2 * act];
    a.thrust_max = t->actuator_ctrlrange[2 * act + 1];
  }
  a.unmix = a.mix.inverse();
  return a;
}

namespace {

using Complex = std::complex<double>;

// The attitude loop's open-loop response at s = jw (bandwidth wa, rotor lag tau, delay).
Complex attitude_loop(double w, double wa, double tau, double delay) {
  const Complex s(0, w);
  return wa * wa * (1.0 + 2.0 * s / wa) / (s * s) / (1.0 + tau * s) * std::exp(-s * delay);
}

// The position loop's open-loop response: PID of the (s + wp)^3 design through the closed
// attitude loop.
Complex position_loop(double w, double wp, double wa, double tau, double delay) {
  const Complex s(0, w);
  const Complex la = attitude_loop(w, wa, tau, delay);
  return (wp * wp * wp + 3 * wp * wp * s + 3 * wp * s * s) / (s * s * s) * (la / (1.0 + la));
}

// Margins of a loop from its response on a logarithmic sweep, refined by bisection: the phase
// margin at the highest gain crossover, the gain margin at the phase crossovers above it.
template <typename F>
LoopMargins margins(F loop) {
  constexpr int kPoints = 6000;
  constexpr double kLo = 1e-3, kHi = 1e4;  // (rad/s)
  std::vector<double> w(kPoints), gain(kPoints), phase(kPoints);
  for (int k = 0; k < kPoints; ++k) {
    w[k] = kLo * std::pow(kHi / kLo, k / (kPoints - 1.0));
    const Complex l = loop(w[k]);
    gain[k] = std::abs(l);
    phase[k] = std::arg(l);
    if (k > 0)  // Unwrap.
      while (phase[k] - phase[k - 1] > M_PI) phase[k] -= 2 * M_PI;
    if (k > 0)
      while (phase[k] - phase[k - 1] < -M_PI) phase[k] += 2 * M_PI;
  }
  auto refine = [&](int k, auto above) {  // Bisection on [w[k], w[k+1]] in log w.
    double a = std::log(w[k]), b = std::log(w[k + 1]);
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (a + b);
      (above(std::exp(mid)) ? a : b) = mid;
    }
    return std::exp(0.5 * (a + b));
  };
  LoopMargins out;
  out.gain_margin_db = std::numeric_limits<double>::infinity();
  int kc = -1;
  for (int k = 0; k + 1 < kPoints; ++k)
    if (gain[k] >= 1 && gain[k + 1] < 1) kc = k;
  if (kc < 0) return out;
  out.crossover = refine(kc, [&](double x) { return std::abs(loop(x)) >= 1; });
  // Phase at the crossover, continued from the unwrapped sweep.
  double ph = std::arg(loop(out.crossover));
  while (ph - phase[kc] > M_PI) ph -= 2 * M_PI;
  while (ph - phase[kc] < -M_PI) ph += 2 * M_PI;
  double pm = 180 + ph * 180 / M_PI;
  while (pm > 180) pm -= 360;
  while (pm <= -180) pm += 360;
  out.phase_margin_deg = pm;
  for (int k = kc; k + 1 < kPoints; ++k) {
    // A crossing of -180 degrees (mod 360) between k and k + 1.
    const double a = (phase[k] + M_PI) / (2 * M_PI), b = (phase[k + 1] + M_PI) / (2 * M_PI);
    if (std::floor(a) == std::floor(b)) continue;
    const double target = 2 * M_PI * std::max(std::floor(a), std::floor(b)) - M_PI;
    const double wx = refine(k, [&](double x) {
      double p = std::arg(loop(x));
      while (p - phase[k] > M_PI) p -= 2 * M_PI;
      while (p - phase[k] < -M_PI) p += 2 * M_PI;
      return (p - target) * (phase[k] - target) > 0;
    });
    out.gain_margin_db = std::min(out.gain_margin_db, -20 * std::log10(std::abs(loop(wx))));
  }
  return out;
}

// The margins the tracker keeps under rotor lag (docs/disturbance.md).
constexpr double kMinPhaseMarginDeg = 45, kMinGainMarginDb = 6;

bool attitude_margins_ok(double wa, double tau, double delay) {
  const LoopMargins m = margins([&](double w) { return attitude_loop(w, wa, tau, delay); });
  return m.phase_margin_deg >= kMinPhaseMarginDeg && m.gain_margin_db >= kMinGainMarginDb;
}

// The attitude bandwidth used: as asked when the margins hold there (always without lag), else
// the largest lower one that keeps them.
double attitude_bandwidth_used(double wa, double tau, double delay) {
  if (tau <= 0) return wa;
  // Remembered per thread for the last settings: every drone of a flight, and every flight of a
  // validation, asks the same.
  thread_local double last[4] = {-1, -1, -1, -1};
  if (last[0] == wa && last[1] == tau && last[2] == delay) return last[3];
  double used = wa;
  if (!attitude_margins_ok(wa, tau, delay)) {
    double ok = 0, bad = wa;
    for (int k = 0; k < 40; ++k) {
      const double mid = 0.5 * (ok + bad);
      (attitude_margins_ok(mid, tau, delay) ? ok : bad) = mid;
    }
    used = ok;
  }
  last[0] = wa, last[1] = tau, last[2] = delay, last[3] = used;
  return used;
}

}  // namespace

TrackerMargins tracker_margins(double attitude_bandwidth, double position_bandwidth,
                               double motor_time_constant, double dt) {
  TrackerMargins out;
  const double delay = dt / 2, tau = motor_time_constant;
  const double wa = attitude_bandwidth_used(attitude_bandwidth, tau, delay);
  const double wp = tau > 0 ? std::min(position_bandwidth, wa / 5) : position_bandwidth;
  out.attitude_bandwidth = wa;
  out.position_bandwidth = wp;
  out.attitude = margins([&](double w) { return attitude_loop(w, wa, tau, delay); });
  out.position = margins([&](double w) { return position_loop(w, wp, wa, tau, delay); });
  return out;
}

TrackerGains tracker_gains(const Airframe& a, const FlightSettings& s, double motor_time_constant) {
  TrackerGains g;
  double wp = s.position_bandwidth, wa = s.attitude_bandwidth;  // (rad/s)
  if (motor_time_constant > 0) {
    wa = attitude_bandwidth_used(wa, motor_time_constant, s.timestep / 2);
    wp = std::min(wp, wa / 5);
  }
  g.kp = 3 * wp * wp;
  g.kd = 3 * wp;
  g.ki = wp * wp * wp;
  g.tan_max_tilt = std::tan(g.max_tilt);
  g.kr = a.inertia * (wa * wa);
  g.kw = a.inertia * (2 * wa);
  // Yaw: the rotors' drag moments give little authority (0.0201 N m per N), so its loop is five
  // times slower than roll and pitch.
  const double wy = wa / 5;  // (rad/s)
  g.kr.z() = a.inertia.z() * wy * wy;
  g.kw.z() = a.inertia.z() * 2 * wy;
  // The cascade with the same linear law: rate loop kw = 2 J w, attitude P w / 2 (the closed
  // loop s^2 + 2 w s + w^2, critically damped at w).
  g.attitude_p = Eigen::Vector3d(wa / 2, wa / 2, wy / 2);
  g.max_tilt_rate = s.max_tilt_rate_deg * M_PI / 180;
  return g;
}

Eigen::Vector4d rotor_wrench(const Airframe& a, const Eigen::Vector4d& u) { return a.mix * u; }

Eigen::Vector4d mix_rotors(const Airframe& a, double f, const Eigen::Vector3d& tau,
                           MixReport* report, double max_raise) {
  MixReport rep;
  const double lo = a.thrust_min, hi = a.thrust_max;
  // Within the rotors' range (nearly always): the exact inverse, nothing scaled.
  const Eigen::Vector4d exact = a.unmix * Eigen::Vector4d(f, tau.x(), tau.y(), tau.z());
  if (exact.minCoeff() >= lo && exact.maxCoeff() <= hi) {
    if (report) *report = rep;
    return exact;
  }
  // Rotor thrusts are affine in each part: u = per_f f + s w + y per_yaw tau_z, with w the roll
  // and pitch part; every rotor lifts (per_f > 0).
  const Eigen::Vector4d per_f = a.unmix.col(0), per_yaw = a.unmix.col(3);
  const Eigen::Vector4d w = a.unmix.col(1) * tau.x() + a.unmix.col(2) * tau.y();
  // The collectives that fit roll and pitch scaled by s: [max_r (lo - s w_r) / per_f_r,
  // min_r (hi - s w_r) / per_f_r]; its width is concave in s and positive at s = 0.
  auto range = [&](double s, double& f_lo, double& f_hi) {
    f_lo = -kUnbounded, f_hi = kUnbounded;
    for (int r = 0; r < 4; ++r) {
      f_lo = std::max(f_lo, (lo - s * w[r]) / per_f[r]);
      f_hi = std::min(f_hi, (hi - s * w[r]) / per_f[r]);
    }
  };
  // The collective is never raised above what was asked (unasked thrust would climb the drone;
  // PX4's mixer without "airmode" does the same); it is lowered when that keeps the roll and
  // pitch torque. So: the largest s in [0, 1] for which min(f, f_hi(s)) >= f_lo(s) (concave in
  // s, true at s = 0), then the collective min(f, f_hi(s)).
  double f_lo, f_hi, s = 1;
  if (max_raise > 0) {
    // Bounded "airmode": a collective too low for the whole roll and pitch torque is raised
    // towards the lowest one that gives it, by at most max_raise.
    range(1, f_lo, f_hi);
    if (f < f_lo && f_lo <= f_hi) {
      const double raised = std::min(f_lo, f + max_raise);
      rep.collective_raised = raised - f;
      f = raised;
    }
  }
  range(0, f_lo, f_hi);  // The collectives the rotors can give at all.
  const double f_asked = std::clamp(f, f_lo, f_hi);
  auto fits = [&](double scale) {
    range(scale, f_lo, f_hi);
    return std::min(f_asked, f_hi) >= f_lo;
  };
  if (!fits(1)) {
    double s_ok = 0, s_bad = 1;
    for (int k = 0; k < 50; ++k) {
      const double mid = 0.5 * (s_ok + s_bad);
      (fits(mid) ? s_ok : s_bad) = mid;
    }
    s = s_ok;
    fits(s);
  }
  rep.attitude_scale = s;
  const double f_used = std::max(f_lo, std::min(f_asked, f_hi));
  rep.collective_limited = f_used != f;
  const Eigen::Vector4d base = per_f * f_used + s * w;
  // Yaw is the least urgent axis: the largest part y in [0, 1] of tau_z that leaves every rotor
  // in range.
  double y = 1;
  for (int r = 0; r < 4; ++r) {
    const double step = tau.z() * per_yaw[r];
    if (step > 0 && base[r] + step > hi) y = std::min(y, std::max(0.0, (hi - base[r]) / step));
    if (step < 0 && base[r] + step < lo) y = std::min(y, std::max(0.0, (lo - base[r]) / step));
  }
  rep.yaw_scale = y;
  if (report) *report = rep;
  // The clamp only removes rounding: every rotor is in range by construction.
  return (base + (y * tau.z()) * per_yaw).cwiseMax(lo).cwiseMin(hi);
}

BodyState body_state(const mjData* d, const Airframe& a) {
  BodyState b;
  b.position = Eigen::Map<const Eigen::Vector3d>(d->qpos + a.qpos);
  b.velocity = Eigen::Map<const Eigen::Vector3d>(d->qvel + a.qvel);
  b.omega = Eigen::Map<const Eigen::Vector3d>(d->qvel + a.qvel + 3);
  const double* q = d->qpos + a.qpos + 3;  // (w, x, y, z)
  b.R = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  return b;
}

Eigen::Vector3d attitude_rate_setpoint(const Eigen::Matrix3d& R, const Eigen::Vector3d& b3d,
                                       const Eigen::Vector3d& b1d, const TrackerGains& g) {
  // Tilt: the shortest rotation taking the body z axis to b3d (the reduced attitude), as a
  // rotation vector. Upside down exactly, any horizontal axis serves: the body x axis.
  const Eigen::Vector3d b3 = R.col(2);
  const double c = std::clamp(b3.dot(b3d), -1.0, 1.0);
  const double tilt = std::acos(c);  // (rad), in [0, pi]
  Eigen::Vector3d axis = b3.cross(b3d);
  const double sin_tilt = axis.norm();
  if (sin_tilt > 1e-9)
    axis /= sin_tilt;
  else
    axis = c < 0 ? Eigen::Vector3d(R.col(0)) : Eigen::Vector3d::Zero();
  // Yaw: what is left about b3d once tilted, the angle from the tilted body x axis to b1d.
  const Eigen::Vector3d b1 = Eigen::AngleAxisd(tilt, axis) * Eigen::Vector3d(R.col(0));
  const double yaw = std::atan2(b1.cross(b1d).dot(b3d), b1.dot(b1d));  // (rad)
  // Rate set-points: P on the tilt (its direction kept, its size capped), then yaw on the body
  // z axis, capped on its own. Roll and pitch share one gain, so the tilt axis is kept.
  const Eigen::Vector3d tilt_body = R.transpose() * (axis * tilt);  // (rad), z part ~0
  Eigen::Vector3d rates(g.attitude_p.x() * tilt_body.x(), g.attitude_p.y() * tilt_body.y(), 0);
  rates = clipped(rates, g.max_tilt_rate);
  rates.z() = std::clamp(g.attitude_p.z() * yaw, -g.max_yaw_rate, g.max_yaw_rate);
  return rates;
}

Eigen::Vector4d track(const BodyState& body, double gravity, const Airframe& a,
                      const TrackerGains& g, const ReferenceState& ref, double dt,
                      TrackerState& state) {
  const Eigen::Vector3d& p = body.position;
  const Eigen::Vector3d& v = body.velocity;
  const Eigen::Vector3d& omega = body.omega;
  const Eigen::Matrix3d& R = body.R;

  // 2 - Position PD with feed-forward: the acceleration wanted, gravity included (m/s^2).
  const Eigen::Vector3d e_p = clipped(p - Eigen::Vector3d(ref.position.x, ref.position.y, ref.position.z),
                                      g.max_position_error);
  const Eigen::Vector3d e_v = clipped(v - Eigen::Vector3d(ref.velocity.x, ref.velocity.y, ref.velocity.z),
                                      g.max_velocity_error);
  // Integral trim, held within its bound, and still while the command is limited (no wind-up).
  if (!state.saturated)
    state.integral = clipped(state.integral + e_p * dt, g.max_integral_accel / g.ki);
  Eigen::Vector3d acc = Eigen::Vector3d(ref.acceleration.x, ref.acceleration.y, ref.acceleration.z) -
                        g.kp * e_p - g.kd * e_v - g.ki * state.integral;
  acc.z() += gravity;

  // 3 - Thrust vector: keep it at least 0.5 g upward and within max_tilt of vertical, and
  // within what the four rotors can give.
  bool limited = acc.z() < 0.5 * gravity;
  acc.z() = std::max(acc.z(), 0.5 * gravity);
  const double horizontal = std::sqrt(acc.x() * acc.x() + acc.y() * acc.y());
  const double max_horizontal = acc.z() * g.tan_max_tilt;
  if (horizontal > max_horizontal) {
    acc.x() *= max_horizontal / horizontal;
    acc.y() *= max_horizontal / horizontal;
    limited = true;
  }
  // |force| >= 0.5 g m > 0, so its direction below is well defined.
  const double f_max = 4 * a.thrust_max;  // (N)
  limited |= a.mass * acc.norm() > f_max;
  const Eigen::Vector3d force = clipped(a.mass * acc, f_max);

  // 4 - Desired attitude: body z along the force, body x as near world x as it allows (b3 is
  // within max_tilt < 90 degrees of vertical, so never along world x).
  const Eigen::Vector3d b3d = force.normalized();
  const Eigen::Vector3d b2d = b3d.cross(Eigen::Vector3d::UnitX()).normalized();
  const Eigen::Vector3d b1d = b2d.cross(b3d);

  // 5 - Attitude rate set-point, tilt first, then the rate loop.
  const Eigen::Vector3d rates = attitude_rate_setpoint(R, b3d, b1d, g);
  const Eigen::Vector3d Jw = a.inertia.cwiseProduct(omega);
  const Eigen::Vector3d tau = g.kw.cwiseProduct(rates - omega) + omega.cross(Jw);

  // 6 - Thrust along the body axis as it is now, never below the armed floor (a drone turned
  // away from the force, even upside down, keeps the rotors' torque to turn back), then the
  // mixer.
  const double f = std::max(force.dot(R.col(2)), g.min_collective * a.mass * gravity);
  MixReport mix;
  const Eigen::Vector4d u = mix_rotors(a, f, tau, &mix, kAirmodeRaise * a.mass * gravity);
  state.saturated = limited || mix.attitude_scale < 1 || mix.collective_limited;
  return u;
}

}  // namespace swarmsim
