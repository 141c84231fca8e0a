// Peer baselines: each pagmo adapter on the paper scene at a reduced equal budget (beats random
// search, counts every evaluation), OMPL RRT* on a one-obstacle scene (certified path start to
// goal), and cmaes-shortcut (the recommended planner before tangent) end to end.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "common/error.h"
#include "experiment/summary.h"
#include "plan/feasibility.h"
#include "plan/random_search.h"
#include "plan/swarm_planner.h"
#include "scene/generate.h"
#include "planners/registry.h"
#include "test_util.h"

namespace swarmsim {
namespace {

using testing::reduced_paper_scene;

#ifdef SWARMSIM_HAVE_PAGMO
TEST(PagmoPeersTest, BeatRandomSearchWithExactlyTheBudget) {
  // N = 20, T = 60: 1220 evaluations per drone, drone 1 of the paper scene (no prior paths).
  const Scene s = reduced_paper_scene(20, 60);
  const PathProblem path(s, 0, {});
  long long calls = 0;  // counted here, independently of pagmo and of the adapter
  auto counted = [&](const double* x) { ++calls; return path.fitness(x); };
  FunctionProblem<decltype(counted)> problem(path.lower(), path.upper(), counted);
  const long long budget = 20 * 61;
  for (const std::string& name : peer_algorithm_names()) {
    if (name.rfind("pagmo-", 0) != 0) continue;
    SCOPED_TRACE(name);
    const auto algo = make_algorithm(name, s.planner);
    double peer = 0, random = 0;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      calls = 0;
      Rng rng(seed);
      const OptimizeResult r = algo->optimize(problem, rng);
      EXPECT_EQ(r.evaluations, budget);  // N + N T, and N + 2 N floor(T / 2) for ABC
      EXPECT_EQ(calls, budget);
      ASSERT_EQ(r.curve.size(), 61u);    // T + 1 checkpoints
      for (std::size_t t = 1; t < r.curve.size(); ++t) EXPECT_LE(r.curve[t], r.curve[t - 1]);
      EXPECT_EQ(r.curve.back(), r.best_f);
      EXPECT_DOUBLE_EQ(path.fitness(r.best_x.data()), r.best_f);
      peer += r.best_f;
      Rng rr(seed);
      random += RandomSearch::run(path, budget, 20, rr).best_f;
    }
    EXPECT_LT(peer, random);
  }
}

TEST(PagmoPeersTest, SameSeedSameResult) {
  const Scene s = reduced_paper_scene(20, 6);
  const PathProblem path(s, 0, {});
  for (const std::string& name : {"pagmo-de", "pagmo-cmaes"}) {
    const auto algo = make_algorithm(name, s.planner);
    Rng a(5), b(5);
    EXPECT_EQ(algo->optimize(path, a).best_x, algo->optimize(path, b).best_x) << name;
  }
}

TEST(PagmoPeersTest, TooSmallPopulationIsAnInputError) {
  const Scene s = reduced_paper_scene(3, 4);  // pagmo's DE needs at least 5
  const PathProblem path(s, 0, {});
  Rng rng(1);
  EXPECT_THROW(make_algorithm("pagmo-de", s.planner)->optimize(path, rng), InputError);
}
#endif

#ifdef SWARMSIM_HAVE_OMPL
TEST(OmplPeerTest, RrtStarPathIsCertifiedFromStartToGoal) {
  // The straight line from (100, 500, 500) to (900, 500, 500) goes through the sphere of radius
  // 100 at the centre: RRT* must go around it.
  Scene s = parse_scene(testing::small_scene("ompl_seconds = 0.05\n"), "small.toml");
  const auto algo = make_algorithm("ompl-rrtstar", s.planner);
  Rng rng(3);
  const DronePlan dp = algo->plan_drone(s, 0, {}, rng);
  ASSERT_GE(dp.path.size(), 3u);
  EXPECT_EQ(dp.path.front(), s.drones[0].start);
  EXPECT_EQ(dp.path.back(), s.drones[0].goal);
  EXPECT_TRUE(check_feasibility(s, {dp.path})[0].certified);
  // Around a sphere of radius 100.5 (drone radius 0.5): at least the tangent detour,
  // 2 (sqrt(400^2 - 100.5^2) + 100.5 asin(100.5 / 400)) = 2 (387.17 + 25.54) = 825.4 m.
  double length = 0;
  for (std::size_t j = 0; j + 1 < dp.path.size(); ++j) length += distance(dp.path[j], dp.path[j + 1]);
  EXPECT_GT(length, 825.0);
  EXPECT_NEAR(dp.cost.pl, length / 800.0, 1e-9);
  EXPECT_GT(dp.evaluations, 0);
  EXPECT_THROW(algo->optimize(PathProblem(s, 0, {}), rng), std::logic_error);
}

// The small scene (drone 1 from (100, 500, 500) to (900, 500, 500), sd = 50 m), its obstacle
// moved out of the way to (200, 200, 200), and a second drone from `start` to `goal`.
Scene two_drones(const char* start, const char* goal) {
  std::string text = testing::small_scene("ompl_seconds = 0.05\n");
  text.replace(text.find("[planner]"), 0,
               std::string("[[drone]]\nstart = ") + start + "\ngoal = " + goal + "\n");
  text.replace(text.find("center = [500, 500, 500]"), 24, "center = [200, 200, 200]");
  return parse_scene(text, "two.toml");
}

TEST(OmplPeerTest, SecondDroneKeepsSafetyDistanceFromTheFirst) {
  // Two drones whose straight lines cross at the box centre; sd = 50 m.
  const Scene s = two_drones("[500, 100, 700]", "[500, 900, 700]");
  const SwarmPlan plan = plan_swarm(s, *make_algorithm("ompl-rrtstar", s.planner), 11);
  for (const auto& f : check_feasibility(s, plan.paths())) EXPECT_TRUE(f.certified);
}

TEST(OmplPeerTest, AStartOnAnEarlierPathIsSaidWithoutSearching) {
  // Drone 2 starts 10 m from drone 1's line (sd = 50 m): no path of it can be free, so RRT* is
  // not run (OMPL would only log that it has no valid start) and the note says why.
  const Scene s = two_drones("[500, 510, 500]", "[500, 900, 500]");
  const auto algo = make_algorithm("ompl-rrtstar", s.planner);
  Rng rng(1);
  const Path first = {s.drones[0].start, s.drones[0].goal};
  ASSERT_NEAR(point_segment_distance(s.drones[1].start, first[0], first[1]), 10, 1e-9);
  const DronePlan dp = algo->plan_drone(s, 1, {first}, rng);
  EXPECT_EQ(dp.path, (Path{s.drones[1].start, s.drones[1].goal}));
  EXPECT_NE(dp.note.find("RRT* not run: its start"), std::string::npos) << dp.note;
  EXPECT_FALSE(check_feasibility(s, {first, dp.path})[1].certified);
}
#endif

TEST(CmaesShortcutTest, PlanEndToEndOnAReducedBudget) {
  // recommended_population 10, recommended_iterations 20: 210 evaluations per drone.
  std::string text = testing::read_text(testing::source_path("scenes/paper.toml"));
  text.replace(text.find("[flight]"), 0, "recommended_population = 10\nrecommended_iterations = 20\n\n");
  const std::string dir = testing::temp_dir("cmaes_shortcut");
  testing::write_text(dir + "/paper.toml", text);
  const auto r = testing::run_swarmsim("plan " + dir + "/paper.toml --algo cmaes-shortcut --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("algorithm cmaes-shortcut"), std::string::npos);
  const auto j = nlohmann::json::parse(testing::read_text(dir + "/paths.json"));
  EXPECT_EQ(j["algorithm"], "cmaes-shortcut");
  const Scene s = load_scene(dir + "/paper.toml");
  std::vector<Path> paths;
  for (std::size_t d = 0; d < j["drones"].size(); ++d) {
    const auto& jd = j["drones"][d];
    EXPECT_EQ(jd["evaluations"], 10 * 21);
    Path p;
    for (const auto& w : jd["waypoints"]) p.push_back({w[0], w[1], w[2]});
    ASSERT_GE(p.size(), 2u);
    ASSERT_LE(p.size(), 10u);  // the shortcut only removes waypoints
    EXPECT_EQ(p.front(), s.drones[d].start);
    EXPECT_EQ(p.back(), s.drones[d].goal);
    paths.push_back(p);
  }
  ASSERT_EQ(paths.size(), 5u);
  // The printed verdict is check_feasibility's on these paths.
  int certified = 0;
  for (const auto& f : check_feasibility(s, paths)) certified += f.certified;
  EXPECT_NE(r.output.find("  certified " + std::to_string(certified) + " of 5; "),
            std::string::npos)
      << r.output;
  EXPECT_EQ(j["certified_drones"], certified);
}

TEST(CmaesShortcutTest, StaysTheGroundMarginAboveTheFloor) {
  // On this generated crossing (10 drones, seed 2) the optimiser's clamp used to put waypoints
  // of two drones on the floor z = 0, where no path can be certified and a flight touches down.
  // The certificate's ground margin is corridor 5 m + drone radius 0.5 m = 5.5 m.
  GenerateOptions g;
  g.family = "crossing", g.drones = 10, g.obstacles = 10, g.seed = 2;
  const Scene s = parse_scene(generate_scene_toml(g), "crossing.toml");
  ASSERT_DOUBLE_EQ(certificate_rules(s).ground_margin, 5.5);
  const SwarmPlan plan = plan_swarm(s, *make_algorithm("cmaes-shortcut", s.planner), 1);
  double lowest = INFINITY;
  for (const Path& p : plan.paths())
    for (std::size_t j = 1; j + 1 < p.size(); ++j) lowest = std::min(lowest, p[j].z);
  EXPECT_GE(lowest, s.lower.z + 5.5);
  for (const auto& f : check_feasibility(s, plan.paths())) EXPECT_EQ(f.ground_crossings, 0);
}

TEST(CmaesShortcutTest, BenchAcceptsPeerNamesAndFlyRejectsUnknownAlgo) {
  const std::string dir = testing::temp_dir("bench_peers");
  std::string algos = "cmaes-shortcut,random";
  for (const auto& n : peer_algorithm_names())
    if (n != "ompl-rrtstar") algos += "," + n;
  const auto r = testing::run_swarmsim("bench " + testing::source_path("scenes/paper.toml") +
                                       " --population 10 --iterations 4 --runs 2 --threads 1 "
                                       "--no-figures --algos " + algos + " --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string tables = testing::read_text(dir + "/tables.md");
  for (const auto& n : peer_algorithm_names())
    if (n != "ompl-rrtstar") EXPECT_NE(tables.find("| " + n + " |"), std::string::npos) << n;
  EXPECT_NE(tables.find("## Certified paths and formation length"), std::string::npos);
  const auto f = testing::run_swarmsim("fly " + testing::source_path("scenes/paper.toml") +
                                       " --algo nope --out " + dir + "/fly");
  EXPECT_EQ(f.exit_code, 2) << f.output;
  EXPECT_NE(f.output.find("unknown algorithm 'nope'"), std::string::npos) << f.output;
}

}  // namespace
}  // namespace swarmsim

namespace swarmsim {
namespace {

TEST(CertifiedSummaryTest, CountsRunsAndFormationLengthByHand) {
  // One drone from (0, 0, 0) to (300, 0, 0) (direct 300 m), two runs:
  // run 1 certified, FV 1.05, straight (ratio 1); run 2 certified, FV 1.2 (a failure), via
  // (150, 200, 0): 2 * 250 m = 500 m, ratio 5/3.
  Scene scene;
  scene.drones = {{{0, 0, 0}, {300, 0, 0}}};
  ProtocolConfig config;
  config.algorithms = {"x"};
  config.runs = 2;
  ProtocolResult result;
  const std::vector<Path> paths = {{{0, 0, 0}, {300, 0, 0}}, {{0, 0, 0}, {150, 200, 0}, {300, 0, 0}}};
  const double fv[] = {1.05, 1.2};
  for (int r = 0; r < 2; ++r) {
    RunRecord rec;
    rec.done = true;
    rec.run = r + 1;
    DronePlan dp;
    dp.path = paths[r];
    dp.cost.total = fv[r];
    dp.curve = {fv[r]};
    rec.plan.drones.push_back(dp);
    rec.crossings = {0};
    rec.certified = {true};
    result.records.push_back(rec);
  }
  const AlgorithmSummary s = summarize(scene, config, result)[0];
  EXPECT_EQ(s.certified_paths, 2);
  EXPECT_EQ(s.certified_runs, 2);
  EXPECT_EQ(s.certified_success_runs, 1);
  EXPECT_NEAR(s.length_ratio[0], 1.0, 1e-12);
  EXPECT_NEAR(s.length_ratio[1], 5.0 / 3.0, 1e-12);
  EXPECT_NEAR(s.mean_length_ratio, (1.0 + 5.0 / 3.0) / 2, 1e-12);
}

}  // namespace
}  // namespace swarmsim
