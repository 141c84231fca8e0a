#include "fly/estimator.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace swarmsim {
namespace {

using Eigen::Matrix2d;
using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

// A zero GNSS noise in the gain computation: 1e-6 (m, m/s). The quantity itself then comes from
// the truth; this only keeps the innovation covariance invertible.
constexpr double kMeasurementFloor = 1e-6;

[[noreturn]] void bad(const std::string& field, const std::string& rule, double value) {
  std::ostringstream s;
  s << field << " must be " << rule << " (got " << value << ")";
  throw std::invalid_argument(s.str());
}

void check_noise(const char* field, double value) {
  if (!(value >= 0) || !std::isfinite(value))
    bad(std::string("SensorNoise.") + field, "finite and >= 0", value);
}

// Three standard normals, drawn in order (a constructor's arguments would be evaluated in an
// unspecified order).
Vector3d normal3(Rng& rng) {
  Vector3d n;
  n.x() = rng.normal();
  n.y() = rng.normal();
  n.z() = rng.normal();
  return n;
}

// Below this |phi|^2 (|phi| < 0.05 rad) the exponentials use their Taylor series to phi^6: the
// first term left out is below 1e-16 relative there, and no sin or cos is needed.
constexpr double kSeries = 2.5e-3;

// exp of the rotation vector phi (rad) as a unit quaternion: the rotation by |phi| about phi.
Quaterniond exp_quaternion(const Vector3d& phi) {
  const double a2 = phi.squaredNorm();
  double c, s;  // cos(|phi|/2), sin(|phi|/2)/|phi|
  if (a2 < kSeries) {
    c = 1 - a2 / 8 * (1 - a2 / 48 * (1 - a2 / 120));
    s = 0.5 * (1 - a2 / 24 * (1 - a2 / 80 * (1 - a2 / 168)));
  } else {
    const double a = std::sqrt(a2);
    c = std::cos(a / 2);
    s = std::sin(a / 2) / a;
  }
  return Quaterniond(c, s * phi.x(), s * phi.y(), s * phi.z());
}

// exp([phi]x) (Rodrigues): I + sin(a)/a [phi]x + (1 - cos(a))/a^2 (phi phi^T - a^2 I), a = |phi|.
Matrix3d exp_so3(const Vector3d& phi) {
  const double a2 = phi.squaredNorm();
  double s, c;  // sin(a)/a, (1 - cos(a))/a^2
  if (a2 < kSeries) {
    s = 1 - a2 / 6 * (1 - a2 / 20 * (1 - a2 / 42));
    c = 0.5 * (1 - a2 / 12 * (1 - a2 / 30 * (1 - a2 / 56)));
  } else {
    const double a = std::sqrt(a2);
    s = std::sin(a) / a;
    c = (1 - std::cos(a)) / a2;
  }
  Matrix3d E = c * (phi * phi.transpose());
  E.diagonal().array() += 1 - c * a2;
  E(0, 1) -= s * phi.z();
  E(1, 0) += s * phi.z();
  E(0, 2) += s * phi.y();
  E(2, 0) -= s * phi.y();
  E(1, 2) -= s * phi.x();
  E(2, 1) += s * phi.x();
  return E;
}

// X = A X A^T + W by doubling: X = sum_k A^k W A^kT (A stable, or W zero where A is not).
Matrix2d lyapunov(const Matrix2d& A, const Matrix2d& W) {
  Matrix2d X = W, Ak = A;
  for (int i = 0; i < 64; ++i) {
    const Matrix2d next = X + Ak * X * Ak.transpose();
    Ak = Ak * Ak;
    const bool done = (next - X).norm() <= 1e-15 * next.norm();
    X = next;
    if (done) break;
  }
  return X;
}

// Process noise of one GNSS interval of n steps of h, for a white acceleration of density q:
// sum_{j<n} F^j (q / h) G G^T F^jT with F^j G = h [(j + 1) h; 1].
Matrix2d interval_noise(double q, double h, double n) {
  const double s1 = n * (n + 1) / 2, s2 = n * (n + 1) * (2 * n + 1) / 6;
  Matrix2d Q;
  Q << h * h * s2, h * s1, h * s1, n;
  return q * h * Q;
}

// Mean over the interval's n steps j = 0..n-1 of the covariance j steps after an update with
// covariance P, for the acceleration density q: F^j P F^jT plus j steps of process noise.
Matrix2d interval_mean(const Matrix2d& P, double q, double h, double n) {
  const double t1 = n * (n - 1) / 2, t2 = (n - 1) * n * (2 * n - 1) / 6, t3 = t1 * t1;
  Matrix2d S;  // sum_j F^j P F^jT
  S(0, 0) = n * P(0, 0) + 2 * h * t1 * P(0, 1) + h * h * t2 * P(1, 1);
  S(0, 1) = S(1, 0) = n * P(0, 1) + h * t1 * P(1, 1);
  S(1, 1) = n * P(1, 1);
  Matrix2d W;  // sum_j of interval_noise(q, h, j) / (q h)
  W(0, 0) = h * h * (2 * t3 + 3 * t2 + t1) / 6;
  W(0, 1) = W(1, 0) = h * (t2 + t1) / 2;
  W(1, 1) = t1;
  return (S + q * h * W) / n;
}

// The steady-state prediction covariance X of the Kalman filter x+ = F x + w (cov Q), measured
// whole (H = I) with noise cov R: X = F X (I + R^-1 X)^-1 F^T + Q, by the structure-preserving
// doubling algorithm for the discrete Riccati equation (E. K.-W. Chu, H.-Y. Fan, W.-W. Lin et
// al., 2004-2005): A0 = F^T, G0 = R^-1, H0 = Q; W = I + G H; A <- A W^-1 A,
// G <- G + A W^-1 G A^T, H <- H + A^T H W^-1 A (all from the previous values); H converges
// quadratically to X (a slow filter, whose plain Riccati iteration would take 1e5 steps, needs
// ~20). Then a few plain iterations polish rounding.
Matrix2d prediction_riccati(const Matrix2d& F, const Matrix2d& Q, const Matrix2d& R) {
  const Matrix2d I = Matrix2d::Identity();
  Matrix2d A = F.transpose(), G = R.inverse(), H = Q;
  for (int i = 0; i < 100; ++i) {
    const Matrix2d Wi = (I + G * H).inverse();
    const Matrix2d next = H + A.transpose() * H * Wi * A;
    G = G + A * Wi * G * A.transpose();
    G = 0.5 * (G + G.transpose());
    A = A * Wi * A;
    const bool done = (next - H).norm() <= 1e-15 * next.norm();
    H = 0.5 * (next + next.transpose());
    if (done) break;
  }
  for (int i = 0; i < 3; ++i) {
    const Matrix2d K = H * (H + R).inverse();
    H = F * ((I - K) * H * (I - K).transpose() + K * R * K.transpose()) * F.transpose() + Q;
  }
  return H;
}

struct Gains {
  SteadyStateError steady;
  double ki = 0;
};

Gains compute_gains(const SensorNoise& z, double h, int interval, bool gyro, bool aid, bool gnss,
                    bool position_exact, bool velocity_exact) {
  Gains g;
  SteadyStateError& s = g.steady;
  // 1 - Attitude, each axis, linearised: x = [e, d], e the attitude error (estimate - truth),
  // d = b^ - b_g. One step: e' = e - h d + h (n_g + n_bg); e+ = (1 - k_P h) e' + k_P h n_att;
  // d+ = d - n_bg + k_I h e' - k_I h n_att.
  const double kp = StateEstimator::kAttitudeGain;
  g.ki = gyro ? StateEstimator::kBiasGain : 0;
  if (gyro || aid) {
    const double ki = g.ki, lam = 1 - kp * h;
    Matrix2d A;
    A << lam, -lam * h, ki * h, 1 - ki * h * h;
    Eigen::Matrix<double, 2, 3> B;  // Columns: n_g, n_bg, n_att.
    B << lam * h, lam * h, kp * h, ki * h * h, ki * h * h - 1, -ki * h;
    const Vector3d var(gyro ? z.rate * z.rate / h : 0,
                       gyro ? z.rate_bias_walk * z.rate_bias_walk * h : 0,
                       aid ? z.attitude * z.attitude : 0);
    const Matrix2d P = lyapunov(A, B * var.asDiagonal() * B.transpose());
    s.attitude = aid ? std::sqrt(P(0, 0)) : 0;  // A perfect aid: the estimate is the truth.
    s.rate_bias = gyro ? std::sqrt(P(1, 1)) : 0;
    s.omega = gyro ? std::sqrt(var[0] + P(1, 1)) : 0;
  }
  // 2 - Position and velocity, each axis.
  if (gnss) {
    const double n = interval;
    const double g0 = StateEstimator::kAllowanceGravity;
    const double q_tilt = 2 * (g0 * s.attitude) * (g0 * s.attitude) / kp;
    const double q_real = z.accel * z.accel + q_tilt;  // (m/s^2)^2/Hz
    const double q_model = q_real + StateEstimator::kAccelFloor * StateEstimator::kAccelFloor;
    Matrix2d F;
    F << 1, n * h, 0, 1;
    const Matrix2d Q = interval_noise(q_model, h, n);
    const double rp = std::max(z.position, kMeasurementFloor);
    const double rv = std::max(z.velocity, kMeasurementFloor);
    const Matrix2d R = Eigen::Vector2d(rp * rp, rv * rv).asDiagonal();
    const Matrix2d I = Matrix2d::Identity();
    const Matrix2d Pm = prediction_riccati(F, Q, R);  // Just before an update.
    const Matrix2d K = Pm * (Pm + R).inverse();
    const Matrix2d P = (I - K) * Pm * (I - K).transpose() + K * R * K.transpose();
    s.gnss_gain = K;
    s.model_covariance = P;
    // The error of this filter for the stated noise (no floor): right after an update, then
    // averaged over the interval.
    const Matrix2d Ra =
        Eigen::Vector2d(z.position * z.position, z.velocity * z.velocity).asDiagonal();
    const Matrix2d Qa = interval_noise(q_real, h, n);
    const Matrix2d Pa =
        lyapunov((I - K) * F, (I - K) * Qa * (I - K).transpose() + K * Ra * K.transpose());
    const Matrix2d mean = interval_mean(Pa, q_real, h, n);
    s.position = position_exact ? 0 : std::sqrt(std::max(0.0, mean(0, 0)));
    s.velocity = velocity_exact ? 0 : std::sqrt(std::max(0.0, mean(1, 1)));
  }
  return g;
}

}  // namespace

void SensorNoise::validate() const {
  check_noise("position", position);
  check_noise("velocity", velocity);
  check_noise("position_bias_walk", position_bias_walk);
  if (!(gnss_rate > 0)) bad("SensorNoise.gnss_rate", "> 0", gnss_rate);
  check_noise("accel", accel);
  check_noise("rate", rate);
  check_noise("rate_bias_walk", rate_bias_walk);
  check_noise("rate_bias_turn_on", rate_bias_turn_on);
  check_noise("attitude", attitude);
}

SensorNoise typical_sensors() {
  SensorNoise n;
  n.position = 1.5;
  n.velocity = 0.1;
  n.position_bias_walk = 0.01;
  n.gnss_rate = 10;
  n.accel = 0.003;
  n.rate = 0.003;
  n.rate_bias_walk = 1e-4;
  n.attitude = 0.01;
  return n;
}

SensorNoise consumer_grade_sensors() {
  SensorNoise n;
  n.position = 2;
  n.velocity = 0.2;
  n.position_bias_walk = 0.05;
  n.gnss_rate = 5;
  n.accel = 0.01;
  n.rate = 0.005;
  n.rate_bias_walk = 3e-4;
  n.rate_bias_turn_on = 0.01;
  n.attitude = 0.02;
  return n;
}

StateEstimator::StateEstimator(const SensorNoise& noise, double dt, std::uint64_t seed,
                               const BodyState& initial)
    : noise_(noise), dt_(dt), rng_(seed) {
  noise.validate();
  if (!(dt > 0) || !std::isfinite(dt)) bad("StateEstimator dt", "finite and > 0", dt);
  const double interval = std::round(1 / (noise.gnss_rate * dt));
  if (!(interval <= 1e9))
    bad("SensorNoise.gnss_rate", "high enough for at most 1e9 steps between GNSS samples",
        noise.gnss_rate);
  gnss_interval_ = std::max(1, static_cast<int>(interval));
  countdown_ = gnss_interval_;

  position_exact_ = noise.position == 0 && noise.position_bias_walk == 0;
  velocity_exact_ = noise.velocity == 0;
  gnss_ = !position_exact_ || !velocity_exact_;
  gyro_ = noise.rate > 0 || noise.rate_bias_walk > 0 || noise.rate_bias_turn_on > 0;
  aid_ = noise.attitude > 0;
  accel_ = noise.accel > 0;
  attitude_filter_ = gyro_ || aid_;
  sqrt_dt_ = std::sqrt(dt);
  rate_std_ = noise.rate / sqrt_dt_;
  accel_std_ = noise.accel / sqrt_dt_;
  bias_step_ = noise.position_bias_walk * std::sqrt(gnss_interval_ * dt);

  const Gains gains = compute_gains(noise, dt, gnss_interval_, gyro_, aid_, gnss_, position_exact_,
                                    velocity_exact_);
  steady_ = gains.steady;
  ki_ = gains.ki;

  if (noise.rate_bias_turn_on > 0) rate_bias_ = noise.rate_bias_turn_on * normal3(rng_);
  est_ = initial;
  truth_ = initial;
  q_hat_ = Quaterniond(initial.R).normalized();
  p_hat_ = initial.position;
  v_hat_ = initial.velocity;
}

const BodyState& StateEstimator::update(const BodyState& truth,
                                        const Vector3d& specific_force_world, double gravity) {
  ++steps_;
  truth_ = truth;
  // 1 - Attitude and rate.
  if (!attitude_filter_) {
    est_.R = truth.R;
    est_.omega = truth.omega;
  } else {
    Vector3d w_m = truth.omega;  // The gyro (rad/s, body).
    if (gyro_) {
      if (noise_.rate_bias_walk > 0)
        rate_bias_ += (noise_.rate_bias_walk * sqrt_dt_) * normal3(rng_);
      w_m += rate_bias_;
      if (rate_std_ > 0) w_m += rate_std_ * normal3(rng_);
    }
    q_hat_ = q_hat_ * exp_quaternion((w_m - rate_bias_hat_) * dt_);
    // R~ = R^T_hat R_m, R_m = R exp([n_att]x); th = vex of its skew part.
    Matrix3d M = q_hat_.toRotationMatrix().transpose() * truth.R;
    if (aid_) M = M * exp_so3(noise_.attitude * normal3(rng_));
    const Vector3d th(0.5 * (M(2, 1) - M(1, 2)), 0.5 * (M(0, 2) - M(2, 0)),
                      0.5 * (M(1, 0) - M(0, 1)));
    // exp of the small correction k_P th dt (|th| <= 1, so <= 0.015 rad for dt <= 10 ms): first
    // order, then normalised (the angle is off by a third of its cube, < 1.2e-6 rad).
    const Vector3d c = (0.5 * kAttitudeGain * dt_) * th;
    q_hat_ = q_hat_ * Quaterniond(1, c.x(), c.y(), c.z());
    q_hat_.normalize();
    rate_bias_hat_ -= (ki_ * dt_) * th;
    est_.R = aid_ ? q_hat_.toRotationMatrix() : truth.R;
    est_.omega = gyro_ ? Vector3d(w_m - rate_bias_hat_) : truth.omega;
  }
  // 2 - Position and velocity.
  if (!gnss_) {
    est_.position = truth.position;
    est_.velocity = truth.velocity;
  } else {
    Vector3d a;  // The measured acceleration, world frame (m/s^2).
    if (accel_)
      a = est_.R * (truth.R.transpose() * specific_force_world + accel_std_ * normal3(rng_));
    else if (aid_)
      a = est_.R * (truth.R.transpose() * specific_force_world);
    else
      a = specific_force_world;
    a.z() -= gravity;
    v_hat_ += a * dt_;
    p_hat_ += v_hat_ * dt_;
    if (--countdown_ == 0) {
      countdown_ = gnss_interval_;
      // The bias walk's N steps since the last sample at once: the same walk, seen only here.
      if (noise_.position_bias_walk > 0) position_bias_ += bias_step_ * normal3(rng_);
      Vector3d zp = truth.position + position_bias_, zv = truth.velocity;
      if (noise_.position > 0) zp += noise_.position * normal3(rng_);
      if (noise_.velocity > 0) zv += noise_.velocity * normal3(rng_);
      const Vector3d yp = zp - p_hat_, yv = zv - v_hat_;
      const Matrix2d& K = steady_.gnss_gain;
      p_hat_ += K(0, 0) * yp + K(0, 1) * yv;
      v_hat_ += K(1, 0) * yp + K(1, 1) * yv;
    }
    est_.position = position_exact_ ? truth.position : p_hat_;
    est_.velocity = velocity_exact_ ? truth.velocity : v_hat_;
  }
  return est_;
}

double StateEstimator::attitude_error() const {
  if (!aid_) return 0;  // The estimate is the truth.
  const Matrix3d M = truth_.R.transpose() * est_.R;
  const double s = 0.5 * Vector3d(M(2, 1) - M(1, 2), M(0, 2) - M(2, 0), M(1, 0) - M(0, 1)).norm();
  return std::atan2(s, 0.5 * (M.trace() - 1));
}

}  // namespace swarmsim
