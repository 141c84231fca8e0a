// The interface of every optimiser, and the pieces they share: evaluation counting, bound
// handling, uniform and chaotic initialisation.
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/rng.h"
#include "plan/problem.h"
#include "scene/scene.h"

namespace swarmsim {

struct OptimizeResult {
  std::vector<double> best_x;      // Best decision vector found.
  double best_f = 0;               // Its cost.
  long long evaluations = 0;       // Calls of the cost function.
  // Best cost so far after each iteration; [0] is the initial population, [t] iteration t.
  std::vector<double> curve;
};

struct DronePlan;
using Path = std::vector<Vec3>;

class Algorithm {
 public:
  virtual ~Algorithm() = default;
  virtual std::string name() const = 0;
  // Minimises `problem`, drawing every random number from `rng`.
  virtual OptimizeResult optimize(const Problem& problem, Rng& rng) const = 0;
  // Plans one drone of a scene against the paths planned before it. The default optimises the
  // free waypoints of the path problem (src/plan/swarm_planner.h) with optimize(); planners
  // that search the geometry directly (sampling-based planners) override it.
  virtual DronePlan plan_drone(const Scene& scene, int drone, const std::vector<Path>& prior,
                               Rng& rng) const;
};

// Counts every evaluation and keeps the best point seen.
class Evaluator {
 public:
  explicit Evaluator(const Problem& p) : problem_(p) {}
  double operator()(const double* x) {
    ++count_;
    return problem_.fitness(x);
  }
  long long count() const { return count_; }

 private:
  const Problem& problem_;
  long long count_ = 0;
};

// Brings a coordinate back into [lo, hi] (clamp, or mirror for kReflect).
inline double bound(double v, double lo, double hi, BoundaryHandling mode) {
  if (v >= lo && v <= hi) return v;
  if (mode == BoundaryHandling::kReflect) {
    const double w = hi - lo;
    double r = std::fmod(v - lo, 2 * w);
    if (r < 0) r += 2 * w;
    v = lo + (r <= w ? r : 2 * w - r);
    if (v >= lo && v <= hi) return v;
  }
  return v < lo ? lo : hi;
}

// A population of n points, uniform in the box.
std::vector<std::vector<double>> uniform_population(const Problem& p, int n, Rng& rng);

// A population of n points from the logistic map (eqs 20-23): for each candidate y0 is drawn
// uniformly in (0, 1), away from the map's fixed points and short cycles (0, 0.25, 0.5, 0.75, 1),
// then y_{j+1} = mu y_j (1 - y_j) gives the j-th coordinate x_j = lo_j + y_j (hi_j - lo_j).
std::vector<std::vector<double>> chaotic_population(const Problem& p, int n, double mu, Rng& rng);

}  // namespace swarmsim
