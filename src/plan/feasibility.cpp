#include "plan/feasibility.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "common/numbering.h"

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

}  // namespace

std::vector<DroneFeasibility> check_feasibility(const Scene& scene,
                                                const std::vector<Path>& paths) {
  const CertificateRules rules = certificate_rules(scene);
  const double ground = scene.lower.z;
  std::vector<DroneFeasibility> out(paths.size());
  std::vector<Box> boxes;
  for (const Path& p : paths) boxes.push_back(box_of(p.data(), p.size()));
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
      const Box segment = box_of(&p[j], 2);
      for (std::size_t o = 0; o < paths.size(); ++o) {
        if (o == i) continue;
        // No segment of path o is nearer than the gap between the boxes: when that is no less
        // than the smallest separation so far, none can lower it (the result is the same as
        // measuring every pair, only sooner).
        if (box_gap(segment, boxes[o]) >= f.min_separation) continue;
        for (std::size_t m = 0; m + 1 < paths[o].size(); ++m) {
          const double d = segment_segment_distance(p[j], p[j + 1], paths[o][m], paths[o][m + 1]);
          if (d < f.min_separation) f.min_separation = d, f.separation_drone = static_cast<int>(o);
        }
      }
    }
    char buf[200] = "";
    if (f.obstacle_crossings > 0)
      std::snprintf(buf, sizeof buf, "%d segment(s) within %.2f m of an obstacle (closest %.2f m, obstacle %d)",
                    f.obstacle_crossings, rules.obstacle_margin, f.min_clearance,
                    number_of(f.clearance_obstacle));
    else if (f.ground_crossings > 0)
      std::snprintf(buf, sizeof buf, "%d segment(s) within %.2f m of the ground (lowest %.2f m)",
                    f.ground_crossings, rules.ground_margin, f.min_ground_clearance);
    else if (f.outside_space > 0)
      std::snprintf(buf, sizeof buf, "%d waypoint(s) outside the flying space", f.outside_space);
    else if (f.min_separation < rules.separation)
      std::snprintf(buf, sizeof buf, "path within %.2f m of drone %d's (< %.2f m)",
                    f.min_separation, number_of(f.separation_drone), rules.separation);
    f.why = buf;
    f.certified = f.why.empty();
  }
  return out;
}

}  // namespace swarmsim
