// The tracker's reference: hand-derived durations, fillet geometry and the corner law; stops at
// reversals; climb and descent rates; a seeded property test over thousands of hostile
// polylines; and the mixer's attitude-first saturation.
#include <gtest/gtest.h>

#include <cmath>

#include "common/rng.h"
#include "fly/metrics.h"
#include "plan/reference.h"
#include "fly/tracker.h"
#include "hostile_paths.h"
#include "model/mjcf.h"
#include "scene/scene.h"
#include "test_util.h"

namespace swarmsim {
namespace {

constexpr double kDt = 0.005;  // s

ReferenceLimits limits(double max_offset = 2.5) {
  ReferenceLimits l;  // 15 m/s, 4 m/s^2, climb 10 m/s, descent 6 m/s
  l.max_offset = max_offset;
  return l;
}

// Runs a reference to its end; returns the largest speed and checks the speed bound.
double run_to_end(Reference& r, double v_bound) {
  double v_max = 0;
  for (long k = 0; !r.state().done && k < 100000000; ++k) {
    const ReferenceState& s = r.advance(kDt);
    v_max = std::max(v_max, norm(s.velocity));
    EXPECT_LE(norm(s.velocity), v_bound + 1e-9);
  }
  EXPECT_TRUE(r.state().done);
  return v_max;
}

TEST(ReferenceTest, DefaultsAreTheScenesHalfCorridor) {
  FlightSettings f;
  f.corridor = 8;
  const ReferenceLimits l = reference_limits(f);
  EXPECT_EQ(l.max_offset, 4);
  EXPECT_EQ(l.cruise_speed, f.cruise_speed);
  EXPECT_EQ(l.max_descent_rate, f.max_descent_rate);
  EXPECT_EQ(l.smoothing, 0.5);
  EXPECT_EQ(l.step, f.timestep);
}

TEST(ReferenceTest, StraightLegIsATrapezoid) {
  // 500 m at 15 m/s with 4 m/s^2: t = L / v + v / a = 33.333 + 3.75 = 37.083 s.
  const Reference r({{0, 0, 0}, {500, 0, 0}}, limits());
  EXPECT_NEAR(r.length(), 500, 1e-9);
  EXPECT_NEAR(r.duration(kDt), 37.083, 0.05);
  Reference run = r;
  EXPECT_NEAR(run_to_end(run, 15), 15, 1e-9);
  EXPECT_NEAR(run.state().position.x, 500, 1e-9);
  EXPECT_EQ(norm(run.state().velocity), 0);
}

TEST(ReferenceTest, RightAngleFilletKeepsWithinTheOffset) {
  // Offset e = 2.5 m at 90 degrees: r = e / (1 - cos 45 deg) = 8.536 m (below v^2/a = 56.25 m),
  // flown at sqrt(a r) = 5.843 m/s; the arc's sag is exactly e.
  const Path p = {{0, 0, 0}, {1000, 0, 0}, {1000, 1000, 0}};
  Reference run(p, limits(2.5));
  const double r = 2.5 / (1 - std::cos(M_PI / 4));
  EXPECT_NEAR(run.max_corner_offset(), 2.5, 1e-9);
  EXPECT_NEAR(run.length(), 2000 - 2 * r + r * M_PI / 2, 1e-6);
  double worst = 0, v_corner = 0, closest = 1e9;
  while (!run.state().done) {
    const ReferenceState& s = run.advance(kDt);
    worst = std::max(worst, polyline_distance(s.position, p));
    const double dc = distance(s.position, p[1]);
    if (dc < closest) closest = dc, v_corner = norm(s.velocity);
  }
  EXPECT_LE(worst, 2.5 + 1e-9);
  EXPECT_NEAR(worst, 2.5, 0.01);
  EXPECT_NEAR(v_corner, std::sqrt(4 * r), 1e-6);
  // Nearest the vertex the arc is r / cos 45 - r from it: that is e / cos 45 deg.
  EXPECT_NEAR(closest, r * (std::sqrt(2.0) - 1), 0.01);
}

TEST(ReferenceTest, GentleTurnAtCruiseRadiusDoesNotSlowDown) {
  // 20 degrees: e / (1 - cos 10 deg) = 164.6 m > v^2/a, so r = 56.25 m and the arc is at 15 m/s.
  const double th = 20 * M_PI / 180;
  const Path p = {{0, 0, 0}, {2000, 0, 0}, {2000 + 2000 * std::cos(th), 2000 * std::sin(th), 0}};
  Reference run(p, limits(2.5));
  EXPECT_NEAR(run.max_corner_offset(), 56.25 * (1 - std::cos(th / 2)), 1e-9);
  double v_min_moving = 15;
  bool started = false;
  for (int k = 0; !run.state().done; ++k) {
    const double v = norm(run.advance(kDt).velocity);
    if (v >= 15 - 1e-9) started = true;
    if (started && distance(run.state().position, p[2]) > 100) v_min_moving = std::min(v_min_moving, v);
  }
  EXPECT_NEAR(v_min_moving, 15, 1e-9);
}

TEST(ReferenceTest, ShortLegsShrinkTheFilletAndTheSpeed) {
  // Legs of 20 m and a generous offset: the tangent length is at most 10 m, so
  // r = 10 / tan(45 deg) = 10 m and the speed on the arc is sqrt(a r) = sqrt(40) = 6.32 m/s.
  Reference run({{0, 0, 0}, {20, 0, 0}, {20, 20, 0}}, limits(100));
  double closest = 1e9, v_at_corner = 0;
  while (!run.state().done) {
    const ReferenceState& s = run.advance(kDt);
    const double dc = distance(s.position, {20, 0, 0});
    if (dc < closest) closest = dc, v_at_corner = norm(s.velocity);
  }
  EXPECT_NEAR(closest, 10 * (std::sqrt(2.0) - 1), 0.01);
  EXPECT_NEAR(v_at_corner, std::sqrt(4 * 10.0), 1e-6);
}

TEST(ReferenceTest, ExactReversalStopsOnTheVertex) {
  // 100 m out and back: two trapezoids of L/v + v/a = 6.667 + 3.75 s; at rest on the vertex,
  // never beyond it; velocity continuous.
  const Path p = {{0, 0, 0}, {100, 0, 0}, {0, 0, 0}};
  Reference run(p, limits());
  EXPECT_EQ(run.stops(), 1);
  EXPECT_NEAR(run.duration(kDt), 2 * (100 / 15.0 + 15 / 4.0), 0.05);
  double x_max = 0, dv_max = 0;
  Vec3 v_prev{};
  while (!run.state().done) {
    const ReferenceState& s = run.advance(kDt);
    x_max = std::max(x_max, s.position.x);
    EXPECT_NEAR(s.position.y, 0, 1e-12);
    dv_max = std::max(dv_max, norm(s.velocity - v_prev));
    v_prev = s.velocity;
  }
  EXPECT_LE(x_max, 100 + 1e-9);
  EXPECT_NEAR(x_max, 100, 1e-3);
  EXPECT_LE(dv_max, 4 * kDt * (1 + 1e-6));  // No +15 -> -15 m/s jump.
}

TEST(ReferenceTest, NearReversalOf179DegreesStopsToo) {
  // The turn that used to produce a zero fillet normal (NaN): now a stop, every value finite.
  const double th = 179.0 * M_PI / 180;
  const Path p = {{0, 0, 0}, {500, 0, 0}, {500 + 300 * std::cos(th), 300 * std::sin(th), 0}};
  Reference run(p, limits());
  EXPECT_EQ(run.stops(), 1);
  double worst = 0;
  while (!run.state().done) {
    const ReferenceState& s = run.advance(kDt);
    ASSERT_TRUE(std::isfinite(s.position.x + s.position.y + s.velocity.x + s.acceleration.x));
    worst = std::max(worst, polyline_distance(s.position, p));
  }
  EXPECT_LE(worst, 1e-9);
}

TEST(ReferenceTest, VerticalLegsKeepClimbAndDescentRates) {
  // 1000 m down at 6 m/s: 1000 / 6 + 6 / 4 = 168.17 s; up at 10 m/s: 100 + 2.5 = 102.5 s.
  Reference down({{0, 0, 1000}, {0, 0, 0}}, limits());
  EXPECT_NEAR(down.duration(kDt), 1000 / 6.0 + 6 / 4.0, 0.05);
  EXPECT_NEAR(run_to_end(down, 6), 6, 1e-9);
  Reference up({{0, 0, 0}, {0, 0, 1000}}, limits());
  EXPECT_NEAR(up.duration(kDt), 102.5, 0.05);
  // A 45-degree descent: 6 m/s downward is 6 / sin 45 deg = 8.49 m/s along the leg.
  Reference slope({{0, 0, 1000}, {1000, 0, 0}}, limits());
  EXPECT_NEAR(run_to_end(slope, 6 * std::sqrt(2.0)), 6 * std::sqrt(2.0), 1e-9);
}

TEST(ReferenceTest, SmoothingRampsTheAccelerationOverTheWindow) {
  // 500 m, T = 0.5 s = 100 steps. The C1 law asks a_max from the first step, so the average of
  // the first k samples is a_max k / 100: a linear ramp, jerk a_max / T = 8 m/s^3, continuous.
  // It comes to rest exactly on the end N - 1 steps after the C1 law (the C1 law's first sample at
  // rest and the N - 1 after it fill the window).
  ReferenceLimits l = limits();
  const Reference c1({{0, 0, 0}, {500, 0, 0}}, l);
  l.smoothing = 0.5, l.step = kDt;
  Reference run({{0, 0, 0}, {500, 0, 0}}, l);
  EXPECT_NEAR(run.smoothing_window(), 0.5, 1e-12);
  for (int k = 1; k <= 100; ++k) {
    const ReferenceState& s = run.advance(kDt);
    ASSERT_NEAR(s.acceleration.x, 4.0 * k / 100, 1e-9) << "step " << k;
  }
  EXPECT_NEAR(run.duration(kDt), c1.duration(kDt) - kDt, 1e-9);  // From here: T - dt has gone by.
  Reference full({{0, 0, 0}, {500, 0, 0}}, l);
  EXPECT_NEAR(full.duration(kDt), c1.duration(kDt) + 0.5 - kDt, 1e-9);
  run_to_end(full, 15);
  EXPECT_EQ(full.state().position, (Vec3{500, 0, 0}));
  EXPECT_EQ(norm(full.state().velocity), 0);
}

TEST(ReferenceTest, SmoothedRightAngleKeepsTheOffsetWithTheFilletsShrunk) {
  // The window's offset a_max T^2 / 8 = 4 * 0.25 / 8 = 0.125 m comes off the fillets' 2.5 m:
  // their sag is 2.375 m, and the smoothed reference stays within 2.5 m of the polyline, cutting
  // the corner by a little more than the fillet alone.
  const Path p = {{0, 0, 0}, {1000, 0, 0}, {1000, 1000, 0}};
  ReferenceLimits l = limits(2.5);
  l.smoothing = 0.5, l.step = kDt;
  Reference run(p, l);
  EXPECT_NEAR(run.max_corner_offset(), 2.375, 1e-9);
  EXPECT_NEAR(run.offset_bound(), 2.5, 1e-9);
  double worst = 0, da = 0;
  Vec3 a_prev{};
  while (!run.state().done) {
    const ReferenceState& s = run.advance(kDt);
    worst = std::max(worst, polyline_distance(s.position, p));
    da = std::max(da, distance(s.acceleration, a_prev));
    a_prev = s.acceleration;
  }
  EXPECT_LE(worst, 2.5);
  EXPECT_GT(worst, 2.375);
  // Entering the arc the C1 law's acceleration jumps by a_max; averaged, by a_max / 100 a step.
  EXPECT_LE(da, 2 * 4.0 / 100 + 1e-9);
}

TEST(ReferenceTest, SmoothingWindowShrinksToKeepHalfTheOffset) {
  // max_offset 0.05 m, a_max 4: T <= sqrt(4 * 0.05 / 4) = 0.2236 s, so 44 steps (0.22 s) of the
  // 1 s asked, and the fillets keep at least half of the offset.
  ReferenceLimits l = limits(0.05);
  l.smoothing = 1, l.step = kDt;
  const Reference r({{0, 0, 0}, {100, 0, 0}, {100, 100, 0}}, l);
  EXPECT_NEAR(r.smoothing_window(), 0.22, 1e-12);
  EXPECT_LE(smoothing_offset(4, r.smoothing_window()), 0.025);
  EXPECT_NEAR(r.max_corner_offset(), 0.05 - 4 * 0.22 * 0.22 / 8, 1e-9);
}

TEST(ReferenceTest, RepeatedPointsAreOnePoint) {
  const Reference a({{0, 0, 0}, {0, 0, 0}, {300, 0, 0}, {300, 0, 0}, {300, 400, 0}}, limits());
  const Reference b({{0, 0, 0}, {300, 0, 0}, {300, 400, 0}}, limits());
  EXPECT_DOUBLE_EQ(a.length(), b.length());
  EXPECT_DOUBLE_EQ(a.duration(kDt), b.duration(kDt));
}

TEST(ReferenceTest, SinglePointHoldsStill) {
  Reference r({{1, 2, 3}}, limits());
  EXPECT_TRUE(r.state().done);
  const ReferenceState& s = r.advance(kDt);
  EXPECT_EQ(s.position, (Vec3{1, 2, 3}));
  EXPECT_EQ(norm(s.velocity), 0);
}

// The property: for every polyline, every value finite, position continuous, speed and its
// vertical part within the limits, tangential and centripetal acceleration within a_max, the
// reference within max_offset of the polyline, and at rest on the last point at the end.
struct Violations {
  int count = 0;
  std::string first;
  void add(const std::string& what) {
    if (count++ == 0) first = what;
  }
};

// Checks the reference built with `built` against `judged` (the same unless given).
void check_reference(const Path& p, const ReferenceLimits& built, Violations& bad,
                     const std::string& who, const ReferenceLimits* judged = nullptr) {
  const ReferenceLimits& l = judged ? *judged : built;
  Reference r(p, built);
  Vec3 prev = r.state().position, a_prev{};
  double v_prev = 0;
  // Smoothed, the acceleration is continuous: a step changes it by at most 2 a_max / N.
  const double window = r.smoothing_window();
  const double da_max = window > 0 ? 2 * l.max_accel * kDt / window : 1e300;
  if (distance(prev, p.front()) > 1e-12) bad.add(who + ": does not start on the first point");
  const long limit = 50000000;
  long k = 0;
  for (; !r.state().done && k < limit; ++k) {
    const ReferenceState& s = r.advance(kDt);
    const double finite = s.position.x + s.position.y + s.position.z + s.velocity.x +
                          s.velocity.y + s.velocity.z + s.acceleration.x + s.acceleration.y +
                          s.acceleration.z;
    if (!std::isfinite(finite)) return bad.add(who + ": non-finite value at step " + std::to_string(k));
    const double v = norm(s.velocity);
    if (v > l.cruise_speed * (1 + 1e-9)) return bad.add(who + ": speed " + std::to_string(v));
    if (s.velocity.z > l.max_climb_rate * (1 + 1e-9) + 1e-9)
      return bad.add(who + ": climb " + std::to_string(s.velocity.z));
    if (-s.velocity.z > l.max_descent_rate * (1 + 1e-9) + 1e-9)
      return bad.add(who + ": descent " + std::to_string(s.velocity.z));
    // Position continuous: a step moves at most (v_old + v) dt / 2 along the path (v before a
    // stop zeroes it is at most v_old + a dt), plus the 0.1 mm a stop may snap.
    const double jump = distance(s.position, prev);
    if (jump > (std::max(v_prev, v) + 0.5 * l.max_accel * kDt) * kDt * (1 + 1e-9) + 1.1e-4)
      return bad.add(who + ": jump " + std::to_string(jump) + " m at step " + std::to_string(k));
    // Tangential |dv/dt| and centripetal v^2 kappa: the tangential part is along the velocity.
    const Vec3 a = s.acceleration;
    const double tangential = v > 0 ? dot(a, (1 / v) * s.velocity) : norm(a);
    const double normal = v > 0 ? norm(a - tangential * ((1 / v) * s.velocity)) : 0.0;
    if (std::fabs(tangential) > l.max_accel * (1 + 1e-6) + 1e-9)
      return bad.add(who + ": tangential acceleration " + std::to_string(tangential) + " at step " +
                     std::to_string(k));
    if (normal > l.max_accel * (1 + 1e-6) + 1e-9)
      return bad.add(who + ": centripetal acceleration " + std::to_string(normal));
    // Both together: what the tracker is asked for, and what the airframe rule budgets.
    if (norm(a) > l.max_accel * (1 + 1e-6) + 1e-9)
      return bad.add(who + ": acceleration " + std::to_string(norm(a)) + " (tangential " +
                     std::to_string(tangential) + ", centripetal " + std::to_string(normal) +
                     ") at step " + std::to_string(k));
    // Smoothed, the speed changes by the average of the C1 law's velocity changes over the
    // window; a step of the C1 law that passes a whole tiny piece turns its velocity by a little
    // more than a_max dt (0.3 % at most over these trials), so the smoothed law gets 1 %.
    const double dv_tol = window > 0 ? 1e-2 : 1e-6;
    if (std::fabs(v - v_prev) > l.max_accel * kDt * (1 + dv_tol) + 1e-12)
      return bad.add(who + ": speed change " + std::to_string(v - v_prev) + " in one step");
    if (distance(a, a_prev) > da_max * (1 + 1e-9) + 1e-12)
      return bad.add(who + ": acceleration jumps by " + std::to_string(distance(a, a_prev)) +
                     " m/s^2 at step " + std::to_string(k));
    a_prev = a;
    const double off = polyline_distance(s.position, p);
    if (off > l.max_offset * (1 + 1e-9) + 1e-9)
      return bad.add(who + ": " + std::to_string(off) + " m off the polyline");
    prev = s.position;
    v_prev = v;
  }
  if (!r.state().done) return bad.add(who + ": not done after " + std::to_string(limit) + " steps");
  if (distance(r.state().position, p.back()) > 1e-6)
    bad.add(who + ": ends " + std::to_string(distance(r.state().position, p.back())) +
            " m from the last point");
}

TEST(ReferencePropertyTest, ThousandsOfHostilePolylines) {
  const std::uint64_t seed = 20261215;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  Rng rng(seed);
  Violations bad;
  int tested = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    // Boxes of 2 m to 300 m a side, and every 50th at the paper's 16 km (fewer points there).
    const bool huge = trial % 50 == 0;
    const double side = huge ? 16000 : std::pow(10.0, rng.uniform(0.3, 2.5));
    testing::HostileBox box{{0, 0, 0}, {side, side * rng.uniform(0.5, 1), side * rng.uniform(0.3, 1)}};
    const int kind = trial % 8;
    const Path p = testing::hostile_polyline(rng, box, kind, huge ? 4 : 10);
    ReferenceLimits l = limits(rng.uniform() < 0.2 ? rng.uniform(0.01, 0.5) : rng.uniform(0.5, 10));
    if (trial % 3 == 0) l.cruise_speed = rng.uniform(1, 25), l.max_accel = rng.uniform(0.5, 8);
    if (trial % 2 == 1) l.smoothing = rng.uniform(0.02, 2), l.step = kDt;  // half smoothed
    check_reference(p, l, bad, "trial " + std::to_string(trial) + " (" + testing::kind_name(kind) + ")");
    ++tested;
  }
  EXPECT_EQ(bad.count, 0) << bad.first << " (" << bad.count << " violations)";
  EXPECT_EQ(tested, 4000);
}

// The smoothed reference is the moving average of the C1 law's last N samples (the window
// starting full of the first waypoint at rest), worked out here the plain way: a queue of the
// law's states, summed afresh every step. Legs straight, and turns only sharp enough to stop on
// (no fillet, so the law is the same with and without the window), over seeded lengths,
// directions, speeds and windows: the cruise's shortcuts (positions alone pushed once the window
// holds a whole cruise, fly/flight's single steps and runs alike) must give the same average.
TEST(ReferencePropertyTest, TheSmoothedReferenceIsTheMovingAverageOfTheLaw) {
  const std::uint64_t seed = 20261222;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  Rng rng(seed);
  double worst = 0;
  long compared = 0;
  for (int trial = 0; trial < 60; ++trial) {
    Path p = {{rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(0, 50)}};
    Vec3 u{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-0.3, 0.3)};
    for (int leg = 0, legs = 1 + trial % 3; leg < legs; ++leg) {
      u = (1.0 / norm(u)) * u;
      p.push_back(p.back() + rng.uniform(20, 400) * u);
      // Back the other way within 30 degrees: a turn of 150 degrees or more, a stop.
      u = -1.0 * u + Vec3{rng.uniform(-0.25, 0.25), rng.uniform(-0.25, 0.25), rng.uniform(-0.1, 0.1)};
    }
    ReferenceLimits l = limits(rng.uniform(1, 5));
    l.cruise_speed = rng.uniform(3, 20);
    l.smoothing = rng.uniform(0.05, 1.0), l.step = kDt;
    ReferenceLimits law_limits = l;
    law_limits.smoothing = 0;
    Reference law(p, law_limits), smoothed(p, l);
    ASSERT_EQ(law.stops(), smoothed.stops());
    const int n = static_cast<int>(std::llround(smoothed.smoothing_window() / kDt));
    ASSERT_GT(n, 1) << "trial " << trial;
    std::vector<ReferenceState> window(n, ReferenceState{p.front(), {}, {}, false});
    std::size_t head = 0;
    for (long k = 0; !smoothed.state().done && k < 10000000; ++k) {
      window[head] = law.advance(kDt);
      head = (head + 1) % window.size();
      const ReferenceState& got = smoothed.advance(kDt);
      Vec3 position{}, velocity{}, acceleration{};
      for (const ReferenceState& w : window) {
        position = position + (w.position - p.front());
        velocity = velocity + w.velocity;
        acceleration = acceleration + w.acceleration;
      }
      const double e = std::max({distance(got.position, p.front() + (1.0 / n) * position),
                                 distance(got.velocity, (1.0 / n) * velocity),
                                 distance(got.acceleration, (1.0 / n) * acceleration)});
      worst = std::max(worst, e);
      ++compared;
      ASSERT_LT(e, 1e-7) << "trial " << trial << ", step " << k;
    }
    EXPECT_TRUE(smoothed.state().done) << "trial " << trial;
  }
  std::printf("worst difference %.3g over %ld steps\n", worst, compared);
  EXPECT_GT(compared, 100000);
}

// advance_steps(dt, n) is n calls of advance(dt), bit for bit, over hostile polylines smoothed
// and not, in runs of random length; it stops after the step that brings the reference to rest.
// (That its straight-cruise shortcut gives what the general law gives is held by the flights'
// goldens, recorded before the shortcut existed.)
TEST(ReferencePropertyTest, StepsInRunsAreStepsOneByOne) {
  const std::uint64_t seed = 20261221;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  Rng rng(seed);
  int mismatches = 0, runs = 0;
  std::string first;
  for (int trial = 0; trial < 300; ++trial) {
    const double side = std::pow(10.0, rng.uniform(0.5, 3.5));
    testing::HostileBox box{{0, 0, 0}, {side, side * rng.uniform(0.5, 1), side * rng.uniform(0.3, 1)}};
    const Path p = testing::hostile_polyline(rng, box, trial % 8, 8);
    ReferenceLimits l = limits(rng.uniform(0.3, 5));
    if (trial % 2 == 1) l.smoothing = rng.uniform(0.02, 1.5), l.step = kDt;
    Reference one(p, l), many(p, l);
    long steps = 0;
    while (!many.state().done && steps < 10000000) {
      const int n = 1 + static_cast<int>(rng.uniform(0, 200));
      const int taken = many.advance_steps(kDt, n);
      ++runs;
      for (int k = 0; k < taken; ++k) one.advance(kDt);
      steps += taken;
      const ReferenceState &a = one.state(), &b = many.state();
      const bool same = a.position == b.position && a.velocity == b.velocity &&
                        a.acceleration == b.acceleration && a.done == b.done;
      const bool stopped_right = taken == n || (b.done && taken < n);
      if ((!same || !stopped_right) && mismatches++ == 0)
        first = "trial " + std::to_string(trial) + " after " + std::to_string(steps) + " steps";
    }
    EXPECT_TRUE(many.state().done) << "trial " << trial;
    // Once at rest, a run takes every step it is given.
    EXPECT_EQ(many.advance_steps(kDt, 7), 7);
  }
  EXPECT_EQ(mismatches, 0) << first;
  EXPECT_GT(runs, 1000);
}

TEST(ReferencePropertyTest, CheckerCatchesAViolation) {
  // The checker itself: a right angle with a 2.5 m offset passes; the same reference checked
  // against limits it does not keep (a 1 m offset, 10 m/s) is caught.
  const Path p = {{0, 0, 0}, {100, 0, 0}, {100, 100, 0}};
  Violations ok, cut, fast;
  check_reference(p, limits(2.5), ok, "ok");
  EXPECT_EQ(ok.count, 0) << ok.first;
  ReferenceLimits tighter = limits(1.0);
  check_reference(p, limits(2.5), cut, "cut", &tighter);
  EXPECT_EQ(cut.count, 1);
  EXPECT_NE(cut.first.find("off the polyline"), std::string::npos) << cut.first;
  ReferenceLimits slower = limits(2.5);
  slower.cruise_speed = 10;
  check_reference(p, limits(2.5), fast, "fast", &slower);
  EXPECT_NE(fast.first.find("speed"), std::string::npos) << fast.first;
}

// --- The mixer ---

Airframe template_airframe() {
  Scene s = parse_scene(testing::small_scene(), "small.toml");
  const ModelPtr model = compile_mjcf(scene_mjcf(s, {{s.drones[0].start, s.drones[0].goal}}));
  return read_airframe(model.get(), 0);
}

TEST(MixerTest, ReproducesWrenchInRange) {
  const Airframe a = template_airframe();
  EXPECT_DOUBLE_EQ(a.mass, 1.325);
  const Eigen::Vector3d tau(0.1, -0.05, 0.02);
  MixReport rep;
  const Eigen::Vector4d u = mix_rotors(a, 1.325 * 9.81, tau, &rep);
  const Eigen::Vector4d w = rotor_wrench(a, u);
  EXPECT_NEAR(w[0], 1.325 * 9.81, 1e-9);
  EXPECT_NEAR(w[1], 0.1, 1e-9);
  EXPECT_NEAR(w[2], -0.05, 1e-9);
  EXPECT_NEAR(w[3], 0.02, 1e-9);
  EXPECT_FALSE(rep.saturated());
  // Roll torque y f: +x torque from rotors at +y (1 and 2) pushing harder.
  EXPECT_GT(u[1] + u[2], u[0] + u[3]);
}

TEST(MixerTest, SaturationKeepsAttitudeAndLowersTheCollective) {
  const Airframe a = template_airframe();
  // Rotors at y = +-0.18 m: roll 1 N m needs +-1 / (4 * 0.18) = 1.389 N on each side. Asked for
  // 100 N, the collective is the most that fits: (13 - 1.389) * 4 = 46.44 N, and the roll torque
  // is kept whole (clamping each rotor at 13 N would have given none).
  MixReport rep;
  const Eigen::Vector4d u = mix_rotors(a, 100, Eigen::Vector3d(1, 0, 0), &rep);
  const Eigen::Vector4d w = rotor_wrench(a, u);
  const double dz = 1 / (4 * 0.18);
  EXPECT_NEAR(w[1], 1.0, 1e-9);
  EXPECT_NEAR(w[0], 4 * (13 - dz), 1e-9);
  EXPECT_TRUE(rep.collective_limited);
  EXPECT_EQ(rep.attitude_scale, 1);
  // Beyond what the rotors can give at all: the most roll is 0.18 * 2 * 13 = 4.68 N m, with
  // rotors (0, 13, 13, 0) and 26 N of collective.
  const Eigen::Vector4d big = mix_rotors(a, 100, Eigen::Vector3d(5, 0, 0), &rep);
  const Eigen::Vector4d wb = rotor_wrench(a, big);
  EXPECT_NEAR(wb[1], 4.68, 1e-6);
  EXPECT_NEAR(wb[0], 26, 1e-6);
  EXPECT_NEAR(rep.attitude_scale, 4.68 / 5, 1e-6);
  EXPECT_LE(big.maxCoeff(), 13.0);
  EXPECT_GE(big.minCoeff(), 0.0);
  // Too little collective for the torque: the collective is not raised, the torque is scaled.
  // Rotors at x = +-0.14 m: pitch 0.5 N m needs +-0.5 / (4 * 0.14) = 0.893 N a rotor, so a
  // collective of 2 N (0.5 N a rotor) carries s = 0.5 / 0.893 = 0.56 of it.
  const Eigen::Vector4d low = mix_rotors(a, 2, Eigen::Vector3d(0, 0.5, 0), &rep);
  const Eigen::Vector4d wl = rotor_wrench(a, low);
  EXPECT_NEAR(wl[0], 2, 1e-9);
  EXPECT_NEAR(wl[2], 0.5 * 0.56, 1e-6);
  EXPECT_NEAR(rep.attitude_scale, 0.56, 1e-6);
  EXPECT_GE(low.minCoeff(), -1e-12);
}

}  // namespace
}  // namespace swarmsim
