// The flight's verdict against physics on paths that are not nice: reversals (the paper iSCA
// plan's own), a 1 m zig-zag, a long vertical descent, legs on the ground, corners next to
// obstacles; the promise that a certified plan never touches anything in a nominal flight, on
// scenes made to break it; and a seeded property test of full flights on hostile polylines.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"
#include "common/rng.h"
#include "fly/flight.h"
#include "fly/metrics.h"
#include "hostile_paths.h"
#include "plan/feasibility.h"
#include "scene/scene.h"
#include "test_util.h"

namespace swarmsim {
namespace {

// A scene of `drones` drones in box [lower, upper] with `obstacles`; starts and goals given.
Scene box_scene(Vec3 lower, Vec3 upper, const std::vector<Path>& paths,
                const std::vector<Obstacle>& obstacles = {}) {
  return testing::box_scene(lower, upper, paths, obstacles, 1, "verdict");
}

// Every logged value finite.
bool log_finite(const FlightResult& r) {
  for (const LogRow& row : r.log) {
    const double sum = row.position.x + row.position.y + row.position.z + row.velocity.x +
                       row.velocity.y + row.velocity.z + row.reference.x + row.reference.y +
                       row.reference.z + row.tracking_error + row.cross_track + row.tilt_deg;
    if (!std::isfinite(sum)) return false;
  }
  return true;
}

std::string reasons(const FlightResult& r) {
  std::string out;
  for (const std::string& s : r.summary.reasons) out += "\n  " + s;
  return out;
}

TEST(FlightVerdictTest, ExactReversalIsFlownWithoutLeavingTheLine) {
  // Out 200 m and back, 100 m up: the reference stops on the vertex; the drone never overshoots
  // it by more than the corridor and passes.
  const Path p = {{50, 100, 100}, {250, 100, 100}, {50.001, 100, 100}};
  const Scene s = box_scene({0, 0, 0}, {300, 200, 200}, {p});
  const FlightResult r = fly(s, {p}, {});
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_TRUE(log_finite(r));
  EXPECT_TRUE(r.summary.pass) << reasons(r);
  double x_max = 0;
  for (const LogRow& row : r.log) x_max = std::max(x_max, row.position.x);
  EXPECT_LT(x_max, 250 + s.flight.corridor);
  EXPECT_GT(x_max, 249);
  EXPECT_TRUE(r.summary.drones[0].certified);
}

// A loop whose goal lies 3 m from its start: the drone is within the 5 m tolerance at t = 0, but
// it has not arrived until its reference has come round (the verdict once passed it at t = 0).
TEST(FlightVerdictTest, LoopBackToTheStartArrivesOnlyAtTheEnd) {
  const Path p = {{100, 500, 50}, {600, 500, 50}, {600, 900, 50}, {103, 500, 50}};
  Scene s = box_scene({0, 0, 0}, {1000, 1000, 200}, {p});
  s.flight.max_time = 20;  // Stopped on the first leg, 300 m out: not arrived.
  const FlightResult cut = fly(s, {p}, {});
  EXPECT_FALSE(cut.summary.pass);
  EXPECT_FALSE(cut.summary.drones[0].reached_goal);
  EXPECT_LT(cut.summary.drones[0].arrival_time, 0);
  EXPECT_GT(cut.summary.drones[0].final_goal_distance, 200);
  ASSERT_EQ(cut.summary.drones[0].failures.size(), 1u);
  EXPECT_EQ(cut.summary.drones[0].failures[0], "not_arrived");
  // Flown whole (about 1540 m at 15 m/s), it arrives at the end.
  s.flight.max_time = 0;
  const FlightResult whole = fly(s, {p}, {});
  EXPECT_TRUE(whole.summary.pass) << reasons(whole);
  EXPECT_GT(whole.summary.drones[0].arrival_time, 1540 / 15.0);
  EXPECT_LE(whole.summary.drones[0].final_goal_distance, s.flight.goal_tolerance);
}

// Collision detection switched off where no contact can happen changes nothing: a flight that
// touches an obstacle and the ground, logged every step, equals the one that detects every step.
TEST(FlightVerdictTest, GatedCollisionDetectionChangesNoNumber) {
  const Obstacle ob{{150, 100, 60}, 20};
  const Path p = {{50, 100, 60}, {250, 100, 60}, {300, 100, 0.3}, {350, 100, 40}};
  const Scene s = box_scene({0, 0, 0}, {400, 200, 200}, {p}, {ob});
  FlightOptions gated, every_step;
  gated.log_interval = every_step.log_interval = s.flight.timestep;
  every_step.gate_collisions = false;
  const FlightResult a = fly(s, {p}, gated), b = fly(s, {p}, every_step);
  ASSERT_GT(a.summary.contacts.drone_obstacle + a.summary.contacts.drone_ground, 0);
  EXPECT_EQ(a.summary.contacts.drone_obstacle, b.summary.contacts.drone_obstacle);
  EXPECT_EQ(a.summary.contacts.drone_ground, b.summary.contacts.drone_ground);
  ASSERT_EQ(a.log.size(), b.log.size());
  for (std::size_t k = 0; k < a.log.size(); ++k) {
    ASSERT_EQ(a.log[k].position.x, b.log[k].position.x) << k;
    ASSERT_EQ(a.log[k].position.y, b.log[k].position.y) << k;
    ASSERT_EQ(a.log[k].position.z, b.log[k].position.z) << k;
    ASSERT_EQ(a.log[k].velocity.z, b.log[k].velocity.z) << k;
  }
  EXPECT_EQ(a.summary.drones[0].min_clearance, b.summary.drones[0].min_clearance);
  EXPECT_EQ(a.summary.drones[0].min_ground_clearance, b.summary.drones[0].min_ground_clearance);
  EXPECT_EQ(a.summary.drones[0].max_tilt_deg, b.summary.drones[0].max_tilt_deg);
}

// A path with a leg on the ground, flown at 1 m/s: the drone bounces along it, then slides on
// it never upside down, and the crash rule that freezes it is the 1 s of contact on end (at 20
// steps or more), not the flip.
TEST(FlightVerdictTest, DroneSlidingOnTheGroundIsFrozenAfterOneSecondOfContact) {
  const Path p = {{50, 100, 30}, {60, 100, 0}, {300, 100, 0}, {350, 100, 30}};
  Scene s = box_scene({0, 0, 0}, {400, 200, 200}, {p}, {});
  s.flight.cruise_speed = 1;
  FlightOptions o;
  o.log_interval = s.flight.timestep;
  const FlightResult r = fly(s, {p}, o);
  ASSERT_TRUE(r.error.empty()) << r.error;
  const DroneSummary& a = r.summary.drones[0];
  ASSERT_GE(a.first_ground_contact, 0);
  ASSERT_GE(a.crash_time, 0);
  EXPECT_LT(a.max_tilt_deg, 90);
  EXPECT_GE(a.crash_time, a.first_ground_contact + 1 - 1e-9);
  EXPECT_EQ(r.summary.ended, "every drone not at its goal has crashed");
}

// A drone flown into an obstacle has crashed once it has touched it for 1 s, or sooner when the
// hit has turned it upside down (this one, head on at cruise speed: 35 ms after the contact): it
// is frozen where it came to rest (no divergence of a wreck pushing into the sphere), the other
// drone's flight goes on and passes, and the flight ends when that one has arrived.
TEST(FlightVerdictTest, CrashedDroneIsFrozenAndTheOthersFlyOn) {
  const Obstacle ob{{200, 100, 60}, 30};
  const Path into = {{50, 100, 60}, {350, 100, 60}};
  const Path clear = {{50, 300, 60}, {350, 300, 60}};
  const Scene s = box_scene({0, 0, 0}, {400, 400, 200}, {into, clear}, {ob});
  const FlightResult r = fly(s, {into, clear}, {});
  ASSERT_TRUE(r.error.empty()) << r.error;
  const DroneSummary& a = r.summary.drones[0];
  const DroneSummary& b = r.summary.drones[1];
  EXPECT_GT(a.contacts.drone_obstacle, 0);
  ASSERT_GE(a.crash_time, 0);
  EXPECT_GE(a.crash_time, a.first_obstacle_contact);
  EXPECT_LT(a.crash_time, a.first_obstacle_contact + 0.2);
  EXPECT_GT(a.max_tilt_deg, 90);  // Upside down when frozen.
  EXPECT_FALSE(a.reached_goal);
  EXPECT_TRUE(b.failures.empty()) << reasons(r);
  EXPECT_TRUE(b.reached_goal);
  EXPECT_EQ(r.summary.ended, "every drone not at its goal has crashed");
  // Frozen: every row after the crash has the same position, next to the sphere.
  Vec3 at;
  bool seen = false;
  for (const LogRow& row : r.log) {
    if (row.drone != 0 || row.time < a.crash_time + 0.05) continue;
    if (!seen) at = row.position, seen = true;
    EXPECT_EQ(row.position.x, at.x) << row.time;
    EXPECT_EQ(row.position.z, at.z) << row.time;
  }
  ASSERT_TRUE(seen);
  EXPECT_LT(distance(at, ob.center), ob.radius + 1.0);
  // It ended when the other drone had arrived and settled, long before the time limit.
  EXPECT_LT(r.sim_time, b.arrival_time + 30);
}

TEST(FlightVerdictTest, PaperIscaReversalOnTheBoxFacesFliesFinite) {
  // The 180-degree reversal of `plan scenes/paper.toml --algo isca --seed 3`, drone 5, on the
  // faces y = z = 16000 of the paper's box (the fillet there used to give NaN rotor commands).
  Scene s = load_scene(testing::source_path("scenes/paper.toml"));
  const Path p = {{9626.666184107955, 16000, 16000},
                  {12085.149864772176, 16000, 16000},
                  {10192.606012599557, 16000, 16000}};
  s.drones = {{p.front(), p.back()}};
  const FlightResult r = fly(s, {p}, {});
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_TRUE(log_finite(r));
  const DroneSummary& d = r.summary.drones[0];
  EXPECT_TRUE(d.reached_goal);
  EXPECT_LT(d.max_cross_track, s.flight.corridor);
  EXPECT_LT(d.corridor_exit_time, 0);
  // On the faces, within the corridor: inside the flying space widened by the corridor.
  EXPECT_LT(d.space_exit_time, 0);
  EXPECT_TRUE(r.summary.pass) << reasons(r);
}

TEST(FlightVerdictTest, OneMetreZigZagIsFlownOnThePlan) {
  // 1 m amplitude, 2 m pitch, 20 corners above 90 degrees: stops at each, within the corridor
  // (the old reference cut them all and flew a smooth line well off the plan).
  Path p = {{10, 50, 50}};
  for (int k = 1; k <= 20; ++k) p.push_back({10 + 2.0 * k, 50 + (k % 2 ? 1.0 : 0.0), 50});
  const Scene s = box_scene({0, 0, 0}, {100, 100, 100}, {p});
  const FlightResult r = fly(s, {p}, {});
  ASSERT_TRUE(r.error.empty()) << r.error;
  const DroneSummary& d = r.summary.drones[0];
  EXPECT_TRUE(r.summary.pass) << reasons(r);
  EXPECT_LT(d.max_cross_track, 0.5);  // A metre-scale path is flown at metre-scale accuracy.
}

TEST(FlightVerdictTest, LongVerticalDescentArrivesWithinTheCorridor) {
  // 500 m straight down at the 6 m/s descent rate: t = 500 / 6 + 6 / 4 = 84.8 s, tracking error
  // small (the old 15 m/s reference outran the thrust floor by kilometres on such legs).
  const Path p = {{100, 100, 520}, {100, 100, 20}};
  const Scene s = box_scene({0, 0, 0}, {200, 200, 600}, {p});
  const FlightResult r = fly(s, {p}, {});
  ASSERT_TRUE(r.error.empty()) << r.error;
  const DroneSummary& d = r.summary.drones[0];
  EXPECT_TRUE(r.summary.pass) << reasons(r);
  EXPECT_NEAR(d.arrival_time, 500 / 6.0 + 6 / 4.0, 3.0);
  EXPECT_LT(d.max_tracking, 2.0);
  double vz_min = 0;
  for (const LogRow& row : r.log) vz_min = std::min(vz_min, row.velocity.z);
  EXPECT_GT(vz_min, -6.0 * 1.1);
}

TEST(FlightVerdictTest, GroundLegIsNotCertifiedAndFailsOnTheGround) {
  // Waypoints on the ground z = 0: the certificate refuses them (ground margin), and the flight
  // fails for touching the ground, not for physics (no exit 4).
  const Path p = {{10, 10, 0}, {60, 10, 0}, {60, 60, 0}};
  const Scene s = box_scene({0, 0, 0}, {100, 100, 50}, {p});
  const std::vector<DroneFeasibility> f = check_feasibility(s, {p});
  EXPECT_FALSE(f[0].certified);
  EXPECT_GT(f[0].ground_crossings, 0);
  const FlightResult r = fly(s, {p}, {});
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_FALSE(r.summary.pass);
  EXPECT_GT(r.summary.drones[0].contacts.drone_ground, 0);
  EXPECT_LT(r.summary.drones[0].min_ground_clearance, 0);
  bool said = false;
  for (const std::string& why : r.summary.reasons) said |= why.find("touched the ground") != std::string::npos;
  EXPECT_TRUE(said) << reasons(r);
}

TEST(FlightVerdictTest, VerdictCatchesACorridorExitItCannotHide) {
  // A corridor of 0.05 m is below what the tracker holds through a corner at 90 degrees: the
  // verdict says so, with the time and the drone.
  const Path p = {{20, 20, 50}, {150, 20, 50}, {150, 150, 50}};
  Scene s = box_scene({0, 0, 0}, {200, 200, 100}, {p});
  s.flight.corridor = 0.05;
  const FlightResult r = fly(s, {p}, {});
  ASSERT_TRUE(r.error.empty()) << r.error;
  const DroneSummary& d = r.summary.drones[0];
  EXPECT_GT(d.max_cross_track, 0.05);
  EXPECT_GE(d.corridor_exit_time, 0);
  EXPECT_FALSE(r.summary.pass);
  bool said = false;
  for (const std::string& why : r.summary.reasons)
    said |= why.find("drone 1 left its 0.05 m corridor at t =") != std::string::npos;
  EXPECT_TRUE(said) << reasons(r);
}

TEST(FlightVerdictTest, SettingsBeyondTheAirframeAreBadInput) {
  // 25 m/s: level drag alone is 15.7 m/s^2, beyond the 9.89 m/s^2 that 80 % of the 0.9 rad
  // tilt limit gives at hover thrust (g tan 0.9 = 12.36); 12 m/s^2 of braking is beyond it too.
  const Path p = {{20, 20, 50}, {150, 20, 50}};
  Scene fast = box_scene({0, 0, 0}, {200, 200, 100}, {p});
  fast.flight.cruise_speed = 25;
  try {
    fly(fast, {p}, {});
    FAIL() << "25 m/s was flown";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("field 'flight.cruise_speed'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("15.70 m/s^2"), std::string::npos) << e.what();
  }
  Scene hard = box_scene({0, 0, 0}, {200, 200, 100}, {p});
  hard.flight.max_accel = 12;
  EXPECT_THROW(fly(hard, {p}, {}), InputError);
  // The defaults fit: 5.65 + 4 = 9.65 m/s^2.
  Scene nominal = box_scene({0, 0, 0}, {200, 200, 100}, {p});
  EXPECT_NO_THROW(fly(nominal, {p}, {}));
}

TEST(FlightVerdictTest, HeadwindIsWaitedForNotCutThrough) {
  // 12 m/s of headwind on the first leg of a corner with an obstacle inside it at the margin:
  // the drone falls behind its reference; the governor holds the reference instead of letting
  // the drone cut the corner to catch up. It arrives late, clear of the obstacle, in corridor.
  const Path p = {{250, 50, 60}, {50, 50, 60}, {50, 250, 60}};
  const double margin = certificate_rules(box_scene({0, 0, 0}, {10, 10, 10}, {{{1, 1, 6}, {2, 1, 6}}}))
                            .obstacle_margin;
  const double R = 10, gap = R + margin + 0.05;
  Scene s = box_scene({0, 0, 0}, {300, 300, 120}, {p}, {{{50 + gap, 50 + gap, 60}, R}});
  s.disturbance.wind = {12, 0, 0};
  ASSERT_TRUE(check_feasibility(s, {p})[0].certified);
  const FlightResult r = fly(s, {p}, {});
  ASSERT_TRUE(r.error.empty()) << r.error;
  const DroneSummary& d = r.summary.drones[0];
  EXPECT_TRUE(r.summary.pass) << reasons(r);
  EXPECT_GT(d.min_clearance, 0);
  EXPECT_LE(d.max_cross_track, s.flight.corridor);
  Scene calm = s;
  calm.disturbance.wind = {0, 0, 0};
  const FlightResult still = fly(calm, {p}, {});
  EXPECT_GT(d.arrival_time, still.summary.drones[0].arrival_time + 1) << "no wait in the wind";
}

// headwind_headroom() against physics: a 1400 m straight leg at the default 15 m/s, in a steady
// headwind 1 m/s within the headroom and 1.5 m/s beyond it. Within, the drone holds its speed
// (it arrives within 0.5 s of its arrival in still air).
// Beyond, its ground speed is at most 15 - 1.5 = 13.5 m/s on the leg's cruise (about 1300 m),
// so it arrives at least 1300 / 13.5 - 1300 / 15 = 9.6 s later than in still air: 5 s asked.
TEST(FlightVerdictTest, AHeadwindWithinTheHeadroomIsHeldAndOneBeyondItIsNot) {
  Scene s = box_scene({0, 0, 0}, {1500, 300, 120}, {{{50, 150, 60}, {1450, 150, 60}}});
  const double headroom = headwind_headroom(s);
  ASSERT_GT(headroom, 1.5);
  ASSERT_LT(headroom, 15);
  const std::vector<Path> p = {{s.drones[0].start, s.drones[0].goal}};
  auto arrival = [&](double headwind) {
    Scene w = s;
    w.disturbance.wind = {-headwind, 0, 0};
    const FlightResult r = fly(w, p, {});
    EXPECT_TRUE(r.error.empty()) << r.error;
    EXPECT_TRUE(r.summary.drones[0].reached_goal) << "headwind " << headwind;
    return r.summary.drones[0].arrival_time;
  };
  const double still = arrival(0);
  EXPECT_LE(arrival(headroom - 1), still + 0.5) << "headroom " << headroom;
  EXPECT_GE(arrival(headroom + 1.5), still + 5) << "headroom " << headroom;
  // Without drag nothing holds it back.
  s.flight.drag = false;
  EXPECT_TRUE(std::isinf(headwind_headroom(s)));
}

// Three drones, each turning a right-angle corner with an obstacle inside the corner at just
// over the certificate's margin from both legs (and the one at 6.6 m of the old certificate,
// whose filleted reference cut the corner into the obstacle).
TEST(FlightVerdictTest, CornerNextToAnObstacleIsNotCut) {
  std::vector<Path> paths;
  std::vector<Obstacle> obstacles;
  const double R = 10;
  const double margin =
      certificate_rules(box_scene({0, 0, 0}, {10, 10, 10}, {{{1, 1, 6}, {2, 1, 6}}})).obstacle_margin;
  for (int i = 0; i < 3; ++i) {
    const double y0 = 50 + 150 * i;
    const Vec3 corner{250, y0, 60};
    paths.push_back({{50, y0, 60}, corner, {250, y0 + 120, 60}});
    // Inside the corner, at distance R + margin + 0.05 m from both legs.
    const double gap = R + margin + 0.05;
    obstacles.push_back({{corner.x - gap, corner.y + gap, 60}, R});
  }
  const Scene s = box_scene({0, 0, 0}, {400, 500, 150}, paths, obstacles);
  for (const DroneFeasibility& f : check_feasibility(s, paths)) EXPECT_TRUE(f.certified) << f.why;
  const FlightResult r = fly(s, paths, {});
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_TRUE(r.summary.pass) << reasons(r);
  EXPECT_EQ(r.summary.contacts.drone_obstacle, 0);
  for (const DroneSummary& d : r.summary.drones) EXPECT_GT(d.min_clearance, 0);
}

// The promise, on scenes built to break it: random obstacles, and paths with sharp corners,
// reversals and vertical legs that the certificate passes with little to spare (clearance
// within 1 m of the margin); every certified path is flown, and none touches anything.
TEST(FlightVerdictTest, CertifiedPlansNeverTouchAnythingInNominalFlight) {
  const std::uint64_t seed = 77;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  Rng rng(seed);
  int flown = 0, tight = 0;
  for (int trial = 0; trial < 400 && flown < 40; ++trial) {
    const Vec3 lower{0, 0, 0}, upper{200, 200, 120};
    // Three to five waypoints, sharp turns likely.
    Path p;
    const int n = 3 + static_cast<int>(rng.below(3));
    for (int k = 0; k < n; ++k)
      p.push_back({rng.uniform(20, 180), rng.uniform(20, 180), rng.uniform(8, 110)});
    if (trial % 4 == 0) p[2] = p[0] + 1e-3 * (p[1] - p[0]);  // a reversal
    if (trial % 4 == 1) p[1] = {p[0].x, p[0].y, rng.uniform(8, 110)};  // a vertical leg
    // Obstacles placed against the path: a sphere touching the margin of a segment corner.
    std::vector<Obstacle> obstacles;
    const Scene probe = box_scene(lower, upper, {p});
    const double margin = certificate_rules(probe).obstacle_margin;
    for (int k = 1; k + 1 < n; ++k) {
      const double R = rng.uniform(3, 15);
      // On the inside of corner k, along the bisector, just outside the margin of both legs.
      const Vec3 u1 = (1 / norm(p[k] - p[k - 1])) * (p[k] - p[k - 1]);
      const Vec3 u2 = (1 / norm(p[k + 1] - p[k])) * (p[k + 1] - p[k]);
      Vec3 in = u2 - u1;
      if (norm(in) < 1e-6) continue;
      in = (1 / norm(in)) * in;
      Vec3 c = p[k] + (R + margin) * in;
      // Push it out until every segment clears the margin, then by a random 0-1 m more.
      auto clearance = [&](Vec3 centre) {
        double best = 1e18;
        for (std::size_t j = 0; j + 1 < p.size(); ++j)
          best = std::min(best, point_segment_distance(centre, p[j], p[j + 1]) - R);
        return best;
      };
      for (int it = 0; it < 200 && clearance(c) < margin; ++it) c = c + 0.25 * in;
      c = c + rng.uniform(0, 1.0) * in;
      if (c.z - R > 0 && clearance(c) >= margin) obstacles.push_back({c, R});
    }
    Scene s;
    try {
      s = box_scene(lower, upper, {p}, obstacles);
    } catch (const std::exception&) {
      continue;  // A start or goal inside an obstacle: not a scene.
    }
    const DroneFeasibility f = check_feasibility(s, {p})[0];
    if (!f.certified) continue;
    tight += f.min_clearance < margin + 1.0;
    const FlightResult r = fly(s, {p}, {});
    ++flown;
    ASSERT_TRUE(r.error.empty()) << "trial " << trial << ": " << r.error;
    const DroneSummary& d = r.summary.drones[0];
    EXPECT_EQ(r.summary.contacts.drone_obstacle + r.summary.contacts.drone_ground, 0)
        << "trial " << trial << reasons(r);
    EXPECT_GT(d.min_clearance, 0) << "trial " << trial;
    EXPECT_GT(d.min_ground_clearance, 0) << "trial " << trial;
    EXPECT_TRUE(r.summary.pass) << "trial " << trial << reasons(r);
  }
  EXPECT_GE(flown, 40);
  EXPECT_GE(tight, 20);  // Most passed within a metre of the margin: the scenes are tight.
}

// Full flights of hostile polylines (the reference property test's generator) in small boxes:
// never a stop for physics, every value finite; a polyline that keeps the ground margin stays in
// its corridor, arrives and passes; one that does not is failed for the ground, truthfully.
TEST(FlightVerdictTest, PropertyHostilePolylinesInFullFlight) {
  const std::uint64_t seed = 4242;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  Rng rng(seed);
  int certified = 0, flown = 0;
  for (int trial = 0; trial < 320; ++trial) {
    const double side = rng.uniform(8, 60);
    const Vec3 lower{0, 0, 0}, upper{side, side, side};
    const int kind = trial % 8;
    // Above the ground margin unless the kind is "faces" (which puts points on the ground).
    testing::HostileBox box{{0, 0, kind == 6 ? 0.0 : 6.0}, upper};
    Path p = testing::hostile_polyline(rng, box, kind, 6);
    // A scene's goal differs from its start: a round trip ends a metre on.
    if (distance(p.front(), p.back()) < 0.01)
      p.push_back(p.back() + Vec3{p.back().x + 1 <= side ? 1.0 : -1.0, 0, 0});
    Scene s = box_scene(lower, upper, {p});
    s.flight.cruise_speed = rng.uniform(3, 15);
    const FlightResult r = fly(s, {p}, {});
    ++flown;
    const std::string who = "trial " + std::to_string(trial) + " (" + testing::kind_name(kind) + ")";
    ASSERT_TRUE(r.error.empty()) << who << ": " << r.error;
    ASSERT_TRUE(log_finite(r)) << who;
    const DroneSummary& d = r.summary.drones[0];
    if (d.certified) {
      ++certified;
      EXPECT_TRUE(r.summary.pass) << who << reasons(r);
      EXPECT_LE(d.max_cross_track, s.flight.corridor) << who;
    } else if (d.contacts.drone_ground > 0) {
      EXPECT_FALSE(r.summary.pass) << who;
    }
  }
  EXPECT_EQ(flown, 320);
  std::printf("%d flights, %d certified\n", flown, certified);
  EXPECT_GE(certified, 200);
}

}  // namespace
}  // namespace swarmsim

namespace swarmsim {
namespace {

// The terminal's table of a large swarm: 60 drones, 58 certified and home, drone 30 not at its
// goal, drone 55 uncertified: rows for drones 1-25, 30 and 55, then "... 33 more drones"; 45
// reasons: the first 40, then "... 5 more reasons".
TEST(SummaryText, ALargeSwarmsTableShowsTheFirstAndTheNotableDrones) {
  FlightSummary s;
  s.drones.resize(60);
  for (DroneSummary& d : s.drones) d.certified = true, d.reached_goal = true, d.arrival_time = 100;
  s.drones[29].reached_goal = false;
  s.drones[54].certified = false;
  for (int k = 0; k < 45; ++k) s.reasons.push_back("reason " + std::to_string(k + 1));
  const std::string text = summary_text(s);
  auto row = [&](int number) {
    char head[16];
    std::snprintf(head, sizeof head, "\n  %5d  ", number);
    return text.find(head) != std::string::npos;
  };
  for (int n = 1; n <= 25; ++n) EXPECT_TRUE(row(n)) << n;
  EXPECT_TRUE(row(30));
  EXPECT_TRUE(row(55));
  EXPECT_FALSE(row(26));
  EXPECT_FALSE(row(60));
  EXPECT_NE(text.find("  ... 33 more drones (every drone is in summary.json)\n"), std::string::npos) << text;
  EXPECT_NE(text.find("    - reason 40\n"), std::string::npos);
  EXPECT_EQ(text.find("    - reason 41\n"), std::string::npos);
  EXPECT_NE(text.find("    ... 5 more reasons (every one is in summary.json)\n"), std::string::npos);
  // A small swarm's table is whole.
  s.drones.resize(25);
  s.reasons.resize(3);
  EXPECT_EQ(summary_text(s).find("more drones"), std::string::npos);
}

}  // namespace
}  // namespace swarmsim
