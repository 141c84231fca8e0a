// The planner `cmaes-shortcut`: an optimiser run on the segment-aware cost, then the shortcut
// pass (src/plan/shortcut.h). It was the project's `recommended` planner until the tangent-graph
// planner (src/plan/tangent_graph.h) beat it on every measure (docs/planners.md); its budget is
// still set by planner.recommended_population and recommended_iterations. The optimiser is given
// by the caller (the registry, src/planners/registry.h, picks pagmo-cmaes, or pso in a build
// without pagmo), so this layer does not depend on the peers.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "plan/algorithm.h"

namespace swarmsim {

class CmaesShortcut final : public Algorithm {
 public:
  // The settings the optimiser is to be built with: the segment-aware cost and the budget
  // planner.recommended_population x (recommended_iterations + 1) per drone.
  static PlannerSettings optimiser_settings(const PlannerSettings& settings);

  // `optimiser` built with optimiser_settings(settings); must not be null.
  CmaesShortcut(const PlannerSettings& settings, std::unique_ptr<Algorithm> optimiser);
  std::string name() const override { return "cmaes-shortcut"; }
  // The inner optimiser on `problem` as given (the segment cost is chosen in plan_drone).
  OptimizeResult optimize(const Problem& problem, Rng& rng) const override;
  // 1 - the optimiser on the segment-aware cost of this drone; 2 - the shortcut pass against the
  // obstacles and the prior paths; cost parts of the result under the scene's own cost model.
  // The curve is in that cost too: entry t is the FV of the shortcut of the optimiser's best
  // point after iteration t (what the planner would have returned then), so it ends at the
  // reported FV; unlike a best-so-far curve it can rise.
  DronePlan plan_drone(const Scene& scene, int drone, const std::vector<Path>& prior,
                       Rng& rng) const override;

 private:
  PlannerSettings s_;
  std::unique_ptr<Algorithm> inner_;
};

}  // namespace swarmsim
