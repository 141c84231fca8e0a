// Scene generator (swarmsim scene generate): families of scenes for many drones, written as
// ordinary, commented scene files (the format of scenes/paper.toml, read by load_scene).
//
// Families: lanes (parallel lanes, as in the paper), crossing (a +x and a +y flow meeting
// mid-space on two flight levels), converging (starts around a circle, goals packed in one goal
// area), dense (a random obstacle field between starts and goals), urban (a grid of buildings,
// each a column of stacked spheres), hub (a vertiport: pads at the centre, each the start of an
// outbound drone and the goal of an inbound one, the other ends around a circle; separable only
// in time).
//
// Guarantees, checked on the values as written before anything is returned:
//   - every start and goal is inside the space and at least kFaceMargin from its faces;
//   - every start and goal is at least 2 sd from every obstacle surface (sd: the safety distance
//     written into [planner]);
//   - starts pairwise and goals pairwise are more than sd apart;
//   - obstacle surfaces are at least kObstacleGap apart (the spheres of one urban building
//     overlap: they make one column), so a drone can pass between any two.
// Placement is retried with the seeded generator a bounded number of times; when the family
// cannot meet the guarantees for the numbers asked, InputError says which number and why.
// The same options give the same bytes.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/vec3.h"
#include "scene/scene.h"

namespace swarmsim {

// Smallest safety distance written (m): twice the default corridor plus drone radius,
// 2 (5 + 0.5) = 11 m, the certificate's smallest path separation, rounded up.
constexpr double kMinSafetyDistance = 12;
// Starts and goals at least this far inside every face of the space (m).
constexpr double kFaceMargin = kMinSafetyDistance;
// Obstacle surfaces at least this far apart (m): a passage the certificate's obstacle margin
// (corridor + drone radius, 5.5 m, on each side) fits through.
constexpr double kObstacleGap = kMinSafetyDistance;
// Nominal spacing of starts (and of goals) below which a family refuses the swarm (m):
// 1.5 kMinSafetyDistance, so that neighbours have room beside the safety distance.
constexpr double kMinSpacing = 18;

// Supported numbers (the CLI's ranges).
constexpr int kMaxGeneratedDrones = 1000;
constexpr int kMaxGeneratedObstacles = 400;

struct GenerateOptions {
  std::string family = "lanes";  // One of scene_family_names().
  int drones = 10;               // N, in [1, kMaxGeneratedDrones].
  int obstacles = 10;            // M, in [0, kMaxGeneratedObstacles]; spheres (urban: spheres,
                                 // not buildings).
  std::uint64_t seed = 1;        // Seed of the project's Rng.
  std::optional<Vec3> space;     // Size of the flying space X, Y, Z (m), lower corner at the
                                 // origin; absent: kDefaultSpace.
  int levels = 2;                // crossing: its flows on two flight levels, or both on one
                                 // (their paths then cross, to be separated in time).
};

// Default flying space (m): a 1900 m crossing at the default 15 m/s cruise takes about 2 min.
constexpr Vec3 kDefaultSpace{2000, 2000, 400};

// The family names, in the order of the documentation: lanes, crossing, converging, dense, urban,
// hub.
const std::vector<std::string>& scene_family_names();

// The scene file's text. Throws InputError (file "command line", field the option: --family,
// --drones, --obstacles, --space) for options out of range, an unknown family, or numbers the
// family cannot place under the guarantees.
std::string generate_scene_toml(const GenerateOptions& options);

// The canonical command line that makes this scene (without --out, which does not change it).
std::string generate_command(const GenerateOptions& options);

// The margins the generator guarantees, measured on a scene (m); infinity where there is
// nothing to measure (one drone, no obstacles).
struct SceneMargins {
  double start_separation;    // Smallest distance between two starts.
  double goal_separation;     // Smallest distance between two goals.
  double obstacle_clearance;  // Smallest distance from a start or goal to an obstacle surface.
  double face_clearance;      // Smallest distance from a start or goal to a face of the space
                              // (negative outside).
};
SceneMargins scene_margins(const Scene& scene);

}  // namespace swarmsim
