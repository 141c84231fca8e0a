#include "plan/free_space.h"

#include <algorithm>
#include <cmath>

#include "plan/feasibility.h"

namespace swarmsim {

FreeSpace::FreeSpace(const Scene& scene, const std::vector<Path>& prior) {
  const CertificateRules rules = certificate_rules(scene);
  for (Obstacle o : scene.obstacles) {
    o.radius += rules.obstacle_margin + kEpsilon;
    spheres_.push_back(o);
  }
  lower_ = scene.lower;
  upper_ = scene.upper;
  lower_.z = std::max(lower_.z, scene.lower.z + rules.ground_margin + kEpsilon);
  separation_ = rules.separation + kEpsilon;
  separate_ = rules.separation > 0;
  // Cells twice the separation, and no smaller than 1/16 of a drone's mean travel (start to
  // goal; the space's largest side if that is larger or zero): a query then meets the segments
  // of a few cells, and a prior segment as long as a travel enters about a hundred. Sized from
  // the space instead, a swarm of separated flows whose space grows with it (lanes side by
  // side) would put O(n) segments in a cell. The cell decides speed only: queries return the
  // first blocker in order whatever it is.
  double extent = 0, travel = 0;
  for (int k = 0; k < 3; ++k) extent = std::max(extent, upper_[k] - lower_[k]);
  for (const Drone& d : scene.drones) travel += distance(d.start, d.goal) / scene.drones.size();
  const double scale = travel > 0 && travel < extent ? travel : extent;
  const double cell = std::max(2 * separation_, scale / 16);
  if (std::isfinite(cell)) {  // validate_scene refuses a space that is not (no grids then)
    if (separate_) index_ = SegmentIndex(separation_, cell);
    if (spheres_.size() > kLinearPriors) {
      spheres_index_ = SegmentIndex(0, cell);
      for (const Obstacle& o : spheres_) spheres_index_.add(o.center, o.center, o.radius);
    }
  }
  for (const Path& p : prior) add_prior(p);
}

void FreeSpace::add_prior(const Path& p) {
  // Under deconfliction "time" the certificate asks no separation in space (the schedule keeps
  // the drones apart): paths may cross, and touch.
  if (!separate_) return;
  for (std::size_t j = 0; j + 1 < p.size(); ++j) {
    prior_.emplace_back(p[j], p[j + 1]);
    Vec3 lo, hi;
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(p[j][a], p[j + 1][a]) - separation_;
      hi[a] = std::max(p[j][a], p[j + 1][a]) + separation_;
    }
    prior_boxes_.emplace_back(lo, hi);
  }
}

void FreeSpace::keep_priors(std::size_t segments) {
  if (segments >= prior_.size()) return;
  prior_.resize(segments);
  prior_boxes_.resize(segments);
  index_.truncate(segments);
}

template <class Hit>
int FreeSpace::first_of(const SegmentIndex& index, std::size_t n, Vec3 a, Vec3 b, Hit&& hit) const {
  candidates_.clear();
  if (n > kLinearPriors && index.size() == n && index.near(a, b, 0, candidates_)) {
    std::sort(candidates_.begin(), candidates_.end());
    int last = -1;
    for (const int i : candidates_) {
      if (i == last) continue;
      last = i;
      if (hit(static_cast<std::size_t>(i))) return i;
    }
    return -1;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (hit(i)) return static_cast<int>(i);
  return -1;
}

Blocker FreeSpace::first_blocker(Vec3 a, Vec3 b) const {
  ++checks_;
  // 1 - Both ends in the space and above the ground margin (the box is convex, and a segment's
  //     lowest point is one of its ends).
  for (int k = 0; k < 3; ++k)
    if (std::min(a[k], b[k]) < lower_[k] || std::max(a[k], b[k]) > upper_[k])
      return {Blocker::Kind::kSpace, -1};
  // 2 - Obstacles in order: a box test first, then the exact point-segment distance. Past
  //     kLinearPriors only the grid's candidates (every sphere the segment enters is one).
  Vec3 lo, hi;
  for (int k = 0; k < 3; ++k) lo[k] = std::min(a[k], b[k]), hi[k] = std::max(a[k], b[k]);
  const auto enters = [&](std::size_t i) {
    const Obstacle& o = spheres_[i];
    bool near = true;
    for (int k = 0; k < 3 && near; ++k)
      near = o.center[k] + o.radius >= lo[k] && o.center[k] - o.radius <= hi[k];
    return near && point_segment_distance(o.center, a, b) < o.radius;
  };
  if (const int i = first_of(spheres_index_, spheres_.size(), a, b, enters); i >= 0)
    return {Blocker::Kind::kObstacle, i};
  // 3 - Prior segments, in order: their boxes grown by sd first, then the segment-segment
  //     distance. Past kLinearPriors only the grid's candidates (every segment within the
  //     separation is one), in the same order.
  const auto blocks = [&](std::size_t i) {
    const auto& [blo, bhi] = prior_boxes_[i];
    bool near = true;
    for (int k = 0; k < 3 && near; ++k) near = bhi[k] >= lo[k] && blo[k] <= hi[k];
    return near && segment_segment_distance(a, b, prior_[i].first, prior_[i].second) < separation_;
  };
  if (prior_.size() > kLinearPriors)
    for (std::size_t i = index_.size(); i < prior_.size(); ++i) index_.add(prior_[i].first, prior_[i].second);
  if (const int i = first_of(index_, prior_.size(), a, b, blocks); i >= 0) return {Blocker::Kind::kPrior, i};
  return {};
}

}  // namespace swarmsim
