// The tracker's attitude cascade (docs/flight.md, "Attitude"): the rate set-point by hand, and
// drones started at 100-170 degrees of tilt at altitude, flown in MuJoCo with the tracker's
// rotor thrusts, which must come back to level flight with torque left at every step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <Eigen/Geometry>

#include "fly/flight.h"
#include "fly/flight_control.h"
#include "fly/tracker.h"
#include "scene/scene.h"
#include "test_util.h"

namespace swarmsim {
namespace {

constexpr double kDeg = M_PI / 180;

TrackerGains nominal_gains() {
  return tracker_gains(read_airframe(quadrotor_template_model(), -1), FlightSettings{});
}

TEST(AttitudeCascade, TheLinearLawIsTheCriticallyDampedPD) {
  // kw = 2 J w, attitude_p = w / 2, so kw * attitude_p = J w^2 = kr: for small errors the
  // cascade asks the torque the PD on SO(3) asked (roll and pitch at w = 25 rad/s, yaw at 5).
  const TrackerGains g = nominal_gains();
  EXPECT_NEAR(g.attitude_p.x(), 12.5, 1e-12);
  EXPECT_NEAR(g.attitude_p.z(), 2.5, 1e-12);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(g.kw[k] * g.attitude_p[k], g.kr[k], 1e-12 * g.kr[k]);
  // A 1-degree roll error about world x, level yaw: the set-point is 12.5 x 1 degree about body
  // x (towards the desired axis), nothing else.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(-1 * kDeg, Eigen::Vector3d::UnitX()).matrix();
  const Eigen::Vector3d w = attitude_rate_setpoint(R, Eigen::Vector3d::UnitZ(),
                                                   Eigen::Vector3d::UnitX(), g);
  EXPECT_NEAR(w.x(), 12.5 * kDeg, 1e-12);
  EXPECT_NEAR(w.y(), 0, 1e-12);
  EXPECT_NEAR(w.z(), 0, 1e-12);
}

TEST(AttitudeCascade, ALargeTiltIsCappedAsAWholeAndYawOnItsOwn) {
  const TrackerGains g = nominal_gains();
  // Tilted 90 degrees about an axis 30 degrees from body x, and 40 degrees of yaw left: the tilt
  // rate is the cap, 220 deg/s, about the same axis (the direction is kept); the yaw rate is
  // 2.5 x 40 degrees (under its cap of 200 deg/s).
  const Eigen::Vector3d axis(std::cos(30 * kDeg), std::sin(30 * kDeg), 0);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(-90 * kDeg, axis).matrix() *
                            Eigen::AngleAxisd(-40 * kDeg, Eigen::Vector3d::UnitZ()).matrix();
  const Eigen::Vector3d w = attitude_rate_setpoint(R, Eigen::Vector3d::UnitZ(),
                                                   Eigen::Vector3d::UnitX(), g);
  EXPECT_NEAR(std::hypot(w.x(), w.y()), 220 * kDeg, 1e-9);
  // In body axes the tilt axis is R^T axis = Rz(40 deg) Raxis(90 deg) axis = Rz(40 deg) axis:
  // at 30 + 40 = 70 degrees.
  EXPECT_NEAR(std::atan2(w.y(), w.x()), 70 * kDeg, 1e-9);
  EXPECT_NEAR(w.z(), 2.5 * 40 * kDeg, 1e-9);
  // Yaw alone beyond its cap: 100 degrees of yaw asks 250 deg/s, capped at 200.
  const Eigen::Matrix3d Ry = Eigen::AngleAxisd(-100 * kDeg, Eigen::Vector3d::UnitZ()).matrix();
  const Eigen::Vector3d wy = attitude_rate_setpoint(Ry, Eigen::Vector3d::UnitZ(),
                                                    Eigen::Vector3d::UnitX(), g);
  EXPECT_NEAR(wy.z(), 200 * kDeg, 1e-9);
  EXPECT_NEAR(std::hypot(wy.x(), wy.y()), 0, 1e-12);
}

TEST(AttitudeCascade, UpsideDownTurnsBackAtTheCap) {
  // Exactly upside down there is no shortest rotation; the body x axis serves, at the cap. The
  // old law's error, vee(Rd^T R - R^T Rd) / 2, is sin(angle) times its axis: zero upside down.
  const TrackerGains g = nominal_gains();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()).matrix();
  const Eigen::Vector3d w = attitude_rate_setpoint(R, Eigen::Vector3d::UnitZ(),
                                                   Eigen::Vector3d::UnitX(), g);
  // Turned about body y, its x axis points back: tilted about body x, it still does, so 180
  // degrees of yaw are left, asked at the yaw cap.
  EXPECT_NEAR(std::fabs(w.x()), 220 * kDeg, 1e-9);
  EXPECT_NEAR(w.y(), 0, 1e-9);
  EXPECT_NEAR(std::fabs(w.z()), 200 * kDeg, 1e-9);
}

// One drone of the model flown at `altitude` above the ground of a 1000 m box, released at rest
// with its body turned by `tilt` about the horizontal axis at `azimuth` (rad) and the tracker
// holding its start, for 8 s.
struct Recovery {
  double level_time = -1;   // (s) After which the tilt stays below 5 degrees (-1: never).
  double upset_time = 0;    // (s) After which it stays at most 55 degrees.
  double min_rotor_sum = 1e9;  // Smallest sum of the four rotor thrusts while armed (N).
  double min_altitude = 1e9;   // (m)
  double max_rate = 0;         // Largest |omega| (rad/s).
  double final_offset = 0;     // Distance from the start after 8 s (m).
};

Recovery recover(double tilt, double azimuth, double altitude) {
  const Scene s = parse_scene(R"(name = "flip"
[space]
lower = [0, 0, 0]
upper = [1000, 1000, 1000]
[[drone]]
start = [500, 500, )" + std::to_string(altitude) + R"(]
goal = [600, 500, )" + std::to_string(altitude) + "]\n" + testing::planner_table(), "flip.toml");
  const Vec3 start = s.drones[0].start;
  const ModelPtr model = compile_flight_model(s, {{start}}, false);
  mjData* d = mj_makeData(model.get());
  const Airframe a = read_airframe(model.get(), 0);
  const TrackerGains g = tracker_gains(a, s.flight);
  const Eigen::Vector3d axis(std::cos(azimuth), std::sin(azimuth), 0);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(tilt, axis));
  double* qp = d->qpos + a.qpos;
  qp[3] = q.w(), qp[4] = q.x(), qp[5] = q.y(), qp[6] = q.z();
  mj_forward(model.get(), d);
  Reference ref({start}, reference_limits(s.flight));
  TrackerState ts;
  const double dt = model->opt.timestep, gravity = -model->opt.gravity[2];
  Recovery out;
  bool level = false;
  while (d->time < 8) {
    const BodyState b = body_state(d, a);
    const Eigen::Vector4d u = track(b, gravity, a, g, ref.advance(dt), dt, ts);
    out.min_rotor_sum = std::min(out.min_rotor_sum, u.sum());
    out.min_altitude = std::min(out.min_altitude, b.position.z());
    out.max_rate = std::max(out.max_rate, b.omega.norm());
    const bool below = b.R(2, 2) > std::cos(5 * kDeg);
    if (below && !level) out.level_time = d->time;
    if (!below) out.level_time = -1;
    if (b.R(2, 2) < std::cos(55 * kDeg)) out.upset_time = d->time + dt;
    level = below;
    if (std::getenv("SWARMSIM_TRACE") && std::fmod(d->time + 1e-9, 0.05) < dt)
      std::printf("%.3f tilt %.1f rate %.2f z %.2f off %.2f u %.2f\n", d->time,
                  std::acos(std::clamp(b.R(2, 2), -1.0, 1.0)) / kDeg, b.omega.norm(),
                  b.position.z(), (b.position - Eigen::Vector3d(start.x, start.y, start.z)).norm(), u.sum());
    apply_wrench(d, a, b, u, nullptr);
    mj_step(model.get(), d);
  }
  out.final_offset = (body_state(d, a).position - Eigen::Vector3d(start.x, start.y, start.z)).norm();
  mj_deleteData(d);
  return out;
}

TEST(AttitudeRecovery, DronesStartedAt100To170DegreesOfTiltLevelOffAndHoldTheirPlace) {
  // Bounds, derived (docs/flight.md, "Attitude"): the body turns at most at the cap, 220 deg/s
  // (and a tenth: the rate loop is first order, so the rate overshoots its set-point only by what
  // the set-point's own fall leaves while braking), so back within 55 degrees (the commanded
  // limit, 52 degrees, and a margin) no sooner than (tilt - 55) / 242 deg/s. At the armed floor
  // (a quarter of the weight, 3.25 N) the rotors give 0.18 x 3.25 = 0.59 N m of roll
  // (16 rad/s^2) and 0.14 x 3.25 = 0.46 N m of pitch (18 rad/s^2): reaching the cap takes
  // 0.24 s, so no later than (tilt - 55) / 220 deg/s + 0.3 s. Then never beyond 55 degrees
  // again, level (below 5 degrees) within 3 s, back on its start.
  for (double tilt_deg : {100.0, 120.0, 140.0, 160.0, 170.0}) {
    for (double azimuth_deg : {0.0, 90.0, 45.0, 200.0}) {
      const Recovery r = recover(tilt_deg * kDeg, azimuth_deg * kDeg, 200);
      const std::string what = std::to_string(tilt_deg) + " deg about azimuth " +
                               std::to_string(azimuth_deg);
      EXPECT_GE(r.upset_time, (tilt_deg - 55) / 242) << what;
      EXPECT_LE(r.upset_time, (tilt_deg - 55) / 220 + 0.3) << what;
      ASSERT_GE(r.level_time, 0) << what << ": not level at the end";
      EXPECT_LE(r.level_time, 3.0) << what;
      // Armed, above the ground: never every rotor at zero; at least the floor.
      EXPECT_GE(r.min_rotor_sum, 0.25 * 1.325 * 9.81 * (1 - 1e-9)) << what;
      EXPECT_GT(r.min_altitude, 195) << what;
      EXPECT_LE(r.max_rate, 1.1 * 220 * kDeg) << what;
      EXPECT_LT(r.final_offset, 0.5) << what << ": did not come back to its start";
    }
  }
}

}  // namespace
}  // namespace swarmsim
