// Every algorithm against the paper scene, a shifted sphere, random search and itself.
#include <gtest/gtest.h>

#include <cmath>

#include "plan/paths_io.h"
#include "plan/random_search.h"
#include "plan/swarm_planner.h"
#include "planners/registry.h"
#include "test_util.h"

namespace swarmsim {
namespace {

using testing::reduced_paper_scene;

class EveryAlgorithm : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryAlgorithm, BeatsItsInitialPopulationAndRandomSearchOnThePaperScene) {
  // Drone 3 (index 2), with drones 1 and 2 planned as straight lines; N = 60, T = 40.
  const Scene s = reduced_paper_scene(60, 40);
  std::vector<Path> prior;
  for (int d = 0; d < 2; ++d) prior.push_back({s.drones[d].start, s.drones[d].goal});
  PathProblem problem(s, 2, prior);
  const auto algo = make_algorithm(GetParam(), s.planner);
  // Mean over three seeds, so the check is about the algorithm, not one lucky draw.
  double algo_sum = 0, random_sum = 0;
  for (std::uint64_t seed : {11u, 12u, 13u}) {
    Rng rng(seed);
    const OptimizeResult r = algo->optimize(problem, rng);
    ASSERT_EQ(r.curve.size(), 41u);
    EXPECT_LT(r.best_f, r.curve.front()) << "no progress over the initial population";
    EXPECT_DOUBLE_EQ(r.best_f, problem.fitness(r.best_x.data()));
    for (std::size_t t = 1; t < r.curve.size(); ++t) EXPECT_LE(r.curve[t], r.curve[t - 1]);
    Rng rng2(seed + 100);
    random_sum += RandomSearch::run(problem, r.evaluations, 60, rng2).best_f;
    algo_sum += r.best_f;
  }
  EXPECT_LT(algo_sum, random_sum) << GetParam() << " mean " << algo_sum / 3 << " vs random "
                                  << random_sum / 3;
}

TEST_P(EveryAlgorithm, CountsItsEvaluations) {
  const Scene s = reduced_paper_scene(30, 12);
  PathProblem problem(s, 0, {});
  long long calls = 0;
  auto counted = [&](const double* x) {
    ++calls;
    return problem.fitness(x);
  };
  FunctionProblem<decltype(counted)> wrapper(problem.lower(), problem.upper(), counted);
  Rng rng(5);
  const OptimizeResult r = make_algorithm(GetParam(), s.planner)->optimize(wrapper, rng);
  EXPECT_EQ(r.evaluations, calls);
  if (GetParam() == "abc") {
    // SN = 15 at the start, then 2 SN per cycle, plus at most one scout per cycle.
    EXPECT_GE(calls, 15 + 12 * 30);
    EXPECT_LE(calls, 15 + 12 * 31);
  } else {
    EXPECT_EQ(calls, 30 * 13);  // N (T + 1)
  }
}

// The sphere sum (x_i - c)^2 on [-10, 30]^6 with its minimum at 0.7 of each range (c = 18),
// away from the origin and from the box centre. N = 40, T = 300, seed 2024.
double sphere_error(const std::string& algo, double c, std::vector<double>* best = nullptr) {
  const int dim = 6;
  auto sphere = [c](const double* x) {
    double f = 0;
    for (int i = 0; i < 6; ++i) f += (x[i] - c) * (x[i] - c);
    return f;
  };
  FunctionProblem<decltype(sphere)> problem(std::vector<double>(dim, c - 28),
                                            std::vector<double>(dim, c + 12), sphere);
  PlannerSettings s;
  s.population = 40;
  s.iterations = 300;
  Rng rng(2024);
  const OptimizeResult r = make_algorithm(algo, s)->optimize(problem, rng);
  if (best) *best = r.best_x;
  double worst = 0;  // Largest coordinate error of the best point.
  for (double v : r.best_x) worst = std::max(worst, std::fabs(v - c));
  return worst;
}

TEST_P(EveryAlgorithm, ShiftedSphere) {
  const std::string a = GetParam();
  const double err = sphere_error(a, 18.0);
  if (a == "pso" || a == "ipso" || a == "abc") {
    // Stated tolerance: every coordinate within 0.05 (1/800 of the range) of the optimum.
    EXPECT_LT(err, 0.05) << a;
  } else if (a == "sca" || a == "cl") {
    // The update |r3 G - X| with r3 in (0, 2) scales its step with |G|, the distance of the
    // best point from the origin, so SCA cannot refine an optimum away from the origin until
    // r1 is almost 0. Stated tolerance for SCA and CL: every coordinate within 6.0 (15 % of the
    // range); measured over seeds 1-10: worst 5.1 (SCA) and 5.3 (CL) coordinate error.
    EXPECT_LT(err, 6.0) << a;
    EXPECT_GT(err, 0.05) << a << " now refines shifted optima: update docs/paper-reading.md";
  } else {
    // iSCA and RCN (eq. 26): CF = beta (1 - t/T) multiplies the position, so early on it pushes
    // every coordinate outward and late it pulls it toward the origin; the optimum at 18 is
    // missed. Measured worst coordinate error over seeds 1-10: 8.5 (iSCA), 7.6 (RCN).
    EXPECT_GT(err, 0.5) << a << " unexpectedly located the shifted optimum";
  }
}

TEST_P(EveryAlgorithm, SphereAtTheOriginIsEasy) {
  // The same sphere with its minimum at the origin: every algorithm, the SCA family included,
  // gets close; the failures above are an origin bias, not a broken optimiser.
  EXPECT_LT(sphere_error(GetParam(), 0.0), 0.05) << GetParam();
}

TEST_P(EveryAlgorithm, SameSeedSameResultOtherSeedOtherResult) {
  const Scene s = reduced_paper_scene(20, 8);
  const auto algo = make_algorithm(GetParam(), s.planner);
  const std::string a = paths_json(plan_swarm(s, *algo, 42), s);
  const std::string b = paths_json(plan_swarm(s, *algo, 42), s);
  const std::string c = paths_json(plan_swarm(s, *algo, 43), s);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

INSTANTIATE_TEST_SUITE_P(Paper, EveryAlgorithm,
                         ::testing::Values("sca", "isca", "rcn", "cl", "pso", "ipso", "abc"),
                         [](const auto& info) { return info.param; });

TEST(ChaoticPopulationTest, InsideTheBoxAndSpread) {
  auto zero = [](const double*) { return 0.0; };
  FunctionProblem<decltype(zero)> p(std::vector<double>(24, 100), std::vector<double>(24, 200),
                                    zero);
  Rng rng(9);
  const auto pop = chaotic_population(p, 300, 4.0, rng);
  // The logistic map at mu = 4 has the arcsine density 1 / (pi sqrt(y (1 - y))): its mean is
  // 1/2 and its variance 1/8 (a uniform variable has 1/12).
  double sum = 0, sum2 = 0;
  for (const auto& x : pop)
    for (double v : x) {
      ASSERT_GT(v, 100);
      ASSERT_LT(v, 200);
      const double y = (v - 100) / 100;
      sum += y, sum2 += y * y;
    }
  const double n = 300 * 24, mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.5, 0.02);
  EXPECT_NEAR(var, 0.125, 0.01);
}

TEST(BoundTest, ClampAndReflect) {
  EXPECT_EQ(bound(-3, 0, 10, BoundaryHandling::kClamp), 0);
  EXPECT_EQ(bound(13, 0, 10, BoundaryHandling::kClamp), 10);
  EXPECT_EQ(bound(-3, 0, 10, BoundaryHandling::kReflect), 3);
  EXPECT_EQ(bound(13, 0, 10, BoundaryHandling::kReflect), 7);
  EXPECT_EQ(bound(5, 0, 10, BoundaryHandling::kReflect), 5);
}

}  // namespace
}  // namespace swarmsim
