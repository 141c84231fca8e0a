// pagmo2 optimisers as peers of the paper's algorithms (docs/peers.md): pso_gen, bee_colony,
// sade, de and cmaes on the very same Problem, through a small pagmo problem adapter that calls
// Problem::fitness and records every evaluation.
//
// Equal budget: N (T + 1) evaluations per drone, the paper algorithms' budget (N = population,
// T = iterations of the scene's planner settings):
//   pagmo-pso   pso_gen,    population N, T generations         -> N + N T
//   pagmo-sade  sade,       population N, T generations         -> N + N T
//   pagmo-de    de,         population N, T generations         -> N + N T
//   pagmo-cmaes cmaes,      lambda = N,   T generations         -> N + N T
//   pagmo-abc   bee_colony, N sources,    floor(T / 2) generations (employed + onlooker phase
//               each evaluate N) -> N + 2 N floor(T / 2), plus one evaluation per scout.
// The count reported is pagmo's own (problem::get_fevals()), checked against the adapter's.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "plan/algorithm.h"

namespace swarmsim {

class PagmoAlgorithm final : public Algorithm {
 public:
  enum class Kind { kPSO, kABC, kSADE, kDE, kCMAES };
  PagmoAlgorithm(Kind kind, const PlannerSettings& settings) : kind_(kind), s_(settings) {}
  std::string name() const override;
  // Draws two 32-bit seeds from `rng` (population initialisation, algorithm), runs the pagmo
  // algorithm once over its whole budget. curve[t] = best cost after N (t + 1) evaluations,
  // t = 0..T; checkpoints past the last evaluation repeat the final best.
  OptimizeResult optimize(const Problem& problem, Rng& rng) const override;

 private:
  Kind kind_;
  PlannerSettings s_;
};

// The pagmo peers' names, in the order of Kind.
const std::vector<std::string>& pagmo_algorithm_names();

}  // namespace swarmsim
