// A drone's sensors with noise, and the estimator between them and the tracker: the tracker flies
// on the estimate instead of the true state.
//
// Sensors (p, v, R, w: the true position, velocity, body->world rotation, body rate after the
// physics step of dt; f the true specific force, world frame; every n below independent, zero-mean
// Gaussian, each axis):
//   GNSS, every N = max(1, round(1 / (gnss_rate dt))) steps:
//     z_p = p + b_p + n_p,  std(n_p) = position;
//       b_p += n_b each step, std(n_b) = position_bias_walk sqrt(dt), b_p = 0 at t = 0 (drawn
//       at each sample for the N steps since the last: the same walk, seen only there)
//     z_v = v + n_v,        std(n_v) = velocity
//   Accelerometer, every step (body frame):  f_m = R^T f + n_a,        std(n_a) = accel / sqrt(dt)
//   Gyro, every step (body frame):           w_m = w + b_g + n_g,      std(n_g) = rate / sqrt(dt)
//       b_g += n_bg each step, std(n_bg) = rate_bias_walk sqrt(dt);
//       b_g at t = 0 ~ N(0, rate_bias_turn_on^2), drawn once
//   Attitude aid (the AHRS's absolute tilt/heading from gravity and magnetometer), every step:
//     R_m = R exp([n_att]x),  std(n_att) = attitude
//
// Estimator, every step:
// 1. Attitude: the passive complementary filter on SO(3) of Mahony, Hamel, Pflimlin, "Nonlinear
//    complementary filters on the special orthogonal group", IEEE TAC 53(5), 2008:
//      R^ <- R^ exp([(w_m - b^) dt]x)              (the gyro, integrated as MuJoCo integrates
//                                                   a free joint: exact for a perfect gyro)
//      th  = vex((R~ - R~^T) / 2),  R~ = R^T_hat R_m   (body-frame error toward the aid)
//      R^ <- R^ exp([k_P th dt]x),   b^ <- b^ - k_I th dt
//    Gains: k_P = 1.5 rad/s, k_I = k_P^2 / 10 = 0.225 1/s^2. Linearised, each axis of the error
//    obeys s^2 + k_P s + k_I: damping ratio sqrt(10)/2 = 1.58 (no overshoot), poles at
//    -0.113 k_P and -0.887 k_P, so the bias estimate settles with a 5.9 s time constant.
//    Why k_P = 1.5: below k_P the aid dominates, above it the gyro. White aid noise passes in as
//    attitude sqrt(k_P dt / 2), gyro noise as rate / sqrt(2 k_P); the white-noise optimum
//    rate / (attitude sqrt(dt)) is ~4 rad/s for the typical sensors (gyro 0.003 rad/s/sqrt(Hz),
//    aid 0.01 rad, dt 5 ms), and 1.5 rad/s costs only 26 % more error there. A real aid is not
//    white: the accelerometer's gravity direction is off by a/g through every manoeuvre and
//    magnetometers see slow disturbances, so the crossover is kept slow (a 0.7 s time
//    constant). The gyro path carries everything faster, including the attitude loop's
//    25 rad/s, with no lag from the filter. k_I = k_P^2/10 keeps the bias loop a decade slower
//    than the correction, so aid noise barely reaches b^.
// 2. Position and velocity: per axis a linear Kalman filter on x = [p, v], predicted every step
//    with the measured acceleration a = R^ f_m - g e_z as MuJoCo's (semi-implicit) Euler step
//    moves the body:  v <- v + a dt,  p <- p + v dt,  i.e. x <- F x + G a, F = [1 dt; 0 1],
//    G = [dt^2; dt]; corrected at each GNSS sample by x <- x + K ([z_p; z_v] - x). K is the
//    steady-state gain, computed once from the discrete Riccati equation of one GNSS interval
//    (N predictions, then the update with H = I, R = diag(position^2, velocity^2)), solved to
//    rounding by doubling. Process noise per step: (q / dt) G G^T with the density
//      q = accel^2 + 2 (g0 s_th)^2 / k_P + q_0   ((m/s^2)^2 / Hz)
//    - accel^2: the accelerometer;
//    - 2 (g0 s_th)^2 / k_P: the allowance for attitude error, g0 = 9.80665 m/s^2 times the
//      steady-state tilt error std s_th of step 1 (an error th tilts the measured gravity by g th),
//      taken as white noise of the same low-frequency density (variance times twice the filter's
//      time constant 1 / k_P); applied to every axis (conservative for z, which tilt barely
//      reaches in hover);
//    - q_0 = (1e-3 m/s^2/sqrt(Hz))^2: a floor for what the model leaves out (the specific force
//      held over the step, the physics' own integration), below any real accelerometer.
//    The GNSS bias b_p is not observable from these sensors (nothing else measures absolute
//    position): the estimate follows p + b_p, its error grows as position_bias_walk sqrt(t).
// 3. Omega for the tracker: w_m - b^ (body frame).
//
// A sensor with no noise passes the truth through: perfect GNSS position (position =
// position_bias_walk = 0) or velocity (velocity = 0) gives the true p or v; GNSS all perfect
// gives both, whatever the accelerometer; a perfect aid (attitude = 0) gives the true R (the
// filter still runs for the gyro bias); a perfect gyro (rate = rate_bias_walk =
// rate_bias_turn_on = 0) gives the true omega (and k_I = 0: no bias to learn). All perfect:
// update returns the truth bit for bit. Normals are drawn only for sensors that are on, in a fixed
// order, from one stream per drone: the same seed and inputs give the same estimates. A zero
// GNSS noise is floored at 1e-6 (m, m/s) in the gain computation only (no division by zero).
// Cost: no allocation; fixed-size Eigen; gains solved in the constructor (~1 us: doubling
// algorithms for the Riccati and Lyapunov equations).
#pragma once

#include <cstdint>

#include <Eigen/Dense>

#include "common/rng.h"
#include "fly/tracker.h"

namespace swarmsim {

// Noise of what the tracker's sensors see. All >= 0; all zero = perfect sensors (the estimator
// then returns the truth unchanged, bit for bit).
// The fields and their units are the scene's (scene/scene.h, [disturbance.sensor_noise]):
//   GNSS, sampled at gnss_rate (Hz, > 0): position, velocity (white noise per sample, each axis,
//   m and m/s), position_bias_walk (m/sqrt(s)); IMU, every physics step: accel
//   (m/s^2/sqrt(Hz)), rate (rad/s/sqrt(Hz)), rate_bias_walk (rad/s/sqrt(s)), rate_bias_turn_on
//   (std of the gyro bias at t = 0, rad/s, drawn once); the attitude aid (the AHRS's absolute
//   tilt and heading), every step: attitude (rad). any(): some noise is not zero.
struct SensorNoise : SensorNoiseSettings {
  SensorNoise() = default;
  explicit SensorNoise(const SensorNoiseSettings& s) : SensorNoiseSettings(s) {}
  // Throws std::invalid_argument (one line, naming the field) unless every noise is finite and
  // >= 0 and gnss_rate > 0.
  void validate() const;
};

// A typical set: GNSS 1.5 m / 0.1 m/s at 10 Hz with a 0.01 m/sqrt(s) bias walk; accelerometer
// 0.003 m/s^2/sqrt(Hz); gyro 0.003 rad/s/sqrt(Hz), bias walk 1e-4 rad/s/sqrt(s); aid 0.01 rad.
SensorNoise typical_sensors();
// A suggested "consumer grade" set (single-frequency GNSS without corrections, MEMS IMU on a
// vibrating frame, accelerometer/magnetometer-aided AHRS): GNSS 2 m / 0.2 m/s at 5 Hz with a
// 0.05 m/sqrt(s) bias walk; accelerometer 0.01 m/s^2/sqrt(Hz); gyro 0.005 rad/s/sqrt(Hz), bias
// walk 3e-4 rad/s/sqrt(s), turn-on bias 0.01 rad/s; aid 0.02 rad.
SensorNoise consumer_grade_sensors();

// What the estimator expects of itself in steady state: the error of its fixed gains for the
// stated noise (standard deviations, each axis; 0 for a quantity passed through), from the
// linearised models above, the floor q_0 left out and the tilt allowance kept (an approximation:
// tilt error is not white; with the typical set simulation agrees within ~10 %).
struct SteadyStateError {
  double position = 0;   // Averaged over the GNSS interval, the GNSS bias b_p left out (m).
  double velocity = 0;   // Averaged over the GNSS interval (m/s).
  double attitude = 0;   // Attitude error, each axis (rad).
  double rate_bias = 0;  // Error of the gyro-bias estimate (rad/s).
  double omega = 0;      // Error of the omega given to the tracker, per step (rad/s).
  // Kalman gain at each GNSS sample: [p; v] += gnss_gain [z_p - p; z_v - v], each axis.
  Eigen::Matrix2d gnss_gain = Eigen::Matrix2d::Zero();
  // Steady-state covariance of the filter's model (process noise with its allowance and floor)
  // right after a GNSS update: [p, v] (m^2, m^2/s, m^2/s^2), each axis.
  Eigen::Matrix2d model_covariance = Eigen::Matrix2d::Zero();
};

class StateEstimator {
 public:
  static constexpr double kAttitudeGain = 1.5;   // k_P (rad/s).
  static constexpr double kBiasGain = 0.225;     // k_I = k_P^2 / 10 (1/s^2).
  static constexpr double kAccelFloor = 1e-3;    // sqrt(q_0) (m/s^2/sqrt(Hz)).
  static constexpr double kAllowanceGravity = 9.80665;  // g0 of the tilt allowance (m/s^2).

  // dt: physics step (s); seed: this drone's sensor noise stream; initial: the true state at
  // t = 0 (the estimate starts there). Throws std::invalid_argument on bad noise or dt.
  StateEstimator(const SensorNoise& noise, double dt, std::uint64_t seed, const BodyState& initial);

  // One step: the true state after the physics step, the true specific force (world frame,
  // m/s^2: every force on the body except gravity, divided by the mass: what an ideal
  // accelerometer measures, rotated to world), gravity (m/s^2, > 0).
  // Returns the estimate the tracker should use. With no noise: returns `truth` exactly.
  const BodyState& update(const BodyState& truth, const Eigen::Vector3d& specific_force_world,
                          double gravity);
  const BodyState& estimate() const { return est_; }  // The last estimate.

  // The last true-minus-estimate errors, for logs and tests.
  Eigen::Vector3d position_error() const { return truth_.position - est_.position; }  // (m)
  Eigen::Vector3d velocity_error() const { return truth_.velocity - est_.velocity; }  // (m/s)
  double attitude_error() const;  // Rotation angle of R^T R_hat, in [0, pi] (rad).
  Eigen::Vector3d omega_error() const { return truth_.omega - est_.omega; }  // Body (rad/s).

  const SensorNoise& noise() const { return noise_; }
  const SteadyStateError& steady_state() const { return steady_; }
  int gnss_interval() const { return gnss_interval_; }  // N: steps between GNSS samples.
  long steps() const { return steps_; }                 // Updates so far.
  Eigen::Vector3d rate_bias() const { return rate_bias_; }  // True gyro bias b_g (rad/s).
  // Sets the true gyro bias b_g (rad/s, body), e.g. a known bias for a test; the estimator is
  // not told. Takes effect only when the gyro is on (rate, rate_bias_walk or rate_bias_turn_on
  // > 0): a perfect gyro passes the truth.
  void set_rate_bias(const Eigen::Vector3d& bias) { rate_bias_ = bias; }
  Eigen::Vector3d rate_bias_estimate() const { return rate_bias_hat_; }  // b^ (rad/s).
  // True GNSS bias b_p (m), as of the last sample.
  Eigen::Vector3d position_bias() const { return position_bias_; }

 private:
  SensorNoise noise_;
  double dt_;
  Rng rng_;
  // Which parts run (a part that is off passes the truth).
  bool gnss_ = false, position_exact_ = false, velocity_exact_ = false;
  bool gyro_ = false, aid_ = false, accel_ = false, attitude_filter_ = false;
  int gnss_interval_ = 1, countdown_ = 1;
  long steps_ = 0;
  double ki_ = 0;  // k_I used (0 with a perfect gyro) (1/s^2).
  double sqrt_dt_ = 0, rate_std_ = 0, accel_std_ = 0;  // Per-sample stds (rad/s, m/s^2).
  double bias_step_ = 0;  // Std of the GNSS bias walk over one interval (m).
  SteadyStateError steady_;

  BodyState truth_, est_;  // The last truth given and estimate returned.
  Eigen::Quaterniond q_hat_;  // The complementary filter's attitude (body -> world).
  Eigen::Vector3d rate_bias_hat_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d rate_bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d position_bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_hat_, v_hat_;  // The Kalman filter's state.
};

}  // namespace swarmsim
