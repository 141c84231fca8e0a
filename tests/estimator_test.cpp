// The sensor models and state estimator (fly/estimator.h): perfect sensors pass the truth bit for
// bit (all of them or one at a time); the Kalman gains and predicted errors against the
// documented model solved here step by step, and a hovering body's GNSS-only errors against that
// covariance; the attitude filter's aid-noise response worked out by hand and its gyro-bias
// estimate; a perfect IMU's prediction is the physics' Euler step; no bias on an accelerating,
// spinning body; stable gains for extreme noise; determinism; bad values.
#include "fly/estimator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

namespace swarmsim {
namespace {

using Eigen::Matrix2d;
using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kDt = 0.005;  // s
constexpr double kG = 9.81;    // m/s^2

BodyState at_rest() {
  BodyState b;
  b.position = Vector3d(1, -2, 3);
  b.velocity.setZero();
  b.omega.setZero();
  b.R.setIdentity();
  return b;
}

template <typename M>
bool same_bits(const M& a, const M& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

// A body moving and turning every step (semi-implicit Euler, as MuJoCo steps it), and its
// specific force.
struct Wobble {
  BodyState body = at_rest();
  Vector3d force = Vector3d(0, 0, kG);
  double t = 0;
  void step() {
    t += kDt;
    const Vector3d a(std::sin(t), 0.5 * std::cos(2 * t), 0.3 * std::sin(3 * t));
    force = a + Vector3d(0, 0, kG);
    body.velocity += a * kDt;
    body.position += body.velocity * kDt;
    body.omega = Vector3d(0.4 * std::cos(t), -0.7 * std::sin(1.3 * t), 0.2);
    body.R = body.R * Eigen::AngleAxisd(body.omega.norm() * kDt, body.omega.normalized())
                          .toRotationMatrix();
  }
};

TEST(Estimator, PerfectSensorsReturnTheTruthBitForBit) {
  const SensorNoise none;
  EXPECT_FALSE(none.any());
  Wobble w;
  StateEstimator e(none, kDt, 7, w.body);
  for (int k = 0; k < 4000; ++k) {
    w.step();
    const BodyState& est = e.update(w.body, w.force, kG);
    ASSERT_TRUE(same_bits(est.position, w.body.position)) << k;
    ASSERT_TRUE(same_bits(est.velocity, w.body.velocity)) << k;
    ASSERT_TRUE(same_bits(est.omega, w.body.omega)) << k;
    ASSERT_TRUE(same_bits(est.R, w.body.R)) << k;
  }
  EXPECT_EQ(e.position_error(), Vector3d::Zero());
  EXPECT_EQ(e.attitude_error(), 0);
}

// Each sensor whose noise is zero passes its quantity through.
TEST(Estimator, EachPerfectSensorPassesItsQuantity) {
  SensorNoise gnss;  // GNSS noise only: attitude and rate stay the truth.
  gnss.position = 1;
  gnss.velocity = 0.1;
  gnss.position_bias_walk = 0.01;
  SensorNoise imu;  // IMU and aid noise, perfect GNSS: position and velocity stay the truth.
  imu.accel = 0.01;
  imu.rate = 0.01;
  imu.rate_bias_walk = 1e-3;
  imu.rate_bias_turn_on = 0.01;
  imu.attitude = 0.02;
  SensorNoise gyro = imu;  // Perfect aid: the attitude is the truth, the rate is not.
  gyro.attitude = 0;
  SensorNoise velocity = gnss;  // Perfect GNSS position: the position is the truth.
  velocity.position = velocity.position_bias_walk = 0;
  for (const SensorNoise* z : {&gnss, &imu, &gyro, &velocity}) {
    Wobble w;
    StateEstimator e(*z, kDt, 11, w.body);
    bool p_differs = false, v_differs = false, r_differs = false, w_differs = false;
    for (int k = 0; k < 2000; ++k) {
      w.step();
      const BodyState& est = e.update(w.body, w.force, kG);
      p_differs |= !same_bits(est.position, w.body.position);
      v_differs |= !same_bits(est.velocity, w.body.velocity);
      r_differs |= !same_bits(est.R, w.body.R);
      w_differs |= !same_bits(est.omega, w.body.omega);
    }
    const bool position_noisy = z->position > 0 || z->position_bias_walk > 0;
    EXPECT_EQ(p_differs, position_noisy);
    EXPECT_EQ(v_differs, z->velocity > 0);
    EXPECT_EQ(r_differs, z->attitude > 0);
    EXPECT_EQ(w_differs, z->rate > 0);
  }
}

TEST(Estimator, GnssIntervalIsRoundedToWholeSteps) {
  const BodyState b = at_rest();
  SensorNoise z;
  z.position = 1;
  EXPECT_EQ(StateEstimator(z, 0.005, 1, b).gnss_interval(), 20);  // 10 Hz
  z.gnss_rate = 3;
  EXPECT_EQ(StateEstimator(z, 0.01, 1, b).gnss_interval(), 33);  // 33.3 steps
  z.gnss_rate = 1000;
  EXPECT_EQ(StateEstimator(z, 0.005, 1, b).gnss_interval(), 1);  // faster than the physics
}

// The header's filter model solved by brute force, step by step: per step F1 = [1 dt; 0 1] and
// noise (q / dt) G G^T with G = [dt^2; dt]; n steps, then the update with R = diag(rp^2, rv^2).
// The gain from the Riccati recursion with the model's density q_model, cycle after cycle; then
// the error covariance of that gain when the real density is q_real, P -> F1 P F1^T + noise each
// step and (I - K) P (I - K)^T + K R K^T at each sample, averaged over the n steps of a cycle.
struct Solved {
  Matrix2d gain;
  double sd_p = 0, sd_v = 0;  // (m, m/s)
};
Solved solve_by_hand(double q_model, double q_real, double rp, double rv, int n, double dt) {
  Matrix2d F1;
  F1 << 1, dt, 0, 1;
  const Eigen::Vector2d G(dt * dt, dt);
  const Matrix2d R = Eigen::Vector2d(rp * rp, rv * rv).asDiagonal(), I = Matrix2d::Identity();
  const int cycles = std::max(2000, 60000 / n);  // 300 s or more: ~20 time constants here.
  Matrix2d P = Matrix2d::Zero(), K = Matrix2d::Zero();
  for (int cycle = 0; cycle < cycles; ++cycle) {
    for (int j = 0; j < n; ++j) P = F1 * P * F1.transpose() + (q_model / dt) * G * G.transpose();
    K = P * (P + R).inverse();
    P = (I - K) * P;
  }
  Matrix2d E = Matrix2d::Zero(), mean = Matrix2d::Zero();
  for (int cycle = 0; cycle < cycles; ++cycle) {
    E = (I - K) * E * (I - K).transpose() + K * R * K.transpose();
    for (int j = 0; j < n; ++j) {
      if (cycle == cycles - 1) mean += E / n;
      E = F1 * E * F1.transpose() + (q_real / dt) * G * G.transpose();
    }
  }
  return {K, std::sqrt(mean(0, 0)), std::sqrt(mean(1, 1))};
}

// The gains and predicted errors against the brute force, with accelerometer noise (the tilt
// allowance is zero with a perfect aid, so q_real = accel^2, q_model = accel^2 + 1e-6).
TEST(Estimator, SteadyStateMatchesTheModelSolvedByHand) {
  for (const auto& [rate, dt] : {std::pair{10.0, 0.005}, std::pair{7.0, 0.01}, {200.0, 0.005}}) {
    SensorNoise z;
    z.position = 1.5;
    z.velocity = 0.1;
    z.accel = 0.02;
    z.gnss_rate = rate;
    const StateEstimator e(z, dt, 0, at_rest());
    const Solved h = solve_by_hand(4e-4 + 1e-6, 4e-4, 1.5, 0.1, e.gnss_interval(), dt);
    const SteadyStateError& s = e.steady_state();
    EXPECT_NEAR((s.gnss_gain - h.gain).norm() / h.gain.norm(), 0, 1e-9) << rate;
    EXPECT_NEAR(s.position, h.sd_p, 1e-8 * h.sd_p) << rate;
    EXPECT_NEAR(s.velocity, h.sd_v, 1e-8 * h.sd_v) << rate;
  }
}

// Hovering, GNSS 0.5 m / 0.1 m/s at 10 Hz, perfect IMU and attitude: the model's density is the
// floor q0 = (1e-3)^2 (m/s^2)^2/Hz alone, and the body's real process noise is zero (a = R f -
// g e_z = 0 exactly). The error's spread over many drones should be what the covariance of this
// filter, solved by hand, says.
TEST(Estimator, HoveringGnssFilterMatchesItsCovariance) {
  SensorNoise z;
  z.position = 0.5;
  z.velocity = 0.1;
  const Solved h = solve_by_hand(1e-6, 0, 0.5, 0.1, 20, kDt);
  const double sd_p = h.sd_p, sd_v = h.sd_v;
  const StateEstimator probe(z, kDt, 0, at_rest());
  EXPECT_NEAR((probe.steady_state().gnss_gain - h.gain).norm() / h.gain.norm(), 0, 1e-9);
  EXPECT_NEAR(probe.steady_state().position, sd_p, 1e-6 * sd_p);
  EXPECT_NEAR(probe.steady_state().velocity, sd_v, 1e-6 * sd_v);
  EXPECT_EQ(probe.steady_state().attitude, 0);

  // 24 drones for 200 s; the filter's time constant is ~17 s, so statistics from 50 s on.
  double sp = 0, sp2 = 0, sv = 0, sv2 = 0;
  long count = 0;
  const int steps = static_cast<int>(200 / kDt), skip = static_cast<int>(50 / kDt);
  for (int drone = 0; drone < 24; ++drone) {
    const BodyState b = at_rest();
    StateEstimator e(z, kDt, derive_seed(42, drone), b);
    for (int k = 0; k < steps; ++k) {
      e.update(b, Vector3d(0, 0, kG), kG);
      if (k < skip) continue;
      const Vector3d ep = e.position_error(), ev = e.velocity_error();
      sp += ep.sum(), sp2 += ep.squaredNorm(), sv += ev.sum(), sv2 += ev.squaredNorm();
      count += 3;
    }
  }
  const double rms_p = std::sqrt(sp2 / count), mean_p = sp / count;
  const double mean_v = sv / count, std_v = std::sqrt(sv2 / count - mean_v * mean_v);
  const double std_p = std::sqrt(sp2 / count - mean_p * mean_p);
  EXPECT_LT(rms_p, 0.5);  // Better than one raw GNSS fix.
  EXPECT_NEAR(std_p, sd_p, 0.15 * sd_p);
  EXPECT_NEAR(std_v, sd_v, 0.15 * sd_v);
  EXPECT_LT(std::abs(mean_v), 1e-3);  // 1 % of the raw velocity noise.
}

// A perfect gyro, aid noise only: each axis of the error is e+ = (1 - a) e + a n with
// a = k_P dt (the gyro path is exact), so its variance is attitude^2 a / (2 - a), and the angle
// of the error has mean square three times that.
TEST(Estimator, AidNoiseIsFilteredAsAFirstOrderLag) {
  SensorNoise z;
  z.attitude = 0.02;
  const double a = StateEstimator::kAttitudeGain * kDt;
  const double sd = z.attitude * std::sqrt(a / (2 - a));  // 1.09e-3 rad
  Wobble w;
  StateEstimator e(z, kDt, 5, w.body);
  EXPECT_NEAR(e.steady_state().attitude, sd, 1e-9);
  EXPECT_EQ(e.steady_state().omega, 0);
  double s2 = 0;
  long count = 0;
  for (int k = 0; k < 24000; ++k) {  // 120 s, from 10 s on (time constant 0.67 s)
    w.step();
    e.update(w.body, w.force, kG);
    if (k < 2000) continue;
    s2 += e.attitude_error() * e.attitude_error();
    ++count;
  }
  const double rms = std::sqrt(s2 / count / 3);
  EXPECT_NEAR(rms, sd, 0.1 * sd);
  EXPECT_LT(rms, z.attitude);  // Far better than the aid alone.
}

// A constant gyro bias of 2 deg/s, a turning body: the bias estimate settles with the filter's
// slow pole, 1 / (0.113 k_P) = 5.9 s, so to ~5e-5 of its start after 60 s, leaving the noise of
// the estimate (~8e-4 rad/s an axis, 4 % of |b| in norm); the attitude error peaks below
// |b| / k_P = 0.025 rad.
TEST(Estimator, ComplementaryFilterLearnsTheGyroBias) {
  SensorNoise z;
  z.rate = 0.003;
  z.attitude = 0.01;
  const Vector3d bias(0.02, -0.03, 0.01);  // rad/s, |b| = 0.037
  Wobble w;
  StateEstimator e(z, kDt, 9, w.body);
  e.set_rate_bias(bias);
  EXPECT_EQ(e.rate_bias(), bias);
  double worst = 0, late2 = 0;
  Vector3d late_bias = Vector3d::Zero();
  long late = 0;
  for (int k = 0; k < 12000; ++k) {  // 60 s
    w.step();
    e.update(w.body, w.force, kG);
    worst = std::max(worst, e.attitude_error());
    if (k >= 10000) {  // the last 10 s
      late2 += e.attitude_error() * e.attitude_error();
      late_bias += e.rate_bias_estimate();
      ++late;
    }
  }
  EXPECT_LT((e.rate_bias_estimate() - bias).norm(), 0.1 * bias.norm());
  EXPECT_LT((late_bias / late - bias).norm(), 0.1 * bias.norm());
  EXPECT_LT(worst, 3 * z.attitude);
  EXPECT_LT(std::sqrt(late2 / late), z.attitude);
  // The tracker's rate: the gyro less the bias estimate, so close to the truth.
  EXPECT_LT(e.omega_error().norm(), 6 * z.rate / std::sqrt(kDt) + 0.1 * bias.norm());
}

// Constant acceleration 2 m/s^2 along x, the body tilted along its specific force (2, 0, g) and
// spinning about its thrust axis at 0.3 rad/s, every sensor noisy: over 12 drones the mean error
// after 10 s is within 3 standard errors of zero (no bias).
TEST(Estimator, AcceleratingBodyIsTrackedWithoutBias) {
  SensorNoise z = typical_sensors();
  z.rate_bias_turn_on = 0.01;
  const Vector3d accel(2, 0, 0), force = accel + Vector3d(0, 0, kG);
  const Matrix3d tilt =
      Eigen::AngleAxisd(std::atan2(2, kG), Vector3d::UnitY()).toRotationMatrix();
  const int drones = 12, steps = static_cast<int>(40 / kDt), skip = static_cast<int>(10 / kDt);
  Vector3d sum_p = Vector3d::Zero(), sum2_p = Vector3d::Zero();
  Vector3d sum_v = Vector3d::Zero(), sum2_v = Vector3d::Zero();
  for (int drone = 0; drone < drones; ++drone) {
    BodyState b = at_rest();
    b.velocity = Vector3d(1, 0.5, 0);
    b.R = tilt;
    b.omega = Vector3d(0, 0, 0.3);
    StateEstimator e(z, kDt, derive_seed(3, drone), b);
    Vector3d mp = Vector3d::Zero(), mv = Vector3d::Zero();
    for (int k = 1; k <= steps; ++k) {
      b.velocity += accel * kDt;
      b.position += b.velocity * kDt;
      b.R = tilt * Eigen::AngleAxisd(0.3 * k * kDt, Vector3d::UnitZ()).toRotationMatrix();
      e.update(b, force, kG);
      if (k <= skip) continue;
      mp += e.position_error() / (steps - skip);
      mv += e.velocity_error() / (steps - skip);
    }
    EXPECT_LT(e.position_error().norm(), 2);
    sum_p += mp, sum2_p += mp.cwiseProduct(mp), sum_v += mv, sum2_v += mv.cwiseProduct(mv);
  }
  for (int axis = 0; axis < 3; ++axis) {
    for (const auto& [sum, sum2] : {std::pair{sum_p, sum2_p}, std::pair{sum_v, sum2_v}}) {
      const double mean = sum[axis] / drones;
      const double sd = std::sqrt((sum2[axis] - drones * mean * mean) / (drones - 1));
      EXPECT_LT(std::abs(mean), 3 * sd / std::sqrt(drones)) << "axis " << axis;
    }
  }
}

// The gain solver over noise from 1 mm to 100 m, 0.01 Hz to 1 kHz GNSS and 1 or 10 ms steps,
// with zero noises among them: every gain finite, every filter stable (the error map of one
// GNSS interval, (I - K) F_N, contracts), every predicted error finite.
TEST(Estimator, GainsAreFiniteAndStableForExtremeNoise) {
  const BodyState b = at_rest();
  int filters = 0;
  for (double p : {0.0, 1e-3, 1.0, 100.0})
    for (double v : {0.0, 1e-3, 0.1, 10.0})
      for (double walk : {0.0, 0.1})
        for (double rate : {0.01, 10.0, 1000.0})
          for (double dt : {0.001, 0.01})
            for (double accel : {0.0, 0.1}) {
              SensorNoise z;
              z.position = p, z.velocity = v, z.position_bias_walk = walk, z.gnss_rate = rate;
              z.accel = accel, z.attitude = 0.01, z.rate = 0.003;
              const StateEstimator e(z, dt, 1, b);
              const SteadyStateError& s = e.steady_state();
              const std::string what = "p " + std::to_string(p) + " v " + std::to_string(v) +
                                       " walk " + std::to_string(walk) + " rate " +
                                       std::to_string(rate) + " dt " + std::to_string(dt);
              ASSERT_TRUE(std::isfinite(s.position) && std::isfinite(s.velocity)) << what;
              ASSERT_TRUE(s.gnss_gain.allFinite()) << what;
              if (p == 0 && v == 0 && walk == 0) continue;  // Perfect GNSS: no filter.
              ++filters;
              Matrix2d F;
              F << 1, e.gnss_interval() * dt, 0, 1;
              const Matrix2d A = (Matrix2d::Identity() - s.gnss_gain) * F;
              // Both eigenvalues inside the unit circle: |det| < 1 and |tr| < 1 + det.
              EXPECT_LT(std::abs(A.determinant()), 1) << what;
              EXPECT_LT(std::abs(A.trace()), 1 + A.determinant()) << what;
            }
  EXPECT_EQ(filters, 4 * 4 * 2 * 3 * 2 * 2 - 1 * 3 * 2 * 2);
}

// A perfect IMU and attitude make the prediction the physics' own semi-implicit Euler step, so on
// an accelerating, turning body with GNSS noise of 1e-6 m and 1e-6 m/s the error stays at that
// level (a prediction off by a dt^2 / 2 a step would be ~1e-4 m off between samples).
TEST(Estimator, PerfectImuPredictsTheEulerStepExactly) {
  SensorNoise z;
  z.position = 1e-6;
  z.velocity = 1e-6;
  Wobble w;
  StateEstimator e(z, kDt, 2, w.body);
  double worst_p = 0, worst_v = 0;
  for (int k = 0; k < 4000; ++k) {
    w.step();
    e.update(w.body, w.force, kG);
    worst_p = std::max(worst_p, e.position_error().norm());
    worst_v = std::max(worst_v, e.velocity_error().norm());
  }
  EXPECT_LT(worst_p, 1e-5);
  EXPECT_LT(worst_v, 1e-5);
}

TEST(Estimator, SameSeedSameSequence) {
  const SensorNoise z = consumer_grade_sensors();
  Wobble w;
  StateEstimator a(z, kDt, 123, w.body), b(z, kDt, 123, w.body), c(z, kDt, 124, w.body);
  bool c_differs = false;
  for (int k = 0; k < 1000; ++k) {
    w.step();
    const BodyState& ea = a.update(w.body, w.force, kG);
    const BodyState& eb = b.update(w.body, w.force, kG);
    const BodyState& ec = c.update(w.body, w.force, kG);
    ASSERT_TRUE(same_bits(ea.position, eb.position) && same_bits(ea.velocity, eb.velocity) &&
                same_bits(ea.R, eb.R) && same_bits(ea.omega, eb.omega))
        << k;
    c_differs |= !same_bits(ea.position, ec.position);
  }
  EXPECT_TRUE(c_differs);
}

TEST(Estimator, BadValuesThrowNamingTheField) {
  const BodyState b = at_rest();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto message = [&](const SensorNoise& z, double dt) -> std::string {
    try {
      StateEstimator e(z, dt, 1, b);
    } catch (const std::invalid_argument& error) {
      return error.what();
    }
    return "(no throw)";
  };
  double SensorNoise::*fields[] = {&SensorNoise::position, &SensorNoise::velocity,
                                   &SensorNoise::position_bias_walk, &SensorNoise::accel,
                                   &SensorNoise::rate, &SensorNoise::rate_bias_walk,
                                   &SensorNoise::rate_bias_turn_on, &SensorNoise::attitude};
  const char* names[] = {"position", "velocity", "position_bias_walk", "accel", "rate",
                         "rate_bias_walk", "rate_bias_turn_on", "attitude"};
  for (int i = 0; i < 8; ++i) {
    for (double bad : {-1e-9, -1.0, nan, inf}) {
      SensorNoise z;
      z.*fields[i] = bad;
      const std::string m = message(z, kDt);
      EXPECT_NE(m.find(std::string("SensorNoise.") + names[i] + " "), std::string::npos) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
  }
  for (double bad : {0.0, -10.0, nan, 1e-300}) {
    SensorNoise z;
    z.gnss_rate = bad;
    EXPECT_NE(message(z, kDt).find("SensorNoise.gnss_rate"), std::string::npos) << bad;
  }
  for (double bad : {0.0, -0.005, nan, inf})
    EXPECT_NE(message(SensorNoise(), bad).find("dt"), std::string::npos) << bad;
  EXPECT_EQ(message(consumer_grade_sensors(), kDt), "(no throw)");
}

}  // namespace
}  // namespace swarmsim
