#include "plan/cmaes_shortcut.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "plan/feasibility.h"
#include "plan/shortcut.h"
#include "plan/swarm_planner.h"

namespace swarmsim {
namespace {

// The optimiser's problem (the segment-aware cost), watched: whenever the best cost seen so far
// improves, the FV under the scene's own cost model of the path the planner would return for
// that point (its shortcut) is recorded. The optimiser's curve of best costs then maps to the
// curve of the planner's answers, in the cost the bench and `plan` report for every algorithm.
// The optimisers evaluate one point at a time on one thread, so the record needs no lock.
class AnswerWatch final : public Problem {
 public:
  AnswerWatch(const PathProblem& optimised, const Scene& scene, int drone,
              const std::vector<Path>& prior)
      : optimised_(optimised), scene_(scene), drone_(drone), prior_(prior) {}
  int dimension() const override { return optimised_.dimension(); }
  const std::vector<double>& lower() const override { return optimised_.lower(); }
  const std::vector<double>& upper() const override { return optimised_.upper(); }
  double fitness(const double* x) const override {
    const double f = optimised_.fitness(x);
    if (f < best_) {
      best_ = f;
      improvements_.push_back({f, answer_fv(x)});
    }
    return f;
  }

  // The answer of a decision vector: its shortcut path and that path's FV (scene's cost model).
  Path answer(const double* x) const {
    return shortcut(scene_, optimised_.cost().path(x), prior_);
  }
  double answer_fv(const double* x) const {
    return path_cost(scene_, drone_, answer(x), prior_).total;
  }

  // The answer's FV when the optimiser's best cost so far is `best` (an entry of its curve): the
  // earliest improvement at or below it, i.e. the point that set that best.
  double answer_at(double best) const {
    for (const Improvement& i : improvements_)
      if (i.cost <= best) return i.answer_fv;
    return improvements_.empty() ? NAN : improvements_.back().answer_fv;
  }

 private:
  struct Improvement {
    double cost;       // The optimiser's new best cost (segment-aware).
    double answer_fv;  // FV of the shortcut path of that point (scene's cost model).
  };
  const PathProblem& optimised_;
  const Scene& scene_;
  const int drone_;
  const std::vector<Path>& prior_;
  mutable double best_ = INFINITY;
  mutable std::vector<Improvement> improvements_;  // Costs strictly decreasing.
};

}  // namespace

PlannerSettings CmaesShortcut::optimiser_settings(const PlannerSettings& settings) {
  PlannerSettings s = settings;
  s.cost = CostModel::kSegment;
  s.population = settings.recommended_population;
  s.iterations = settings.recommended_iterations;
  return s;
}

CmaesShortcut::CmaesShortcut(const PlannerSettings& settings, std::unique_ptr<Algorithm> optimiser)
    : s_(optimiser_settings(settings)), inner_(std::move(optimiser)) {
  if (!inner_) throw std::invalid_argument("CmaesShortcut: no optimiser given");
}

OptimizeResult CmaesShortcut::optimize(const Problem& problem, Rng& rng) const {
  return inner_->optimize(problem, rng);
}

DronePlan CmaesShortcut::plan_drone(const Scene& scene, int drone, const std::vector<Path>& prior,
                                  Rng& rng) const {
  // 1 - The optimiser on the segment-aware cost, its improvements watched.
  Scene segment = scene;
  segment.planner = s_;
  // The optimiser's box starts the certificate's ground margin above the ground: at the space's
  // floor a waypoint (where the optimiser's clamp puts many) can never be certified, and a flown
  // path there touches down (docs/campaigns.md measured this on generated scenes). Straight
  // segments between waypoints above the margin stay above it.
  segment.lower.z = std::min(scene.upper.z, scene.lower.z + certificate_rules(scene).ground_margin);
  const PathProblem problem(segment, drone, prior);
  const AnswerWatch watch(problem, scene, drone, prior);
  const OptimizeResult r = inner_->optimize(watch, rng);
  // 2 - Shortcut, then the cost parts under the scene's cost model.
  DronePlan dp;
  dp.path = watch.answer(r.best_x.data());
  dp.cost = path_cost(scene, drone, dp.path, prior);
  dp.evaluations = r.evaluations;
  // 3 - The curve in the same cost: after iteration t, the FV of the path returned had the
  // planner stopped there. It can rise where a better segment-aware cost shortcuts to a path of
  // higher FV; it ends at dp.cost.total.
  for (double best : r.curve) dp.curve.push_back(watch.answer_at(best));
  return dp;
}

}  // namespace swarmsim
