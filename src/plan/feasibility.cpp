#include "plan/feasibility.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <tuple>
#include <utility>

#include "common/number_format.h"
#include "common/numbering.h"
#include "plan/segment_index.h"

namespace swarmsim {

double segment_segment_distance(Vec3 p0, Vec3 p1, Vec3 q0, Vec3 q1) {
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, r);
  const double eps = 1e-12;
  double s, t;
  if (a <= eps && e <= eps) return norm(r);  // Both segments are points.
  if (a <= eps) {
    s = 0;
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = dot(d1, r);
    if (e <= eps) {
      t = 0;
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = dot(d1, d2), denom = a * e - b * b;
      // Closest point on line 1 to line 2, clamped to segment 1 (any s when parallel).
      s = denom > eps * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      // Clamp t and recompute s for the clamped t.
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return distance(p0 + s * d1, q0 + t * d2);
}

CertificateRules certificate_rules(const Scene& scene) {
  CertificateRules r;
  r.drone_radius = std::max(scene.planner.drone_radius, kDroneHullRadius);
  r.corridor = scene.flight.corridor;
  r.obstacle_margin = r.ground_margin = r.corridor + r.drone_radius;
  r.clearance_margin = scene.planner.clearance_margin;
  r.obstacle_margin += r.clearance_margin;
  r.separation = std::max(scene.planner.safety_distance, 2 * (r.corridor + r.drone_radius));
  // Separated in time, paths may cross: the schedule keeps the drones apart (plan/schedule.h),
  // and the planners that keep paths apart plan against the obstacles alone.
  if (scene.planner.deconfliction == Deconfliction::kTime) r.separation = 0;
  return r;
}

namespace {

// The axis-aligned box of n points (m).
struct Box {
  Vec3 lo, hi;
};
Box box_of(const Vec3* points, std::size_t n) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (n == 0) return {{inf, inf, inf}, {-inf, -inf, -inf}};  // Far from everything.
  Box b{points[0], points[0]};
  for (std::size_t i = 1; i < n; ++i)
    for (int a = 0; a < 3; ++a)
      b.lo[a] = std::min(b.lo[a], points[i][a]), b.hi[a] = std::max(b.hi[a], points[i][a]);
  return b;
}
// Distance between two boxes (m), 0 when they overlap: a lower bound of the distance between
// anything inside one and anything inside the other.
double box_gap(const Box& a, const Box& b) {
  double s = 0;
  for (int k = 0; k < 3; ++k) {
    const double g = std::max({0.0, b.lo[k] - a.hi[k], a.lo[k] - b.hi[k]});
    s += g * g;
  }
  return std::sqrt(s);
}

// The separation of every path to the others, exactly: for each path the smallest distance from
// one of its segments to a segment of another path, and the other's index (the first in the
// order segment of this path, other path, its segment, among those at that distance).
class Separations {
 public:
  explicit Separations(const std::vector<Path>& paths) : paths_(paths) {
    for (const Path& p : paths) boxes_.push_back(box_of(p.data(), p.size()));
    // A grid of every segment (plan/segment_index.h), with cells of the order of a segment
    // (a quarter of the mean length, at least 1 mm): separated paths are then candidates of
    // each other's queries only when near. Reach is half a cell.
    double total = 0;
    std::size_t count = 0;
    for (const Path& p : paths)
      for (std::size_t j = 0; j + 1 < p.size(); ++j) total += distance(p[j], p[j + 1]), ++count;
    indexed_ = count > kLinearSegments && std::isfinite(total);
    if (!indexed_) return;
    const double cell = std::max(1e-3, total / count / 4);
    index_.emplace(cell / 2, cell);
    for (std::size_t i = 0; i < paths.size(); ++i)
      for (std::size_t j = 0; j + 1 < paths[i].size(); ++j)
        index_->add(paths[i][j], paths[i][j + 1]), owner_.push_back({static_cast<int>(i), static_cast<int>(j)});
  }

  // Path i's smallest distance to another path (m, infinity when alone) and that path's index.
  std::pair<double, int> of(std::size_t i) {
    if (indexed_ && from_candidates(i)) return best_;
    return all_pairs(i);
  }

 private:
  static constexpr std::size_t kLinearSegments = 256;

  // Every pair, a path skipped whose box is no nearer than the smallest distance so far (no
  // segment of it can be nearer).
  std::pair<double, int> all_pairs(std::size_t i) const {
    const Path& p = paths_[i];
    double best = std::numeric_limits<double>::infinity();
    int drone = -1;
    for (std::size_t j = 0; j + 1 < p.size(); ++j) {
      const Box segment = box_of(&p[j], 2);
      for (std::size_t o = 0; o < paths_.size(); ++o) {
        if (o == i || box_gap(segment, boxes_[o]) >= best) continue;
        for (std::size_t m = 0; m + 1 < paths_[o].size(); ++m) {
          const double d = segment_segment_distance(p[j], p[j + 1], paths_[o][m], paths_[o][m + 1]);
          if (d < best) best = d, drone = static_cast<int>(o);
        }
      }
    }
    return {best, drone};
  }

  // The grid's candidates of path i within reach + extra, extra 0, 1, 3, 7, ... cells:
  // once the nearest candidate is nearer than reach + extra, every segment at least as near is
  // a candidate, so it is the nearest of all, and the same one the scan of every pair finds
  // (candidates are measured in that order). False when the rounds would visit more cells than
  // the grid holds (a scan of every pair is then no dearer).
  bool from_candidates(std::size_t i) {
    const Path& p = paths_[i];
    if (p.size() < 2) return false;
    const long max_cells = 4 * static_cast<long>(index_->occupied_cells()) + 64;
    for (double extra = 0;; extra = 2 * extra + index_->cell()) {
      candidates_.clear();
      for (std::size_t j = 0; j + 1 < p.size(); ++j)
        if (!index_->near(p[j], p[j + 1], extra, candidates_, max_cells)) return false;
      std::sort(candidates_.begin(), candidates_.end());
      candidates_.erase(std::unique(candidates_.begin(), candidates_.end()), candidates_.end());
      best_ = {std::numeric_limits<double>::infinity(), -1};
      for (std::size_t j = 0; j + 1 < p.size(); ++j)
        for (const int c : candidates_) {
          const auto [o, m] = owner_[c];
          if (o == static_cast<int>(i)) continue;
          const Path& q = paths_[o];
          const double d = segment_segment_distance(p[j], p[j + 1], q[m], q[m + 1]);
          if (d < best_.first) best_ = {d, o};
        }
      if (best_.first < index_->reach() + extra) return true;
    }
  }

  const std::vector<Path>& paths_;
  std::vector<Box> boxes_;
  bool indexed_ = false;
  std::optional<SegmentIndex> index_;
  std::vector<std::pair<int, int>> owner_;  // Each indexed segment's path and number in it.
  std::vector<int> candidates_;
  std::pair<double, int> best_;
};

}  // namespace

std::vector<DroneFeasibility> check_feasibility(const Scene& scene,
                                                const std::vector<Path>& paths) {
  const CertificateRules rules = certificate_rules(scene);
  const double ground = scene.lower.z;
  std::vector<DroneFeasibility> out(paths.size());
  Separations separations(paths);
  for (std::size_t i = 0; i < paths.size(); ++i) {
    DroneFeasibility& f = out[i];
    f.min_clearance = std::numeric_limits<double>::infinity();
    f.min_ground_clearance = std::numeric_limits<double>::infinity();
    f.min_separation = std::numeric_limits<double>::infinity();
    const Path& p = paths[i];
    for (const Vec3& w : p) {
      f.min_ground_clearance = std::min(f.min_ground_clearance, w.z - ground);
      bool inside = true;
      for (int a = 0; a < 3; ++a) inside &= w[a] >= scene.lower[a] && w[a] <= scene.upper[a];
      f.outside_space += !inside;
    }
    for (std::size_t j = 0; j + 1 < p.size(); ++j) {
      bool crosses = false;
      for (std::size_t k = 0; k < scene.obstacles.size(); ++k) {
        const Obstacle& o = scene.obstacles[k];
        const double c = point_segment_distance(o.center, p[j], p[j + 1]) - o.radius;
        if (c < f.min_clearance) f.min_clearance = c, f.clearance_obstacle = static_cast<int>(k);
        crosses |= c < rules.obstacle_margin;
      }
      f.obstacle_crossings += crosses;
      // A segment's lowest point is one of its ends.
      f.ground_crossings += std::min(p[j].z, p[j + 1].z) - ground < rules.ground_margin;
    }
    std::tie(f.min_separation, f.separation_drone) = separations.of(i);
    if (f.obstacle_crossings > 0) {
      const auto [closest, margin] = apart(f.min_clearance, rules.obstacle_margin);
      f.why = format_text("%d segment(s) within %s m of an obstacle (closest %s m, obstacle %d)",
                          f.obstacle_crossings, margin.c_str(), closest.c_str(),
                          number_of(f.clearance_obstacle));
    } else if (f.ground_crossings > 0) {
      const auto [lowest, margin] = apart(f.min_ground_clearance, rules.ground_margin);
      f.why = format_text("%d segment(s) within %s m of the ground (lowest %s m)", f.ground_crossings,
                          margin.c_str(), lowest.c_str());
    } else if (f.outside_space > 0) {
      f.why = format_text("%d waypoint(s) outside the flying space", f.outside_space);
    } else if (f.min_separation < rules.separation) {
      const auto [within, separation] = apart(f.min_separation, rules.separation);
      f.why = format_text("path within %s m of drone %d's (< %s m)", within.c_str(),
                          number_of(f.separation_drone), separation.c_str());
    }
    f.certified = f.why.empty();
  }
  return out;
}

}  // namespace swarmsim
