// The tangent-graph planner (src/plan/tangent_graph.h): the closed-form shortest path around one
// sphere, the straight case, the ground, a swarm whose earlier path blocks a later drone, a
// drone that cannot be certified, and determinism; certified paths are also checked by the
// bench's independent segment test (experiment/segment_check.h) on the raw spheres.
#include <gtest/gtest.h>

#include <cmath>

#include "experiment/segment_check.h"
#include "plan/feasibility.h"
#include "plan/paths_io.h"
#include "plan/swarm_planner.h"
#include "plan/tangent_graph.h"
#include "planners/registry.h"
#include "scene/generate.h"
#include "test_util.h"

namespace swarmsim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A 2000 m box, its floor at z = 0, one drone from `start` to `goal`, obstacles as given.
Scene box(Vec3 start, Vec3 goal, std::vector<Obstacle> obstacles) {
  Scene s;
  s.name = "box";
  s.lower = {0, 0, 0};
  s.upper = {2000, 2000, 2000};
  s.obstacles = std::move(obstacles);
  s.drones = {{start, goal}};
  s.planner.safety_distance = 20;
  return s;
}

SwarmPlan plan_tangent(const Scene& s) {
  const auto algorithm = make_algorithm("tangent", s.planner);
  return plan_swarm(s, *algorithm, 1);
}

// The shortest path from a to b around the sphere (c, r), when [a, b] passes through it: the
// two tangent segments and the great-circle arc between their tangent points in the plane of
// a, b and c: sqrt(|ac|^2 - r^2) + sqrt(|bc|^2 - r^2) + r (angle acb - acos(r/|ac|) - acos(r/|bc|)).
double tangent_length(Vec3 a, Vec3 b, Vec3 c, double r) {
  const double da = distance(a, c), db = distance(b, c);
  const double angle = std::acos(dot(a - c, b - c) / (da * db));
  return std::sqrt(da * da - r * r) + std::sqrt(db * db - r * r) +
         r * (angle - std::acos(r / da) - std::acos(r / db));
}

void expect_certified_and_clear(const Scene& s, const SwarmPlan& plan) {
  for (std::size_t d = 0; d < plan.drones.size(); ++d) {
    EXPECT_TRUE(plan.feasibility[d].certified) << "drone " << d + 1 << ": " << plan.feasibility[d].why;
    EXPECT_EQ(segment_crossings(s, plan.drones[d].path), 0) << "drone " << d + 1;
  }
}

TEST(TangentGraph, OneSphereOnTheLineIsPassedWithinHalfAPercentOfTheTangentPath) {
  const Scene s = box({200, 1000, 800}, {1800, 1000, 800}, {{{1000, 1000, 800}, 300}});
  const SwarmPlan plan = plan_tangent(s);
  expect_certified_and_clear(s, plan);
  const double r = 300 + certificate_rules(s).obstacle_margin;
  const double best = tangent_length(s.drones[0].start, s.drones[0].goal, {1000, 1000, 800}, r);
  // By hand: |ac| = 800, r = 300 + 5.5 = 305.5, sqrt(800^2 - 305.5^2) = 739.37 m each side, the
  // arc 305.5 (pi - 2 acos(305.5 / 800)) = 305.5 x 0.78363 = 239.40 m: 1718.1 m in all, against
  // 1600 m straight.
  ASSERT_DOUBLE_EQ(r, 305.5);
  EXPECT_NEAR(best, 1718.1, 0.1);
  const double length = path_length(plan.drones[0].path);
  EXPECT_GE(length, best * (1 - 1e-9));  // No free path is shorter than the optimum.
  EXPECT_LE(length, best * 1.005);
}

TEST(TangentGraph, AnOffCentreSphereIsPassedWithinHalfAPercentOfTheTangentPath) {
  const Vec3 c{900, 1080, 760};
  const Scene s = box({150, 1000, 700}, {1850, 1100, 900}, {{c, 250}});
  const SwarmPlan plan = plan_tangent(s);
  expect_certified_and_clear(s, plan);
  const double best = tangent_length(s.drones[0].start, s.drones[0].goal, c, 250 + certificate_rules(s).obstacle_margin);
  const double length = path_length(plan.drones[0].path);
  EXPECT_GE(length, best * (1 - 1e-9));
  EXPECT_LE(length, best * 1.005);
}

// The stop is asked inside one drone's search, not only between drones: in a one-drone scene
// whose straight line is blocked, the first question is before the drone and the second before
// the graph's first round, so a stop that says yes the second time ends the plan there.
TEST(TangentGraph, AStopAskedInsideOneDronesSearchEndsThePlan) {
  const Scene s = box({200, 1000, 800}, {1800, 1000, 800}, {{{1000, 1000, 800}, 300}});
  const auto algorithm = make_algorithm("tangent", s.planner);
  int asked = 0, progress = 0;
  EXPECT_THROW(plan_swarm(s, *algorithm, 1, [&](int, const DronePlan&) { ++progress; },
                          [&] { return ++asked == 2; }),
               PlanStopped);
  EXPECT_EQ(asked, 2);
  EXPECT_EQ(progress, 0);  // No drone was reported planned.

  // A stop that never says yes is asked more often than that and changes nothing.
  asked = 0;
  const SwarmPlan asked_plan = plan_swarm(s, *algorithm, 1, {}, [&] { return ++asked < 0; });
  EXPECT_GT(asked, 2);
  EXPECT_EQ(paths_json(asked_plan, s), paths_json(plan_tangent(s), s));
}

TEST(TangentGraph, AFreeSegmentIsTheStraightPath) {
  const Scene s = box({200, 1000, 800}, {1800, 1000, 800}, {{{1000, 1500, 800}, 300}});
  const SwarmPlan plan = plan_tangent(s);
  ASSERT_EQ(plan.drones[0].path.size(), 2u);
  EXPECT_EQ(plan.drones[0].evaluations, 1);  // One segment check.
  expect_certified_and_clear(s, plan);
}

TEST(TangentGraph, NeverDivesIntoTheGroundMargin) {
  // A dome on the ground between start and goal, low enough that under it is the ground margin:
  // the path goes over or around, every segment above the margin.
  const Scene s = box({200, 1000, 60}, {1800, 1000, 60}, {{{1000, 1000, 0}, 120}});
  const SwarmPlan plan = plan_tangent(s);
  expect_certified_and_clear(s, plan);
  for (const Vec3& w : plan.drones[0].path) EXPECT_GE(w.z, certificate_rules(s).ground_margin);
}

TEST(TangentGraph, AnEarlierPathThatBlocksALaterDroneIsRevised) {
  // Drone 1 flies along x at z = 800; drone 2 climbs from 5 m beside and 5 m above drone 1's
  // line (7.1 m from it, within the 20 m separation), so no path of drone 2 keeps the separation
  // from drone 1's straight path. Planned in order (Algorithm 3), drone 2 could not be
  // certified; the planner moves drone 2 first and drone 1 around it.
  Scene s = box({200, 1000, 800}, {1800, 1000, 800}, {});
  s.drones.push_back({{1000, 1005, 805}, {1000, 1005, 1500}});
  const SwarmPlan plan = plan_tangent(s);
  expect_certified_and_clear(s, plan);
  EXPECT_EQ(plan.drones[1].path.size(), 2u);  // Drone 2 flies straight,
  EXPECT_GT(plan.drones[0].path.size(), 2u);  // drone 1 goes round it.
  EXPECT_GE(plan.feasibility[0].min_separation, certificate_rules(s).separation);
}

TEST(TangentGraph, ADroneThatCannotBeCertifiedIsReportedWithItsNeighbour) {
  // Two goals 5 m apart, against a separation of 20 m: no two paths can be certified.
  Scene s = box({200, 900, 800}, {1800, 1000, 800}, {});
  s.drones.push_back({{200, 1100, 800}, {1800, 1005, 800}});
  const SwarmPlan plan = plan_tangent(s);
  EXPECT_FALSE(plan.feasibility[0].certified);
  EXPECT_FALSE(plan.feasibility[1].certified);
  EXPECT_NE(plan.feasibility[1].why.find("drone 1"), std::string::npos) << plan.feasibility[1].why;
}

// A row of 49 spheres along the drone's line, one more than the graph takes, and a wall of
// overlapping spheres with one gap of 10 m radius (4.5 m once inflated) off the drone's line:
// the graph gives up on both. With the RRT* rescue both are certified (and clear by the
// independent segment test), the same paths twice; without it, neither is, and the reason says
// that no free path was found. A wall without the gap: not certified with the rescue either.
#ifdef SWARMSIM_HAVE_OMPL
TEST(TangentGraph, TheRescueCertifiesWhatTheGraphGivesUpOn) {
  Scene rod;
  rod.name = "rod";
  rod.lower = {0, 0, 0};
  rod.upper = {500, 200, 200};
  rod.planner.safety_distance = 20;
  for (int k = 0; k < 49; ++k) rod.obstacles.push_back({{60 + 7.5 * k, 100, 100}, 5});
  rod.drones = {{{20, 100, 100}, {480, 100, 100}}};
  Scene wall;
  wall.name = "wall";
  wall.lower = {0, 0, 0};
  wall.upper = {500, 200, 100};
  wall.planner.safety_distance = 20;
  for (int y = 0; y <= 200; y += 40)
    for (int z = 0; z <= 80; z += 40)
      if (!(y == 160 && z == 80)) wall.obstacles.push_back({{250, double(y), double(z)}, 30});
  wall.drones = {{{50, 40, 50}, {450, 40, 50}}};
  Scene closed = wall;
  closed.obstacles.push_back({{250, 160, 80}, 30});
  for (Scene* s : {&rod, &wall, &closed}) validate_scene(*s);

  for (const Scene* s : {&rod, &wall}) {
    const SwarmPlan plan = plan_tangent(*s);
    expect_certified_and_clear(*s, plan);
    EXPECT_EQ(plan_tangent(*s).paths(), plan.paths()) << s->name;
    Scene off = *s;
    off.planner.tangent_rescue = 0;
    const SwarmPlan alone = plan_tangent(off);
    EXPECT_FALSE(alone.feasibility[0].certified) << s->name;
    EXPECT_EQ(alone.feasibility[0].why.rfind("no free path found (the tangent graph gave up", 0), 0u)
        << alone.feasibility[0].why;
  }
  const SwarmPlan shut = plan_tangent(closed);
  EXPECT_FALSE(shut.feasibility[0].certified);
  EXPECT_NE(shut.feasibility[0].why.find("and so did the RRT* rescue): 1 segment(s) within 5.50 m of an obstacle"),
            std::string::npos) << shut.feasibility[0].why;
}
#endif

// Under deconfliction "time" the schedule keeps the drones apart, so a planner plans against
// obstacles and the ground alone: two flows crossing at one level, with no obstacle, get their
// straight lines (each path its start and goal), which cross, and every drone is certified by
// its schedule.
TEST(TangentGraph, UnderTimeDeconflictionPathsMayCross) {
  GenerateOptions o;
  o.family = "crossing";
  o.levels = 1;
  o.drones = 40;
  o.obstacles = 0;
  Scene s = parse_scene(generate_scene_toml(o), "crossing.toml");
  s.planner.deconfliction = Deconfliction::kTime;
  const SwarmPlan plan = plan_tangent(s);
  for (std::size_t d = 0; d < s.drones.size(); ++d) {
    EXPECT_EQ(plan.drones[d].path, (Path{s.drones[d].start, s.drones[d].goal})) << "drone " << d + 1;
    EXPECT_TRUE(plan.feasibility[d].certified) << plan.feasibility[d].why;
  }
}

// The paper's cost of two straight parallel paths 100 m apart (sd = 20 m, alpha = 1): F_pl = 1,
// F_oc = 0 (no obstacle), and the later drone's F_mc pairs its two waypoints with the earlier
// drone's: 2 exp(-100 / 20) + 2 exp(-sqrt(1600^2 + 100^2) / 20) = 0.0134759 (the second term is
// exp(-80.2), below 1e-34). Under paper_cost = "skip" the same paths and F_pl, and F_oc, F_mc
// and F not computed: NaN, null in paths.json.
TEST(TangentGraph, ThePaperCostIsReportedOrSkipped) {
  Scene s = box({200, 1000, 800}, {1800, 1000, 800}, {});
  s.drones.push_back({{200, 1100, 800}, {1800, 1100, 800}});
  const SwarmPlan reported = plan_tangent(s);
  const double mc = 2 * std::exp(-5.0) + 2 * std::exp(-std::sqrt(1600.0 * 1600 + 100 * 100) / 20);
  EXPECT_NEAR(mc, 0.0134759, 1e-7);
  double sum = 0;
  for (const DronePlan& dp : reported.drones) {
    ASSERT_EQ(dp.path.size(), 2u);
    EXPECT_DOUBLE_EQ(dp.cost.pl, 1.0);
    EXPECT_EQ(dp.cost.oc, 0.0);
    EXPECT_DOUBLE_EQ(dp.cost.total, dp.cost.pl + dp.cost.oc + dp.cost.mc);
    sum += dp.cost.mc;
  }
  EXPECT_NEAR(sum, mc, 1e-15);  // One of the two is 0: the first drone has no earlier one.

  s.planner.paper_cost = PaperCost::kSkip;
  const SwarmPlan skipped = plan_tangent(s);
  for (std::size_t d = 0; d < 2; ++d) {
    EXPECT_EQ(skipped.drones[d].path, reported.drones[d].path);
    EXPECT_EQ(skipped.drones[d].cost.pl, reported.drones[d].cost.pl);
    EXPECT_TRUE(std::isnan(skipped.drones[d].cost.oc));
    EXPECT_TRUE(std::isnan(skipped.drones[d].cost.mc));
    EXPECT_TRUE(std::isnan(skipped.drones[d].cost.total));
    EXPECT_TRUE(skipped.feasibility[d].certified);
  }
  const std::string json = paths_json(skipped, s);
  EXPECT_NE(json.find("\"mc\": null"), std::string::npos) << json.substr(0, 600);
  EXPECT_NE(json.find("\"paper_fv_below_threshold\": null"), std::string::npos);
  EXPECT_EQ(paths_json(reported, s).find("\"mc\": null"), std::string::npos);
}

TEST(TangentGraph, GeneratedScenesAreCertifiedShortAndTheSameTwice) {
  for (const std::string family : {"lanes", "crossing", "converging", "dense", "urban"}) {
    GenerateOptions o;
    o.family = family;
    o.drones = 30;
    o.obstacles = 30;
    o.seed = 5;
    const Scene s = parse_scene(generate_scene_toml(o), family + ".toml");
    const SwarmPlan a = plan_tangent(s), b = plan_tangent(s);
    expect_certified_and_clear(s, a);
    for (std::size_t d = 0; d < s.drones.size(); ++d) {
      EXPECT_EQ(a.drones[d].path, b.drones[d].path) << family << " drone " << d + 1;
      const double straight = distance(s.drones[d].start, s.drones[d].goal);
      EXPECT_LE(path_length(a.drones[d].path), 1.2 * straight) << family << " drone " << d + 1;
    }
  }
}

}  // namespace
}  // namespace swarmsim
