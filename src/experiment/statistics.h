// Statistics of the Monte-Carlo comparison: sample summaries, the paper's convergence criterion
// (AMI), the Wilcoxon rank-sum test and Holm's step-down correction.
#pragma once

#include <vector>

namespace swarmsim {

double mean(const std::vector<double>& v);
// Linear-interpolation quantile (Hyndman-Fan type 7, as R's default and NumPy's "linear"):
// position h = (n - 1) q in the sorted sample. q in [0, 1], v non-empty.
double quantile(std::vector<double> v, double q);
inline double median(const std::vector<double>& v) { return quantile(v, 0.5); }

// The paper's minimum iteration: the first t >= window with |curve[t - window] - curve[t]| <
// tolerance, where curve[0] is the initial population and curve[t] iteration t. Returns -1 when
// no t <= curve.size() - 1 satisfies it.
int minimum_iteration(const std::vector<double>& curve, int window = 20, double tolerance = 1e-3);

// Wilson score interval of a binomial proportion: k successes in n >= 1 trials at normal
// quantile z (1.959964 for 95 %). Returns {lower, upper}, within [0, 1].
struct Interval {
  double lower = 0, upper = 1;
};
Interval wilson_interval(long long k, long long n, double z = 1.959963984540054);

// Wilcoxon rank-sum (Mann-Whitney U) test of two independent samples.
struct RankSumResult {
  double u = 0;        // U of sample a: pairs (a_i, b_j) with a_i > b_j, ties counted 1/2.
  double z = 0;        // Normal approximation with tie and continuity correction.
  double p = 1;        // Two-sided p-value, 2 (1 - Phi(|z|)).
  double a12 = 0.5;    // Vargha-Delaney A = U / (n_a n_b): P(a > b) + P(a = b) / 2.
};
// Midranks for ties; variance n_a n_b / 12 ((n + 1) - sum(t^3 - t) / (n (n - 1))); continuity
// correction 0.5 toward zero. Both samples non-empty.
RankSumResult rank_sum_test(const std::vector<double>& a, const std::vector<double>& b);

// Holm's step-down adjusted p-values, in the input order: sort p ascending, p_(i) times
// (m - i + 1) (i from 1), running maximum, capped at 1.
std::vector<double> holm_adjust(const std::vector<double>& p);

}  // namespace swarmsim
