// Segment geometry, the feasibility check and the segment-aware cost, on hand-computed cases.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/rng.h"
#include "common/number_format.h"
#include "plan/cost.h"
#include "plan/feasibility.h"
#include "test_util.h"

namespace swarmsim {
namespace {

TEST(SegmentDistanceTest, HandCases) {
  // Parallel, 3 apart.
  EXPECT_DOUBLE_EQ(segment_segment_distance({0, 0, 0}, {10, 0, 0}, {0, 3, 0}, {10, 3, 0}), 3.0);
  // Skew, crossing above at height 4.
  EXPECT_DOUBLE_EQ(segment_segment_distance({0, 0, 0}, {10, 0, 0}, {5, -5, 4}, {5, 5, 4}), 4.0);
  // Collinear, disjoint: gap of 2.
  EXPECT_DOUBLE_EQ(segment_segment_distance({0, 0, 0}, {1, 0, 0}, {3, 0, 0}, {4, 0, 0}), 2.0);
  // Endpoint to endpoint region: (1,0,0) to (2,1,0).
  EXPECT_DOUBLE_EQ(segment_segment_distance({0, 0, 0}, {1, 0, 0}, {2, 1, 0}, {2, 5, 0}),
                   std::sqrt(2.0));
  // A point (degenerate segment) against a segment.
  EXPECT_DOUBLE_EQ(segment_segment_distance({5, 2, 0}, {5, 2, 0}, {0, 0, 0}, {10, 0, 0}), 2.0);
}

TEST(SegmentDistanceTest, NeverAboveSampledMinimum) {
  // Against brute force on random segments: the closed form is the minimum over the segments.
  Rng rng(4);
  for (int trial = 0; trial < 300; ++trial) {
    Vec3 p[4];
    for (auto& v : p) v = {rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10)};
    const double d = segment_segment_distance(p[0], p[1], p[2], p[3]);
    double sampled = INFINITY;
    for (int i = 0; i <= 200; ++i)
      for (int j = 0; j <= 200; ++j)
        sampled = std::min(sampled, distance(p[0] + (i / 200.0) * (p[1] - p[0]),
                                             p[2] + (j / 200.0) * (p[3] - p[2])));
    EXPECT_LE(d, sampled + 1e-9);
    EXPECT_GE(d, sampled - 0.2);  // Sampling spacing is at most 0.2 on these segments.
  }
}

// Box 0..1000, drone (0,0,0) -> (300,0,0), D = 3, no margin; an obstacle at (75,0,0), R = 20
// that both waypoints (0,0,0) and (150,0,0) miss by 75 m while the first segment runs through it.
Scene crossing_scene(CostModel model) {
  Scene s;
  s.name = "crossing";
  s.lower = {0, -500, -500};
  s.upper = {1000, 500, 500};
  s.obstacles = {{{75, 0, 0}, 20}};
  s.drones = {{{0, 0, 0}, {300, 0, 0}}};
  s.planner.waypoints = 3;
  s.planner.alpha = 1.0;
  s.planner.safety_distance = 100;
  s.planner.drone_radius = 0;
  s.planner.cost = model;
  return s;
}

TEST(SegmentCostTest, PaperCostMissesTheCrossingSegmentCostSeesIt) {
  const double x[3] = {150, 0, 0};
  // Paper: waypoints at 75, 75 and 225 m from the centre.
  const CostParts paper = PathCost(crossing_scene(CostModel::kPaper), 0, {}).parts(x);
  EXPECT_NEAR(paper.oc, 2 * std::exp(-75.0 / 20) + std::exp(-225.0 / 20), 1e-15);
  // Segments: the first passes through the centre (d = 0), the second starts 75 m away.
  PathCost seg(crossing_scene(CostModel::kSegment), 0, {});
  const CostParts s = seg.parts(x);
  EXPECT_NEAR(s.oc, 1.0 + std::exp(-75.0 / 20), 1e-15);
  EXPECT_DOUBLE_EQ(s.pl, 1.0);
  EXPECT_NEAR(seg(x), s.total, 1e-15);
}

TEST(SegmentCostTest, MemberTermOnSegments) {
  // Prior path 100 m to the side, two segments; every pair of segments is 100 m apart.
  Scene sc = crossing_scene(CostModel::kSegment);
  sc.obstacles.clear();
  sc.planner.alpha = 0.5;
  const Path prior = {{0, 100, 0}, {150, 100, 0}, {300, 100, 0}};
  const double x[3] = {150, 0, 0};
  const CostParts c = PathCost(sc, 0, {prior}).parts(x);
  EXPECT_NEAR(c.mc, 4 * std::exp(-0.5 * 100.0 / 100), 1e-15);
}

TEST(SegmentCostTest, DroneRadiusInflatesTheObstacle) {
  Scene sc = crossing_scene(CostModel::kSegment);
  sc.planner.drone_radius = 5;
  const double x[3] = {150, 0, 0};
  EXPECT_NEAR(PathCost(sc, 0, {}).parts(x).oc, 1.0 + std::exp(-75.0 / 25), 1e-15);
}

TEST(FeasibilityTest, CrossingAndSeparation) {
  const Scene sc = crossing_scene(CostModel::kPaper);
  const Path through = {{0, 0, 0}, {150, 0, 0}, {300, 0, 0}};
  const Path around = {{0, 0, 0}, {150, 60, 0}, {300, 0, 0}};
  auto f = check_feasibility(sc, {through});
  EXPECT_EQ(f[0].obstacle_crossings, 1);
  EXPECT_DOUBLE_EQ(f[0].min_clearance, -20.0);  // The centre lies on the segment.
  EXPECT_FALSE(f[0].certified);
  // Around: the segment (0,0,0)-(150,60,0) passes the centre (75,0,0) at 75 * 60 / |(150,60)|.
  f = check_feasibility(sc, {around});
  EXPECT_NEAR(f[0].min_clearance, 75.0 * 60 / std::sqrt(150.0 * 150 + 60 * 60) - 20, 1e-12);
  EXPECT_EQ(f[0].obstacle_crossings, 0);
  EXPECT_TRUE(f[0].certified);
  // Two drones: paths 50 m apart break sd = 100.
  Scene two = sc;
  two.drones.push_back({{0, 200, 0}, {300, 200, 0}});
  const Path other = {{0, 200, 0}, {150, 110, 0}, {300, 200, 0}};
  f = check_feasibility(two, {around, other});
  EXPECT_NEAR(f[0].min_separation, 50.0, 1e-12);
  EXPECT_EQ(f[0].separation_drone, 1);
  EXPECT_FALSE(f[0].certified);
  EXPECT_FALSE(f[1].certified);
}

// A rule broken by less than its two decimals show: the figure and the limit are printed with
// the digits it takes for them to read apart (both "5.41" before), lowest below within.
TEST(FeasibilityTest, AFigureJustUnderItsLimitReadsUnderIt) {
  Scene s = crossing_scene(CostModel::kPaper);
  s.obstacles.clear();
  s.lower.z = 0;
  const double margin = certificate_rules(s).ground_margin;  // corridor + hull radius
  const double z = margin - 1e-7;
  const auto f = check_feasibility(s, {{{0, 0, z}, {150, 0, z + 10}, {300, 0, z + 20}}});
  ASSERT_EQ(f[0].ground_crossings, 1) << f[0].why;
  int count = 0;
  double within = 0, lowest = 0;
  ASSERT_EQ(std::sscanf(f[0].why.c_str(), "%d segment(s) within %lf m of the ground (lowest %lf m)",
                        &count, &within, &lowest), 3) << f[0].why;
  EXPECT_LT(lowest, within) << f[0].why;
  EXPECT_NEAR(lowest, z, 1e-6);  // printed to the digit where the two differ
  // Apart by more than a hundredth: two decimals, as before.
  EXPECT_EQ(apart(5.3, 5.5), std::make_pair(std::string("5.30"), std::string("5.50")));
  EXPECT_EQ(apart(-45.0, 5.5), std::make_pair(std::string("-45.00"), std::string("5.50")));
}

TEST(SegmentCostTest, SkippingMatchesFullSumOnThePaperScene) {
  Scene s = load_scene(testing::source_path("scenes/paper.toml"));
  s.planner.cost = CostModel::kSegment;
  const std::vector<Path> prior = testing::straight_paths(s, 4, 10);
  PathCost cost(s, 4, prior);
  Rng rng(8);
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<double> x(cost.dimension());
    for (auto& v : x) v = rng.uniform(0, 16000);
    const CostParts c = cost.parts(x.data());
    EXPECT_NEAR(cost(x.data()), c.total, 2e-15 * c.total);
  }
}

}  // namespace
}  // namespace swarmsim
