// Planner speed: one cost evaluation on the paper scene (drone 5, four drones already planned),
// one full five-drone iSCA plan, and the tangent-graph planner on separated lanes of 10, 100 and
// 1000 drones (straight, and with an obstacle on every fifth lane). Run:
// build/bench/planner_benchmark (--benchmark_filter=Tangent for the tangent planner alone).
#include <benchmark/benchmark.h>

#include <chrono>

#include "common/rng.h"
#include "plan/reference.h"
#include "plan/schedule.h"
#include "plan/swarm_planner.h"
#include "scene/generate.h"
#include "scene/scene_reader.h"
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

// n parallel lanes along +x, 30 m apart in y, 1800 m long at z = 100 m, in a space sized to
// them; with `obstacles`, a sphere of radius 5 m halfway along every fifth lane (each drone of
// such a lane goes round it, inside its own lane: 30 m apart, the separation is 12 m).
Scene lanes(int n, bool obstacles) {
  Scene s;
  s.name = "lanes";
  s.lower = {0, 0, 0};
  s.upper = {2000, 30.0 * n + 60, 300};
  s.planner.safety_distance = 12;
  for (int k = 0; k < n; ++k) {
    const double y = 30.0 + 30.0 * k;
    s.drones.push_back({{100, y, 100}, {1900, y, 100}});
    if (obstacles && k % 5 == 0) s.obstacles.push_back({{1000, y, 100}, 5});
  }
  return s;
}

// Wall time of one formation of n drones; the counter is the time per drone. skip: the paper's
// cost left out (planner.paper_cost = "skip"), whose F_mc is the one all-pairs part.
void BM_TangentLanes(benchmark::State& state, bool obstacles, bool skip) {
  Scene s = lanes(static_cast<int>(state.range(0)), obstacles);
  if (skip) s.planner.paper_cost = PaperCost::kSkip;
  const auto a = make_algorithm("tangent", s.planner);
  int certified = 0;
  double search = 0, formation = 0, total = 0;  // Sums over the iterations (s).
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const SwarmPlan p = plan_swarm(s, *a, 1);
    total += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    formation += p.seconds;
    for (const auto& d : p.drones) search += d.seconds;
    certified = 0;
    for (const auto& f : p.feasibility) certified += f.certified;
    benchmark::DoNotOptimize(p.drones.back().path.size());
  }
  // Per drone (us): the search (the drones' own times), the paper's cost F of every path (the
  // rest of the formation's time) and the certificate (the rest of plan_swarm's).
  const double per = 1e6 / (static_cast<double>(state.iterations()) * state.range(0));
  state.counters["search_us"] = search * per;
  state.counters["paper_cost_us"] = (formation - search) * per;
  state.counters["certificate_us"] = (total - formation) * per;
  state.counters["whole_us"] = total * per;
  state.counters["certified"] = certified;
  state.counters["per_drone"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * state.range(0),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK_CAPTURE(BM_TangentLanes, straight, false, false)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TangentLanes, obstacles, true, false)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TangentLanes, straight_skip, false, true)->Arg(10)->Arg(100)->Arg(1000)->Arg(4000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TangentLanes, obstacles_skip, true, true)->Arg(10)->Arg(100)->Arg(1000)->Arg(4000)->Unit(benchmark::kMillisecond);

// Deconfliction of n drones on straight paths in the generated crossing family with both flows
// at one level (`scene generate --family crossing --levels 1 --drones n --obstacles 0`, space
// max(2000, 20 n) m a side): every +y drone crosses every +x lane. Counters: the drones delayed,
// total delay and makespan against the undelayed one (s), the drones certified.
void BM_DeconflictCrossing(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  GenerateOptions g;
  g.family = "crossing", g.levels = 1, g.drones = n, g.obstacles = 0;
  const double side = std::max(2000.0, 20.0 * n);
  g.space = Vec3{side, side, 400};
  const Scene s = parse_scene(generate_scene_toml(g), "crossing.toml");
  std::vector<Path> paths;
  for (const Drone& d : s.drones) paths.push_back({d.start, d.goal});
  ScheduleReport r;
  for (auto _ : state) {
    r = deconflict(s, paths, {});
    benchmark::DoNotOptimize(r.makespan);
  }
  state.counters["delayed"] = r.delayed;
  state.counters["certified"] = r.certified;
  state.counters["unresolved"] = r.unresolved;
  state.counters["total_delay_s"] = r.total_delay;
  state.counters["makespan_s"] = r.makespan;
  state.counters["undelayed_s"] = r.undelayed_makespan;
}
BENCHMARK(BM_DeconflictCrossing)->Arg(30)->Arg(100)->Arg(300)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(1);

// One drone's flight reference stepped from start to rest at the default flight settings (5 ms
// steps, 0.5 s smoothing): a 20 km straight leg (cruise, the case deconfliction steps most), and
// a zig-zag of 40 legs of 50 m (arcs and brakings). Counter: time per step.
void BM_ReferenceSteps(benchmark::State& state) {
  const FlightSettings f;
  Path path;
  if (state.range(0) == 0) {
    path = {{0, 0, 50}, {20000, 0, 50}};
  } else {
    for (int k = 0; k <= 40; ++k) path.push_back({50.0 * k, (k % 2) * 30.0, 50});
  }
  const ReferenceLimits limits = reference_limits(f);
  long steps = 0;
  for (auto _ : state) {
    Reference ref(path, limits);
    while (!ref.state().done) ref.advance(f.timestep), ++steps;
    benchmark::DoNotOptimize(ref.state().position);
  }
  state.counters["ns_per_step"] = benchmark::Counter(
      static_cast<double>(steps) * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ReferenceSteps)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace swarmsim

BENCHMARK_MAIN();
