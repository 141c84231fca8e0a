// The paper's cost of one drone's path (eqs 6-11):
//   F    = F_pl + F_oc + F_mc                                           (eq. 6)
//   F_pl = sum_j |w_{j+1} - w_j| / |w_D - w_1|                           (eq. 7)
//   F_oc = sum_{j=1..D} sum_k exp(-alpha dist(w_j, c_k) / R_k)           (eqs 8, 9)
//   F_mc = sum_{j=1..D} sum_{other paths} sum_{j1} exp(-alpha dist(w_j, w'_j1) / sd)
//                                                                        (eqs 10, 11)
// Waypoints only, distances to obstacle centres, F_mc against the drones planned before this one.
// The decision vector holds the D - 2 free waypoints as absolute x, y, z (start and goal fixed).
//
// Segment-aware variant (planner.cost = "segment", docs/feasibility.md): the same F_pl, and
//   F_oc = sum_{segments s} sum_k exp(-alpha dist(c_k, s) / (R_k + r))
//   F_mc = sum_{segments s} sum_{other paths' segments s'} exp(-alpha dist(s, s') / sd)
// with r the drone's radius (planner.drone_radius) plus planner.clearance_margin: a path pays for
// the closest approach of every segment, not only of its waypoints.
#pragma once

#include <vector>

#include "common/vec3.h"
#include "scene/scene.h"

namespace swarmsim {

struct CostParts {
  double pl = 0;     // F_pl, path length ratio (>= 1).
  double oc = 0;     // F_oc, obstacle cost.
  double mc = 0;     // F_mc, member collision cost.
  double total = 0;  // F = F_pl + F_oc + F_mc.
};

using Path = std::vector<Vec3>;  // Waypoints, start and goal included (m).

// The cost of one drone's path given the paths already planned.
class PathCost {
 public:
  // Terms exp(-a) with a above this are skipped by the fast evaluation: each is below
  // exp(-40) = 4.2e-18 and F >= 1, so the whole skipped mass for the paper scene (at most 352
  // terms) is below 1.5e-15, about 7 ulp of F. parts() never skips. The fast path also uses
  // exp_nonpositive (src/common/fast_math.h, within 2 ulp of std::exp).
  static constexpr double kSkipExponent = 40.0;

  // scene: obstacles and planner settings; drone: index into scene.drones; prior: full paths of
  // the drones planned before this one.
  PathCost(const Scene& scene, int drone, const std::vector<Path>& prior);

  int free_waypoints() const { return free_; }
  int dimension() const { return 3 * free_; }

  // F for the decision vector x (dimension() values), fast path used by the optimisers.
  double operator()(const double* x) const;
  // F and its parts, every term summed (no skipping), on the same vector.
  CostParts parts(const double* x) const;
  CostModel model() const { return model_; }
  // The full path (start, free waypoints, goal) of a decision vector.
  Path path(const double* x) const;
  // The decision vector of a full path (its free waypoints).
  std::vector<double> decision(const Path& path) const;

 private:
  CostParts segment_parts(const double* x, bool skip) const;

  CostModel model_;
  Vec3 start_, goal_;
  double inv_direct_;      // 1 / |goal - start| (1/m).
  int free_;               // D - 2.
  // Targets of the exp terms, structure of arrays: obstacle centres (scale alpha / R) followed
  // by the other drones' waypoints (scale alpha / sd).
  std::vector<double> tx_, ty_, tz_, scale_, scale2_;

  int n_obstacles_;
  double fixed_oc_, fixed_mc_;  // Terms of this path's start and goal (constant).
  // Segment variant: obstacles (centre, alpha / (R + r)) and the other paths' segments.
  std::vector<Obstacle> obstacles_;
  double alpha_, drone_radius_, safety_distance_;  // drone_radius_: radius + clearance margin.
  struct Segment {
    Vec3 a, b, mid;
    double half;  // Half length (m).
  };
  std::vector<Segment> prior_segments_;
};

// Cost parts of a full path against the scene and prior paths (every term summed).
CostParts path_cost(const Scene& scene, int drone, const Path& path, const std::vector<Path>& prior);

// The paper's cost of a path from a planner that does not minimise it (tangent, ompl-rrtstar):
// path_cost, or under planner.paper_cost = "skip" F_pl alone, F_oc, F_mc and F NaN (not
// computed): F_mc pairs the path with every prior one and F_oc with every obstacle, O(n) a drone
// and O(n^2) a swarm of n drones among O(n) obstacles.
CostParts reported_cost(const Scene& scene, int drone, const Path& path,
                        const std::vector<Path>& prior);

}  // namespace swarmsim
