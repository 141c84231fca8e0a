// Distances a flight reports, from positions alone (m).
#pragma once

#include <functional>
#include <limits>
#include <vector>

#include "common/vec3.h"
#include "plan/cost.h"
#include "scene/scene.h"

namespace swarmsim {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Distance from p to the polyline (a single point when it has one).
double polyline_distance(Vec3 p, const Path& polyline);

// polyline_distance, the same number, and in *arc the arc length (m) from the polyline's start
// to its point nearest p (the first such point).
double polyline_distance(Vec3 p, const Path& polyline, double* arc);

// Gap between a drone's bounding sphere (centre p, radius drone_radius) and the nearest obstacle
// surface: |p - c| - R - drone_radius, negative when they overlap; +inf without obstacles.
// `nearest` receives that obstacle's index (-1 without obstacles).
double obstacle_clearance(Vec3 p, double drone_radius, const std::vector<Obstacle>& obstacles,
                          int* nearest);

// The nearest other drone of every drone, exactly, at a cost near O(n) a call for a swarm that
// moves a little between calls (a Verlet list). At a rebuild, with every drone at its anchor
// position a_i, drone i lists the drones within D_i + 4 s of it (D_i its nearest distance then,
// s the skin, found with a k-d tree); until some drone has moved more than s from its anchor,
// the nearest drone is the closest listed one. Exact: a drone j not listed has
// |p_i - p_j| >= |a_i - a_j| - 2 s > D_i + 2 s >= |p_i - p_k| for i's nearest k at the rebuild,
// which is listed. Ties go to the lowest index. (All pairs would be O(n^2) a call, and a sweep
// along one axis is O(n^2) too when the swarm lies across it, as flows crossing at one level do.)
class NearestDrones {
 public:
  explicit NearestDrones(double skin = 2.0) : skin_(skin) {}
  // distance[i] (m, +inf when alone) and drone[i] (-1 when alone) for positions p.
  void update(const std::vector<Vec3>& p);
  // The same, with the drones' lists, when they are made again, worked out over ranges of
  // drones by for_range(n, part), which must call part(begin, end) over ranges covering [0, n)
  // once each (side by side, as the flight's step pool does: each drone's list is its own).
  using ForRange = std::function<void(int n, const std::function<void(int begin, int end)>& part)>;
  void update(const std::vector<Vec3>& p, const ForRange& for_range);
  const std::vector<double>& distance() const { return distance_; }
  const std::vector<int>& drone() const { return drone_; }
  long long rebuilds() const { return rebuilds_; }  // Lists made so far.

 private:
  void rebuild(const std::vector<Vec3>& p, const ForRange& for_range);
  double skin_;
  std::vector<Vec3> anchor_;
  std::vector<std::vector<int>> lists_;  // Drone i's list, by index.
  std::vector<double> distance_;
  std::vector<int> drone_;
  long long rebuilds_ = 0;
};

}  // namespace swarmsim
