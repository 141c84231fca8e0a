// Planner speed: one cost evaluation on the paper scene (drone 5, four drones already planned)
// and one full five-drone iSCA plan. Run: build/bench/planner_benchmark
#include <benchmark/benchmark.h>

#include "common/rng.h"
#include "plan/swarm_planner.h"
#include "planners/registry.h"

namespace swarmsim {
namespace {

const Scene& paper() {
  static const Scene s = load_scene(SWARMSIM_SOURCE_DIR "/scenes/paper.toml");
  return s;
}

// The paper scene's first four drones planned by iSCA with seed 1 (a realistic F_mc context).
const std::vector<Path>& four_planned() {
  static const std::vector<Path> prior = [] {
    Scene s = paper();
    s.drones.resize(4);
    return plan_swarm(s, *make_algorithm("isca", s.planner), 1).paths();
  }();
  return prior;
}

void BM_CostEvaluation(benchmark::State& state) {
  PathProblem problem(paper(), 4, four_planned());
  // A pool of points from an iSCA-like spread: uniform in the box.
  Rng rng(1);
  std::vector<std::vector<double>> xs(1024, std::vector<double>(problem.dimension()));
  for (auto& x : xs)
    for (auto& v : x) v = rng.uniform(0, 16000);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(problem.fitness(xs[i++ & 1023].data()));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CostEvaluation);

void BM_PlanFormation(benchmark::State& state, const char* algo) {
  const auto a = make_algorithm(algo, paper().planner);
  long long evals = 0;
  for (auto _ : state) {
    const SwarmPlan p = plan_swarm(paper(), *a, 1);
    evals += p.evaluations();
    benchmark::DoNotOptimize(p.drones.back().cost.total);
  }
  state.counters["evals_per_s"] = benchmark::Counter(static_cast<double>(evals),
                                                     benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_PlanFormation, isca, "isca")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PlanFormation, pso, "pso")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PlanFormation, abc, "abc")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace swarmsim

BENCHMARK_MAIN();
