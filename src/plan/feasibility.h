// Geometric checks the paper's waypoint-only cost does not make: segments against obstacle
// spheres, the ground, the flying space and the other drones' segments, with margins for what
// the flight will fly (the corridor and the drone's radius). Used for "certified" success by
// plan, bench and fly (docs/flight.md).
#pragma once

#include <string>
#include <vector>

#include "common/vec3.h"
#include "plan/cost.h"
#include "scene/scene.h"

namespace swarmsim {

// Shortest distance between segments [p0, p1] and [q0, q1] (m). Closed form of Ericson,
// Real-Time Collision Detection (2005), section 5.1.9.
double segment_segment_distance(Vec3 p0, Vec3 p1, Vec3 q0, Vec3 q1);

// Bounding radius of a drone's hull in models/quadrotor.xml (m): the box of half-sizes
// 0.27 x 0.31 x 0.04 m, sqrt(0.27^2 + 0.31^2 + 0.04^2) (tests/mjcf_test.cpp checks it against
// the compiled model).
constexpr double kDroneHullRadius = 0.4130375285612677;

// The certificate's rules (docs/flight.md). A drone flying within the corridor of a certified
// path stays clear of every obstacle, the ground and every other certified path.
struct CertificateRules {
  double drone_radius = 0;     // max(planner.drone_radius, kDroneHullRadius) (m).
  double corridor = 0;         // flight.corridor (m).
  double clearance_margin = 0; // planner.clearance_margin (m).
  double obstacle_margin = 0;  // Every segment at least this from every obstacle surface (m):
                               // corridor + drone radius + clearance margin.
  double ground_margin = 0;    // Every segment at least this above the ground z = lower.z (m):
                               // corridor + drone radius.
  double separation = 0;       // Segments of two paths at least this apart (m):
                               // max(planner.safety_distance, 2 (corridor + drone radius));
                               // 0 under deconfliction "time" (the schedule's rule instead).
  // And every waypoint inside the flying space (so every segment is: the box is convex).
};

CertificateRules certificate_rules(const Scene& scene);

struct DroneFeasibility {
  double min_clearance = 0;   // Smallest distance from a segment to an obstacle surface (m);
                              // negative when a segment enters the sphere.
  int clearance_obstacle = -1;  // Index of that obstacle, -1 without obstacles.
  int obstacle_crossings = 0;  // Segments that come within the obstacle margin of an obstacle.
  double min_ground_clearance = 0;  // Lowest waypoint above the ground z = lower.z (m).
  int ground_crossings = 0;    // Segments that come within the ground margin of the ground.
  int outside_space = 0;       // Waypoints outside the flying space.
  double min_separation = 0;   // Smallest segment-to-segment distance to another path (m).
  int separation_drone = -1;    // Index of that drone, -1 when alone.
  bool certified = false;      // Every rule of certificate_rules met.
  std::string why;             // The first rule broken, empty when certified (obstacles and
                               // drones named by their numbers, from 1: "obstacle 3").
};

// For each drone, under certificate_rules(scene): clearance of its segments to every obstacle,
// to the ground, the flying space, and separation to every other drone's path (all of them,
// planned before or after).
std::vector<DroneFeasibility> check_feasibility(const Scene& scene, const std::vector<Path>& paths);

}  // namespace swarmsim
