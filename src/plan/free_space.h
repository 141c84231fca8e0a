// The free space of one drone under the certificate's rules (plan/feasibility.h): waypoints in
// the flying space and above the ground margin, segments outside every obstacle inflated by the
// obstacle margin and at least the separation from every segment of the paths planned before.
// A path whose every waypoint and segment pass here is certified against those paths.
#pragma once

#include <utility>
#include <vector>

#include "common/vec3.h"
#include "plan/cost.h"
#include "plan/segment_index.h"
#include "scene/scene.h"

namespace swarmsim {

// What blocks a segment: nothing, an obstacle, a prior path, or the space/ground.
struct Blocker {
  enum class Kind { kNone, kObstacle, kPrior, kSpace } kind = Kind::kNone;
  int index = -1;  // Obstacle index, or prior segment index into FreeSpace::prior_segments.
};

class FreeSpace {
 public:
  // Margins added to every test so that a path accepted here passes check_feasibility after
  // rounding (m).
  static constexpr double kEpsilon = 1e-6;

  FreeSpace(const Scene& scene, const std::vector<Path>& prior);

  // Adds the segments of a path planned before (its drone's separation then applies).
  void add_prior(const Path& path);
  // Keeps the first `segments` prior segments, forgetting those added after.
  void keep_priors(std::size_t segments);

  // True when the waypoint lies in the flying space, above the ground margin, outside every
  // inflated obstacle and at least the separation from every prior segment.
  bool point_free(Vec3 p) const { return first_blocker(p, p).kind == Blocker::Kind::kNone; }
  // True when the segment [a, b] (its ends included) is free.
  bool segment_free(Vec3 a, Vec3 b) const { return first_blocker(a, b).kind == Blocker::Kind::kNone; }
  // The first thing that blocks [a, b]: the space and ground first, then obstacles in scene
  // order, then prior segments in order.
  Blocker first_blocker(Vec3 a, Vec3 b) const;

  const std::vector<Obstacle>& spheres() const { return spheres_; }
  const std::vector<std::pair<Vec3, Vec3>>& prior_segments() const { return prior_; }
  double separation() const { return separation_; }
  long long checks() const { return checks_; }

 private:
  // The first i < n in order with hit(i): of the grid's candidates when it holds the n items
  // (and there are more than kLinearPriors), else of them all; -1 when none.
  template <class Hit>
  int first_of(const SegmentIndex& index, std::size_t n, Vec3 a, Vec3 b, Hit&& hit) const;

  std::vector<Obstacle> spheres_;  // Radii inflated by the obstacle margin (m).
  Vec3 lower_, upper_;             // The flying space, its floor raised to the ground margin (m).
  std::vector<std::pair<Vec3, Vec3>> prior_;
  std::vector<std::pair<Vec3, Vec3>> prior_boxes_;  // Each prior segment's box, grown by sd.
  // The prior segments in a grid, built when first asked for with more than kLinearPriors of
  // them (below that a scan is quicker) and kept up to date from then on; the same blocker
  // either way.
  static constexpr std::size_t kLinearPriors = 32;
  mutable SegmentIndex index_{0, 1};
  // The inflated spheres in a grid of the same cells (each sphere a point with its radius as
  // reach), asked once there are more than kLinearPriors of them.
  SegmentIndex spheres_index_{0, 1};
  mutable std::vector<int> candidates_;
  double separation_ = 0;  // Segments of two paths at least this apart (m).
  bool separate_ = true;   // False under deconfliction "time": prior paths are not kept.
  mutable long long checks_ = 0;
};

}  // namespace swarmsim
