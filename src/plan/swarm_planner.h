// Algorithm 3: the drones are planned one after another, each against the paths of the drones
// planned before it (F_mc of eq. 10).
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "plan/algorithm.h"
#include "plan/cost.h"
#include "plan/feasibility.h"
#include "plan/schedule.h"
#include "scene/scene.h"

namespace swarmsim {

// One drone's path as a box-bounded problem: the free waypoints inside the scene's bounds.
class PathProblem final : public Problem {
 public:
  PathProblem(const Scene& scene, int drone, const std::vector<Path>& prior);
  int dimension() const override { return cost_.dimension(); }
  const std::vector<double>& lower() const override { return lower_; }
  const std::vector<double>& upper() const override { return upper_; }
  double fitness(const double* x) const override { return cost_(x); }
  const PathCost& cost() const { return cost_; }

 private:
  PathCost cost_;
  std::vector<double> lower_, upper_;
};

struct DronePlan {
  Path path;                  // Waypoints, start and goal included (m).
  CostParts cost;             // Its cost parts (every term summed).
  long long evaluations = 0;  // Cost evaluations the algorithm used.
  // FV of the path the algorithm would return after each iteration, [0] = initial population:
  // the best FV so far, except for cmaes-shortcut (src/plan/cmaes_shortcut.h).
  std::vector<double> curve;
  double seconds = 0;         // Wall time of this drone's optimisation (s).
  // What the planner could not do for this drone, said before the certificate's reason when the
  // path is not certified (empty: nothing).
  std::string note;
};

struct SwarmPlan {
  std::string scene, algorithm;
  std::uint64_t seed = 0;
  std::vector<DronePlan> drones;
  double seconds = 0;  // Wall time of the whole formation (s).
  // Per drone: segments against the obstacles and the formation's other paths (certified or
  // not), checked once when the formation is complete.
  std::vector<DroneFeasibility> feasibility;
  // Under [planner] deconfliction = "time": the schedule and its 4-D certificate, which then
  // stands for the certificate's separation rule in `feasibility`. Unset under "space".
  bool scheduled = false;
  ScheduleReport schedule;

  long long evaluations() const;
  std::vector<Path> paths() const;
  // Each drone's departure (s) from the schedule; empty when not scheduled.
  std::vector<double> departures() const;
};

// Called after each drone is planned (drone index, its plan).
using PlanProgress = std::function<void(int, const DronePlan&)>;

// Asked at intervals while a plan is made: between drones, and inside the search of a single
// drone by planners whose search of one drone can be long (the tangent graph's); true stops the
// plan, which then throws PlanStopped. The predicate may throw its own exception instead.
using PlanStop = std::function<bool()>;

class PlanStopped : public std::runtime_error {
 public:
  PlanStopped() : std::runtime_error("the plan was stopped") {}
};

// Throws PlanStopped when `stop` is set and says so.
inline void check_stop(const PlanStop& stop) {
  if (stop && stop()) throw PlanStopped();
}

// A planner of the whole swarm at once, which may revise the order of the drones or the paths
// planned earlier (plan/tangent_graph.h), instead of Algorithm 3's drone after drone:
// plan_swarm calls plan_formation for it. It returns one plan per drone, in the scene's order,
// and calls `progress` for each.
class FormationPlanner : public Algorithm {
 public:
  virtual std::vector<DronePlan> plan_formation(const Scene& scene, Rng& rng,
                                                const PlanProgress& progress,
                                                const PlanStop& stop) const = 0;
};

// Plans every drone in order with one random engine seeded by `seed` (a FormationPlanner plans
// the swarm its own way). `stop` is asked between drones and, by a FormationPlanner, inside its
// search; a plan that is let run is the same whether `stop` is given or not.
SwarmPlan plan_swarm(const Scene& scene, const Algorithm& algorithm, std::uint64_t seed,
                     const PlanProgress& progress = {}, const PlanStop& stop = {});

}  // namespace swarmsim
