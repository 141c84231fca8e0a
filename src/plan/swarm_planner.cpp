#include "plan/swarm_planner.h"

#include <chrono>

namespace swarmsim {

PathProblem::PathProblem(const Scene& scene, int drone, const std::vector<Path>& prior)
    : cost_(scene, drone, prior) {
  for (int j = 0; j < cost_.free_waypoints(); ++j)
    for (int a = 0; a < 3; ++a) lower_.push_back(scene.lower[a]), upper_.push_back(scene.upper[a]);
}

long long SwarmPlan::evaluations() const {
  long long n = 0;
  for (const auto& d : drones) n += d.evaluations;
  return n;
}

std::vector<double> SwarmPlan::departures() const {
  std::vector<double> d;
  for (const DroneSchedule& s : schedule.drones) d.push_back(s.departure);
  return d;
}

std::vector<Path> SwarmPlan::paths() const {
  std::vector<Path> p;
  for (const auto& d : drones) p.push_back(d.path);
  return p;
}

DronePlan Algorithm::plan_drone(const Scene& scene, int drone, const std::vector<Path>& prior,
                                Rng& rng) const {
  PathProblem problem(scene, drone, prior);
  OptimizeResult r = optimize(problem, rng);
  DronePlan dp;
  dp.path = problem.cost().path(r.best_x.data());
  dp.cost = problem.cost().parts(r.best_x.data());
  dp.evaluations = r.evaluations;
  dp.curve = std::move(r.curve);
  return dp;
}

namespace {

// The certificate of a complete plan; under deconfliction "time" the departures first
// (deconflict(), timed into plan.seconds) and the 4-D rule for the separation.
// The planner's notes before the certificate's reasons, for the drones not certified.
void add_notes(SwarmPlan& plan) {
  for (std::size_t i = 0; i < plan.drones.size(); ++i)
    if (!plan.feasibility[i].certified && !plan.drones[i].note.empty())
      plan.feasibility[i].why = plan.drones[i].note + ": " + plan.feasibility[i].why;
}

void certify_plan(const Scene& scene, SwarmPlan& plan) {
  const std::vector<Path> paths = plan.paths();
  plan.feasibility = check_feasibility(scene, paths);
  if (scene.planner.deconfliction != Deconfliction::kTime) return add_notes(plan);
  const auto t0 = std::chrono::steady_clock::now();
  plan.schedule = deconflict(scene, paths, {});
  if (plan.schedule.offset > 0) {  // Paths moved aside: theirs are the plan's, certified anew.
    for (std::size_t i = 0; i < plan.drones.size(); ++i) plan.drones[i].path = plan.schedule.paths[i];
    plan.feasibility = check_feasibility(scene, plan.schedule.paths);
  }
  plan.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  plan.scheduled = true;
  use_schedule(plan.feasibility, plan.schedule);
  add_notes(plan);
}

}  // namespace

SwarmPlan plan_swarm(const Scene& scene, const Algorithm& algorithm, std::uint64_t seed,
                     const PlanProgress& progress, const PlanStop& stop) {
  using Clock = std::chrono::steady_clock;
  SwarmPlan plan;
  plan.scene = scene.name;
  plan.algorithm = algorithm.name();
  plan.seed = seed;
  Rng rng(seed);
  std::vector<Path> prior;
  const auto t0 = Clock::now();
  if (const auto* formation = dynamic_cast<const FormationPlanner*>(&algorithm)) {
    plan.drones = formation->plan_formation(scene, rng, progress, stop);
    plan.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    certify_plan(scene, plan);
    return plan;
  }
  for (int d = 0; d < static_cast<int>(scene.drones.size()); ++d) {
    check_stop(stop);
    const auto td = Clock::now();
    DronePlan dp = algorithm.plan_drone(scene, d, prior, rng);
    dp.seconds = std::chrono::duration<double>(Clock::now() - td).count();
    prior.push_back(dp.path);
    plan.drones.push_back(std::move(dp));
    if (progress) progress(d, plan.drones.back());
  }
  plan.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  certify_plan(scene, plan);
  return plan;
}

}  // namespace swarmsim
