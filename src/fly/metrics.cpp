#include "fly/metrics.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

#include <nanoflann.hpp>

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

namespace {

// The anchors as nanoflann's dataset.
struct AnchorCloud {
  const std::vector<Vec3>& p;
  std::size_t kdtree_get_point_count() const { return p.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t axis) const { return p[i][static_cast<int>(axis)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};

using AnchorTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, AnchorCloud>,
                                        AnchorCloud, 3, std::size_t>;

}  // namespace

void NearestDrones::rebuild(const std::vector<Vec3>& p, const ForRange& for_range) {
  ++rebuilds_;
  const int n = static_cast<int>(p.size());
  anchor_ = p;
  const AnchorCloud cloud{anchor_};
  AnchorTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();
  lists_.resize(n);
  // Each drone's list on its own (the built tree is only read), so ranges of drones may be
  // listed side by side.
  for_range(n, [&](int begin, int end) {
    std::vector<std::pair<std::size_t, double>> found;
    for (int i = begin; i < end; ++i) {
      const double q[3] = {p[i].x, p[i].y, p[i].z};
      // D_i: the nearest other anchor (the two closest hold i itself unless another coincides).
      std::size_t index[2];
      double d2[2];
      const std::size_t k = tree.knnSearch(q, 2, index, d2);
      double nearest = kInfinity;
      for (std::size_t m = 0; m < k; ++m)
        if (static_cast<int>(index[m]) != i) nearest = std::min(nearest, std::sqrt(d2[m]));
      const double reach = nearest + 4 * skin_;
      tree.radiusSearch(q, reach * reach, found, nanoflann::SearchParams(32, 0, false));
      std::vector<int>& list = lists_[i];
      list.clear();
      for (const auto& [j, unused] : found)
        if (static_cast<int>(j) != i) list.push_back(static_cast<int>(j));
      std::sort(list.begin(), list.end());
    }
  });
}

void NearestDrones::update(const std::vector<Vec3>& p) {
  update(p, [](int n, const std::function<void(int, int)>& part) { part(0, n); });
}

void NearestDrones::update(const std::vector<Vec3>& p, const ForRange& for_range) {
  const int n = static_cast<int>(p.size());
  distance_.assign(n, kInfinity);
  drone_.assign(n, -1);
  if (n < 2) return;
  bool fresh = static_cast<int>(anchor_.size()) == n;
  for (int i = 0; fresh && i < n; ++i) fresh = swarmsim::distance(p[i], anchor_[i]) <= skin_;
  if (!fresh) rebuild(p, for_range);
  // A few distances a drone: less than handing ranges to other threads costs.
  for (int i = 0; i < n; ++i) {
    double best = kInfinity;
    int who = -1;
    for (const int j : lists_[i]) {
      const double dij = swarmsim::distance(p[i], p[j]);
      if (dij < best) best = dij, who = j;
    }
    distance_[i] = best;
    drone_[i] = who;
  }
}

}  // namespace swarmsim
