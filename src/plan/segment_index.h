// A uniform grid of segments, for the free space's prior paths and the certificate's separation
// (plan/free_space.h, plan/feasibility.h). Each segment is entered in every cell that a point
// within `reach` of it may lie in, so the cells a query segment passes through hold every
// segment within reach of it, and others: a query returns candidates, which the caller measures
// exactly. With a cell of the order of the reach, a swarm of separated flows gives each query a
// bounded number of candidates whatever the swarm's size.
//
// How: a segment is cut into pieces no longer than a cell, and each piece's box, grown by the
// reach, names the cells it is entered in. A point q within reach of the segment is within reach
// of a point p of one piece, so q lies in that piece's grown box and q's cell holds the segment;
// a query visits the cells of its own pieces' boxes, one of which holds q. Asked for reach +
// extra, the query grows its boxes by extra: the point on the line from q to p at distance
// extra from q is within reach of p. Boxes are grown by a further 1e-9 of a cell against
// rounding. A segment that would take more than kMaxCells cells (non-finite, or vastly longer
// than a cell) is kept apart and returned by every query.
#pragma once

#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "common/vec3.h"

namespace swarmsim {

class SegmentIndex {
 public:
  static constexpr long kMaxCells = 1 << 16;

  // reach >= 0 (m); cell > 0 (m), the grid's pitch.
  SegmentIndex(double reach, double cell);

  // Enters [a, b] as segment number size().
  void add(Vec3 a, Vec3 b) { add(a, b, reach_); }
  // The same with a reach of its own (>= 0), for this segment: a sphere is the point [c, c]
  // with its radius as reach.
  void add(Vec3 a, Vec3 b, double reach);
  // Forgets the segments numbered n and above.
  void truncate(std::size_t n);
  std::size_t size() const { return key_begin_.size() - 1; }
  double reach() const { return reach_; }
  double cell() const { return cell_; }
  std::size_t occupied_cells() const { return cells_.size(); }

  // Appends to `out` the number of every segment that may come within its reach + extra of [a, b]
  // (unsorted, maybe more than once), and returns true; returns false, `out` then partly
  // filled, when that would visit more than max_cells cells.
  bool near(Vec3 a, Vec3 b, double extra, std::vector<int>& out, long max_cells = kMaxCells) const;

 private:
  // f(key) for the cells of the boxes of [a, b]'s pieces grown by `grow`; false, early, once
  // more than max_cells would be visited.
  template <class F>
  bool for_cells(Vec3 a, Vec3 b, double grow, long max_cells, F&& f) const;
  long cell_of(double v) const;

  double reach_, cell_;
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;  // Each list in increasing order.
  std::vector<std::uint64_t> keys_;      // The cells of each segment, one after another.
  std::vector<std::size_t> key_begin_;   // Segment s's cells: keys_[key_begin_[s], [s + 1]).
  std::vector<int> everywhere_;          // Segments kept apart, in increasing order.
};

}  // namespace swarmsim
