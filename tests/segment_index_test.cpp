// The segment grid (plan/segment_index.h) and its two users: every segment within reach of a
// query is among its candidates, on hostile segments; the certificate's separations and the free
// space's first blocker, computed with the grid, are those of a scan of every pair, to the bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/rng.h"
#include "plan/feasibility.h"
#include "plan/free_space.h"
#include "plan/segment_index.h"
#include "test_util.h"

namespace swarmsim {
namespace {

Vec3 random_point(Rng& rng, double side) {
  return {rng.uniform(0, side), rng.uniform(0, side), rng.uniform(0, side / 8)};
}

// Segments of every awkward kind: long and short, points, repeats, axis-aligned, in a box of
// `side` (flat, as flying spaces are).
std::vector<std::pair<Vec3, Vec3>> hostile_segments(Rng& rng, int n, double side) {
  std::vector<std::pair<Vec3, Vec3>> s;
  for (int i = 0; i < n; ++i) {
    const Vec3 a = random_point(rng, side);
    Vec3 b;
    switch (i % 6) {
      case 0: b = random_point(rng, side); break;                                   // anywhere
      case 1: b = a + Vec3{rng.uniform(-5, 5), rng.uniform(-5, 5), 0}; break;      // short
      case 2: b = a; break;                                                          // a point
      case 3: b = {a.x + rng.uniform(-side, side), a.y, a.z}; break;                 // along x
      case 4: s.push_back(s.back()); continue;                                       // repeat
      default: b = a + Vec3{0, 0, rng.uniform(-30, 30)}; break;                      // vertical
    }
    s.emplace_back(a, b);
  }
  return s;
}

TEST(SegmentIndexTest, EverySegmentWithinReachIsACandidate) {
  Rng rng(11);
  for (const auto& [reach, cell] : {std::pair{10.0, 20.0}, {10.0, 200.0}, {50.0, 30.0}, {0.0, 15.0}}) {
    const auto segments = hostile_segments(rng, 300, 1000);
    SegmentIndex index(reach, cell);
    for (const auto& [a, b] : segments) index.add(a, b);
    ASSERT_EQ(index.size(), segments.size());
    int near_pairs = 0;
    for (int q = 0; q < 200; ++q) {
      const auto [a, b] = hostile_segments(rng, 6, 1000)[q % 6 == 4 ? 0 : q % 6];
      for (const double extra : {0.0, 7.0, 60.0}) {
        std::vector<int> c;
        ASSERT_TRUE(index.near(a, b, extra, c));
        std::sort(c.begin(), c.end());
        for (std::size_t i = 0; i < segments.size(); ++i) {
          if (segment_segment_distance(a, b, segments[i].first, segments[i].second) > reach + extra) continue;
          ++near_pairs;
          EXPECT_TRUE(std::binary_search(c.begin(), c.end(), static_cast<int>(i)))
              << "segment " << i << " within " << reach + extra << " m, not a candidate (cell " << cell << ")";
        }
      }
    }
    EXPECT_GT(near_pairs, 50);  // The check met near pairs.
  }
}

TEST(SegmentIndexTest, ATruncatedIndexForgetsTheLastSegmentsAndKeepsTheOthers) {
  Rng rng(12);
  const auto segments = hostile_segments(rng, 120, 500);
  SegmentIndex index(20, 40);
  for (const auto& [a, b] : segments) index.add(a, b);
  index.truncate(70);
  ASSERT_EQ(index.size(), 70u);
  // Added again after the cut: numbered from 70.
  for (std::size_t i = 70; i < 90; ++i) index.add(segments[i].first, segments[i].second);
  for (std::size_t i = 0; i < segments.size(); ++i) {
    std::vector<int> c;
    ASSERT_TRUE(index.near(segments[i].first, segments[i].second, 0, c));
    EXPECT_TRUE(std::all_of(c.begin(), c.end(), [](int id) { return id < 90; }));
    for (std::size_t k = 0; k < 90; ++k)
      if (segment_segment_distance(segments[i].first, segments[i].second, segments[k].first, segments[k].second) <= 20)
        EXPECT_NE(std::find(c.begin(), c.end(), static_cast<int>(k)), c.end()) << k;
  }
  index.truncate(0);
  std::vector<int> c;
  ASSERT_TRUE(index.near({0, 0, 0}, {500, 500, 60}, 0, c));
  EXPECT_TRUE(c.empty());
}

TEST(SegmentIndexTest, ASegmentTooLongForItsCellsIsEveryQuerysCandidate) {
  SegmentIndex index(1e-3, 1e-3);
  const double inf = std::numeric_limits<double>::infinity();
  index.add({0, 0, 0}, {1e6, 0, 0});   // 1e9 cells long
  index.add({0, 0, 0}, {inf, 0, 0});   // not finite
  index.add({5, 5, 5}, {5, 5, 5});
  std::vector<int> c;
  ASSERT_TRUE(index.near({-100, -100, -100}, {-100, -100, -100}, 0, c));
  std::sort(c.begin(), c.end());
  EXPECT_EQ(c, (std::vector<int>{0, 1}));
  EXPECT_THROW(SegmentIndex(-1, 1), std::invalid_argument);
  EXPECT_THROW(SegmentIndex(1, 0), std::invalid_argument);
}

// The smallest separation of each path and its drone, by the scan of every pair in the order
// (segment of this path, other path, its segment), the first pair at the smallest distance.
std::vector<std::pair<double, int>> separations_by_scan(const std::vector<Path>& paths) {
  std::vector<std::pair<double, int>> out;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    std::pair<double, int> best{std::numeric_limits<double>::infinity(), -1};
    for (std::size_t j = 0; j + 1 < paths[i].size(); ++j)
      for (std::size_t o = 0; o < paths.size(); ++o)
        for (std::size_t m = 0; o != i && m + 1 < paths[o].size(); ++m) {
          const double d = segment_segment_distance(paths[i][j], paths[i][j + 1], paths[o][m], paths[o][m + 1]);
          if (d < best.first) best = {d, static_cast<int>(o)};
        }
    out.push_back(best);
  }
  return out;
}

TEST(SegmentIndexTest, TheCertificatesSeparationsAreThoseOfEveryPair) {
  Rng rng(13);
  for (int trial = 0; trial < 8; ++trial) {
    // Lanes 30 m apart (separated flows), random polylines (or short legs in a thin layer, where
    // the nearest path is many cells away), coincident paths, an isolated drone far from the
    // rest, and a path of one waypoint.
    std::vector<Path> paths;
    for (int k = 0; k < 200; ++k) paths.push_back({{0, 30.0 * k, 50}, {1800, 30.0 * k, 50}});
    for (int k = 0; k < 60; ++k) {
      Path p{random_point(rng, 6000)};
      for (int w = 0; w < 1 + k % 5; ++w) p.push_back(random_point(rng, 6000));
      paths.push_back(p);
    }
    if (trial % 2) {
      paths.clear();
      for (int k = 0; k < 400; ++k) {
        const Vec3 a{rng.uniform(50, 1950), rng.uniform(50, 1950), rng.uniform(50, 52)};
        paths.push_back({a, a + Vec3{rng.uniform(-40, 40), rng.uniform(-40, 40), 0}});
      }
    }
    paths.push_back(paths[3]);
    paths.push_back(paths[210]);
    paths.push_back({{19000, 19000, 100}, {19500, 19000, 100}});
    paths.push_back({{900, 900, 60}});
    const std::vector<Path> drones(paths.begin(), paths.end() - 1);  // a drone needs a leg
    const Scene s = testing::box_scene({-1, -1, 0}, {20000, 20000, 1000}, drones, {}, 20);
    const auto f = check_feasibility(s, paths);
    const auto expected = separations_by_scan(paths);
    for (std::size_t i = 0; i < paths.size(); ++i) {
      EXPECT_EQ(f[i].min_separation, expected[i].first) << "drone " << i;
      EXPECT_EQ(f[i].separation_drone, expected[i].second) << "drone " << i;
    }
  }
}

TEST(SegmentIndexTest, TheFreeSpacesFirstBlockerIsThatOfAScanInOrder) {
  Rng rng(14);
  std::vector<Path> prior;
  for (int k = 0; k < 150; ++k) {
    Path p{random_point(rng, 3000)};
    for (int w = 0; w < 1 + k % 3; ++w) p.push_back(random_point(rng, 3000));
    prior.push_back(p);
  }
  for (int k = 0; k < 50; ++k) prior.push_back({{0, 30.0 * k, 100}, {3000, 30.0 * k, 100}});
  std::vector<Path> drones = prior;
  // Spheres of 2 to 60 m, some on the ground, one of them a repeat.
  std::vector<Obstacle> obstacles;
  for (int k = 0; k < 80; ++k) obstacles.push_back({random_point(rng, 3000), rng.uniform(2, 60)});
  obstacles.push_back(obstacles[5]);
  const Scene s = testing::box_scene({0, 0, 0}, {3000, 3000, 400}, drones, obstacles, 20);
  FreeSpace free(s, prior);
  const auto& segs = free.prior_segments();
  ASSERT_GT(segs.size(), 300u);
  int blocked = 0, by_obstacle = 0;
  for (int q = 0; q < 2000; ++q) {
    // Queries inside the space, above the ground margin: obstacles (first, in order) and prior
    // segments (then, in order) block them.
    Vec3 a = random_point(rng, 3000), b = a + Vec3{rng.uniform(-300, 300), rng.uniform(-300, 300), 0};
    a.z = b.z = rng.uniform(20, 300);
    for (int k = 0; k < 2; ++k) b[k] = std::clamp(b[k], 1.0, 2999.0);
    Blocker expected;
    for (std::size_t i = 0; i < free.spheres().size() && expected.index < 0; ++i)
      if (point_segment_distance(free.spheres()[i].center, a, b) < free.spheres()[i].radius)
        expected = {Blocker::Kind::kObstacle, static_cast<int>(i)};
    for (std::size_t i = 0; i < segs.size() && expected.index < 0; ++i)
      if (segment_segment_distance(a, b, segs[i].first, segs[i].second) < free.separation())
        expected = {Blocker::Kind::kPrior, static_cast<int>(i)};
    const Blocker got = free.first_blocker(a, b);
    blocked += expected.index >= 0;
    by_obstacle += expected.kind == Blocker::Kind::kObstacle;
    EXPECT_EQ(got.kind, expected.kind) << q;
    EXPECT_EQ(got.index, expected.index) << q;
  }
  EXPECT_GT(by_obstacle, 40);
  EXPECT_GT(blocked - by_obstacle, 200);
  EXPECT_LT(blocked, 1900);
  // Forgetting the last paths, as priority revision does: the same with the first 100 paths.
  free.keep_priors(segs.size() / 2);
  const std::size_t kept = free.prior_segments().size();
  for (int q = 0; q < 500; ++q) {
    Vec3 a = random_point(rng, 3000), b = random_point(rng, 3000);
    a.z = b.z = 150;
    int expected = -1;
    for (std::size_t i = 0; i < free.spheres().size() && expected < 0; ++i)
      if (point_segment_distance(free.spheres()[i].center, a, b) < free.spheres()[i].radius)
        expected = static_cast<int>(i);
    for (std::size_t i = 0; i < kept && expected < 0; ++i)
      if (segment_segment_distance(a, b, segs[i].first, segs[i].second) < free.separation())
        expected = static_cast<int>(i);
    EXPECT_EQ(free.first_blocker(a, b).index, expected) << q;
  }
}

}  // namespace
}  // namespace swarmsim
