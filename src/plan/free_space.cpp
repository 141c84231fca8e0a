#include "plan/free_space.h"

#include <algorithm>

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
}

Blocker FreeSpace::first_blocker(Vec3 a, Vec3 b) const {
  ++checks_;
  // 1 - Both ends in the space and above the ground margin (the box is convex, and a segment's
  //     lowest point is one of its ends).
  for (int k = 0; k < 3; ++k)
    if (std::min(a[k], b[k]) < lower_[k] || std::max(a[k], b[k]) > upper_[k])
      return {Blocker::Kind::kSpace, -1};
  // 2 - Obstacles: a box test first, then the exact point-segment distance.
  Vec3 lo, hi;
  for (int k = 0; k < 3; ++k) lo[k] = std::min(a[k], b[k]), hi[k] = std::max(a[k], b[k]);
  for (std::size_t i = 0; i < spheres_.size(); ++i) {
    const Obstacle& o = spheres_[i];
    bool near = true;
    for (int k = 0; k < 3 && near; ++k)
      near = o.center[k] + o.radius >= lo[k] && o.center[k] - o.radius <= hi[k];
    if (near && point_segment_distance(o.center, a, b) < o.radius)
      return {Blocker::Kind::kObstacle, static_cast<int>(i)};
  }
  // 3 - Prior segments: their boxes grown by sd first, then the segment-segment distance.
  for (std::size_t i = 0; i < prior_.size(); ++i) {
    const auto& [blo, bhi] = prior_boxes_[i];
    bool near = true;
    for (int k = 0; k < 3 && near; ++k) near = bhi[k] >= lo[k] && blo[k] <= hi[k];
    if (near && segment_segment_distance(a, b, prior_[i].first, prior_[i].second) < separation_)
      return {Blocker::Kind::kPrior, static_cast<int>(i)};
  }
  return {};
}

}  // namespace swarmsim
