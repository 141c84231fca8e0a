// Distances a flight reports, from positions alone (m).
#pragma once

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
// moves a little between calls: drones sorted along the axis of largest spread (insertion sort
// from the last call's order), each scanning outwards until the gap along that axis alone
// exceeds the nearest distance found. (All pairs would be O(n^2) a step.)
class NearestDrones {
 public:
  // distance[i] (m, +inf when alone) and drone[i] (-1 when alone) for positions p.
  void update(const std::vector<Vec3>& p);
  const std::vector<double>& distance() const { return distance_; }
  const std::vector<int>& drone() const { return drone_; }

 private:
  std::vector<int> order_;
  std::vector<double> key_;
  std::vector<double> distance_;
  std::vector<int> drone_;
  int axis_ = -1;
};

}  // namespace swarmsim
