// isca-origin-free (ours): iSCA's chaotic initialisation, eq. 24 and CF of eq. 25 applied to the
// offset from the destination, X <- G + CF (X - G) + r1 sin|cos(r2) r3 (G - X). Its results move
// with a translated scene; the paper's iSCA (eq. 26, CF X and r3 G) does not.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <functional>

#include "planners/registry.h"
#include "plan/swarm_planner.h"
#include "test_util.h"

namespace swarmsim {
namespace {

constexpr double kTwoPi = 6.283185307179586;

// A tiny problem: a sphere sum (x_j - c_j)^2 on a box, every point the algorithm evaluates
// recorded in order (so points[k N .. k N + N - 1] is the population of iteration k).
struct Recorded {
  std::vector<std::vector<double>> points;
  std::vector<double> values;
};

Recorded run_recorded(const std::string& algo, const PlannerSettings& s,
                      const std::vector<double>& lo, const std::vector<double>& hi,
                      const std::vector<double>& centre, std::uint64_t seed) {
  Recorded rec;
  const int dim = static_cast<int>(lo.size());
  auto sphere = [&](const double* x) {
    double f = 0;
    for (int j = 0; j < dim; ++j) f += (x[j] - centre[j]) * (x[j] - centre[j]);
    rec.points.emplace_back(x, x + dim);
    rec.values.push_back(f);
    return f;
  };
  FunctionProblem<decltype(sphere)> problem(lo, hi, sphere);
  Rng rng(seed);
  make_algorithm(algo, s)->optimize(problem, rng);
  return rec;
}

// The first iteration's move replayed by hand from the seed: the initial population of eqs
// 20-23 (the same draws as the algorithm), its best point G, then per candidate and coordinate
// r2, r3, r4 in that order and `move(x, g, wave, r3)` clamped to the box.
std::vector<std::vector<double>> replay_first_move(
    const PlannerSettings& s, const std::vector<double>& lo, const std::vector<double>& hi,
    const std::vector<double>& centre, std::uint64_t seed,
    const std::function<double(double x, double g, double wave, double r3)>& move) {
  const int dim = static_cast<int>(lo.size());
  auto sphere = [&](const double* x) {
    double f = 0;
    for (int j = 0; j < dim; ++j) f += (x[j] - centre[j]) * (x[j] - centre[j]);
    return f;
  };
  FunctionProblem<decltype(sphere)> problem(lo, hi, sphere);
  Rng rng(seed);
  std::vector<std::vector<double>> x = chaotic_population(problem, s.population, s.mu, rng);
  std::vector<double> g = x[0];
  for (const auto& xi : x)
    if (sphere(xi.data()) < sphere(g.data())) g = xi;
  for (auto& xi : x)
    for (int j = 0; j < dim; ++j) {
      const double r2 = kTwoPi * rng.uniform();
      const double r3 = 2 * rng.uniform();
      const double wave = rng.uniform() < 0.5 ? std::sin(r2) : std::cos(r2);
      xi[j] = bound(move(xi[j], g[j], wave, r3), lo[j], hi[j], BoundaryHandling::kClamp);
    }
  return x;
}

// N = 4, T = 4, beta = 2, gamma = 1: at t = 1, CF = beta (1 - 1/T) = 1.5 (eq. 25) and
// r1 = gamma exp(-1 / (beta T)^2) = exp(-1/64) = 0.98450 (eq. 24).
PlannerSettings tiny_settings() {
  PlannerSettings s;
  s.population = 4;
  s.iterations = 4;
  s.beta = 2;
  s.gamma = 1;
  s.mu = 4;
  s.boundary = BoundaryHandling::kClamp;
  return s;
}
const double kCF = 1.5;
const double kR1 = std::exp(-1.0 / 64);

TEST(OriginFreeIscaTest, RegisteredUnderItsName) {
  const PlannerSettings s = tiny_settings();
  EXPECT_EQ(make_algorithm("isca-origin-free", s)->name(), "isca-origin-free");
  const auto& extra = extra_algorithm_names();
  EXPECT_NE(std::find(extra.begin(), extra.end(), "isca-origin-free"), extra.end());
  // Not one of the paper's seven.
  const auto& paper = algorithm_names();
  EXPECT_EQ(std::find(paper.begin(), paper.end(), "isca-origin-free"), paper.end());
}

TEST(OriginFreeIscaTest, FirstStepIsTheStatedFormula) {
  const PlannerSettings s = tiny_settings();
  const std::vector<double> lo = {0, 0, 0}, hi = {100, 100, 100}, centre = {70, 20, 55};
  const Recorded rec = run_recorded("isca-origin-free", s, lo, hi, centre, 7);
  ASSERT_EQ(rec.points.size(), 4u * 5u);  // N (T + 1)

  // X <- G + CF (X - G) + r1 sin|cos(r2) r3 (G - X), with the library's sin and cos.
  const auto expected = replay_first_move(s, lo, hi, centre, 7, [](double x, double g, double w,
                                                                   double r3) {
    return g + kCF * (x - g) + kR1 * w * r3 * (g - x);
  });
  int inside = 0;  // Coordinates the formula leaves inside the box (not clamped).
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(rec.points[4 + i][j], expected[i][j], 1e-12) << "candidate " << i << ", " << j;
      inside += expected[i][j] > 0 && expected[i][j] < 100;
    }
  EXPECT_GE(inside, 6) << "the check should not rest on the clamp alone";

  // The destination itself (the best initial point) is a fixed point of the move: its offset is
  // zero, whatever CF, r1 and the draws.
  int best = 0;
  for (int i = 1; i < 4; ++i)
    if (rec.values[i] < rec.values[best]) best = i;
  EXPECT_EQ(rec.points[4 + best], rec.points[best]);
}

TEST(OriginFreeIscaTest, PaperIscaFirstStepMovesWithTheOrigin) {
  // The same problem moved by s = 10 in every coordinate. Eq. 26 in the moved frame gives
  //   CF (X + s) + r1 w (r3 (G + s) - (X + s)) = [CF X + r1 w (r3 G - X)] + s (CF + r1 w (r3 - 1)),
  // so before clamping the move differs from the translated one by s (CF - 1 + r1 w (r3 - 1)):
  // at least s (1.5 - 1 - 0.98450) = -4.8 and at most s (0.5 + 0.98450) = 14.8, zero only by
  // chance.
  const PlannerSettings s = tiny_settings();
  const double shift = 10;
  const std::vector<double> lo = {0, 0, 0}, hi = {100, 100, 100}, centre = {70, 20, 55};
  const std::vector<double> lo_s = {10, 10, 10}, hi_s = {110, 110, 110}, centre_s = {80, 30, 65};
  const Recorded a = run_recorded("isca", s, lo, hi, centre, 7);
  const Recorded b = run_recorded("isca", s, lo_s, hi_s, centre_s, 7);
  const Recorded c = run_recorded("isca-origin-free", s, lo, hi, centre, 7);
  const Recorded d = run_recorded("isca-origin-free", s, lo_s, hi_s, centre_s, 7);

  // Eq. 26 reproduced by hand in both frames.
  auto eq26 = [](double x, double g, double w, double r3) {
    return kCF * x + kR1 * w * (r3 * g - x);
  };
  const auto ea = replay_first_move(s, lo, hi, centre, 7, eq26);
  const auto eb = replay_first_move(s, lo_s, hi_s, centre_s, 7, eq26);
  int moved = 0;  // Coordinates inside the box in both frames that differ by more than 1.
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) {
      // The initial populations are the same points, translated.
      EXPECT_NEAR(b.points[i][j] - shift, a.points[i][j], 1e-12);
      EXPECT_NEAR(a.points[4 + i][j], ea[i][j], 1e-12);
      EXPECT_NEAR(b.points[4 + i][j], eb[i][j], 1e-12);
      const bool inside = ea[i][j] > 0 && ea[i][j] < 100 && eb[i][j] > 10 && eb[i][j] < 110;
      if (inside && std::fabs(b.points[4 + i][j] - shift - a.points[4 + i][j]) > 1) ++moved;
      // The origin-free move translates with the scene, to rounding.
      EXPECT_NEAR(d.points[4 + i][j] - shift, c.points[4 + i][j], 1e-12);
    }
  EXPECT_GE(moved, 1) << "eq. 26 should not translate with the scene";
  // Over the whole run: the origin-free variant's best values agree to rounding, iSCA's do not.
  double worst_free = 0, worst_paper = 0;
  for (std::size_t k = 0; k < a.values.size(); ++k) {
    worst_free = std::max(worst_free, std::fabs(d.values[k] - c.values[k]));
    worst_paper = std::max(worst_paper, std::fabs(b.values[k] - a.values[k]));
  }
  EXPECT_LT(worst_free, 1e-9);
  EXPECT_GT(worst_paper, 1.0);
}

// The paper scene (N = 30, T = 20, all five drones) and the same scene moved by (5000, 5000, 0),
// the bench's --shift: same seed, the FV of every drone and its waypoints (moved back).
struct ShiftGap {
  double fv = 0;        // Largest FV difference over the drones.
  double waypoint = 0;  // Largest waypoint coordinate difference (m).
};

ShiftGap shift_gap(const std::string& algo) {
  const Scene s = testing::reduced_paper_scene(30, 20);
  const Vec3 shift{5000, 5000, 0};
  const Scene moved = translated(s, shift);
  const auto a = make_algorithm(algo, s.planner);
  const SwarmPlan p = plan_swarm(s, *a, 3), q = plan_swarm(moved, *a, 3);
  ShiftGap gap;
  for (std::size_t d = 0; d < p.drones.size(); ++d) {
    gap.fv = std::max(gap.fv, std::fabs(p.drones[d].cost.total - q.drones[d].cost.total));
    for (std::size_t k = 0; k < p.drones[d].path.size(); ++k) {
      const Vec3 back = q.drones[d].path[k] - shift, w = p.drones[d].path[k];
      gap.waypoint = std::max({gap.waypoint, std::fabs(back.x - w.x), std::fabs(back.y - w.y),
                               std::fabs(back.z - w.z)});
    }
  }
  return gap;
}

TEST(OriginFreeIscaTest, PaperScenePlansMoveWithTheScene) {
  const ShiftGap free = shift_gap("isca-origin-free");
  // Equal to rounding: coordinates of up to 21 000 m carry about 4e-12 m of rounding a step.
  EXPECT_LT(free.fv, 1e-9);
  EXPECT_LT(free.waypoint, 1e-6);
  const ShiftGap paper = shift_gap("isca");
  EXPECT_GT(paper.fv, 1e-3);
  EXPECT_GT(paper.waypoint, 1.0);
}

TEST(OriginFreeIscaTest, SphereErrorIsTheSameWhereverTheOptimumSits) {
  // The sphere of tests/algorithm_test.cpp: sum (x_i - c)^2 on [c - 28, c + 12]^6, N = 40,
  // T = 300. c = 0 and c = 18 are the same problem translated; the paper's iSCA finds the one
  // and misses the other, the origin-free variant must do equally well on both.
  auto best_error = [](double c) {
    std::vector<double> lo(6, c - 28), hi(6, c + 12), centre(6, c);
    PlannerSettings s;
    s.population = 40;
    s.iterations = 300;
    const Recorded r = run_recorded("isca-origin-free", s, lo, hi, centre, 2024);
    return *std::min_element(r.values.begin(), r.values.end());
  };
  const double at_origin = best_error(0), away = best_error(18);
  EXPECT_NEAR(away, at_origin, 1e-9 + 1e-6 * at_origin);
  // And it finds the optimum: stated tolerance every coordinate within 0.05 (f below 0.05^2),
  // as for PSO in tests/algorithm_test.cpp; measured f = 6.5e-13 at both.
  EXPECT_LT(away, 0.05 * 0.05);
}

TEST(OriginFreeIscaTest, SameSeedSameResult) {
  const Scene s = testing::reduced_paper_scene(20, 8);
  const auto a = make_algorithm("isca-origin-free", s.planner);
  const SwarmPlan p = plan_swarm(s, *a, 42), q = plan_swarm(s, *a, 42), r = plan_swarm(s, *a, 43);
  EXPECT_EQ(p.paths(), q.paths());
  EXPECT_NE(p.paths(), r.paths());
  EXPECT_EQ(p.evaluations(), 5 * 20 * 9);  // five drones, N (T + 1) each
}

}  // namespace
}  // namespace swarmsim
