// Random and hostile polylines for the property tests of the reference and of the flight:
// reversals (exact and near), repeated points, legs from micrometres to kilometres, vertical legs,
// zig-zags, legs on a face of the box (ground included). Seeded: the same seed gives the same
// polylines.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "common/rng.h"
#include "plan/cost.h"

namespace swarmsim::testing {

struct HostileBox {
  Vec3 lower, upper;  // Every point lies in here (m).
};

// One polyline of 2 to max_points points in box b, of the kind `kind` % 8 (named by kind_name).
inline Path hostile_polyline(Rng& rng, const HostileBox& b, int kind, int max_points = 10) {
  const Vec3 size = b.upper - b.lower;
  auto inside = [&](Vec3 p) {
    for (int a = 0; a < 3; ++a) p[a] = std::clamp(p[a], b.lower[a], b.upper[a]);
    return p;
  };
  auto random_point = [&]() {
    Vec3 p;
    for (int a = 0; a < 3; ++a) p[a] = rng.uniform(b.lower[a], b.upper[a]);
    return p;
  };
  const int n = 2 + static_cast<int>(rng.below(static_cast<std::uint64_t>(max_points - 1)));
  Path p = {random_point()};
  const double scale = std::min({size.x, size.y, size.z});
  while (static_cast<int>(p.size()) < n) {
    const Vec3 last = p.back();
    Vec3 next;
    switch (kind % 8) {
      case 0:  // Anywhere.
        next = random_point();
        break;
      case 1: {  // Axis-aligned reversals: out along an axis and back (exactly or nearly).
        const int a = static_cast<int>(rng.below(3));
        next = last;
        next[a] += (rng.uniform() < 0.5 ? -1 : 1) * rng.uniform(0.1, 0.5) * size[a];
        next = inside(next);
        p.push_back(next);
        if (static_cast<int>(p.size()) >= n) continue;
        next = rng.uniform() < 0.5 ? last : last + Vec3{1e-3 * rng.uniform(), 0, 0};
        break;
      }
      case 2:  // Repeated points and near-repeats (below and above the 1 um merge distance).
        next = rng.uniform() < 0.3 ? last
               : rng.uniform() < 0.5 ? last + Vec3{1e-7, 0, 0}
                                     : random_point();
        break;
      case 3: {  // Tiny legs: 1 um to 1 m, any direction.
        const double len = std::pow(10.0, rng.uniform(-6, 0));
        Vec3 dir{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
        dir = (1.0 / std::max(norm(dir), 1e-9)) * dir;
        next = inside(last + len * dir);
        break;
      }
      case 4: {  // Vertical legs, up or down, between random horizontal moves.
        next = last;
        if (p.size() % 2 == 1)
          next.z = rng.uniform(b.lower.z, b.upper.z);
        else
          next.x = rng.uniform(b.lower.x, b.upper.x);
        break;
      }
      case 5: {  // A zig-zag of 1 m amplitude and 1-3 m pitch.
        next = inside(last + Vec3{rng.uniform(1, 3), (p.size() % 2 ? 1.0 : -1.0), 0});
        break;
      }
      case 6: {  // On the faces of the box, the ground z = lower.z included.
        next = random_point();
        const int a = static_cast<int>(rng.below(3));
        next[a] = rng.uniform() < 0.5 ? b.lower[a] : b.upper[a];
        if (rng.uniform() < 0.5) next.z = b.lower.z;
        break;
      }
      default: {  // Sharp turns near the arc/stop threshold (110 to 130 degrees) and 179.x.
        const double phi = rng.uniform() < 0.5 ? rng.uniform(1.9, 2.3) : rng.uniform(3.12, 3.1415);
        Vec3 d1 = p.size() >= 2 ? last - p[p.size() - 2] : Vec3{1, 0, 0};
        d1 = (1.0 / std::max(norm(d1), 1e-12)) * d1;
        // A unit vector perpendicular to d1.
        Vec3 perp = std::fabs(d1.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
        perp = perp - dot(perp, d1) * d1;
        perp = (1.0 / norm(perp)) * perp;
        const Vec3 d2 = std::cos(phi) * d1 + std::sin(phi) * perp;
        next = inside(last + rng.uniform(0.05, 0.3) * scale * d2);
        break;
      }
    }
    p.push_back(next);
  }
  return p;
}

inline std::string kind_name(int kind) {
  static const char* names[] = {"random",  "reversals", "repeats", "tiny legs",
                                "vertical", "zig-zag",  "faces",   "sharp turns"};
  return names[kind % 8];
}

}  // namespace swarmsim::testing
