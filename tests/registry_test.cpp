// The planner registry (src/planners/registry.h): every name builds the planner of that name, the
// lists are the documented ones in the documented order, unknown names are input errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "common/error.h"
#include "plan/cmaes_shortcut.h"
#include "planners/registry.h"

namespace swarmsim {
namespace {

std::vector<std::string> every_name() {
  std::vector<std::string> all = algorithm_names();
  for (const auto& n : extra_algorithm_names()) all.push_back(n);
  return all;
}

TEST(RegistryTest, ThePapersSevenInThePapersOrder) {
  EXPECT_EQ(algorithm_names(),
            (std::vector<std::string>{"sca", "isca", "rcn", "cl", "pso", "ipso", "abc"}));
}

TEST(RegistryTest, ExtrasStartWithRandomAndEndWithThePeers) {
  const auto& extra = extra_algorithm_names();
  const auto& peers = peer_algorithm_names();
  ASSERT_GE(extra.size(), peers.size() + 2);
  EXPECT_EQ(extra.front(), "random");
  // The project's own planners, recommended, tangent and cmaes-shortcut among them, then the
  // peers in their own order.
  const std::vector<std::string> own(extra.begin(), extra.end() - peers.size());
  for (const char* name : {"recommended", "tangent", "cmaes-shortcut"})
    EXPECT_NE(std::find(own.begin(), own.end(), name), own.end()) << name;
  EXPECT_EQ(std::vector<std::string>(extra.end() - peers.size(), extra.end()), peers);
#ifdef SWARMSIM_HAVE_PAGMO
  EXPECT_EQ(std::vector<std::string>(peers.begin(), peers.begin() + 5),
            (std::vector<std::string>{"pagmo-pso", "pagmo-abc", "pagmo-sade", "pagmo-de",
                                      "pagmo-cmaes"}));
#endif
#ifdef SWARMSIM_HAVE_OMPL
  EXPECT_EQ(peers.back(), "ompl-rrtstar");
#endif
}

TEST(RegistryTest, EveryNameIsUniqueAndBuildsThePlannerOfThatName) {
  const PlannerSettings s;
  const std::vector<std::string> all = every_name();
  EXPECT_EQ(std::set<std::string>(all.begin(), all.end()).size(), all.size());
  for (const std::string& name : all) {
    const auto algorithm = make_algorithm(name, s);
    ASSERT_NE(algorithm, nullptr) << name;
    // `recommended` is the name of the best planner, which keeps its own name in every output.
    EXPECT_EQ(algorithm->name(), name == "recommended" ? recommended_planner() : name);
  }
}

TEST(RegistryTest, AnUnknownNameIsAnInputErrorListingEveryName) {
  try {
    make_algorithm("isca2", PlannerSettings{});
    FAIL() << "no error for an unknown name";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "command line");
    EXPECT_EQ(e.field(), "--algo");
    for (const std::string& name : every_name())
      EXPECT_NE(e.rule().find(name), std::string::npos) << name;
  }
}

TEST(RegistryTest, RecommendedIsTheTangentPlannerWithItsBudget) {
  EXPECT_STREQ(recommended_planner(), "tangent");
  PlannerSettings s;
  s.tangent_rescue = 900;
  EXPECT_EQ(budget_text("recommended", s), budget_text("tangent", s));
  EXPECT_EQ(population_and_iterations("recommended", s), population_and_iterations("tangent", s));
}

TEST(RegistryTest, TheShortcutPlannersOptimiserAndItsBudget) {
#ifdef SWARMSIM_HAVE_PAGMO
  EXPECT_STREQ(shortcut_optimiser(), "pagmo-cmaes");
#else
  EXPECT_STREQ(shortcut_optimiser(), "pso");
#endif
  PlannerSettings s;
  s.population = 300, s.iterations = 150;
  s.recommended_population = 20, s.recommended_iterations = 40;
  // Its own budget, on the segment-aware cost; the others run with N and T.
  const PlannerSettings inner = CmaesShortcut::optimiser_settings(s);
  EXPECT_EQ(inner.cost, CostModel::kSegment);
  EXPECT_EQ(inner.population, 20);
  EXPECT_EQ(inner.iterations, 40);
  EXPECT_EQ(population_and_iterations("cmaes-shortcut", s), std::make_pair(20, 40));
  EXPECT_EQ(population_and_iterations("isca", s), std::make_pair(300, 150));
}

// What plan, fly and compare print of a planner's budget: N, T and D where they are used.
TEST(Registry, EachPlannerIsPrintedWithTheBudgetItUses) {
  PlannerSettings s;
  s.waypoints = 7;
  EXPECT_EQ(budget_text("isca", s), "N = 300, T = 150, D = 7");
  s.ompl_iterations = 500;
  EXPECT_EQ(budget_text("ompl-rrtstar", s), "500 iterations a drone");
  s.tangent_rescue = 0;
  EXPECT_EQ(budget_text("tangent", s), "no iteration budget, no rescue");
#ifdef SWARMSIM_HAVE_OMPL
  s.tangent_rescue = 900;
  EXPECT_EQ(budget_text("tangent", s), "no iteration budget, RRT* rescue of 900 iterations");
#endif
}

}  // namespace
}  // namespace swarmsim
