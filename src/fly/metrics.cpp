#include "fly/metrics.h"

#include <algorithm>
#include <cmath>

namespace swarmsim {

double polyline_distance(Vec3 p, const Path& polyline) {
  if (polyline.empty()) return kInfinity;
  if (polyline.size() == 1) return distance(p, polyline[0]);
  double best = kInfinity;
  for (std::size_t j = 0; j + 1 < polyline.size(); ++j)
    best = std::min(best, point_segment_distance(p, polyline[j], polyline[j + 1]));
  return best;
}

double polyline_distance(Vec3 p, const Path& polyline, double* arc) {
  *arc = 0;
  if (polyline.empty()) return kInfinity;
  if (polyline.size() == 1) return distance(p, polyline[0]);
  double best = kInfinity, along = 0;
  for (std::size_t j = 0; j + 1 < polyline.size(); ++j) {
    // point_segment_distance, written out to keep its parameter.
    const Vec3 a = polyline[j], ab = polyline[j + 1] - a;
    const double len2 = dot(ab, ab);
    double s = len2 > 0 ? dot(p - a, ab) / len2 : 0.0;
    s = s < 0 ? 0 : (s > 1 ? 1 : s);
    const double d = distance(p, a + s * ab), len = std::sqrt(len2);
    if (d < best) best = d, *arc = along + s * len;
    along += len;
  }
  return best;
}

double obstacle_clearance(Vec3 p, double drone_radius, const std::vector<Obstacle>& obstacles,
                          int* nearest) {
  double best = kInfinity;
  int which = -1;
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    const double c = distance(p, obstacles[k].center) - obstacles[k].radius - drone_radius;
    if (c < best) best = c, which = static_cast<int>(k);
  }
  if (nearest) *nearest = which;
  return best;
}

void NearestDrones::update(const std::vector<Vec3>& p) {
  const int n = static_cast<int>(p.size());
  distance_.assign(n, kInfinity);
  drone_.assign(n, -1);
  if (n < 2) return;
  // 1 - The axis of largest spread, and the drones in order along it.
  int axis = 0;
  double spread = -1;
  for (int a = 0; a < 3; ++a) {
    double lo = kInfinity, hi = -kInfinity;
    for (const Vec3& q : p) lo = std::min(lo, q[a]), hi = std::max(hi, q[a]);
    if (hi - lo > spread) spread = hi - lo, axis = a;
  }
  if (axis != axis_ || static_cast<int>(order_.size()) != n) {
    axis_ = axis;
    order_.resize(n);
    for (int i = 0; i < n; ++i) order_[i] = i;
  }
  key_.resize(n);
  for (int i = 0; i < n; ++i) key_[i] = p[i][axis];
  for (int k = 1; k < n; ++k) {  // Insertion sort: linear when nearly sorted.
    const int i = order_[k];
    int j = k - 1;
    while (j >= 0 && key_[order_[j]] > key_[i]) order_[j + 1] = order_[j], --j;
    order_[j + 1] = i;
  }
  // 2 - Each drone scans outwards while the gap along the axis is below its best distance.
  for (int k = 0; k < n; ++k) {
    const int i = order_[k];
    double best = distance_[i];
    int who = drone_[i];
    auto visit = [&](int j) {
      const double dij = swarmsim::distance(p[i], p[j]);
      if (dij < best) best = dij, who = j;
    };
    for (int m = k - 1; m >= 0 && key_[i] - key_[order_[m]] < best; --m) visit(order_[m]);
    for (int m = k + 1; m < n && key_[order_[m]] - key_[i] < best; ++m) visit(order_[m]);
    distance_[i] = best;
    drone_[i] = who;
  }
}

}  // namespace swarmsim
