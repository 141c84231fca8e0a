// Speed of the physics-in-the-loop flight: the whole paper flight (5 drones, 16 km each, no
// video), MuJoCo's own step of the same model with the rotors held at hover, how the cost per
// drone scales with the size of the swarm for both force models, and how far the two models'
// flights of the paper scene differ.
// The paper paths: start -> the midpoint of start and goal raised to 2000 m -> goal, which clear
// every obstacle (16.5 km, about 1100 s at 15 m/s); fixed so the figure does not depend on a plan.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <utility>

#include "fly/flight.h"
#include "fly/flight_parts.h"
#include "fly/tracker.h"
#include "model/mjcf.h"
#include "scene/scene.h"

namespace swarmsim {
namespace {

Scene paper() { return load_scene(std::string(SWARMSIM_SOURCE_DIR) + "/scenes/paper.toml"); }

std::vector<Path> arch_paths(const Scene& s) {
  std::vector<Path> paths;
  for (const Drone& d : s.drones) {
    const Vec3 mid = 0.5 * (d.start + d.goal);
    paths.push_back({d.start, {mid.x, mid.y, 2000}, d.goal});
  }
  return paths;
}

void BM_PaperFlight(benchmark::State& state) {
  Scene s = paper();
  s.flight.drag = state.range(0) != 0;
  const std::vector<Path> paths = arch_paths(s);
  double sim = 0, wall = 0;
  long long steps = 0;
  bool pass = true;
  for (auto _ : state) {
    const FlightResult r = fly(s, paths, {});
    sim = r.sim_time, wall = r.wall_seconds, steps = r.steps;
    pass = pass && r.summary.pass;
    benchmark::DoNotOptimize(r.log.data());
  }
  state.counters["sim_s"] = sim;
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["loop_s"] = wall;  // The stepping loop alone (no model build, no outputs).
  state.counters["real_time_x"] = sim / wall;
  state.counters["us_per_step"] = 1e6 * wall / static_cast<double>(steps);
  state.counters["pass"] = pass;
}
BENCHMARK(BM_PaperFlight)->ArgName("drag")->Arg(1)->Arg(0)->Unit(benchmark::kSecond)->Iterations(2);

// mj_step alone on the model fly() steps (no tracker, no measurements): the floor. actuated:0 is
// the wrench model (hover force written to each free joint's qfrc_applied, as fly() does),
// actuated:1 the per-rotor model (hover thrust on its four motors, MuJoCo's drag).
void BM_MjStepPaperModel(benchmark::State& state) {
  const Scene s = paper();
  const bool actuated = state.range(0) != 0;
  const ModelPtr m = compile_mjcf(
      scene_mjcf(s, arch_paths(s), actuated ? MjcfKind::kFlownActuated : MjcfKind::kFlown));
  const DataPtr d(mj_makeData(m.get()));
  for (int i = 0; i < static_cast<int>(s.drones.size()); ++i) {
    const Airframe a = read_airframe(m.get(), i);
    if (actuated) {
      for (int r = 0; r < 4; ++r) d->ctrl[a.actuator[r]] = a.mass * -m->opt.gravity[2] / 4;
    } else {
      d->qfrc_applied[a.qvel + 2] = a.mass * -m->opt.gravity[2];  // hover (N, world z)
    }
  }
  for (auto _ : state) mj_step(m.get(), d.get());
  state.counters["us_per_step"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 1e-6,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_MjStepPaperModel)->ArgName("actuated")->Arg(0)->Arg(1);

// ---- The tracker step ------------------------------------------------------------------------
// One call of track() (position loop, attitude, mixer) on 4096 seeded states of the template
// airframe, taken in turn. hostile = 0: as in nominal flight, the body within 1 degree of the
// thrust axis asked, position errors to 0.2 m, velocity errors to 0.2 m/s, rates to 0.1 rad/s,
// reference accelerations to 0.5 m/s^2 (the mixer's exact path);
// hostile = 1: attitudes from level to upside down, errors to 20 m and 10 m/s, rates to 5 rad/s,
// so most ask more torque than the rotors give (the mixer's scaled path), accelerations to
// 4 m/s^2. References move at up to 15 m/s. Compare with us_per_drone_step of BM_SwarmScaling: the whole
// step of a drone.
void BM_TrackerStep(benchmark::State& state) {
  const double h = state.range(0) ? 1.0 : 0.0;
  const Airframe a = read_airframe(quadrotor_template_model(), -1);
  const TrackerGains g = tracker_gains(a, FlightSettings{});
  constexpr int kStates = 4096;
  std::vector<BodyState> bodies(kStates);
  std::vector<ReferenceState> refs(kStates);
  std::uint64_t x = 20261220;
  auto uniform = [&x](double lo, double hi) {  // xorshift64*
    x ^= x >> 12, x ^= x << 25, x ^= x >> 27;
    return lo + (hi - lo) * static_cast<double>((x * 2685821657736338717ULL) >> 11) * 0x1.0p-53;
  };
  for (int k = 0; k < kStates; ++k) {
    const double e = h ? 20 : 0.2, ev = h ? 10 : 0.2, w = h ? 5 : 0.1, acc = h ? 4 : 0.5;
    BodyState& b = bodies[k];
    ReferenceState& r = refs[k];
    r.position = {0, 0, 100};
    r.velocity = {uniform(-15, 15), 0, 0};
    r.acceleration = {uniform(-acc, acc), uniform(-acc, acc), 0};
    b.position = Eigen::Vector3d(uniform(-e, e), uniform(-e, e), 100 + uniform(-e, e));
    b.velocity = Eigen::Vector3d(r.velocity.x + uniform(-ev, ev), uniform(-ev, ev), uniform(-ev, ev));
    b.omega = Eigen::Vector3d(uniform(-w, w), uniform(-w, w), uniform(-w, w));
    // Nominal: the body within 1 degree of the thrust axis the position loop asks for; hostile:
    // any tilt up to upside down.
    const Eigen::Vector3d asked =
        Eigen::Vector3d(r.acceleration.x, r.acceleration.y, 9.81) - g.kp * (b.position - Eigen::Vector3d(0, 0, 100)) -
        g.kd * (b.velocity - Eigen::Vector3d(r.velocity.x, 0, 0));
    const Eigen::Matrix3d toward = h ? Eigen::Matrix3d::Identity()
                                     : Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), asked)
                                           .toRotationMatrix();
    const Eigen::Vector3d axis = Eigen::Vector3d(uniform(-1, 1), uniform(-1, 1), 0).normalized();
    const double tilt = h ? uniform(0, M_PI) : uniform(0, M_PI / 180);
    b.R = toward * Eigen::AngleAxisd(tilt, axis).toRotationMatrix();
  }
  int k = 0;
  for (auto _ : state) {
    TrackerState ts;  // Fresh: the integral would otherwise grow over the calls.
    benchmark::DoNotOptimize(track(bodies[k], 9.81, a, g, refs[k], 0.005, ts));
    k = (k + 1) % kStates;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TrackerStep)->ArgName("hostile")->Arg(0)->Arg(1);

// ---- Swarm scaling ------------------------------------------------------------------------
// n drones in lanes 50 m apart (y = 100 + 50 i), each flying the same 2.9 km path at 100 m:
// start (100, y, 100) -> raised midpoint (1550, y, 150) -> goal (3000, y, 100), about 197 s at
// the default 15 m/s cruise, then settling at the goal. Three obstacles sit beyond the last lane
// (40 m from it), far from every path, so each drone's flight, and its cost, is the same for
// every n.
constexpr double kLaneSpacing = 50, kLaneY0 = 100;

Scene swarm_scene(int n) {
  Scene s;
  s.name = "swarm" + std::to_string(n);
  s.source = "bench/flight_benchmark.cpp";
  const double last_lane = kLaneY0 + kLaneSpacing * (n - 1);
  s.lower = {0, 0, 0};
  s.upper = {3100, last_lane + 100, 300};
  for (double x : {800.0, 1550.0, 2300.0}) s.obstacles.push_back({{x, last_lane + 60, 100}, 20});
  for (int i = 0; i < n; ++i) {
    const double y = kLaneY0 + kLaneSpacing * i;
    s.drones.push_back({{100, y, 100}, {3000, y, 100}});
  }
  s.planner.waypoints = 3;
  validate_scene(s);
  return s;
}

std::vector<Path> swarm_paths(const Scene& s) {
  std::vector<Path> paths;
  for (const Drone& d : s.drones) {
    const Vec3 mid = 0.5 * (d.start + d.goal);
    paths.push_back({d.start, {mid.x, mid.y, mid.z + 50}, d.goal});
  }
  return paths;
}

void print_reasons_once(const char* what, int n, const FlightSummary& sum) {
  static bool printed = false;
  if (printed) return;
  printed = true;
  std::fprintf(stderr, "%s n = %d: verdict fail:\n", what, n);
  for (const std::string& r : sum.reasons) std::fprintf(stderr, "  %s\n", r.c_str());
}

void swarm_scaling(benchmark::State& state, bool actuated, int threads = 1,
                   double log_interval = 0.1, int drones_per_part = 0) {
  const int n = static_cast<int>(state.range(0));
  Scene s = swarm_scene(n);
  s.flight.added_mass_moment = true;  // The per-rotor model is MuJoCo's drag, which has it.
  const std::vector<Path> paths = swarm_paths(s);
  FlightOptions options;
  options.actuated = actuated;
  options.threads = threads;
  options.log_interval = log_interval;
  options.drones_per_part = drones_per_part;
  double sim = 0, wall = 0;
  long long steps = 0;
  bool pass = true;
  for (auto _ : state) {
    const FlightResult r = fly(s, paths, options);
    sim = r.sim_time, wall = r.wall_seconds, steps = r.steps;
    if (!r.summary.pass) print_reasons_once(actuated ? "actuated" : "wrench", n, r.summary);
    pass = pass && r.summary.pass;
    benchmark::DoNotOptimize(r.log.data());
  }
  state.counters["drones"] = n;
  state.counters["sim_s"] = sim;
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["loop_s"] = wall;
  state.counters["us_per_drone_step"] = 1e6 * wall / (static_cast<double>(steps) * n);
  state.counters["real_time_x"] = sim / wall;
  state.counters["pass"] = pass;
  state.counters["parts"] = flight_part_count(n, options);
}

void BM_SwarmScaling(benchmark::State& state) { swarm_scaling(state, false); }
BENCHMARK(BM_SwarmScaling)
    ->ArgName("drones")
    ->Arg(5)->Arg(10)->Arg(20)->Arg(50)->Arg(100)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

// The wrench model at swarm sizes up to 1000, on one thread and on the step pool's two (fly
// --threads): the per-drone-step cost against the swarm's size, and what the second thread buys.
// Third argument 1: the whole swarm in one MuJoCo model, not in parts (fly/flight_parts.h).
void BM_SwarmScalingThreads(benchmark::State& state) {
  const int one_model = state.range(2) ? 1 << 30 : 0;
  swarm_scaling(state, false, static_cast<int>(state.range(1)), 1.0, one_model);  // Rows every second.
  state.counters["threads"] = static_cast<double>(state.range(1));
}
BENCHMARK(BM_SwarmScalingThreads)
    ->ArgNames({"drones", "threads", "one_model"})
    ->Args({100, 1, 0})->Args({100, 2, 0})->Args({300, 1, 0})->Args({300, 2, 0})
    ->Args({1000, 1, 0})->Args({1000, 2, 0})->Args({1000, 1, 1})->Args({1000, 2, 1})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

void BM_SwarmScalingActuated(benchmark::State& state) { swarm_scaling(state, true); }
BENCHMARK(BM_SwarmScalingActuated)
    ->ArgName("drones")
    ->Arg(5)->Arg(10)->Arg(20)->Arg(50)->Arg(100)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

// ---- The two force models on the paper flight ----------------------------------------------
// The largest distance between the wrench and the per-rotor model's logged positions of the
// same drone at the same logged time, over the whole flight (rows logged by one flight only,
// after the other ended, are not compared), and the largest difference of a drone's arrival.
void BM_ModelsAgree(benchmark::State& state) {
  Scene s = paper();
  s.flight.added_mass_moment = true;  // MuJoCo's drag always applies it.
  const std::vector<Path> paths = arch_paths(s);
  const double dt = s.flight.timestep;
  FlightOptions wrench_options, actuated_options;
  actuated_options.actuated = true;
  double max_diff = 0, max_diff_time = 0, max_arrival_diff = 0;
  int max_diff_drone = -1, compared = 0, unmatched = 0;
  bool pass_wrench = false, pass_actuated = false;
  for (auto _ : state) {
    const FlightResult w = fly(s, paths, wrench_options);
    const FlightResult a = fly(s, paths, actuated_options);
    pass_wrench = w.summary.pass, pass_actuated = a.summary.pass;
    std::map<std::pair<int, long long>, Vec3> at;  // (drone, step) -> wrench model's position
    for (const LogRow& r : w.log) at[{r.drone, std::llround(r.time / dt)}] = r.position;
    max_diff = 0, compared = 0, unmatched = 0;
    for (const LogRow& r : a.log) {
      const auto it = at.find({r.drone, std::llround(r.time / dt)});
      if (it == at.end()) {
        ++unmatched;
        continue;
      }
      ++compared;
      const double e = distance(r.position, it->second);
      if (e > max_diff) max_diff = e, max_diff_time = r.time, max_diff_drone = r.drone;
    }
    unmatched += static_cast<int>(w.log.size()) - compared;
    max_arrival_diff = 0;
    for (std::size_t i = 0; i < s.drones.size(); ++i)
      max_arrival_diff = std::max(max_arrival_diff, std::abs(w.summary.drones[i].arrival_time -
                                                             a.summary.drones[i].arrival_time));
    std::fprintf(stderr,
                 "BM_ModelsAgree (%s vs %s): max position difference %.3g m (drone %d, t = %.1f s) "
                 "over %d rows (%d unmatched); sim time %.2f s vs %.2f s; arrivals (s):",
                 w.summary.force_model.c_str(), a.summary.force_model.c_str(), max_diff,
                 max_diff_drone, max_diff_time, compared, unmatched, w.sim_time, a.sim_time);
    for (std::size_t i = 0; i < s.drones.size(); ++i)
      std::fprintf(stderr, " %.3f/%.3f", w.summary.drones[i].arrival_time,
                   a.summary.drones[i].arrival_time);
    std::fprintf(stderr, "\n");
  }
  state.counters["max_pos_diff_m"] = max_diff;
  state.counters["max_diff_time_s"] = max_diff_time;
  state.counters["max_arrival_diff_s"] = max_arrival_diff;
  state.counters["rows_compared"] = compared;
  state.counters["pass_wrench"] = pass_wrench;
  state.counters["pass_actuated"] = pass_actuated;
}
BENCHMARK(BM_ModelsAgree)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace swarmsim

BENCHMARK_MAIN();
