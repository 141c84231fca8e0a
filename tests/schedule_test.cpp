// The 4-D certificate and the deconfliction (plan/schedule.h): two flows crossing at one level
// with the delay derived by hand, the certificate's lower bound against the scheduled positions
// stepped independently at every physics step, a head-on pair no delay separates, and the
// deconflicted pair flown in physics.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "common/rng.h"
#include "fly/flight.h"
#include "plan/reference.h"
#include "plan/feasibility.h"
#include "plan/schedule.h"
#include "scene/generate.h"
#include "scene/scene_validation.h"
#include "test_util.h"

namespace swarmsim {
namespace {

// Two straight legs crossing at (500, 500, 100), 500 m from both starts; sd = 20 m.
Scene crossing() {
  return testing::box_scene({0, 0, 0}, {1000, 1000, 300},
                            {{{0, 500, 100}, {1000, 500, 100}}, {{500, 0, 100}, {500, 1000, 100}}},
                            {}, 20.0, "crossing");
}

std::vector<Path> straight(const Scene& s) {
  std::vector<Path> p;
  for (const Drone& d : s.drones) p.push_back({d.start, d.goal});
  return p;
}

// A pair both certified, none unresolved, with drone `moved` alone moved aside, up, onto `up`
// and the other on its straight line.
void expect_moved_up_alone(const Scene& s, const ScheduleReport& r, int moved, const Path& up) {
  EXPECT_EQ(r.unresolved, 0);
  EXPECT_EQ(r.certified, 2);
  EXPECT_EQ(r.offset, 1);
  EXPECT_STREQ(r.drones[moved].offset, "up");
  EXPECT_STREQ(r.drones[1 - moved].offset, "");
  EXPECT_EQ(r.paths[moved], up);
  EXPECT_EQ(r.paths[1 - moved], straight(s)[1 - moved]);
}

// The deconfliction's paths flown in physics on its departures: the verdict passes and every
// drone keeps S - 2 A from the others.
void expect_flown_safe(const Scene& s, const ScheduleReport& r) {
  FlightOptions o;
  o.keep_log = false;
  for (const DroneSchedule& d : r.drones) o.departures.push_back(d.departure);
  const FlightResult f = fly(s, r.paths, o);
  ASSERT_TRUE(f.error.empty()) << f.error;
  EXPECT_TRUE(f.summary.pass) << (f.summary.reasons.empty() ? "" : f.summary.reasons[0]);
  for (const DroneSummary& d : f.summary.drones)
    EXPECT_GE(d.min_separation, r.rules.separation - 2 * r.rules.allowance);
}

// The scheduled position of each drone at every physics step, stepped here as the flight loop
// does (the part of each step after the departure), and their smallest distance (m).
double dense_min_distance(const Scene& s, const std::vector<Path>& paths,
                          const std::vector<double>& dep, double* when) {
  const ReferenceLimits l = reference_limits(s.flight);
  Reference a(paths[0], l), b(paths[1], l);
  const double dt = s.flight.timestep;
  double best = 1e300;
  for (long n = 1; !(a.state().done && b.state().done) || n < 10; ++n) {
    const double t = n * dt;
    if (t - dep[0] > 0) a.advance(std::min(dt, t - dep[0]));
    if (t - dep[1] > 0) b.advance(std::min(dt, t - dep[1]));
    const double d = distance(a.state().position, b.state().position);
    if (d < best) best = d, *when = t;
  }
  return best;
}

// The Dryden low-altitude sigma_u (MIL-HDBK-1797, docs/disturbance.md) at h m above the ground
// for W20 (m/s): sigma_w = 0.1 W20, sigma_u = sigma_w / (0.177 + 0.000823 h_ft)^0.4.
double low_altitude_sigma_u(double h, double w20) {
  const double ft = std::max(10.0, h / 0.3048);
  return 0.1 * w20 / std::pow(0.177 + 0.000823 * ft, 0.4);
}

// apply_schedule_speed: under "time" in light turbulence (W20 15 kt) the cruise speed is the
// airframe's level airspeed less the mean wind and 6 sigma_u at the lowest start or goal
// (60 m: sigma_u = 0.7717 / 0.33901^0.4 = 1.1894 m/s), the scene's own kept; again it gives the
// same, and without turbulence, under "space", with 0 or without drag the cruise is the scene's.
TEST(ScheduleTest, AScheduleInTurbulenceFliesSlowerByItsHeadroom) {
  Scene s = testing::box_scene({0, 0, 0}, {1000, 1000, 300},
                               {{{0, 500, 100}, {1000, 500, 60}}, {{500, 0, 120}, {500, 1000, 100}}},
                               {}, 20.0, "gusty");
  s.planner.deconfliction = Deconfliction::kTime;
  ASSERT_TRUE(set_turbulence_level("light", s.disturbance));
  const double w20 = 15 * 0.514444;
  const double sigma = low_altitude_sigma_u(60, w20);
  EXPECT_NEAR(sigma, 1.1894, 1e-4);
  const double limit = max_level_airspeed(s.flight);
  ASSERT_GT(limit, 15);
  ASSERT_LT(limit - 6 * sigma, 15);
  apply_schedule_speed(s);
  EXPECT_NEAR(s.flight.cruise_speed, limit - 6 * sigma, 1e-9);
  EXPECT_EQ(s.flight.asked_cruise_speed, 15);
  EXPECT_NEAR(headwind_headroom(s), 6 * sigma, 1e-9);  // What it keeps in hand.
  EXPECT_NE(headroom_note(s).find("instead of flight.cruise_speed 15"), std::string::npos)
      << headroom_note(s);
  const double once = s.flight.cruise_speed;
  apply_schedule_speed(s);
  EXPECT_EQ(s.flight.cruise_speed, once);
  // A mean wind of 5 m/s is taken off too.
  s.disturbance.wind = {3, -4, 0};
  apply_schedule_speed(s);
  EXPECT_NEAR(s.flight.cruise_speed, limit - 5 - 6 * sigma, 1e-9);
  // The wind alone: the airframe rule at the airspeed of a 5 m/s headwind. max_rule_airspeed is
  // the edge of check_airframe_can_fly's rule: just under it a scene flies, just over it not.
  set_turbulence_level("none", s.disturbance);
  const double rule = max_rule_airspeed(s.flight);
  apply_schedule_speed(s);
  EXPECT_NEAR(s.flight.cruise_speed, rule - 5, 1e-9);
  EXPECT_NE(headroom_note(s).find("the airframe rule"), std::string::npos) << headroom_note(s);
  for (const double d : {-0.01, 0.01}) {
    Scene t = s;
    t.disturbance.wind = {};
    t.flight.asked_cruise_speed = 0, t.flight.cruise_speed = rule + d;
    if (d < 0) EXPECT_NO_THROW(check_airframe_can_fly(t));
    else EXPECT_THROW(check_airframe_can_fly(t), InputError);
  }
  s.disturbance.wind = {};
  set_turbulence_level("light", s.disturbance);
  // Each of these leaves the scene's own speed.
  auto own_speed = [&](auto change) {
    Scene t = s;
    change(t);
    apply_schedule_speed(t);
    return t.flight.cruise_speed == 15 && t.flight.asked_cruise_speed == 0;
  };
  EXPECT_TRUE(own_speed([](Scene& t) { set_turbulence_level("none", t.disturbance); }));
  EXPECT_TRUE(own_speed([](Scene& t) { t.planner.deconfliction = Deconfliction::kSpace; }));
  EXPECT_TRUE(own_speed([](Scene& t) { t.planner.schedule_headroom = 0; }));
  EXPECT_TRUE(own_speed([](Scene& t) { t.flight.drag = false; }));
  // A scene already slow enough keeps its speed.
  Scene slow = s;
  slow.flight.cruise_speed = slow.flight.asked_cruise_speed = 0;
  slow.flight.cruise_speed = 10;
  apply_schedule_speed(slow);
  EXPECT_EQ(slow.flight.cruise_speed, 10);
  // Severe turbulence (W20 45 kt, sigma_u 3.57 m/s) with 20 sigma_u in hand leaves nothing.
  Scene severe = s;
  set_turbulence_level("severe", severe.disturbance);
  severe.planner.schedule_headroom = 20;
  try {
    apply_schedule_speed(severe);
    ADD_FAILURE() << "a headroom beyond the airframe was taken";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), std::string("planner.schedule_headroom"));
  }
}

// The crossing of DeconflictedCrossingFliesSafeInPhysics in a steady 5 m/s wind from the east:
// drone 1 flies into it. At 15 m/s it needs 20 m/s of airspeed, beyond the 18.56 the airframe
// holds level (FlightVerdictTest.AHeadwindWithinTheHeadroomIsHeldAndOneBeyondItIsNot): at most
// 13.56 m/s over the ground, it falls at least 1.4 m/s x (its 60 s of cruise) = 87 m behind its
// schedule, which the verdict fails. Scheduled at the speed apply_schedule_speed gives (the
// airframe rule at 20 m/s of airspeed, about 10.3 m/s), the same crossing flies safe.
TEST(ScheduleTest, AScheduleInAHeadwindFliesSafeOnlyAtTheSpeedTheWindLeaves) {
  Scene s = crossing();
  s.planner.deconfliction = Deconfliction::kTime;
  s.disturbance.wind = {-5, 0, 0};
  auto flown = [](const Scene& scene) {
    const ScheduleReport r = deconflict(scene, straight(scene), {});
    EXPECT_EQ(r.certified, 2);
    FlightOptions o;
    o.keep_log = false;
    for (const DroneSchedule& d : r.drones) o.departures.push_back(d.departure);
    const FlightResult f = fly(scene, straight(scene), o);
    EXPECT_TRUE(f.error.empty()) << f.error;
    return f.summary;
  };
  const FlightSummary fast = flown(s);
  EXPECT_FALSE(fast.pass);
  EXPECT_GT(fast.drones[0].max_schedule_slip, 80);
  apply_schedule_speed(s);
  EXPECT_LT(s.flight.cruise_speed, 11);
  EXPECT_GT(s.flight.cruise_speed, 9);
  const FlightSummary slow = flown(s);
  EXPECT_TRUE(slow.pass) << (slow.reasons.empty() ? "" : slow.reasons[0]);
  for (const DroneSummary& d : slow.drones) {
    EXPECT_TRUE(d.reached_goal);
    EXPECT_LT(d.max_schedule_slip, 2.5);
  }
}

TEST(ScheduleTest, SceneFilesChooseTheDeconfliction) {
  EXPECT_EQ(parse_scene(testing::small_scene(), "s.toml").planner.deconfliction, Deconfliction::kSpace);
  const Scene t = parse_scene(testing::small_scene("deconfliction = \"time\"\nmax_delay = 30\n"), "t.toml");
  EXPECT_EQ(t.planner.deconfliction, Deconfliction::kTime);
  EXPECT_EQ(t.planner.max_delay, 30);
}

TEST(ScheduleTest, RulesFollowTheCorridorAndTheSafetyDistance) {
  const Scene s = crossing();
  const ScheduleRules r = schedule_rules(s);
  EXPECT_EQ(r.allowance, 2.5);                   // half the 5 m corridor
  EXPECT_EQ(r.drone_radius, 0.5);                // planner.drone_radius above the hull's 0.413
  EXPECT_EQ(r.separation, 20);                   // sd above 2 (2.5 + 0.5) = 6
  EXPECT_EQ(r.knot_steps, 50);                   // 0.25 s of 5 ms steps
  EXPECT_NEAR(r.slack, 4 * 0.25 * 0.25 / 4, 1e-15);  // a_max h^2 / 4
}

TEST(ScheduleTest, AWiderAllowanceWidensTheSeparationOnlyBeyondTheSafetyDistance) {
  Scene s = crossing();
  s.planner.schedule_allowance = 6;  // sd 20 >= 2 (6 + 0.5) = 13: S unchanged
  ScheduleRules r = schedule_rules(s);
  EXPECT_EQ(r.allowance, 6);
  EXPECT_EQ(r.separation, 20);
  s.planner.schedule_allowance = 12;  // 2 (12 + 0.5) = 25 > sd
  r = schedule_rules(s);
  EXPECT_EQ(r.separation, 25);
  // Less than half the corridor (a drone may be 2.5 m across its path) is refused.
  s.planner.schedule_allowance = 2;
  try {
    validate_scene(s);
    ADD_FAILURE() << "an allowance under half the corridor accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), std::string("planner.schedule_allowance"));
    EXPECT_EQ(e.rule(), std::string("must be 0 (half of flight.corridor) or at least half of "
                                    "flight.corridor (2.5 m): a drone may be that far across its path"));
  }
}

TEST(ScheduleTest, SimultaneousCrossingIsNotCertifiedAndNamesTheOtherDroneAndTheTime) {
  // Both reach the crossing together: 3.75 s of speed-up over 28.125 m, 471.875 m at 15 m/s
  // (31.458 s), and the smoothing's lag (N - 1) dt / 2 = 0.2475 s: t = 35.46 s.
  const Scene s = crossing();
  const ScheduleReport r = check_schedule(s, straight(s), {});
  ASSERT_EQ(r.drones.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    const DroneSchedule& d = r.drones[i];
    EXPECT_FALSE(d.certified);
    EXPECT_EQ(d.neighbour, 1 - i);
    EXPECT_LT(d.min_separation, 0.5);
    EXPECT_NEAR(d.time, 35.46, 0.3);
    EXPECT_NE(d.why.find("drone " + std::to_string(2 - i)), std::string::npos) << d.why;
  }
  EXPECT_EQ(r.certified, 0);
}

TEST(ScheduleTest, DeconflictionDelaysTheSecondFlowByTheDerivedAmount) {
  // At cruise through the crossing, B delayed by delta: |A - B| = v sqrt(s^2 + (s - delta)^2),
  // least v delta / sqrt(2) at s = delta / 2. Apart by S = 20 m less the slack 0.0625 m:
  // delta >= sqrt(2) 20.0625 / 15 = 1.8915 s, the next knot: 2.0 s.
  const Scene s = crossing();
  const std::vector<Path> paths = straight(s);
  const ScheduleReport r = deconflict(s, paths, {});
  ASSERT_EQ(r.drones.size(), 2u);
  EXPECT_EQ(r.drones[0].delay, 0);
  EXPECT_NEAR(r.drones[1].delay, 2.0, 1e-12);
  EXPECT_NEAR(r.drones[1].departure, 2.0, 1e-12);
  EXPECT_EQ(r.certified, 2);
  EXPECT_EQ(r.unresolved, 0);
  EXPECT_NEAR(r.total_delay, 2.0, 1e-12);
  EXPECT_NEAR(r.makespan - r.undelayed_makespan, 2.0, 1e-9);
  // Reported: v delta / sqrt(2) = 21.213 m less the slack, a lower bound.
  EXPECT_NEAR(r.drones[1].min_separation, 15 * 2.0 / std::sqrt(2.0) - r.rules.slack, 0.05);
  // The scheduled positions at every step: never nearer than the report, and the report within
  // the slack of the truth.
  double when = 0;
  const double dense = dense_min_distance(s, paths, {0.0, 2.0}, &when);
  EXPECT_GE(dense, r.drones[1].min_separation);
  EXPECT_LE(dense - r.drones[1].min_separation, r.rules.slack + 0.01);
  EXPECT_GE(dense, r.rules.separation);
  // One knot less is a conflict.
  const ScheduleReport early = check_schedule(s, paths, {0.0, 1.75});
  EXPECT_FALSE(early.drones[1].certified);
  EXPECT_LT(early.drones[1].min_separation, 20);
}

TEST(ScheduleTest, LowerBoundHoldsOnCurvedAndStoppingPaths) {
  // Paths with arcs, a reversal and a climb, departures off the knots: the bound never exceeds
  // the distance of the scheduled positions stepped at every physics step.
  const Scene s = testing::box_scene({0, 0, 0}, {1000, 1000, 300},
                                     {{{100, 100, 50}, {400, 420, 80}, {600, 300, 60}, {900, 900, 200}},
                                      {{900, 100, 50}, {500, 380, 70}, {700, 380, 70}, {100, 900, 150}}},
                                     {}, 20.0, "curves");
  const std::vector<Path> paths = {
      {{100, 100, 50}, {400, 420, 80}, {600, 300, 60}, {900, 900, 200}},
      {{900, 100, 50}, {500, 380, 70}, {700, 380, 70}, {100, 900, 150}}};
  for (double d1 : {0.0, 3.3, 7.123, 12.0, 20.6}) {
    const std::vector<double> dep = {1.1, d1};
    const ScheduleReport r = check_schedule(s, paths, dep);
    double when = 0;
    const double dense = dense_min_distance(s, paths, dep, &when);
    const double reported = std::min(r.drones[0].min_separation, 2 * r.rules.separation);
    EXPECT_LE(reported, dense + 1e-9) << "departure " << d1;
    if (dense < 2 * r.rules.separation) {
      EXPECT_GE(reported, dense - r.rules.slack - 0.05) << "departure " << d1;
      EXPECT_NEAR(r.drones[0].time, when, 0.5) << "departure " << d1;
    }
  }
}

TEST(ScheduleTest, HeadOnOnOneLineIsUnresolvedAndSaysWhy) {
  // B starts on A's line, ahead of it, and flies back along it: whenever B leaves, the two meet
  // on the line (or A passes B waiting). No delay separates them, and in a tube 40 m across no
  // offset fits (up, down, left and right all leave the space): B keeps its departure and path,
  // and the report names A.
  const Scene s = testing::head_on_scene({0, 480, 80}, {1000, 520, 120}, Deconfliction::kSpace);
  const ScheduleReport r = deconflict(s, straight(s), {});
  EXPECT_EQ(r.unresolved, 1);
  EXPECT_EQ(r.offset, 0);
  EXPECT_EQ(r.drones[1].delay, 0);
  EXPECT_FALSE(r.drones[1].certified);
  EXPECT_EQ(r.paths[1], straight(s)[1]);
  EXPECT_NE(r.drones[1].why.find("drone 1"), std::string::npos) << r.drones[1].why;
}

TEST(ScheduleTest, HeadOnWithRoomIsMovedAsideAndFliesSafe) {
  // The same pair in open space: B's path moved up by S + 2 A = 20 + 2 x 2.5 = 25 m (start,
  // start + 25 m up, goal + 25 m up, goal), which keeps S from A's line whenever they pass, and
  // B's climb at x = 800 is done long before A gets there (800 m at 15 m/s). Both certified; flown
  // in physics both pass, at least S - 2 A apart.
  const Scene s = testing::head_on_scene({0, 0, 0}, {1000, 1000, 300}, Deconfliction::kTime);
  const ScheduleReport r = deconflict(s, straight(s), {});
  expect_moved_up_alone(s, r, 1, {{800, 500, 100}, {800, 500, 125}, {100, 500, 125}, {100, 500, 100}});
  expect_flown_safe(s, r);
}

TEST(ScheduleTest, DeconflictedCrossingFliesSafeInPhysics) {
  Scene s = crossing();
  s.planner.deconfliction = Deconfliction::kTime;
  const std::vector<Path> paths = straight(s);
  const ScheduleReport r = deconflict(s, paths, {});
  FlightOptions o;
  o.keep_log = false;
  for (const DroneSchedule& d : r.drones) o.departures.push_back(d.departure);
  const FlightResult f = fly(s, paths, o);
  ASSERT_TRUE(f.error.empty()) << f.error;
  EXPECT_TRUE(f.summary.pass);
  for (const DroneSummary& d : f.summary.drones) {
    EXPECT_TRUE(d.certified) << d.uncertified_because;
    EXPECT_TRUE(d.reached_goal);
    // The schedule keeps their reference points 20 m apart; each drone within its 2.5 m
    // allowance of its own: at least 15 m apart in flight.
    EXPECT_GE(d.min_separation, 20 - 2 * 2.5);
    // And each within the allowance of its scheduled position all the way (the verdict's rule).
    EXPECT_GT(d.max_schedule_slip, 0);
    EXPECT_LT(d.max_schedule_slip, 2.5);
    EXPECT_LT(d.schedule_loss_time, 0);
  }
  // Undelayed, the same flight collides at the crossing.
  o.departures.clear();
  const FlightResult g = fly(s, paths, o);
  ASSERT_TRUE(g.error.empty()) << g.error;
  EXPECT_FALSE(g.summary.drones[0].certified);
  EXPECT_LT(g.summary.drones[0].min_separation, 5.0);
  EXPECT_FALSE(g.summary.pass);
}

// A drone whose goal lies on another's path, ahead of it: drone 1 flies 200 m east and comes to
// rest at G = (600, 500, 100) after about 17.6 s (ramps of 3.75 s at a_max = 4 m/s^2, the
// window's lag); drone 2 flies north through G, which it reaches at 28.8 s (3.75 s + 371.9 m /
// 15 m/s + the 0.25 s lag). In the scene's order drone 1 goes first and rests on G before drone
// 2 comes: no delay of drone 2 helps (the later, the longer drone 1 has sat there), so drone 2
// is unresolved. The repair gives drone 2 priority: it leaves at once, and drone 1 waits. At the
// least until drone 2 is S = 20 m past G when drone 1 comes to rest there: 28.8 + 20 / 15 - 17.6
// = 12.5 s; at most until then plus the 3.75 s drone 1 takes to stop from cruise. And it is the
// smallest such delay: stepped at every physics step, the two keep S apart with it, and not one
// knot sooner (within the certificate's slack).
// The index against all pairs: 40 drones on random two- and three-point paths in a 300 m box,
// with random departures (waits at starts and goals overlap flights). For each drone, the
// smallest distance over all others and all knot intervals, by the same closest approach of
// the linear motions less the slack, taken here pair by pair with no index: the certificate's
// bound is never above it (the index prunes nothing it should have kept), and every drone it
// certifies is at least S from every other by that count. Then the same for a deconflicted swarm.
TEST(ScheduleTest, IndexMissesNoPairThatAllPairsFind) {
  const std::uint64_t seed = 20261221;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  Rng rng(seed);
  std::vector<Path> paths;
  std::vector<double> dep;
  for (int i = 0; i < 40; ++i) {
    auto point = [&] { return Vec3{rng.uniform(0, 300), rng.uniform(0, 300), rng.uniform(20, 80)}; };
    Path p = {point(), point()};
    if (i % 3 == 0) p.insert(p.begin() + 1, point());
    paths.push_back(p);
    dep.push_back(rng.uniform(0, 30));
  }
  const Scene s = testing::box_scene({0, 0, 0}, {300, 300, 100}, paths, {}, 12.0, "random");
  auto all_pairs = [&](const std::vector<double>& departures, const ScheduleReport& r,
                       const std::vector<Path>& paths) {
    const ReferenceLimits l = reference_limits(s.flight);
    std::vector<ScheduledTrack> t;
    for (std::size_t i = 0; i < paths.size(); ++i)
      t.push_back(scheduled_track(paths[i], departures[i], l, r.rules));
    long end = 0;
    for (const ScheduledTrack& x : t) end = std::max(end, x.last() + 1);
    int above = 0, conflicts = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      double best = 1e300;
      for (std::size_t j = 0; j < t.size(); ++j)
        for (long k = 0; j != i && k <= end; ++k) {
          const Vec3 a0 = t[i].at(k), a1 = t[i].at(k + 1), b0 = t[j].at(k), b1 = t[j].at(k + 1);
          const Vec3 r0 = a0 - b0, d = (a1 - b1) - r0;
          const double dd = dot(d, d), u = dd > 0 ? std::clamp(-dot(r0, d) / dd, 0.0, 1.0) : 0.0;
          best = std::min(best, norm(r0 + u * d) - r.rules.slack);
        }
      const double reported = r.drones[i].min_separation;  // Capped at 2 S when none is near.
      if (reported > std::min(best, 2 * r.rules.separation) + 1e-9) ++above;
      if (r.drones[i].certified && best < r.rules.separation) ++conflicts;
    }
    EXPECT_EQ(above, 0);
    EXPECT_EQ(conflicts, 0);
  };
  const ScheduleReport checked = check_schedule(s, paths, dep);
  EXPECT_LT(checked.certified, 40);  // Some pairs do meet: the comparison means something.
  all_pairs(dep, checked, paths);
  Scene timed = s;
  timed.planner.deconfliction = Deconfliction::kTime;
  const ScheduleReport r = deconflict(timed, paths, dep);
  std::vector<double> deconflicted;
  for (const DroneSchedule& d : r.drones) deconflicted.push_back(d.departure);
  EXPECT_GT(r.certified, checked.certified);
  all_pairs(deconflicted, r, r.paths);  // Those moved aside included.
}

TEST(ScheduleTest, ADroneRestingInAnothersWayIsScheduledAfterIt) {
  Scene s = testing::box_scene({0, 0, 0}, {1000, 1000, 300},
                               {{{400, 500, 100}, {600, 500, 100}}, {{600, 100, 100}, {600, 900, 100}}},
                               {}, 20.0, "in-the-way");
  s.planner.deconfliction = Deconfliction::kTime;
  const std::vector<Path> paths = straight(s);
  const ScheduleReport r = deconflict(s, paths, {});
  EXPECT_EQ(r.unresolved, 0);
  EXPECT_EQ(r.certified, 2);
  EXPECT_EQ(r.drones[1].delay, 0);
  const double delay = r.drones[0].delay;
  EXPECT_GE(delay, 12.5);
  EXPECT_LE(delay, 12.5 + 3.75);
  double when = 0;
  EXPECT_GE(dense_min_distance(s, paths, {delay, 0}, &when), 20);
  EXPECT_LT(dense_min_distance(s, paths, {delay - r.rules.knot, 0}, &when), 20 + r.rules.slack);
}

// A passer-by over a pad where another drone comes to rest: B flies x = 100 -> 900 along
// y = 500, over A's goal (500, 500, 100), which A reaches from 200 m away while B is still 400 m
// off (both at 15 m/s). B passing first would need A held some 13 s, and planner.max_delay is 5 s;
// A first would need B to pass before A lands, earlier than B can. No offset of A's own path
// moves its goal, so B, the passer-by, is moved up by S + 2 A = 25 m: it passes 25 m over A's
// pad, neither delayed. Flown in physics both pass, at least S - 2 A apart.
TEST(ScheduleTest, APasserByOverAPadAnotherComesToRestOnIsMovedAside) {
  Scene s = testing::box_scene({0, 0, 0}, {1000, 1000, 300},
                               {{{100, 500, 100}, {900, 500, 100}}, {{500, 300, 100}, {500, 500, 100}}},
                               {}, 20.0, "passer-by");
  s.planner.deconfliction = Deconfliction::kTime;
  s.planner.max_delay = 5;
  const ScheduleReport r = deconflict(s, straight(s), {});
  expect_moved_up_alone(s, r, 0, {{100, 500, 100}, {100, 500, 125}, {900, 500, 125}, {900, 500, 100}});
  EXPECT_EQ(r.drones[0].delay, 0);
  EXPECT_EQ(r.drones[1].delay, 0);
  // The nearest they come is B straight over A's pad: 25 m, less the certificate's slack.
  EXPECT_LE(r.drones[1].min_separation, 25 + 1e-9);
  EXPECT_GE(r.drones[1].min_separation, 25 - r.rules.slack - 1e-9);
  expect_flown_safe(s, r);
}

// The hub family (scene/generate.h): each pad is an outbound drone's start and an inbound one's
// goal, so in space no two of them are ever apart (the geometric certificate fails every drone),
// and in time the outbound one must leave before the inbound one lands. 12 drones on straight
// paths: every drone 4-D certified by delays alone, none unresolved, and flown in physics every
// drone passes.
TEST(ScheduleTest, HubIsSeparatedInTimeAndFliesSafe) {
  GenerateOptions g;
  g.family = "hub";
  g.drones = 12;
  g.obstacles = 0;
  Scene s = parse_scene(generate_scene_toml(g), "hub.toml");
  s.planner.deconfliction = Deconfliction::kTime;
  const std::vector<Path> paths = straight(s);
  Scene in_space = s;
  in_space.planner.deconfliction = Deconfliction::kSpace;
  for (const DroneFeasibility& f : check_feasibility(in_space, paths)) EXPECT_FALSE(f.certified);
  const ScheduleReport r = deconflict(s, paths, {});
  EXPECT_EQ(r.certified, 12);
  EXPECT_EQ(r.unresolved, 0);
  for (int k = 0; k < 6; ++k) {
    // The inbound drone reaches its pad after the outbound one has left it by S at least.
    const DroneSchedule &out = r.drones[2 * k], &in = r.drones[2 * k + 1];
    EXPECT_GT(in.arrival, out.departure) << "pad " << k + 1;
  }
  FlightOptions o;
  o.keep_log = false;
  for (const DroneSchedule& d : r.drones) o.departures.push_back(d.departure);
  const FlightResult f = fly(s, paths, o);
  ASSERT_TRUE(f.error.empty()) << f.error;
  EXPECT_TRUE(f.summary.pass) << (f.summary.reasons.empty() ? "" : f.summary.reasons[0]);
  for (const DroneSummary& d : f.summary.drones) {
    EXPECT_TRUE(d.certified) << d.uncertified_because;
    EXPECT_TRUE(d.reached_goal);
    EXPECT_GE(d.min_separation, r.rules.separation - 2 * r.rules.allowance);
  }
}

// One drone on a 1500 m leg under deconfliction "time", a headwind gust of 7 m/s at 20 s, and
// an allowance of 30 m, so that the verdict lets it fall that far behind and its slip is measured.
std::pair<Scene, std::vector<Path>> gust_scene() {
  const std::vector<Path> paths = {{{20, 100, 60}, {1520, 100, 60}}};
  Scene s = testing::box_scene({0, 0, 0}, {1540, 200, 120}, paths, {}, 12.0, "gust");
  s.planner.deconfliction = Deconfliction::kTime;
  s.planner.schedule_allowance = 30;
  s.disturbance.gust.amplitude = 7;
  s.disturbance.gust.length = 80;
  s.disturbance.gust.times = {20};
  s.disturbance.gust.direction = {-1, 0, 0};
  validate_scene(s);
  return {s, paths};
}

// A headwind gust holds a drone back beyond what the governor tolerates, so its reference falls
// behind the schedule; at pace 1 it would stay behind for the rest of the flight. It catches up
// (fly/flight_control.cpp): the slip peaks in the gust, then shrinks to what still air leaves,
// well before the goal.
TEST(ScheduleTest, AReferenceHeldBackByAGustCatchesUpWithTheSchedule) {
  const auto [s, paths] = gust_scene();
  FlightOptions o;
  o.departures = {0.0};
  const FlightResult f = fly(s, paths, o);
  ASSERT_TRUE(f.error.empty()) << f.error;
  double peak = 0, peak_time = 0, late = 0;
  int rows = 0;
  for (const LogRow& row : f.log) {
    if (row.schedule_slip > peak) peak = row.schedule_slip, peak_time = row.time;
    if (row.time > 70 && row.time < 95) late = std::max(late, row.schedule_slip), ++rows;
  }
  EXPECT_GT(rows, 100);
  std::printf("slip peak %.2f m at %.1f s, largest from 70 to 95 s %.3f m (%d rows); arrival %.1f s\n",
              peak, peak_time, late, rows, f.summary.drones[0].arrival_time);
  EXPECT_GT(peak, 2 * std::max(0.25 * s.flight.corridor, 1.0));  // beyond where the governor stops it
  EXPECT_LT(late, 0.2);
  EXPECT_TRUE(f.summary.pass) << (f.summary.reasons.empty() ? "" : f.summary.reasons[0]);
}

// While the governor leaves a drone alone its schedule is not stepped apart from its reference
// (fly/flight_state.h, schedule_shared); the gust above holds the drone back, and from then on
// the two differ. Either way the slip must be from the reference on the clock: here that
// reference is stepped on its own, a step at a time, and every row's slip is measured from it.
TEST(ScheduleTest, TheSlipIsFromTheReferenceOnTheClockBeforeAndAfterTheGovernorActs) {
  const auto [s, paths] = gust_scene();
  FlightOptions o;
  o.departures = {0.0};
  const FlightResult f = fly(s, paths, o);
  ASSERT_TRUE(f.error.empty()) << f.error;
  Reference clock(paths[0], reference_limits(s.flight));
  const double dt = s.flight.timestep;
  long long stepped = 0;
  double behind = 0;  // The farthest the flown reference fell behind the clock's (m).
  int rows = 0;
  for (const LogRow& row : f.log) {
    const long long k = std::llround(row.time / dt);
    ASSERT_GE(k, stepped);
    for (; stepped < k; ++stepped) clock.advance(dt);
    ASSERT_DOUBLE_EQ(row.schedule_slip, distance(row.position, clock.state().position)) << "t = " << row.time;
    behind = std::max(behind, distance(row.reference, clock.state().position));
    ++rows;
  }
  EXPECT_GT(rows, 1000);
  EXPECT_GT(behind, 1.0);  // The governor did hold the reference back: both ways were flown.
}

TEST(ScheduleTest, AScheduleFlownPerturbedBeyondItsSlackIsCaughtByTheVerdict) {
  // The certified schedule departs drone 2 at 2.0 s; flown at 0.5 s instead, the drones pass the
  // crossing v 0.5 / sqrt(2) = 5.3 m apart in schedule, so in flight under 15 m (S less two
  // allowances) though they never touch: the verdict names the pair for the schedule's rule.
  Scene s = crossing();
  s.planner.deconfliction = Deconfliction::kTime;
  const std::vector<Path> paths = straight(s);
  FlightOptions o;
  o.keep_log = false;
  o.departures = {0.0, 0.5};
  const FlightResult f = fly(s, paths, o);
  ASSERT_TRUE(f.error.empty()) << f.error;
  EXPECT_FALSE(f.summary.pass);
  const DroneSummary& d = f.summary.drones[0];
  EXPECT_LT(d.min_separation, 15);
  EXPECT_EQ(d.contacts.drone_drone, 0);
  EXPECT_NE(std::find(d.failures.begin(), d.failures.end(), "schedule_separation"), d.failures.end());
  bool named = false;
  for (const std::string& r : f.summary.reasons)
    named |= r.find("drone 1 and drone 2 came") != std::string::npos &&
             r.find("the schedule's separation") != std::string::npos;
  EXPECT_TRUE(named);
}

}  // namespace
}  // namespace swarmsim
