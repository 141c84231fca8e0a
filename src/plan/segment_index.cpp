#include "plan/segment_index.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/grid_key.h"

namespace swarmsim {

SegmentIndex::SegmentIndex(double reach, double cell) : reach_(reach), cell_(cell), key_begin_{0} {
  if (!(reach >= 0) || !(cell > 0) || !std::isfinite(reach) || !std::isfinite(cell))
    throw std::invalid_argument("SegmentIndex: reach must be >= 0 and cell > 0, both finite");
}

long SegmentIndex::cell_of(double v) const {
  double c = std::floor(v / cell_);
  if (!(c >= -1e12)) c = -1e12;  // NaN too.
  if (c > 1e12) c = 1e12;
  return static_cast<long>(c);
}

template <class F>
bool SegmentIndex::for_cells(Vec3 a, Vec3 b, double grow, long max_cells, F&& f) const {
  const double len = distance(a, b);
  if (!std::isfinite(len) || !std::isfinite(grow)) return false;
  const double pieces_d = std::max(1.0, std::ceil(len / cell_));
  if (pieces_d > static_cast<double>(max_cells)) return false;
  const int pieces = static_cast<int>(pieces_d);
  const double g = grow + 1e-9 * cell_;
  long visited = 0;
  Vec3 p0 = a;
  for (int k = 1; k <= pieces; ++k) {
    const Vec3 p1 = k == pieces ? b : a + (static_cast<double>(k) / pieces) * (b - a);
    long lo[3], hi[3];
    long count = 1;
    for (int i = 0; i < 3; ++i) {
      lo[i] = cell_of(std::min(p0[i], p1[i]) - g);
      hi[i] = cell_of(std::max(p0[i], p1[i]) + g);
      count *= std::min(hi[i] - lo[i] + 1, max_cells + 1);
      if (count > max_cells) return false;
    }
    visited += count;
    if (visited > max_cells) return false;
    for (long x = lo[0]; x <= hi[0]; ++x)
      for (long y = lo[1]; y <= hi[1]; ++y)
        for (long z = lo[2]; z <= hi[2]; ++z) f(grid_key(x, y, z));
    p0 = p1;
  }
  return true;
}

void SegmentIndex::add(Vec3 a, Vec3 b, double reach) {
  const int id = static_cast<int>(size());
  const std::size_t first = keys_.size();
  const bool fits = reach >= 0 && for_cells(a, b, reach, kMaxCells, [&](std::uint64_t key) {
    std::vector<int>& v = cells_[key];
    if (v.empty() || v.back() != id) v.push_back(id), keys_.push_back(key);
  });
  if (!fits) {
    // Undo the cells entered so far and keep the segment apart.
    for (std::size_t i = keys_.size(); i-- > first;) {
      auto it = cells_.find(keys_[i]);
      it->second.pop_back();
      if (it->second.empty()) cells_.erase(it);
    }
    keys_.resize(first);
    everywhere_.push_back(id);
  }
  key_begin_.push_back(keys_.size());
}

void SegmentIndex::truncate(std::size_t n) {
  if (n >= size()) return;
  // Lists are in increasing order, so the forgotten segments are at their ends.
  for (std::size_t i = keys_.size(); i-- > key_begin_[n];) {
    auto it = cells_.find(keys_[i]);
    it->second.pop_back();
    if (it->second.empty()) cells_.erase(it);
  }
  keys_.resize(key_begin_[n]);
  key_begin_.resize(n + 1);
  while (!everywhere_.empty() && everywhere_.back() >= static_cast<int>(n)) everywhere_.pop_back();
}

bool SegmentIndex::near(Vec3 a, Vec3 b, double extra, std::vector<int>& out, long max_cells) const {
  out.insert(out.end(), everywhere_.begin(), everywhere_.end());
  if (cells_.empty()) return true;
  return for_cells(a, b, extra, max_cells, [&](std::uint64_t key) {
    if (auto it = cells_.find(key); it != cells_.end())
      out.insert(out.end(), it->second.begin(), it->second.end());
  });
}

}  // namespace swarmsim
