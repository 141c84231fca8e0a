#include "plan/cost.h"

#include <algorithm>
#include <cmath>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include "common/fast_math.h"
#include "plan/feasibility.h"

namespace swarmsim {

PathCost::PathCost(const Scene& scene, int drone, const std::vector<Path>& prior)
    : model_(scene.planner.cost),
      start_(scene.drones.at(drone).start),
      goal_(scene.drones.at(drone).goal),
      inv_direct_(1.0 / distance(start_, goal_)),
      free_(scene.planner.waypoints - 2),
      n_obstacles_(static_cast<int>(scene.obstacles.size())) {
  const double alpha = scene.planner.alpha;
  auto add = [&](Vec3 c, double scale) {
    tx_.push_back(c.x), ty_.push_back(c.y), tz_.push_back(c.z);
    scale_.push_back(scale), scale2_.push_back(scale * scale);
  };
  for (const Obstacle& o : scene.obstacles) add(o.center, alpha / o.radius);
  for (const Path& p : prior)
    for (const Vec3& w : p) add(w, alpha / scene.planner.safety_distance);
  // Segment variant data.
  obstacles_ = scene.obstacles;
  alpha_ = alpha;
  drone_radius_ = scene.planner.drone_radius + scene.planner.clearance_margin;
  safety_distance_ = scene.planner.safety_distance;
  for (const Path& p : prior)
    for (std::size_t j = 0; j + 1 < p.size(); ++j)
      prior_segments_.push_back({p[j], p[j + 1], 0.5 * (p[j] + p[j + 1]),
                                 0.5 * distance(p[j], p[j + 1])});
  // Start and goal are waypoints 1 and D of eqs 8 and 10: their terms are constant.
  fixed_oc_ = fixed_mc_ = 0;
  for (Vec3 w : {start_, goal_})
    for (std::size_t k = 0; k < tx_.size(); ++k) {
      const double e = std::exp(-scale_[k] * distance(w, {tx_[k], ty_[k], tz_[k]}));
      (static_cast<int>(k) < n_obstacles_ ? fixed_oc_ : fixed_mc_) += e;
    }
}

namespace {

// a2[k] = (scale_k |p - t_k|)^2, the squared exponent of each target's term (structure of
// arrays); vectorisable.
__attribute__((target_clones("avx512f", "avx2", "default")))
void squared_exponents(double px, double py, double pz, const double* tx, const double* ty,
                       const double* tz, const double* scale2, double* a2, int n) {
  for (int k = 0; k < n; ++k) {
    const double dx = px - tx[k], dy = py - ty[k], dz = pz - tz[k];
    a2[k] = (dx * dx + dy * dy + dz * dz) * scale2[k];
  }
}

// sum_i exp(-sqrt(a2_i)) over n terms, vectorisable: the terms go to `out` first and are then
// summed by four accumulators in a fixed order (the same result for any instruction set).
__attribute__((target_clones("avx512f", "avx2", "default")))
double sum_exp_terms(const double* a2, double* out, int n) {
  for (int i = 0; i < n; ++i) out[i] = exp_nonpositive(-std::sqrt(a2[i]));
  double acc[4] = {0, 0, 0, 0};
  int i = 0;
  for (; i + 4 <= n; i += 4)
    acc[0] += out[i], acc[1] += out[i + 1], acc[2] += out[i + 2], acc[3] += out[i + 3];
  for (; i < n; ++i) acc[0] += out[i];
  return (acc[0] + acc[1]) + (acc[2] + acc[3]);
}

// Appends to kept[m..] the a2[k] <= limit, k < n, in order; returns the new m. The AVX-512
// version compresses eight at a time; both give the same array.
int keep_below_scalar(const double* a2, int n, double limit, double* kept, int m) {
  for (int k = 0; k < n; ++k) {
    kept[m] = a2[k];
    m += a2[k] <= limit;
  }
  return m;
}

#if defined(__x86_64__)
__attribute__((target("avx512f")))
int keep_below_avx512(const double* a2, int n, double limit, double* kept, int m) {
  const __m512d lim = _mm512_set1_pd(limit);
  int k = 0;
  for (; k + 8 <= n; k += 8) {
    const __m512d v = _mm512_loadu_pd(a2 + k);
    const __mmask8 mask = _mm512_cmp_pd_mask(v, lim, _CMP_LE_OQ);
    _mm512_mask_compressstoreu_pd(kept + m, mask, v);
    m += __builtin_popcount(mask);
  }
  return keep_below_scalar(a2 + k, n - k, limit, kept, m);
}
#endif

int keep_below(const double* a2, int n, double limit, double* kept, int m) {
#if defined(__x86_64__)
  static const bool avx512 = __builtin_cpu_supports("avx512f");
  if (avx512) return keep_below_avx512(a2, n, limit, kept, m);
#endif
  return keep_below_scalar(a2, n, limit, kept, m);
}

}  // namespace

double PathCost::operator()(const double* x) const {
  if (__builtin_expect(model_ == CostModel::kSegment, 0)) return segment_parts(x, true).total;
  // Scratch: squared exponents of one waypoint, then those kept for the exp pass. On the stack
  // when they fit (the paper scene needs 3 x 352 values), else per-thread vectors.
  const int targets = static_cast<int>(tx_.size());
  const std::size_t max_terms = static_cast<std::size_t>(targets) * free_;
  constexpr std::size_t kStack = 1024;
  double stack_a2_all[kStack], stack_kept[kStack], stack_out[kStack];
  double *a2_all_p = stack_a2_all, *a2_kept_p = stack_kept, *out_p = stack_out;
  if (max_terms > kStack) {
    thread_local std::vector<double> a2_all, a2_kept, out;
    if (a2_kept.size() < max_terms) a2_all.resize(max_terms), a2_kept.resize(max_terms), out.resize(max_terms);
    a2_all_p = a2_all.data(), a2_kept_p = a2_kept.data(), out_p = out.data();
  }
  const double skip2 = kSkipExponent * kSkipExponent;
  // eq. 7: path length over the direct distance.
  double length = 0;
  double qx = start_.x, qy = start_.y, qz = start_.z;
  int m = 0;
  for (int j = 0; j < free_; ++j) {
    const double px = x[3 * j], py = x[3 * j + 1], pz = x[3 * j + 2];
    length += std::sqrt((px - qx) * (px - qx) + (py - qy) * (py - qy) + (pz - qz) * (pz - qz));
    // eqs 8 and 10 for waypoint j: keep the terms above the skip threshold.
    squared_exponents(px, py, pz, tx_.data(), ty_.data(), tz_.data(), scale2_.data(), a2_all_p,
                      targets);
    m = keep_below(a2_all_p, targets, skip2, a2_kept_p, m);
    qx = px, qy = py, qz = pz;
  }
  length += std::sqrt((goal_.x - qx) * (goal_.x - qx) + (goal_.y - qy) * (goal_.y - qy) +
                      (goal_.z - qz) * (goal_.z - qz));
  const double exp_terms = sum_exp_terms(a2_kept_p, out_p, m);
  return length * inv_direct_ + ((fixed_oc_ + fixed_mc_) + exp_terms);
}

__attribute__((noinline, cold))
CostParts PathCost::segment_parts(const double* x, bool skip) const {
  CostParts c;
  const Path p = path(x);
  double length = 0;
  for (std::size_t j = 0; j + 1 < p.size(); ++j) length += distance(p[j], p[j + 1]);
  c.pl = length * inv_direct_;
  for (std::size_t j = 0; j + 1 < p.size(); ++j) {
    const Vec3 a = p[j], b = p[j + 1], mid = 0.5 * (a + b);
    const double half = 0.5 * distance(a, b);
    for (const Obstacle& o : obstacles_) {
      const double scale = alpha_ / (o.radius + drone_radius_);
      // |mid - c| - half is a lower bound of the segment's distance to c.
      if (skip && scale * (distance(mid, o.center) - half) > kSkipExponent) continue;
      c.oc += std::exp(-scale * point_segment_distance(o.center, a, b));
    }
    const double scale = alpha_ / safety_distance_;
    for (const Segment& s : prior_segments_) {
      if (skip && scale * (distance(mid, s.mid) - half - s.half) > kSkipExponent) continue;
      c.mc += std::exp(-scale * segment_segment_distance(a, b, s.a, s.b));
    }
  }
  c.total = c.pl + c.oc + c.mc;
  return c;
}

CostParts PathCost::parts(const double* x) const {
  if (model_ == CostModel::kSegment) return segment_parts(x, false);
  CostParts c;
  const Path p = path(x);
  double length = 0;
  for (std::size_t j = 0; j + 1 < p.size(); ++j) length += distance(p[j], p[j + 1]);
  c.pl = length * inv_direct_;
  c.oc = fixed_oc_;
  c.mc = fixed_mc_;
  for (int j = 0; j < free_; ++j) {
    const Vec3 w = p[j + 1];
    for (std::size_t k = 0; k < tx_.size(); ++k) {
      const double e = std::exp(-scale_[k] * distance(w, {tx_[k], ty_[k], tz_[k]}));
      (static_cast<int>(k) < n_obstacles_ ? c.oc : c.mc) += e;
    }
  }
  c.total = c.pl + c.oc + c.mc;
  return c;
}

Path PathCost::path(const double* x) const {
  Path p;
  p.reserve(free_ + 2);
  p.push_back(start_);
  for (int j = 0; j < free_; ++j) p.push_back({x[3 * j], x[3 * j + 1], x[3 * j + 2]});
  p.push_back(goal_);
  return p;
}

std::vector<double> PathCost::decision(const Path& path) const {
  std::vector<double> x;
  for (int j = 1; j <= free_; ++j)
    x.insert(x.end(), {path.at(j).x, path.at(j).y, path.at(j).z});
  return x;
}

CostParts path_cost(const Scene& scene, int drone, const Path& path,
                    const std::vector<Path>& prior) {
  // The cost reads the obstacles, the settings and this drone's ends: a copy of the whole
  // scene (every drone) would make a swarm's costs O(n^2) even without F_mc.
  Scene s;
  s.planner = scene.planner;
  s.planner.waypoints = static_cast<int>(path.size());
  s.obstacles = scene.obstacles;
  s.drones = {scene.drones.at(drone)};
  s.drones[0] = {path.front(), path.back()};
  PathCost cost(s, 0, prior);
  const std::vector<double> x = cost.decision(path);
  return cost.parts(x.data());
}

CostParts reported_cost(const Scene& scene, int drone, const Path& path,
                        const std::vector<Path>& prior) {
  if (scene.planner.paper_cost == PaperCost::kReport) return path_cost(scene, drone, path, prior);
  Scene alone;  // F_pl alone: no obstacle, no prior path.
  alone.planner = scene.planner;
  alone.drones = {scene.drones.at(drone)};
  CostParts c = path_cost(alone, 0, path, {});
  c.oc = c.mc = c.total = std::numeric_limits<double>::quiet_NaN();
  return c;
}

}  // namespace swarmsim
