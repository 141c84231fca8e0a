#include "plan/sine_cosine.h"

#include <cmath>

#include "common/fast_math.h"

namespace swarmsim {
namespace {

// The random numbers of one candidate's move, one entry per coordinate.
struct Draws {
  std::vector<double> r2_turns;  // r2 / (2 pi), r2 uniform in (0, 2 pi)
  std::vector<double> r3;        // in (0, 2)
  std::vector<double> r4;        // in (0, 1): sine below 0.5, cosine above
};

// The update rule of one variant.
enum class Move {
  kAbsolute,     // eq. 18: X + r1 sin|cos(r2) |r3 G - X|
  kConvergence,  // eq. 26: CF X + r1 sin|cos(r2) (r3 G - X)
  kOriginFree,   // ours: G + CF (X - G) + r1 sin|cos(r2) r3 (G - X)
};

// One candidate's move. Bounds are applied by the caller.
template <Move kMove>
void sine_cosine_step_impl(double* x, const double* g, const double* r2_turns, const double* r3,
                           const double* r4, int dim, double r1, double cf) {
  for (int j = 0; j < dim; ++j) {
    const SinCos sc = sincos_turns(r2_turns[j]);
    const double wave = r4[j] < 0.5 ? sc.sin : sc.cos;
    if (kMove == Move::kOriginFree) {
      // Only offsets from the destination enter, so translating X and G translates the result:
      // CF scales the offset from G (CF > 1 widens the search around G, CF < 1 draws it in;
      // eq. 26 does this about the origin), and r3 in (0, 2), SCA's random weight of the
      // destination, scales the distance G - X instead of G.
      x[j] = g[j] + cf * (x[j] - g[j]) + r1 * wave * r3[j] * (g[j] - x[j]);
    } else {
      const double diff = r3[j] * g[j] - x[j];
      x[j] = cf * x[j] + r1 * wave * (kMove == Move::kAbsolute ? std::fabs(diff) : diff);
    }
  }
}

__attribute__((target_clones("avx512f", "avx2", "default")))
void sine_cosine_step(double* x, const double* g, const Draws& d, int dim, double r1, double cf,
                      Move move) {
  const double *r2 = d.r2_turns.data(), *r3 = d.r3.data(), *r4 = d.r4.data();
  switch (move) {
    case Move::kAbsolute:
      sine_cosine_step_impl<Move::kAbsolute>(x, g, r2, r3, r4, dim, r1, cf);
      break;
    case Move::kConvergence:
      sine_cosine_step_impl<Move::kConvergence>(x, g, r2, r3, r4, dim, r1, cf);
      break;
    case Move::kOriginFree:
      sine_cosine_step_impl<Move::kOriginFree>(x, g, r2, r3, r4, dim, r1, cf);
      break;
  }
}

}  // namespace

SineCosine::SineCosine(Variant variant, const PlannerSettings& settings)
    : variant_(variant),
      chaotic_init_(variant == Variant::kISCA || variant == Variant::kCL ||
                    variant == Variant::kISCAOriginFree),
      exponential_r1_(variant == Variant::kISCA || variant == Variant::kRCN ||
                      variant == Variant::kISCAOriginFree),
      convergence_factor_(variant == Variant::kISCA || variant == Variant::kRCN ||
                          variant == Variant::kISCAOriginFree),
      origin_free_(variant == Variant::kISCAOriginFree),
      s_(settings) {}

std::string SineCosine::name() const {
  switch (variant_) {
    case Variant::kSCA: return "sca";
    case Variant::kISCA: return "isca";
    case Variant::kRCN: return "rcn";
    case Variant::kISCAOriginFree: return "isca-origin-free";
    default: return "cl";
  }
}

OptimizeResult SineCosine::optimize(const Problem& problem, Rng& rng) const {
  const int n = s_.population, dim = problem.dimension(), T = s_.iterations;
  const std::vector<double>& lo = problem.lower();
  const std::vector<double>& hi = problem.upper();
  Evaluator eval(problem);
  OptimizeResult r;

  // 1 - Initial population (uniform, or the logistic map of eqs 20-23), evaluated.
  std::vector<std::vector<double>> x = chaotic_init_ ? chaotic_population(problem, n, s_.mu, rng)
                                                     : uniform_population(problem, n, rng);
  r.best_f = INFINITY;
  for (const auto& xi : x) {
    const double f = eval(xi.data());
    if (f < r.best_f) r.best_f = f, r.best_x = xi;
  }
  r.curve.push_back(r.best_f);

  Draws draws{std::vector<double>(dim), std::vector<double>(dim), std::vector<double>(dim)};
  const Move move = origin_free_ ? Move::kOriginFree
                    : convergence_factor_ ? Move::kConvergence
                                          : Move::kAbsolute;
  for (int t = 1; t <= T; ++t) {
    // 2 - Step size and convergence factor of this iteration.
    const double progress = static_cast<double>(t) / T;
    const double r1 = exponential_r1_
                          ? s_.gamma * std::exp(-(double(t) * t) / ((s_.beta * T) * (s_.beta * T)))  // eq. 24
                          : s_.beta * (1 - progress);                                  // eq. 19
    const double cf = convergence_factor_ ? s_.beta * (1 - progress) : 1.0;            // eq. 25

    // 3 - Move every candidate towards/around the destination G (eq. 18, eq. 26 or its
    // origin-free form). The random numbers r2, r3, r4 of each coordinate are drawn first, in
    // that order, then the update runs as one vectorisable pass.
    const std::vector<double> g = r.best_x;
    for (auto& xi : x) {
      for (int j = 0; j < dim; ++j) {
        draws.r2_turns[j] = rng.uniform();
        draws.r3[j] = 2 * rng.uniform();
        draws.r4[j] = rng.uniform();
      }
      sine_cosine_step(xi.data(), g.data(), draws, dim, r1, cf, move);
      for (int j = 0; j < dim; ++j) xi[j] = bound(xi[j], lo[j], hi[j], s_.boundary);
    }
    // 4 - Evaluate; the destination is the best point seen so far.
    for (const auto& xi : x) {
      const double f = eval(xi.data());
      if (f < r.best_f) r.best_f = f, r.best_x = xi;
    }
    r.curve.push_back(r.best_f);
  }
  r.evaluations = eval.count();
  return r;
}

}  // namespace swarmsim
