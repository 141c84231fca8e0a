// The MuJoCo scene of a swarmsim scene: ground plane, flying-space edges, obstacles as static
// collidable spheres, one quadrotor (models/quadrotor.xml) per drone at its start, and visual-only
// markers for the goals and planned waypoints. Names: see src/fly/flight.h.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "common/numbering.h"
#include "plan/cost.h"
#include "scene/scene.h"

namespace swarmsim {

// Air at 20 C, 1 atm: density (kg/m^3) and dynamic viscosity (Pa s).
constexpr double kAirDensity = 1.204;
constexpr double kAirViscosity = 1.81e-5;

// Collision bits: drones collide with drones (bit 0 of both) and with the world's obstacles and
// ground (contype 0, conaffinity 1); obstacles and ground never test against each other.
constexpr int kDroneContype = 1, kDroneConaffinity = 1;
constexpr int kWorldContype = 0, kWorldConaffinity = 1;

// Which MJCF of a scene.
enum class MjcfKind {
  // scene.xml: every marker, four thrust motors per drone on its rotor sites, MuJoCo's
  // ellipsoid drag (air density and viscosity in <option>): flyable in mujoco-simulate.
  kSceneFile,
  // The model flown: no waypoint, leg or bounds sites (massless: the physics is the same, and
  // MuJoCo computes every site's pose at every step), no actuators, no drone rotor sites and no
  // drag geom (models/quadrotor.xml's "drone rotors and drag" block), no MuJoCo fluid: swarmsim
  // applies each drone's rotor and drag wrench to its free joint (qfrc_applied), O(1) a drone,
  // where MuJoCo 2.2.2's site actuators and fluid forces cost O(nv) each (docs/flight.md).
  kFlown,
  // As kFlown but with the motors and MuJoCo's drag of kSceneFile: the per-rotor model, kept to
  // check the wrench model against.
  kFlownActuated,
};

// Names in the generated MJCF (the list is in src/fly/flight.h), numbered as every output numbers
// them (src/common/numbering.h): drone index 0 is "drone1", obstacle index 0 "obstacle1".
inline std::string drone_name(std::size_t drone) { return "drone" + std::to_string(number_of(drone)); }
inline std::string obstacle_name(std::size_t obstacle) {
  return "obstacle" + std::to_string(number_of(obstacle));
}
inline std::string goal_name(std::size_t drone) { return "goal" + std::to_string(number_of(drone)); }

// MJCF text of the scene, with `paths` (one per drone) drawn as markers. Timestep and drag
// from scene.flight.
std::string scene_mjcf(const Scene& scene, const std::vector<Path>& paths,
                       MjcfKind kind = MjcfKind::kSceneFile);

// The model flown (MjcfKind::kFlown) of a part of the swarm: the drones listed (indices into
// scene.drones, each named as in the whole scene's model), the ground and every obstacle, and no
// marker. A large swarm is flown as several such parts stepped side by side (src/fly/flight.h).
std::string flight_part_mjcf(const Scene& scene, const std::vector<int>& drones);

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Compiles MJCF text in memory (a virtual file named `name`). Throws std::runtime_error with
// MuJoCo's message when it does not compile.
ModelPtr compile_mjcf(const std::string& xml, const std::string& name = "scene.xml");

}  // namespace swarmsim
