#include "experiment/statistics.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace swarmsim {

double mean(const std::vector<double>& v) {
  if (v.empty()) return 0;
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double h = (static_cast<double>(v.size()) - 1) * q;
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

Interval wilson_interval(long long k, long long n, double z) {
  if (n <= 0) return {0, 1};
  const double nn = static_cast<double>(n), p = static_cast<double>(k) / nn, z2 = z * z;
  const double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
  const double half = z * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn)) / (1 + z2 / nn);
  // At k = 0 (k = n) the lower (upper) end is 0 (1) exactly; the formula gives it to rounding.
  return {k <= 0 ? 0.0 : std::max(0.0, centre - half), k >= n ? 1.0 : std::min(1.0, centre + half)};
}

int minimum_iteration(const std::vector<double>& curve, int window, double tolerance) {
  for (int t = window; t < static_cast<int>(curve.size()); ++t)
    if (std::abs(curve[t - window] - curve[t]) < tolerance) return t;
  return -1;
}

RankSumResult rank_sum_test(const std::vector<double>& a, const std::vector<double>& b) {
  // 1 - Pool the samples and give midranks to ties.
  const std::size_t na = a.size(), nb = b.size(), n = na + nb;
  std::vector<std::pair<double, int>> all;  // value, 0 for a and 1 for b
  for (double x : a) all.push_back({x, 0});
  for (double x : b) all.push_back({x, 1});
  std::sort(all.begin(), all.end(),
            [](const auto& l, const auto& r) { return l.first < r.first; });
  double rank_sum_a = 0, tie_term = 0;  // sum of a's ranks; sum of (t^3 - t) over tie groups
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j < n && all[j].first == all[i].first) ++j;
    const double midrank = 0.5 * static_cast<double>(i + 1 + j);  // ranks i+1 .. j
    for (std::size_t k = i; k < j; ++k)
      if (all[k].second == 0) rank_sum_a += midrank;
    const double t = static_cast<double>(j - i);
    tie_term += t * t * t - t;
    i = j;
  }
  // 2 - U, its mean and tie-corrected variance under the null hypothesis.
  RankSumResult r;
  const double dna = static_cast<double>(na), dnb = static_cast<double>(nb);
  const double dn = static_cast<double>(n);
  r.u = rank_sum_a - dna * (dna + 1) / 2;
  r.a12 = r.u / (dna * dnb);
  const double mu = dna * dnb / 2;
  const double var = dn > 1 ? dna * dnb / 12 * ((dn + 1) - tie_term / (dn * (dn - 1))) : 0;
  if (var <= 0) return r;  // every value tied: z = 0, p = 1
  // 3 - Normal approximation with continuity correction, two-sided.
  const double d = r.u - mu;
  const double corrected = std::abs(d) <= 0.5 ? 0.0 : (d > 0 ? d - 0.5 : d + 0.5);
  r.z = corrected / std::sqrt(var);
  r.p = std::min(1.0, std::erfc(std::abs(r.z) / std::sqrt(2.0)));
  return r;
}

std::vector<double> holm_adjust(const std::vector<double>& p) {
  const std::size_t m = p.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t l, std::size_t r) { return p[l] < p[r]; });
  std::vector<double> adj(m);
  double running = 0;
  for (std::size_t i = 0; i < m; ++i) {
    running = std::max(running, std::min(1.0, p[order[i]] * static_cast<double>(m - i)));
    adj[order[i]] = running;
  }
  return adj;
}

}  // namespace swarmsim
