#include "peers/pagmo_algorithms.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "common/error.h"

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/bee_colony.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

namespace swarmsim {
namespace {

// What the adapter sees of the run: every evaluation, the best point, the checkpoint curve.
struct Recorder {
  const Problem* problem = nullptr;
  long long per_checkpoint = 1;  // N: one curve entry after every N evaluations.
  long long count = 0;
  double best_f = std::numeric_limits<double>::infinity();
  std::vector<double> best_x;
  std::vector<double> curve;
};

// The pagmo user-defined problem: bounds and fitness of our Problem. Copies (pagmo copies its
// problem into every population) share one recorder.
struct Udp {
  std::shared_ptr<Recorder> rec;
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    const double f = rec->problem->fitness(x.data());
    ++rec->count;
    if (f < rec->best_f) rec->best_f = f, rec->best_x = x;
    if (rec->count % rec->per_checkpoint == 0) rec->curve.push_back(rec->best_f);
    return {f};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {rec->problem->lower(), rec->problem->upper()};
  }
  std::string get_name() const { return "swarmsim path problem"; }
};

// pagmo's messages span several lines (throw location first); keep the last non-empty one.
std::string first_line(const std::string& what) {
  std::string best, line;
  for (char c : what + "\n") {
    if (c == '\n') {
      if (!line.empty()) best = line;
      line.clear();
    } else {
      line += c;
    }
  }
  return best;
}

// A 32-bit seed from the project's engine.
unsigned draw_seed(Rng& rng) { return static_cast<unsigned>(rng.next_u64() >> 32); }

}  // namespace

const std::vector<std::string>& pagmo_algorithm_names() {
  static const std::vector<std::string> names = {"pagmo-pso", "pagmo-abc", "pagmo-sade", "pagmo-de",
                                                 "pagmo-cmaes"};
  return names;
}

std::string PagmoAlgorithm::name() const {
  return pagmo_algorithm_names()[static_cast<int>(kind_)];
}

OptimizeResult PagmoAlgorithm::optimize(const Problem& problem, Rng& rng) const {
  // 1 - Budget: N (T + 1) evaluations (header); tolerances 0 so no algorithm stops early.
  const unsigned n = static_cast<unsigned>(s_.population);
  const unsigned t = static_cast<unsigned>(s_.iterations);
  const unsigned pop_seed = draw_seed(rng), algo_seed = draw_seed(rng);
  pagmo::algorithm algo;
  unsigned pop_size = n;
  switch (kind_) {
    case Kind::kPSO:  // pagmo defaults: constriction variant 5, lbest ring of 4
      algo = pagmo::algorithm(pagmo::pso_gen(t, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, false, algo_seed));
      break;
    case Kind::kABC:  // pagmo's default limit 20; two phases of N evaluations per generation
      algo = pagmo::algorithm(pagmo::bee_colony(t / 2, 20u, algo_seed));
      break;
    case Kind::kSADE:  // rand/1/exp with jDE self-adaptation (pagmo defaults)
      algo = pagmo::algorithm(pagmo::sade(t, 2u, 1u, 0.0, 0.0, false, algo_seed));
      break;
    case Kind::kDE:  // F = 0.8, CR = 0.9, rand/1/exp (pagmo defaults)
      algo = pagmo::algorithm(pagmo::de(t, 0.8, 0.9, 2u, 0.0, 0.0, algo_seed));
      break;
    case Kind::kCMAES:  // automatic learning rates, sigma0 = 0.5, samples kept inside the box
      algo = pagmo::algorithm(
          pagmo::cmaes(t, -1, -1, -1, -1, 0.5, 0.0, 0.0, false, true, algo_seed));
      break;
  }
  if (kind_ == Kind::kABC && t < 2)
    throw std::invalid_argument("pagmo-abc needs at least 2 iterations (one generation)");

  // 2 - Run once over the whole budget.
  auto rec = std::make_shared<Recorder>();
  rec->problem = &problem;
  rec->per_checkpoint = n;
  pagmo::problem prob{Udp{rec}};
  pagmo::population pop;
  try {
    pop = pagmo::population(prob, pop_size, pop_seed);
    pop = algo.evolve(pop);
  } catch (const std::invalid_argument& e) {  // e.g. a population too small for DE (< 5)
    throw InputError("scene", "planner.population", name() + ": " + first_line(e.what()));
  }

  // 3 - Pagmo's counter is the evaluation count; the adapter's must agree.
  OptimizeResult r;
  r.evaluations = static_cast<long long>(pop.get_problem().get_fevals());
  if (r.evaluations != rec->count)
    throw std::logic_error("pagmo adapter: pagmo counted " + std::to_string(r.evaluations) +
                           " evaluations, the adapter " + std::to_string(rec->count));
  r.best_f = rec->best_f;
  r.best_x = rec->best_x;
  r.curve = rec->curve;
  if (rec->count % n != 0) r.curve.push_back(rec->best_f);  // the last, partial block
  // Past the budget (ABC's scouts): the last entry is the final best. Short of it: the
  // checkpoints after the last evaluation repeat the final best.
  if (r.curve.size() > t + 1) r.curve.resize(t + 1), r.curve[t] = rec->best_f;
  r.curve.resize(t + 1, rec->best_f);
  return r;
}

}  // namespace swarmsim
