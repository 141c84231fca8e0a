#include "plan/algorithm.h"

#include <cmath>

namespace swarmsim {

std::vector<std::vector<double>> uniform_population(const Problem& p, int n, Rng& rng) {
  const int dim = p.dimension();
  std::vector<std::vector<double>> pop(n, std::vector<double>(dim));
  for (auto& x : pop)
    for (int j = 0; j < dim; ++j) x[j] = rng.uniform(p.lower()[j], p.upper()[j]);
  return pop;
}

std::vector<std::vector<double>> chaotic_population(const Problem& p, int n, double mu, Rng& rng) {
  const int dim = p.dimension();
  auto degenerate = [](double y) {
    for (double f : {0.0, 0.25, 0.5, 0.75, 1.0})
      if (std::fabs(y - f) < 1e-6) return true;
    return false;
  };
  std::vector<std::vector<double>> pop(n, std::vector<double>(dim));
  for (auto& x : pop) {
    double y;
    do y = rng.uniform_open(); while (degenerate(y));  // y0 in (0, 1)
    for (int j = 0; j < dim; ++j) {
      y = mu * y * (1 - y);  // eq. 21
      // A floating-point orbit can land on 0 or 1 and stay; restart it from a fresh y.
      while (degenerate(y)) y = rng.uniform_open();
      x[j] = p.lower()[j] + y * (p.upper()[j] - p.lower()[j]);  // eq. 22
    }
  }
  return pop;
}

}  // namespace swarmsim
