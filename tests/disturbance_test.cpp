// The scene's [disturbance] in the flight and in validation, against hand-derived values and
// physics: reproduction of the nominal flight when nothing is on, determinism by seed (and not
// by thread count), Dryden turbulence of the specified intensity, a mean wind and a 1-cosine gust
// as the standard defines them, the tracker's margins under rotor lag, mass scatter, ISA air and
// the thrust it leaves, cancelling a validation, and the Wilson interval of its odds.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <complex>
#include <limits>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "common/error.h"
#include "experiment/statistics.h"
#include "experiment/validation.h"
#include "fly/disturbance.h"
#include "fly/flight.h"
#include "fly/fluid_drag.h"
#include "fly/tracker.h"
#include "fly/turbulence.h"
#include "scene/scene.h"
#include "test_util.h"

namespace swarmsim {
namespace {

constexpr double kKnot = 0.514444;  // m/s

// A scene in box [lower, upper] with one drone per path (start and goal its ends).
Scene box_scene(Vec3 lower, Vec3 upper, const std::vector<Path>& paths,
                const std::vector<Obstacle>& obstacles = {}) {
  return testing::box_scene(lower, upper, paths, obstacles, 10, "disturbance");
}

// Two drones, one turning a right-angle corner past an obstacle, one on a straight leg: the
// nominal test flight (about 25 s simulated).
const std::vector<Path> kTwoPaths = {{{20, 60, 60}, {200, 60, 60}, {200, 160, 60}},
                                     {{20, 140, 40}, {260, 140, 40}}};
Scene two_drone_scene() {
  return box_scene({0, 0, 0}, {300, 200, 120}, kTwoPaths, {{{140, 90, 60}, 12}});
}

// Moderate turbulence, noisy sensors, scattered rotors and masses.
void disturb(Scene& s) {
  DisturbanceSettings& d = s.disturbance;
  d.turbulence = "moderate";
  d.turbulence_w20 = 30 * kKnot;
  d.thrust_scatter = 0.05;
  d.mass_scatter = 0.1;
  d.sensor_noise.position = 0.3;
  d.sensor_noise.velocity = 0.1;
  d.sensor_noise.accel = 0.05;
  d.sensor_noise.rate = 0.002;
  d.sensor_noise.attitude = 0.005;
  validate_scene(s);
}

std::string reasons(const FlightSummary& s) {
  std::string out;
  for (const std::string& r : s.reasons) out += "\n  " + r;
  return out;
}

// The numbers a trial reports of a drone, bit for bit.
void expect_same(const DroneSummary& a, const DroneSummary& b, const std::string& what) {
  EXPECT_EQ(a.reached_goal, b.reached_goal) << what;
  EXPECT_EQ(a.min_clearance, b.min_clearance) << what;
  EXPECT_EQ(a.min_ground_clearance, b.min_ground_clearance) << what;
  EXPECT_EQ(a.max_cross_track, b.max_cross_track) << what;
  EXPECT_EQ(a.arrival_time, b.arrival_time) << what;
  EXPECT_EQ(a.max_tilt_deg, b.max_tilt_deg) << what;
  EXPECT_EQ(a.flown_length, b.flown_length) << what;
}

// ---------------------------------------------------------------------------------------------
// 1 - Nothing on: validate reproduces the nominal flight in every trial.

TEST(DisturbanceTest, WithoutDisturbanceEveryTrialIsTheNominalFlight) {
  const Scene s = two_drone_scene();
  ASSERT_FALSE(s.disturbance.any());
  const FlightResult nominal = fly(s, kTwoPaths, {});
  ASSERT_TRUE(nominal.error.empty()) << nominal.error;
  ASSERT_TRUE(nominal.summary.pass) << reasons(nominal.summary);
  ASSERT_TRUE(std::isfinite(nominal.summary.drones[0].min_clearance));
  // A different seed changes nothing: nothing is random.
  FlightOptions other;
  other.disturbance_seed = 12345;
  const FlightResult reseeded = fly(s, kTwoPaths, other);
  for (int i = 0; i < 2; ++i)
    expect_same(reseeded.summary.drones[i], nominal.summary.drones[i], "reseeded drone " + std::to_string(i));

  ValidationOptions one;
  one.trials = 1;
  one.threads = 1;
  const ValidationRun single = validate_plan(s, kTwoPaths, one);
  ASSERT_EQ(single.trials.size(), 1u);
  EXPECT_FALSE(single.cancelled);
  ValidationOptions three;
  three.trials = 3;
  three.threads = 2;
  three.seed = 99;
  const ValidationRun multi = validate_plan(s, kTwoPaths, three);
  ASSERT_EQ(multi.trials.size(), 3u);
  EXPECT_EQ(multi.threads, 2);
  for (const ValidationRun* run : {&single, &multi})
    for (const TrialRecord& t : run->trials) {
      EXPECT_TRUE(t.finished);
      EXPECT_TRUE(t.pass);
      EXPECT_TRUE(t.error.empty()) << t.error;
      ASSERT_EQ(t.drones.size(), 2u);
      for (int i = 0; i < 2; ++i)
        expect_same(t.drones[i], nominal.summary.drones[i],
                    "trial " + std::to_string(t.trial) + " drone " + std::to_string(i));
    }
  EXPECT_EQ(single.drone_radius, nominal.summary.drone_radius);
}

// ---------------------------------------------------------------------------------------------
// 2 - Determinism: a flight is a function of its seed.

TEST(DisturbanceTest, DisturbedFlightDependsOnItsSeedAloneNotOnThreads) {
  Scene s = two_drone_scene();
  disturb(s);
  ASSERT_TRUE(s.disturbance.random());
  FlightOptions a;
  a.disturbance_seed = 11;
  const FlightResult first = fly(s, kTwoPaths, a);
  const FlightResult again = fly(s, kTwoPaths, a);
  ASSERT_TRUE(first.error.empty()) << first.error;
  EXPECT_EQ(first.summary.disturbance_seed, 11u);
  for (int i = 0; i < 2; ++i)
    expect_same(again.summary.drones[i], first.summary.drones[i], "same seed, drone " + std::to_string(i));
  ASSERT_EQ(first.log.size(), again.log.size());
  for (std::size_t k = 0; k < first.log.size(); ++k) {
    ASSERT_EQ(first.log[k].wind.x, again.log[k].wind.x) << k;
    ASSERT_EQ(first.log[k].estimate_error, again.log[k].estimate_error) << k;
  }
  FlightOptions b;
  b.disturbance_seed = 12;
  const FlightResult other = fly(s, kTwoPaths, b);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NE(other.summary.drones[i].max_cross_track, first.summary.drones[i].max_cross_track) << i;
    EXPECT_NE(other.summary.drones[i].flown_length, first.summary.drones[i].flown_length) << i;
  }

  ValidationOptions v;
  v.trials = 3;
  v.seed = 2024;
  v.threads = 1;
  const ValidationRun serial = validate_plan(s, kTwoPaths, v);
  v.threads = 2;
  const ValidationRun parallel = validate_plan(s, kTwoPaths, v);
  ASSERT_EQ(serial.trials.size(), 3u);
  ASSERT_EQ(parallel.trials.size(), 3u);
  EXPECT_EQ(parallel.threads, 2);
  EXPECT_EQ(trials_csv(serial), trials_csv(parallel));
  // The trials differ from one another (each has its own seed).
  EXPECT_NE(serial.trials[0].drones[0].max_cross_track, serial.trials[1].drones[0].max_cross_track);
  // Trial k is `fly --disturbance-seed trial_seed(S, k)`.
  for (int k = 0; k < 3; ++k) {
    const TrialRecord& t = serial.trials[k];
    EXPECT_EQ(t.trial, k);
    EXPECT_EQ(t.seed, trial_seed(2024, k));
    FlightOptions replay;
    replay.disturbance_seed = trial_seed(2024, k);
    const FlightResult r = fly(s, kTwoPaths, replay);
    EXPECT_EQ(r.summary.pass, t.pass) << k;
    for (int i = 0; i < 2; ++i)
      expect_same(r.summary.drones[i], t.drones[i],
                  "replay of trial " + std::to_string(k) + ", drone " + std::to_string(i));
  }
  // trial_seed is derived, not the base plus k (neighbouring bases must not share trials).
  EXPECT_NE(trial_seed(2024, 1), trial_seed(2025, 0));
  EXPECT_NE(trial_seed(2024, 0), trial_seed(2024, 1));
}

// ---------------------------------------------------------------------------------------------
// 3 - Dryden turbulence: the logged wind has the specification's intensities.

TEST(DisturbanceTest, SevereTurbulenceHasTheSpecifiedIntensityAndStillAirHasNone) {
  // Three drones on parallel 600 m legs along +x at 60 m above the ground (about 45 s each).
  const double h = 60;
  std::vector<Path> paths;
  for (double y : {40.0, 100.0, 160.0}) paths.push_back({{20, y, h}, {620, y, h}});
  Scene still = box_scene({0, 0, 0}, {650, 200, 150}, paths);
  const FlightResult calm = fly(still, paths, {});
  ASSERT_TRUE(calm.error.empty()) << calm.error;
  for (const LogRow& row : calm.log) {
    ASSERT_EQ(row.wind.x, 0.0);
    ASSERT_EQ(row.wind.y, 0.0);
    ASSERT_EQ(row.wind.z, 0.0);
    ASSERT_EQ(row.estimate_error, 0.0);
  }

  Scene rough = still;
  rough.disturbance.turbulence = "severe";
  rough.disturbance.turbulence_w20 = 45 * kKnot;
  FlightOptions o;
  o.disturbance_seed = 5;
  const FlightResult r = fly(rough, paths, o);
  ASSERT_TRUE(r.error.empty()) << r.error;
  // The specification at 60 m (196.9 ft) for W20 = 45 kt = 23.15 m/s, by hand:
  // sigma_w = 0.1 W20 = 2.315 m/s; sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 * 196.9)^0.4
  // = 2.315 / 0.33901^0.4 = 2.315 / 0.64879 = 3.568 m/s; L_w = h = 60 m, L_u = L_v =
  // 196.9 ft / 0.33901^1.2 = 196.9 / 0.27309 = 721.0 ft = 219.8 m.
  const DrydenParameters p = dryden_parameters(h, 45 * kKnot);
  EXPECT_NEAR(p.sigma_w, 2.315, 0.001);
  EXPECT_NEAR(p.sigma_u, 3.568, 0.002);
  EXPECT_NEAR(p.sigma_v, p.sigma_u, 1e-12);
  EXPECT_NEAR(p.length_w, 60, 1e-9);
  EXPECT_NEAR(p.length_u, 219.8, 0.2);
  // Each drone flies along +x, so the turbulence axes u, v, w are the world's x, y, z. RMS about
  // the zero mean of each component over the rows after the first 5 s, pooled over the drones.
  double sum[3] = {0, 0, 0};
  int rows = 0;
  std::vector<double> first_row_wind(3, std::numeric_limits<double>::quiet_NaN());
  for (const LogRow& row : r.log) {
    if (row.time < 5 || row.time > 40) continue;
    sum[0] += row.wind.x * row.wind.x;
    sum[1] += row.wind.y * row.wind.y;
    sum[2] += row.wind.z * row.wind.z;
    ++rows;
    if (std::isnan(first_row_wind[row.drone])) first_row_wind[row.drone] = row.wind.y;
  }
  ASSERT_GT(rows, 3 * 300);
  const double rms_u = std::sqrt(sum[0] / rows), rms_v = std::sqrt(sum[1] / rows),
               rms_w = std::sqrt(sum[2] / rows);
  // A 35 s window is a few correlation times (L_u / V = 219.8 / 15 = 14.7 s, L_w / V = 4 s):
  // within a factor 2 of sigma.
  EXPECT_GT(rms_u, p.sigma_u / 2);
  EXPECT_LT(rms_u, p.sigma_u * 2);
  EXPECT_GT(rms_v, p.sigma_v / 2);
  EXPECT_LT(rms_v, p.sigma_v * 2);
  EXPECT_GT(rms_w, p.sigma_w / 2);
  EXPECT_LT(rms_w, p.sigma_w * 2);
  // Each drone has its own realisation.
  EXPECT_NE(first_row_wind[0], first_row_wind[1]);
  EXPECT_NE(first_row_wind[1], first_row_wind[2]);
  // The turbulence moves the drones: they are off the line more than in still air.
  for (int i = 0; i < 3; ++i)
    EXPECT_GT(r.summary.drones[i].rms_cross_track, 2 * calm.summary.drones[i].rms_cross_track) << i;
}

// ---------------------------------------------------------------------------------------------
// 4 - A steady crosswind.

TEST(DisturbanceTest, SteadyCrosswindIsTheLoggedWindAndIsFlownThrough) {
  const std::vector<Path> paths = {{{20, 100, 60}, {320, 100, 60}}};
  Scene s = box_scene({0, 0, 0}, {340, 200, 120}, paths);
  const FlightResult calm = fly(s, paths, {});
  s.disturbance.wind = {0, 8, 0};
  validate_scene(s);
  ASSERT_TRUE(s.disturbance.any());
  ASSERT_FALSE(s.disturbance.random());
  const FlightResult r = fly(s, paths, {});
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_TRUE(r.summary.pass) << reasons(r.summary);
  EXPECT_TRUE(r.summary.disturbed);
  ASSERT_GT(r.log.size(), 200u);
  for (const LogRow& row : r.log) {
    ASSERT_EQ(row.wind.x, 0.0) << row.time;
    ASSERT_EQ(row.wind.y, 8.0) << row.time;
    ASSERT_EQ(row.wind.z, 0.0) << row.time;
  }
  const DroneSummary& d = r.summary.drones[0];
  EXPECT_TRUE(d.reached_goal);
  EXPECT_LT(d.max_cross_track, s.flight.corridor);
  // The wind acts on the airframe: to hold the line against 8 m/s of crosswind drag the drone
  // leans into it, more than in still air, and flies with almost no y velocity over the ground.
  double tilt_wind = 0, tilt_calm = 0, vy = 0;
  int n = 0, m = 0;
  for (const LogRow& row : r.log)
    if (row.time > 8 && row.time < 16) tilt_wind += row.tilt_deg, vy = std::max(vy, std::fabs(row.velocity.y)), ++n;
  for (const LogRow& row : calm.log)
    if (row.time > 8 && row.time < 16) tilt_calm += row.tilt_deg, ++m;
  ASSERT_GT(n, 0);
  ASSERT_GT(m, 0);
  EXPECT_GT(tilt_wind / n, tilt_calm / m + 3);
  EXPECT_LT(vy, 1.0);
}

// ---------------------------------------------------------------------------------------------
// 5 - Rotor lag: the tracker's margins and a flight that needs them.

// The attitude loop's open-loop response at jw as the tracker's header defines it, here
// independently: L = wa^2 (1 + 2 s / wa) / s^2 / (1 + tau s) e^(-s delay).
std::complex<double> attitude_loop(double w, double wa, double tau, double delay) {
  const std::complex<double> s(0, w);
  return wa * wa * (1.0 + 2.0 * s / wa) / (s * s) / (1.0 + tau * s) * std::exp(-s * delay);
}

// The loop's phase margin (degrees) at its one gain crossover, found by bisection on log w
// (|L| falls monotonically in w for these loops).
double phase_margin(double wa, double tau, double delay, double* crossover = nullptr) {
  double lo = 1e-2, hi = 1e4;
  for (int it = 0; it < 200; ++it) {
    const double mid = std::sqrt(lo * hi);
    (std::abs(attitude_loop(mid, wa, tau, delay)) >= 1 ? lo : hi) = mid;
  }
  if (crossover) *crossover = lo;
  // The phase, unwrapped by hand: -180 + atan(2w/wa) - atan(w tau) - w delay (degrees).
  const double w = lo;
  return (std::atan(2 * w / wa) - std::atan(w * tau) - w * delay) * 180 / M_PI;
}

TEST(DisturbanceTest, TrackerMarginsWithoutAndWithRotorLag) {
  // No lag, no delay: |L| = 1 where w^4 = wa^4 + 4 wa^2 w^2, i.e. w^2 = wa^2 (2 + sqrt 5),
  // w = 2.05817 wa = 51.454 rad/s; PM = atan(2 w / wa) = atan(4.11634) = 76.345 degrees. The
  // phase never reaches -180 degrees: no gain margin limit.
  const TrackerMargins ideal = tracker_margins(25, 2, 0, 0);
  EXPECT_EQ(ideal.attitude_bandwidth, 25);
  EXPECT_EQ(ideal.position_bandwidth, 2);
  EXPECT_NEAR(ideal.attitude.crossover, 25 * std::sqrt(2 + std::sqrt(5.0)), 0.01);
  EXPECT_NEAR(ideal.attitude.phase_margin_deg, 76.345, 0.01);
  EXPECT_TRUE(std::isinf(ideal.attitude.gain_margin_db));
  // The position loop (wp^3 + 3 wp^2 s + 3 wp s^2) / s^3 through a perfect attitude loop: with
  // x = w / wp, |L| = 1 where x^6 - 9 x^4 - 3 x^2 - 1 = 0, x^2 = 9.33292, x = 3.05498 (w = 6.11
  // rad/s), PM = 180 + arg((1 - 3 x^2 + 3 j x) / (j x)^3) = 71.250 degrees. The closed attitude
  // loop only adds phase lag: below that, and still above 45.
  EXPECT_GT(ideal.position.phase_margin_deg, 45);
  EXPECT_LT(ideal.position.phase_margin_deg, 71.25);
  EXPECT_GT(ideal.position.phase_margin_deg, 65);  // 25 rad/s is four times 6.11 rad/s.
  EXPECT_NEAR(ideal.position.crossover, 2 * 3.05498, 0.5);

  // With tau = 0.05 s and the 5 ms step's half-step delay, at the asked 25 rad/s the loop would
  // keep only a few degrees (computed here: crossover 30.03 rad/s, PM = 67.4 - 56.3 - 4.3 = 6.8
  // degrees; the 76.35 - atan(2.058 wa tau) = 7.6 estimate ignores that the lag also lowers the
  // crossover; its gain margin, at the -180 degree crossing at 52.3 rad/s, would be 9.1 dB): the
  // phase margin makes the tracker derate.
  const double tau = 0.05, dt = 0.005;
  double wc = 0;
  const double undegraded = phase_margin(25, tau, dt / 2, &wc);
  EXPECT_NEAR(wc, 30.03, 0.05);
  EXPECT_NEAR(undegraded, 6.76, 0.05);
  EXPECT_NEAR(phase_margin(25, tau, 0), 11.07, 0.05);  // Without the delay.
  const TrackerMargins lagged = tracker_margins(25, 2, tau, dt);
  EXPECT_LT(lagged.attitude_bandwidth, 25);
  EXPECT_GT(lagged.attitude_bandwidth, 2);
  EXPECT_GE(lagged.attitude.phase_margin_deg, 45 - 1e-6);
  EXPECT_GE(lagged.attitude.gain_margin_db, 6 - 1e-6);
  // The largest bandwidth that keeps them: one of the two binds (within the bisection).
  EXPECT_LT(std::min(lagged.attitude.phase_margin_deg - 45, lagged.attitude.gain_margin_db - 6), 0.1);
  EXPECT_LE(lagged.position_bandwidth, lagged.attitude_bandwidth / 5 + 1e-12);
  EXPECT_GT(lagged.position.phase_margin_deg, 30);
  // tracker_margins' phase margin agrees with the one computed here for the bandwidth it uses.
  EXPECT_NEAR(lagged.attitude.phase_margin_deg, phase_margin(lagged.attitude_bandwidth, tau, dt / 2), 0.01);
  // Without lag the delay alone costs w_c dt / 2 = 51.45 * 0.0025 rad = 7.37 degrees and needs
  // no derating.
  const TrackerMargins delayed = tracker_margins(25, 2, 0, dt);
  EXPECT_EQ(delayed.attitude_bandwidth, 25);
  EXPECT_NEAR(delayed.attitude.phase_margin_deg, 76.345 - 51.454 * 0.0025 * 180 / M_PI, 0.02);
}

// A 90-degree corner and a reversal: stop on the corner's vertex (turn > 120 degrees is a stop),
// the 90-degree corner on an arc.
const std::vector<Path> kCornerAndReversal = {
    {{20, 20, 50}, {150, 20, 50}, {150, 150, 50}, {150, 60, 50}}};

FlightResult fly_with_lag(double tau, bool drag, Scene* scene_out = nullptr,
                          bool added_mass_moment = false) {
  Scene s = box_scene({0, 0, 0}, {200, 200, 100}, kCornerAndReversal);
  s.disturbance.motor_time_constant = tau;
  s.flight.drag = drag;
  s.flight.added_mass_moment = added_mass_moment;
  validate_scene(s);
  if (scene_out) *scene_out = s;
  return fly(s, kCornerAndReversal, {});
}

void expect_flown_within_limits(const FlightResult& r, const Scene& s, const std::string& what) {
  ASSERT_TRUE(r.error.empty()) << what << ": " << r.error;
  EXPECT_TRUE(r.summary.pass) << what << reasons(r.summary);
  const DroneSummary& d = r.summary.drones[0];
  EXPECT_TRUE(d.reached_goal) << what;
  EXPECT_LT(d.max_tilt_deg, s.flight.tilt_limit_deg) << what;
  EXPECT_LT(d.flip_time, 0) << what;
  EXPECT_LE(d.max_cross_track, s.flight.corridor) << what;
}

TEST(DisturbanceTest, TwentyMsMotorLagFliesACornerAndAReversal) {
  // tau = 0.02 s: the attitude bandwidth is derated (to about 13 rad/s) and the flight passes.
  EXPECT_LT(tracker_margins(25, 2, 0.02, 0.005).attitude_bandwidth, 20);
  Scene s;
  const FlightResult r = fly_with_lag(0.02, true, &s);
  expect_flown_within_limits(r, s, "tau = 0.02 s");
}

// BUG (src/fly/tracker.cpp, attitude_bandwidth_used / tracker_gains): for rotor lag the
// attitude bandwidth is derated from the hover linearisation alone (tau = 0.05 s: 25 -> 5.86
// rad/s, so k_R = J w_a^2 falls 18-fold, to 0.0247 * 5.86^2 = 0.848 N m/rad in pitch). The
// airframe's own drag model (MuJoCo's ellipsoid, fly/fluid_drag.h) has the added-mass (Munk)
// pitching moment (rho m_a v) x v, which at 15 m/s reaches rho V^2 (m_z - m_x) / 2 =
// 1.204 * 225 * (0.009862 - 0.001583) / 2 = 1.121 N m at 45 degrees of angle of attack and turns
// the rotor disc broadside to the flow. Holding still, the attitude cascade gives k_R e for an
// error e in its linear zone and at most k_w x 220 deg/s = 2 J w_a x 3.84 rad/s = 1.11 N m
// beyond it (the PD on SO(3) before it, at most k_R = 0.848 N m): neither holds 1.121 N m, so
// the drone pitches past its commanded 52 degrees and flips at about 13 m/s on the first leg (t = 3.5 s), even on a straight line. With
// drag off the same flight passes (below); with drag on it passes for tau <= 0.03 s (w_a = 9.36,
// k_R = 2.16 N m/rad) and flips for tau = 0.04 s (w_a = 7.21, k_R = 1.28 N m/rad) as well.
TEST(DisturbanceTest, FiftyMsMotorLagFliesACornerAndAReversal) {
  const double tau = 0.05;
  // Without drag (no aerodynamic moment) the derated tracker flies it.
  Scene calm;
  const FlightResult no_drag = fly_with_lag(tau, false, &calm);
  expect_flown_within_limits(no_drag, calm, "tau = 0.05 s, no drag");

  // The largest pitching moment of the drag model at cruise, against the derated stiffness.
  const mjModel* t = quadrotor_template_model();
  const double still[3] = {0, 0, 0};
  const EllipsoidFluid fluid =
      read_ellipsoid_fluid(t, mj_name2id(t, mjOBJ_GEOM, "drone_drag"), 1.204, 1.81e-5, still);
  const double V = 15, hand = 1.204 * V * V * (fluid.virtual_mass[2] - fluid.virtual_mass[0]) / 2;
  EXPECT_NEAR(hand, 1.121, 0.005);
  double largest = 0;
  for (int k = 0; k <= 90; ++k) {  // Body pitched by a, flying along world x.
    const double a = k * M_PI / 180;
    const double R[9] = {std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a)};
    const double v[3] = {V, 0, 0}, w[3] = {0, 0, 0};
    double f[3], m[3];
    ellipsoid_fluid_wrench(fluid, R, v, w, f, m);
    largest = std::max(largest, std::fabs(m[1]));
  }
  EXPECT_NEAR(largest, hand, 0.01 * hand);  // The Munk moment is the only torque without rotation.
  const Airframe a = read_airframe(t, -1);
  FlightSettings fs;
  const TrackerGains nominal = tracker_gains(a, fs, 0);
  const TrackerGains derated = tracker_gains(a, fs, tau);
  EXPECT_NEAR(nominal.kr.y(), 0.0247 * 25 * 25, 1e-9);
  EXPECT_GT(nominal.kr.y(), 10 * largest);
  // Why flights leave the added-mass moment out by default ([flight] added_mass_moment): the
  // derated stiffness cannot hold it, and with it the drone flips.
  EXPECT_LT(derated.kr.y(), largest);
  Scene with_moment;
  const FlightResult flipped = fly_with_lag(tau, true, &with_moment, true);
  EXPECT_FALSE(flipped.summary.pass);
  EXPECT_GE(flipped.summary.drones[0].flip_time, 0) << "the added-mass moment no longer flips it";

  // The flight the brief asks for, with the default drag model.
  Scene s;
  const FlightResult r = fly_with_lag(tau, true, &s);
  expect_flown_within_limits(r, s, "tau = 0.05 s, drag on");
}

// ---------------------------------------------------------------------------------------------
// 6 - Mass scatter.

std::vector<BodyState> hovering(int n) {
  BodyState b;
  b.position = Eigen::Vector3d(0, 0, 10);
  b.velocity = Eigen::Vector3d::Zero();
  b.omega = Eigen::Vector3d::Zero();
  b.R = Eigen::Matrix3d::Identity();
  return std::vector<BodyState>(n, b);
}

TEST(DisturbanceTest, MassScatterIsClippedNormalAndReachesThePhysics) {
  const std::vector<Path> paths = {{{20, 60, 50}, {170, 60, 50}}, {{20, 140, 50}, {170, 140, 50}}};
  Scene s = box_scene({0, 0, 0}, {200, 200, 100}, paths);
  s.disturbance.mass_scatter = 0.2;
  validate_scene(s);
  // The factors of many drones: 1 + 0.2 N(0, 1) clamped at 3 sigma, so within [0.4, 1.6], mean
  // 1 and standard deviation 0.2 sqrt(Var clamp(N, -3, 3)) = 0.2 sqrt(1 - 6 phi(3) + 16 Q(3))
  // = 0.2 sqrt(1 - 0.026591 + 0.021598) = 0.1995; for 4000 drones the sample's standard error
  // is 0.2 / sqrt(8000) = 0.0022.
  const int many = 4000;
  Disturbances big(s, 0.005, 10, 77, hovering(many), 3.25);
  double sum = 0, sum2 = 0, lo = 2, hi = 0;
  for (int i = 0; i < many; ++i) {
    const double f = big.mass_factor(i);
    sum += f, sum2 += f * f, lo = std::min(lo, f), hi = std::max(hi, f);
  }
  const double mean = sum / many, sd = std::sqrt(sum2 / many - mean * mean);
  EXPECT_GE(lo, 1 - 3 * 0.2);
  EXPECT_LE(hi, 1 + 3 * 0.2);
  EXPECT_LT(lo, 0.7);  // Some of the tail is drawn.
  EXPECT_GT(hi, 1.3);
  EXPECT_NEAR(mean, 1, 3 * 0.2 / std::sqrt(many));
  EXPECT_NEAR(sd, 0.1995, 0.0067);  // 3 standard errors.
  // Each part has its own stream: turning thrust scatter on leaves the masses as they were.
  Scene both = s;
  both.disturbance.thrust_scatter = 0.1;
  Disturbances with_thrust(both, 0.005, 10, 77, hovering(50), 3.25);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(with_thrust.mass_factor(i), big.mass_factor(i)) << i;
  Disturbances none(two_drone_scene(), 0.005, 10, 77, hovering(2), 3.25);
  EXPECT_EQ(none.mass_factor(0), 1.0);

  // In the flight: the model flown holds nominal x factor (seen by the frame callback), and the
  // drones (their tracker knowing the nominal mass, the integral taking up the rest) arrive and
  // pass for several seeds.
  const double nominal = read_airframe(quadrotor_template_model(), -1).mass;
  EXPECT_NEAR(nominal, 1.325, 1e-12);
  std::vector<double> factors;
  for (std::uint64_t seed : {1, 2, 3}) {
    Disturbances expected(s, 0.005, 10, seed, hovering(2), 3.25);
    FlightOptions o;
    o.disturbance_seed = seed;
    o.frame_interval = 5;
    std::vector<double> seen(2, 0);
    o.on_frame = [&](const mjModel* m, const mjData*, double) {
      for (int i = 0; i < 2; ++i)
        seen[i] = m->body_mass[mj_name2id(m, mjOBJ_BODY, drone_name(i).c_str())];
    };
    const FlightResult r = fly(s, paths, o);
    ASSERT_TRUE(r.error.empty()) << r.error;
    EXPECT_TRUE(r.summary.pass) << "seed " << seed << reasons(r.summary);
    for (int i = 0; i < 2; ++i) {
      EXPECT_TRUE(r.summary.drones[i].reached_goal) << seed;
      EXPECT_DOUBLE_EQ(seen[i], nominal * expected.mass_factor(i)) << "seed " << seed << " drone " << i;
      factors.push_back(expected.mass_factor(i));
    }
  }
  std::sort(factors.begin(), factors.end());
  EXPECT_LT(factors.front(), factors.back());  // Not all equal.
}

// ---------------------------------------------------------------------------------------------
// 7 - ISA air.

// The ISA troposphere by hand: T = 288.15 - 0.0065 h, p = 101325 (T / 288.15)^5.25588,
// rho = p / (287.05287 T), mu = 1.458e-6 T^1.5 / (T + 110.4).
double isa_density_by_hand(double h) {
  const double t = 288.15 - 0.0065 * h;
  return 101325 * std::pow(t / 288.15, 5.25588) / (287.05287 * t);
}

TEST(DisturbanceTest, IsaAirAtAltitudeAndTheThrustItLeaves) {
  // The ground (z = lower.z = 100) at 1000 m above sea level: z = 600 is 1500 m.
  const std::vector<Path> paths = {{{20, 100, 300}, {60, 100, 300}}};
  Scene s = box_scene({0, 0, 100}, {200, 200, 900}, paths);
  s.disturbance.isa_density = true;
  s.disturbance.ground_altitude = 1000;
  validate_scene(s);
  Disturbances d(s, 0.005, 10, 1, hovering(1), 3.25);
  // T = 278.4 K, p = 84555.9 Pa, rho = 1.05807 kg/m^3 (the standard's table: 1.0581).
  EXPECT_NEAR(d.air(600).density, isa_density_by_hand(1500), 1e-5);
  EXPECT_NEAR(d.air(600).density, 1.0581, 2e-4);
  EXPECT_NEAR(d.air(600).viscosity, 1.458e-6 * std::pow(278.4, 1.5) / (278.4 + 110.4), 1e-10);
  EXPECT_NEAR(d.air(600).viscosity, 1.7419e-5, 1e-8);
  // At and below the ground: the ground's 1000 m (1.11164 kg/m^3).
  EXPECT_NEAR(d.air(100).density, isa_density_by_hand(1000), 1e-5);
  EXPECT_NEAR(d.air(40).density, isa_density_by_hand(1000), 1e-5);
  // The rotors give the command times rho / 1.204 (no lag, no scatter).
  const Eigen::Vector4d cmd(4, 5, 6, 7);
  const Eigen::Vector4d out = d.rotor_thrusts(0, cmd, d.air(600).density);
  for (int r = 0; r < 4; ++r) EXPECT_NEAR(out[r], cmd[r] * d.air(600).density / 1.204, 1e-12);
  // Constant air: 1.204 kg/m^3 and 1.81e-5 Pa s at any height.
  Disturbances constant(two_drone_scene(), 0.005, 10, 1, hovering(2), 3.25);
  EXPECT_EQ(constant.air(5000).density, 1.204);
  EXPECT_EQ(constant.air(5000).viscosity, 1.81e-5);
  // Flown at 1200 m above sea level the short leg passes.
  const FlightResult low = fly(s, paths, {});
  ASSERT_TRUE(low.error.empty()) << low.error;
  EXPECT_TRUE(low.summary.pass) << reasons(low.summary);

  // The thrust check. The airframe needs m sqrt(g^2 + a_max^2) / 0.8 = 1.325 * sqrt(9.81^2 +
  // 4^2) / 0.8 = 17.55 N; the rotors give 4 x 13 N x rho / 1.204.
  const Airframe a = read_airframe(quadrotor_template_model(), -1);
  ASSERT_NEAR(a.thrust_max, 13, 1e-12);
  const double need = 1.325 * std::hypot(9.81, 4.0) / 0.8;
  EXPECT_NEAR(need, 17.547, 0.001);
  // Ground at 9000 m: a path at 500 m above it (9500 m: T = 226.4 K, rho = 0.4389 kg/m^3) has
  // 52 x 0.4389 / 1.204 = 18.96 N: flown. A path up to 3000 m above it (12000 m, in the
  // tropopause: p = 22632 exp(-9.80665 * 1000 / (287.05287 * 216.65)) = 19330 Pa, rho = 0.3108
  // kg/m^3) has 13.42 N: refused, naming disturbance.air_density.
  EXPECT_NEAR(52 * isa_density_by_hand(9500) / 1.204, 18.96, 0.01);
  const double rho12 = 22632.04 * std::exp(-9.80665 * 1000 / (287.05287 * 216.65)) / (287.05287 * 216.65);
  EXPECT_NEAR(rho12, 0.3108, 1e-4);
  EXPECT_LT(52 * rho12 / 1.204, need);
  const std::vector<Path> high_ok = {{{20, 100, 500}, {60, 100, 500}}};
  const std::vector<Path> too_high = {{{20, 100, 500}, {60, 100, 3000}, {100, 100, 500}}};
  Scene mountain = box_scene({0, 0, 0}, {200, 200, 3500}, high_ok);
  mountain.disturbance.isa_density = true;
  mountain.disturbance.ground_altitude = 9000;
  validate_scene(mountain);
  const FlightResult ok = fly(mountain, high_ok, {});
  ASSERT_TRUE(ok.error.empty()) << ok.error;
  EXPECT_TRUE(ok.summary.drones[0].reached_goal) << reasons(ok.summary);
  Scene peak = mountain;
  peak.drones[0] = {too_high[0].front(), too_high[0].back()};
  try {
    fly(peak, too_high, {});
    FAIL() << "a path to 12000 m above sea level was flown";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "disturbance.air_density") << e.what();
    EXPECT_NE(std::string(e.what()).find("12000 m"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("13.4 N"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("17.5 N"), std::string::npos) << e.what();
  }
  // validate refuses it the same way, before any trial.
  ValidationOptions v;
  v.trials = 2;
  v.threads = 1;
  EXPECT_THROW(validate_plan(peak, too_high, v), InputError);
}

// ---------------------------------------------------------------------------------------------
// 8 - A discrete 1-cosine gust.

TEST(DisturbanceTest, OneCosineGustMeetsTheDroneWhereTheStandardSays) {
  const std::vector<Path> paths = {{{20, 100, 60}, {320, 100, 60}}};
  Scene s = box_scene({0, 0, 0}, {340, 200, 120}, paths);
  const double t0 = 8, amplitude = 6, length = 50;
  s.disturbance.gust.amplitude = amplitude;
  s.disturbance.gust.length = length;
  s.disturbance.gust.times = {t0};
  s.disturbance.gust.direction = {0, 1, 0};
  validate_scene(s);
  const FlightResult r = fly(s, paths, {});
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_TRUE(r.summary.pass) << reasons(r.summary);
  // x = distance flown through the air since t0 (the speed over the ground: no mean wind), from
  // the logged velocities by the trapezoid rule; the gust is amplitude/2 (1 - cos(pi x / length))
  // for x in [0, 2 length], along +y.
  double x = 0, peak = 0, peak_time = -1, end_time = -1, prev_speed = 0, prev_t = -1;
  double cross_before = 0, push = 0, push_time = -1, cross_late = 0;
  for (const LogRow& row : r.log) {
    const double speed = norm(row.velocity);
    if (row.time < t0 - 1e-6) {
      ASSERT_EQ(row.wind.x, 0.0);
      ASSERT_EQ(row.wind.y, 0.0) << row.time;
      ASSERT_EQ(row.wind.z, 0.0);
      if (row.time > 6) cross_before = std::max(cross_before, row.cross_track);
      prev_speed = speed, prev_t = row.time;
      continue;
    }
    x += 0.5 * (speed + prev_speed) * (row.time - std::max(prev_t, t0));
    prev_speed = speed, prev_t = row.time;
    EXPECT_EQ(row.wind.x, 0.0);
    EXPECT_EQ(row.wind.z, 0.0);
    const double expected = x <= 2 * length ? amplitude / 2 * (1 - std::cos(M_PI * x / length)) : 0;
    if (x < 2 * length - 1) EXPECT_NEAR(row.wind.y, expected, 0.1) << "t = " << row.time << ", x = " << x;
    if (x > 2 * length + 1) {
      EXPECT_EQ(row.wind.y, 0.0) << "t = " << row.time;
      if (end_time < 0) end_time = row.time;
    }
    if (row.wind.y > peak) peak = row.wind.y, peak_time = row.time;
    // Pushed along the gust, +y off the line y = 100.
    if (row.position.y - 100 > push) push = row.position.y - 100, push_time = row.time;
    // Off the line sideways (the cross-track error also counts the overshoot past the goal).
    if (row.time > t0 + 2 * length / 15 + 6) cross_late = std::max(cross_late, std::fabs(row.position.y - 100));
  }
  // Peak 6 m/s at t0 + 50 m / 15 m/s = 11.33 s (the drone cruises at 15 m/s by then), gone by
  // t0 + 100 / 15 = 14.67 s.
  EXPECT_NEAR(peak, amplitude, 0.05);
  EXPECT_NEAR(peak_time, t0 + length / 15, 0.25);
  EXPECT_NEAR(end_time, t0 + 2 * length / 15, 0.3);
  // Cruising in still air before it, the drone is on the line within centimetres; the gust's
  // drag pushes it along +y, most after the gust has risen for a while and before it is gone,
  // and the tracker brings it back within the corridor.
  EXPECT_LT(cross_before, 0.02);
  EXPECT_GT(push, 0.05);
  EXPECT_GT(push, 5 * cross_before);
  EXPECT_GT(push_time, t0 + 1);
  EXPECT_LT(push_time, t0 + 2 * length / 15);
  EXPECT_LT(cross_late, push / 5);  // Settled back once it is gone.
  EXPECT_LE(r.summary.drones[0].max_cross_track, s.flight.corridor);
  // Without the gust nothing pushes it: the same window of the calm flight stays on the line.
  Scene calm_scene = s;
  calm_scene.disturbance.gust = GustSettings{};
  const FlightResult calm = fly(calm_scene, paths, {});
  double calm_push = 0;
  for (const LogRow& row : calm.log)
    if (row.time > t0 && row.time < t0 + 2 * length / 15) calm_push = std::max(calm_push, row.position.y - 100);
  EXPECT_LT(calm_push, push / 10);
}

// ---------------------------------------------------------------------------------------------
// 9 - Cancelling a validation.

TEST(DisturbanceTest, CancelledValidationKeepsOnlyFinishedTrials) {
  Scene s = two_drone_scene();
  s.disturbance.turbulence = "light";
  s.disturbance.turbulence_w20 = 15 * kKnot;
  std::atomic<bool> cancel{false};
  ValidationOptions v;
  v.trials = 10;
  v.threads = 1;
  v.seed = 3;
  v.cancel = &cancel;
  int calls = 0;
  v.on_progress = [&](int done, int total, int) {
    ++calls;
    EXPECT_EQ(total, 10);
    if (done >= 2) cancel.store(true);
  };
  const ValidationRun run = validate_plan(s, kTwoPaths, v);
  EXPECT_TRUE(run.cancelled);
  EXPECT_EQ(run.asked, 10);
  // One thread: the worker sees the flag before the third trial starts.
  ASSERT_EQ(run.trials.size(), 2u);
  EXPECT_EQ(calls, 2);
  for (int k = 0; k < 2; ++k) {
    const TrialRecord& t = run.trials[k];
    EXPECT_EQ(t.trial, k);
    EXPECT_TRUE(t.finished);
    EXPECT_TRUE(t.error.empty()) << t.error;
    ASSERT_EQ(t.drones.size(), 2u);
    FlightOptions replay;
    replay.disturbance_seed = trial_seed(3, k);
    const FlightResult r = fly(s, kTwoPaths, replay);
    for (int i = 0; i < 2; ++i) expect_same(r.summary.drones[i], t.drones[i], "trial " + std::to_string(k));
  }
  // trials.csv has their rows only.
  const std::string csv = trials_csv(run);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 2);

  // Two threads: the trial running when the flag is set stops part-way and is dropped.
  cancel.store(false);
  v.threads = 2;
  const ValidationRun two = validate_plan(s, kTwoPaths, v);
  EXPECT_TRUE(two.cancelled);
  EXPECT_GE(two.trials.size(), 2u);
  EXPECT_LT(two.trials.size(), 10u);
  for (const TrialRecord& t : two.trials) {
    EXPECT_TRUE(t.finished);
    EXPECT_TRUE(t.error.empty()) << t.error;
    EXPECT_EQ(t.drones.size(), 2u);
  }
  // Cancelled before it starts: nothing flown.
  cancel.store(true);
  const ValidationRun none = validate_plan(s, kTwoPaths, v);
  EXPECT_TRUE(none.cancelled);
  EXPECT_TRUE(none.trials.empty());
}

// ---------------------------------------------------------------------------------------------
// 10 - The Wilson score interval.

TEST(DisturbanceTest, WilsonIntervalHandValues) {
  // center = (p + z^2 / 2n) / (1 + z^2 / n), half = z sqrt(p (1 - p) / n + z^2 / 4n^2) /
  // (1 + z^2 / n), z = 1.959964, z^2 = 3.841459.
  Interval i = wilson_interval(0, 10);  // upper = z^2 / (n + z^2) = 3.8415 / 13.8415
  EXPECT_NEAR(i.lower, 0, 1e-12);
  EXPECT_NEAR(i.upper, 0.277533, 1e-6);
  i = wilson_interval(5, 10);  // 0.5 -+ 1.96 * 0.186021 / 1.384146
  EXPECT_NEAR(i.lower, 0.236593, 1e-6);
  EXPECT_NEAR(i.upper, 0.763407, 1e-6);
  i = wilson_interval(10, 10);
  EXPECT_NEAR(i.lower, 0.722467, 1e-6);
  EXPECT_NEAR(i.upper, 1, 1e-12);
  i = wilson_interval(3, 3);  // n / (n + z^2) = 3 / 6.841459
  EXPECT_NEAR(i.lower, 0.438503, 1e-6);
  EXPECT_NEAR(i.upper, 1, 1e-12);
  // Symmetry: k of n against n - k of n.
  const Interval a = wilson_interval(2, 7), b = wilson_interval(5, 7);
  EXPECT_NEAR(a.lower, 1 - b.upper, 1e-12);
  EXPECT_NEAR(a.upper, 1 - b.lower, 1e-12);
}

}  // namespace
}  // namespace swarmsim
