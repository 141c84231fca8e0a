// Flights against physics: hover, a straight leg within a derived cross-track bound, a path
// through an obstacle that must fail, and determinism.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"
#include "fly/flight.h"
#include "scene/scene.h"
#include "test_util.h"

namespace swarmsim {
namespace {

// One drone at 100 m altitude in a 1000 m box, no obstacles; `extra` is appended (TOML).
Scene one_drone(const std::string& extra = "") {
  return parse_scene(R"(name = "one"
[space]
lower = [0, 0, 0]
upper = [1000, 1000, 1000]
[[drone]]
start = [100, 500, 100]
goal = [600, 500, 100]
)" + testing::planner_table() + extra, "one.toml");
}

TEST(FlightTest, ADroneWaitsAtItsStartUntilItsDeparture) {
  // The same leg flown with departure 0 and 20 s: the late drone hovers on its start until 20 s
  // (it is at rest there, so nothing moves it), then flies what the early one flew, 20 s later:
  // arrival 20 s later to within a step, the time limit 20 s later (docs/flight.md).
  const Scene s = one_drone();
  const std::vector<Path> leg = {{s.drones[0].start, s.drones[0].goal}};
  const FlightResult early = fly(s, leg, {});
  FlightOptions late_options;
  late_options.departures = {20};
  const FlightResult late = fly(s, leg, late_options);
  ASSERT_TRUE(early.error.empty() && late.error.empty()) << early.error << late.error;
  const DroneSummary &a = early.summary.drones[0], &b = late.summary.drones[0];
  ASSERT_TRUE(a.reached_goal && b.reached_goal);
  EXPECT_EQ(a.departure, 0);
  EXPECT_EQ(b.departure, 20);
  EXPECT_NEAR(b.arrival_time, a.arrival_time + 20, s.flight.timestep + 1e-9);
  EXPECT_NEAR(b.max_tracking, a.max_tracking, 1e-3);
  EXPECT_TRUE(late.summary.pass) << late.summary.reasons.size();
  int waiting = 0;
  for (const LogRow& row : late.log) {
    if (row.time >= 20 - 1e-6) break;
    ++waiting;
    EXPECT_LT(distance(row.position, s.drones[0].start), 0.01) << "t = " << row.time;
    EXPECT_LT(distance(row.reference, s.drones[0].start), 1e-12) << "t = " << row.time;
  }
  EXPECT_EQ(waiting, 200);  // Rows every 0.1 s from 0 to 19.9 s.
  // flight.csv says which rows wait: those 200, and no other; no schedule to slip from.
  int flagged = 0;
  for (const LogRow& row : late.log) {
    flagged += row.waiting;
    EXPECT_EQ(row.waiting, row.time < 20 - 1e-6) << "t = " << row.time;
    EXPECT_TRUE(std::isnan(row.schedule_slip));
  }
  EXPECT_EQ(flagged, 200);
  // A schedule that does not fit, or a negative departure, is refused.
  FlightOptions bad;
  bad.departures = {1, 2};
  EXPECT_THROW(fly(s, leg, bad), InputError);
  bad.departures = {-1};
  EXPECT_THROW(fly(s, leg, bad), InputError);
}

TEST(FlightTest, HoverHoldsAltitudeForTenSeconds) {
  const Scene s = one_drone();
  FlightOptions o;
  o.max_time = 10;
  const Vec3 start = s.drones[0].start;
  const FlightResult r = fly(s, {{start}}, o);  // a one-point path: hold the start
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_NEAR(r.sim_time, 10, 1e-9);
  ASSERT_GE(r.log.size(), 100u);  // 10 Hz for 10 s
  for (const LogRow& row : r.log) {
    EXPECT_NEAR(row.position.z, start.z, 0.1) << "t = " << row.time;
    EXPECT_NEAR(row.position.x, start.x, 0.1);
    EXPECT_NEAR(row.position.y, start.y, 0.1);
  }
  EXPECT_EQ(r.summary.contacts.drone_ground, 0);
}

// Cross-track bound of a straight leg. With ideal attitude, the tracker's position error obeys
// e''' + 3w e'' + 3w^2 e' + w^3 e = delta'(t) for an unmodelled specific force delta (m/s^2), so
// e = h * delta with h the impulse response of s / (s + w)^3, h(t) = (t - w t^2 / 2) e^(-w t),
// and |e| <= max|delta| * integral |h| = max|delta| * 4 e^-2 / w^2 = 0.5413 max|delta| / w^2.
// The forces the tracker does not model: drag, at most 7.49 N / 1.325 kg = 5.65 m/s^2 at 15 m/s
// (mjcf_test), and the lag of the attitude loop behind a change of the feed-forward acceleration,
// at most the reference's a_max = 4 m/s^2. With w = 2 rad/s:
// bound = 0.5413 (5.65 + 4) / 4 = 1.31 m.
TEST(FlightTest, StraightLegStaysWithinDerivedCrossTrackBound) {
  const Scene s = one_drone();
  const double bound = 0.5413 * (7.489 / 1.325 + s.flight.max_accel) /
                       (s.flight.position_bandwidth * s.flight.position_bandwidth);
  EXPECT_NEAR(bound, 1.31, 0.01);
  const FlightResult r = fly(s, {{s.drones[0].start, s.drones[0].goal}}, {});
  ASSERT_TRUE(r.error.empty()) << r.error;
  const DroneSummary& d = r.summary.drones[0];
  EXPECT_LE(d.max_cross_track, bound);
  for (const LogRow& row : r.log) EXPECT_LE(row.cross_track, bound);
  EXPECT_TRUE(d.reached_goal);
  EXPECT_LE(distance(r.log.back().position, s.drones[0].goal), s.flight.goal_tolerance);
  // The C1 law takes 500 / 15 + 15 / 4 = 37.08 s and the smoothing window T - dt = 0.495 s more;
  // arrival counts from then (the drone is within 5 m of the goal earlier).
  EXPECT_GT(d.arrival_time, 33.0);
  EXPECT_LT(d.arrival_time, 37.08 + s.flight.reference_smoothing + 0.01);
  EXPECT_NEAR(d.flown_length, 500, 2.0);
  EXPECT_TRUE(r.summary.pass) << r.summary.reasons.size();
}

TEST(FlightTest, DiagonalClimbingLegHoldsYawAndTheBound) {
  // Along a diagonal, climbing leg the rotors' pitch and roll torques leave yaw little room; the
  // mixer must still keep yaw (held at 0) from drifting away: bounded on the way (the yaw torque
  // is what the rotors have left), back near 0 at rest. Without yaw control it drifts past 1 rad.
  const Scene s = parse_scene(R"(name = "diag"
[space]
lower = [0, 0, 0]
upper = [1000, 1000, 1000]
[[drone]]
start = [100, 100, 100]
goal = [700, 400, 250]
)" + testing::planner_table(), "diag.toml");
  FlightOptions o;
  o.frame_interval = 0.1;
  double worst_yaw = 0, last_yaw = 0;
  o.on_frame = [&](const mjModel*, const mjData* d, double) {
    const double* q = d->qpos + 3;  // (w, x, y, z)
    const double yaw = std::atan2(2 * (q[0] * q[3] + q[1] * q[2]), 1 - 2 * (q[2] * q[2] + q[3] * q[3]));
    worst_yaw = std::max(worst_yaw, std::fabs(yaw));
    last_yaw = yaw;
  };
  const FlightResult r = fly(s, {{s.drones[0].start, s.drones[0].goal}}, o);
  EXPECT_LT(worst_yaw, 0.5);
  EXPECT_LT(std::fabs(last_yaw), 0.15);
  EXPECT_LE(r.summary.drones[0].max_cross_track, 1.31);  // the bound derived above
  EXPECT_TRUE(r.summary.drones[0].reached_goal);
}

TEST(FlightTest, PathThroughAnObstacleTouchesItAndFails) {
  // A 30 m sphere centred on the straight line at x = 350.
  const Scene s = one_drone("[[obstacle]]\ncenter = [350, 500, 100]\nradius = 30\n");
  FlightOptions o;
  o.max_time = 40;
  const FlightResult r = fly(s, {{s.drones[0].start, s.drones[0].goal}}, o);
  ASSERT_TRUE(r.error.empty()) << r.error;
  const DroneSummary& d = r.summary.drones[0];
  EXPECT_LT(d.min_clearance, 0);
  EXPECT_EQ(d.min_clearance_obstacle, 0);
  EXPECT_GE(d.contacts.drone_obstacle, 1);
  EXPECT_GE(r.summary.contacts.drone_obstacle, 1);
  ASSERT_FALSE(r.summary.contact_events.empty());
  EXPECT_EQ(r.summary.contact_events[0].other, "obstacle1");
  // The contact happens near the sphere's surface, x = 350 - 30 = 320 m, at about
  // (220 m - 28 m) / 15 m/s + 3.75 s = 16.5 s.
  EXPECT_NEAR(r.summary.contact_events[0].time, 16.5, 1.5);
  EXPECT_FALSE(r.summary.pass);
}

// Two drones in a 1000 m box: drone 0 from (100, 480, 100) to (300, 480, 100), drone 1 from
// start1 to goal1; `extra` is appended (TOML).
Scene two_drones(Vec3 start1, Vec3 goal1, const std::string& extra = "") {
  auto v = [](Vec3 p) {
    return "[" + std::to_string(p.x) + ", " + std::to_string(p.y) + ", " + std::to_string(p.z) + "]";
  };
  return parse_scene("name = \"two\"\n[space]\nlower = [0, 0, 0]\nupper = [1000, 1000, 1000]\n"
                     "[[drone]]\nstart = [100, 480, 100]\ngoal = [300, 480, 100]\n[[drone]]\nstart = " +
                         v(start1) + "\ngoal = " + v(goal1) + "\n" + testing::planner_table() + extra,
                     "two.toml");
}

// The O(n) wrench model (rotor and drag wrench written to the free joints by swarmsim) against
// MuJoCo's per-rotor model (four site motors a drone, MuJoCo's ellipsoid drag): the same flight
// to rounding. Two drones, a climbing corner and a reversal, with drag and with wind.
TEST(FlightTest, WrenchModelFliesAsThePerRotorModel) {
  const Scene s = two_drones({100, 560, 100}, {100.5, 560, 100}, "[flight]\nadded_mass_moment = true\n[disturbance]\nwind = [3, -2, 0.5]\n");
  const std::vector<Path> paths = {{s.drones[0].start, {200, 480, 150}, s.drones[0].goal},
                                   {s.drones[1].start, {300, 560, 100}, s.drones[1].goal}};
  FlightOptions actuated;
  actuated.actuated = true;
  const FlightResult w = fly(s, paths, {}), a = fly(s, paths, actuated);
  EXPECT_EQ(w.summary.force_model, "wrench");
  EXPECT_EQ(a.summary.force_model, "actuators");
  ASSERT_EQ(w.log.size(), a.log.size());
  double worst = 0;
  for (std::size_t k = 0; k < w.log.size(); ++k) {
    ASSERT_EQ(w.log[k].drone, a.log[k].drone);
    worst = std::max(worst, distance(w.log[k].position, a.log[k].position));
  }
  EXPECT_LT(worst, 1e-6) << "largest difference " << worst << " m";
  EXPECT_TRUE(w.summary.pass);
  EXPECT_TRUE(a.summary.pass);
}

TEST(FlightTest, TwoDronesSameInputSameLog) {
  const Scene s = two_drones({100, 520, 100}, {300, 520, 110});
  const std::vector<Path> paths = {{s.drones[0].start, {200, 500, 100}, s.drones[0].goal},
                                   {s.drones[1].start, s.drones[1].goal}};
  const FlightResult a = fly(s, paths, {}), b = fly(s, paths, {});
  EXPECT_EQ(flight_csv(a.log), flight_csv(b.log));
  EXPECT_EQ(a.steps, b.steps);
  // Drone 0 bends towards drone 1's line: they come closer than the initial 40 m.
  EXPECT_LT(a.summary.drones[0].min_separation, 40);
  EXPECT_EQ(a.summary.drones[0].min_separation_drone, 1);
}

// 40 drones (three chunks of the step pool or more) in light Dryden turbulence with sensor
// noise, motor lag and scattered thrust and mass, one of them flown into an obstacle (a crash and
// a frozen hull) and two into each other.
std::pair<Scene, std::vector<Path>> pool_scene() {
  std::string toml = "name = \"pool\"\n[space]\nlower = [0, 0, 0]\nupper = [800, 800, 300]\n"
                     "[[obstacle]]\ncenter = [400, 100, 100]\nradius = 10\n";
  for (int i = 0; i < 40; ++i) {
    const double y = 100 + 15 * i;
    toml += "[[drone]]\nstart = [100, " + std::to_string(y) + ", 100]\ngoal = [700, " +
            std::to_string(y) + ", 100]\n";
  }
  Scene s = parse_scene(toml + testing::planner_table() + "[disturbance]\nturbulence = \"light\"\n"
                        "motor_time_constant = 0.03\nthrust_scatter = 0.02\nmass_scatter = 0.02\n",
                        "pool.toml");
  s.disturbance.sensor_noise.position = 0.3;
  s.disturbance.sensor_noise.rate = 0.01;
  std::vector<Path> paths;
  for (const Drone& d : s.drones) paths.push_back({d.start, d.goal});
  // Drone 1 flies through the obstacle; drones 21 and 22 both turn through one point and meet.
  paths[20] = {s.drones[20].start, {400, 407.5, 100}, s.drones[20].goal};
  paths[21] = {s.drones[21].start, {400, 407.5, 100}, s.drones[21].goal};
  return {s, paths};
}

// The step pool shares each step's drones among threads; a drone's work touches only its own
// state, so 1, 2 and 3 threads fly the same numbers, byte for byte, on pool_scene().
TEST(FlightTest, ThreadCountChangesNoNumber) {
  const auto [s, paths] = pool_scene();
  FlightOptions options;
  options.max_time = 80;
  const FlightResult one = fly(s, paths, options);
  ASSERT_TRUE(one.error.empty()) << one.error;
  EXPECT_FALSE(one.summary.pass);  // The crash and the collision are there to be flown.
  for (int threads : {2, 3}) {
    options.threads = threads;
    FlightResult many = fly(s, paths, options);
    ASSERT_TRUE(many.error.empty()) << many.error;
    many.summary.wall_seconds = one.summary.wall_seconds;  // The one number that may differ.
    EXPECT_EQ(flight_csv(many.log), flight_csv(one.log)) << threads << " threads";
    EXPECT_EQ(summary_json(many.summary), summary_json(one.summary)) << threads << " threads";
    EXPECT_EQ(many.steps, one.steps);
  }
  options.threads = 0;
  EXPECT_THROW(fly(s, paths, options), InputError);
}

// A large swarm flies in parts, each drone in the model of its part; drones of two parts that
// may touch each other merge the parts into the whole swarm's model. The parts change no number:
// the pool's 40 drones in 40 parts (drone 1's crash in its own, drones 21 and 22 meeting from
// two) fly byte for byte what one model flies, on 1 and 2 threads.
TEST(FlightTest, PartsChangeNoNumber) {
  const auto [s, paths] = pool_scene();
  FlightOptions options;
  options.max_time = 80;
  const FlightResult one = fly(s, paths, options);
  ASSERT_TRUE(one.error.empty()) << one.error;
  EXPECT_EQ(one.parts, 1);
  EXPECT_EQ(one.merged_time, -1);
  options.drones_per_part = 1;
  for (int threads : {1, 2}) {
    options.threads = threads;
    FlightResult parts = fly(s, paths, options);
    ASSERT_TRUE(parts.error.empty()) << parts.error;
    EXPECT_EQ(parts.parts, 40);
    // Drones 21 and 22 meet at x = 400 m, 300 m from their starts (20 s at 15 m/s): the parts
    // merge shortly before they touch (within 2 guards, under 2 m, closing at under 1 m/s).
    const double contact = one.summary.drones[20].first_drone_contact;
    EXPECT_GT(contact, 15);
    EXPECT_LT(parts.merged_time, contact);
    EXPECT_GT(parts.merged_time, contact - 3);
    parts.summary.wall_seconds = one.summary.wall_seconds;
    EXPECT_EQ(flight_csv(parts.log), flight_csv(one.log)) << threads << " threads";
    EXPECT_EQ(summary_json(parts.summary), summary_json(one.summary)) << threads << " threads";
  }
  // 4 parts of 10: drones 21 and 22 share one, and no drones of two parts come near.
  options.drones_per_part = 10;
  FlightResult four = fly(s, paths, options);
  EXPECT_EQ(four.parts, 4);
  EXPECT_EQ(four.merged_time, -1);
  four.summary.wall_seconds = one.summary.wall_seconds;
  EXPECT_EQ(flight_csv(four.log), flight_csv(one.log));
}

// A flight in parts that diverges names the drone and MuJoCo's own text of the warning. The
// divergence is fly_fault_test's: 1 s steps in 10 m/s of crosswind; a drone flying across the
// wind diverges at 6 s, drones hovering on their starts (start = goal) do not within 60 s.
// Sixteen drones, each its own part, on two threads, each in turn the diverging one. (Its speed
// before the warning widens its guard, so the parts merge a step before it: the text the error
// gives is then the whole model's. Each part keeps the text its own step raised, whichever
// thread stepped it, for a part that warns unmerged.)
TEST(FlightTest, ADivergingSwarmInPartsNamesTheDroneAndMuJoCosText) {
  const Scene across = one_drone(
      "[flight]\nmax_time = 60\nattitude_bandwidth = 50.0\ntimestep = 1.0\ncheck_gains = false\n"
      "[disturbance]\nwind = [0, 10, 0]\n");
  FlightOptions options;
  options.drones_per_part = 1;
  options.threads = 2;
  constexpr int kDrones = 16;
  for (int diverging = 0; diverging < kDrones; ++diverging) {
    // The others hover 200 m and more above it and from each other.
    Scene s = across;
    s.drones.clear();
    for (int i = 0, h = 0; i < kDrones; ++i) {
      if (i == diverging) {
        s.drones.push_back(across.drones[0]);
        continue;
      }
      const Vec3 at{200.0 + 300 * (h % 3), 500, 300.0 + 150 * (h / 3)};
      s.drones.push_back({at, at});
      ++h;
    }
    std::vector<Path> paths;
    for (const Drone& d : s.drones) paths.push_back({d.start, d.goal});
    for (int run = 0; run < 2; ++run) {
      const FlightResult r = fly(s, paths, options);
      ASSERT_EQ(r.parts, kDrones);
      EXPECT_EQ(r.merged_time, 5);
      const std::string named = "MuJoCo warning 'bad qacc' on drone " + std::to_string(diverging + 1);
      ASSERT_NE(r.error.find("flight stopped at t = 6.000 s: " + named), std::string::npos) << r.error;
      EXPECT_NE(r.error.find(" (Nan, Inf or huge value in QACC at DOF "), std::string::npos)
          << "drone " << diverging + 1 << ", run " << run << ": " << r.error;
    }
  }
}

TEST(FlightTest, FramesEveryIntervalOfSimulatedTime) {
  const Scene s = one_drone();
  FlightOptions o;
  o.max_time = 2;
  o.frame_interval = 0.5;
  std::vector<double> times;
  o.on_frame = [&](const mjModel* m, const mjData* d, double t) {
    EXPECT_EQ(d->time, t);
    EXPECT_GE(mj_name2id(m, mjOBJ_BODY, "drone1"), 0);
    times.push_back(t);
  };
  fly(s, {{s.drones[0].start, s.drones[0].goal}}, o);
  // t = 0, 0.5, 1, 1.5, 2, then the final state (2 again).
  ASSERT_EQ(times.size(), 6u);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(times[k], 0.5 * k, 1e-9);
}

TEST(FlightTest, WrongNumberOfPathsIsBadInput) {
  const Scene s = one_drone();
  EXPECT_THROW(fly(s, {}, {}), InputError);
}

}  // namespace
}  // namespace swarmsim
