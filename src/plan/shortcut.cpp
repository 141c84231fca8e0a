#include "plan/shortcut.h"

#include <algorithm>

#include "plan/feasibility.h"

namespace swarmsim {

bool segment_clear(const Scene& scene, Vec3 a, Vec3 b, const std::vector<Path>& prior) {
  const CertificateRules rules = certificate_rules(scene);
  if (std::min(a.z, b.z) - scene.lower.z < rules.ground_margin) return false;
  for (const Obstacle& o : scene.obstacles)
    if (point_segment_distance(o.center, a, b) - o.radius < rules.obstacle_margin) return false;
  for (const Path& p : prior)
    for (std::size_t m = 0; m + 1 < p.size(); ++m)
      if (segment_segment_distance(a, b, p[m], p[m + 1]) < rules.separation) return false;
  return true;
}

Path shortcut(const Scene& scene, const Path& path, const std::vector<Path>& prior) {
  if (path.size() <= 2) return path;
  Path out = {path.front()};
  std::size_t i = 0;
  const std::size_t last = path.size() - 1;
  while (i < last) {
    std::size_t next = i + 1;  // the original segment, clear or not
    for (std::size_t j = last; j > i + 1; --j)
      if (segment_clear(scene, path[i], path[j], prior)) {
        next = j;
        break;
      }
    out.push_back(path[next]);
    i = next;
  }
  return out;
}

}  // namespace swarmsim
