// The physics-in-the-loop flight: every drone of a scene flown at once in one mjData, each by its
// own cascade tracker (src/fly/tracker.h) along its planned polyline.
//
// CONTRACT with the recorder (src/record/) and anything else that watches a flight:
// - fly() builds the MJCF of the scene (src/model/mjcf.h), loads it, and steps it until every
//   drone has arrived and settled, or the time limit. It runs the same with or without on_frame.
// - When options.frame_interval > 0 and options.on_frame is set, on_frame(m, d, t) is called at
//   t = 0 and then every frame_interval of simulated time (s), after the step that reaches it,
//   and once more at the final state. m and d are only valid during the call; do not step d.
// - Names in the generated model, numbered from 1 as every output numbers drones and obstacles
//   (src/common/numbering.h; drone_name, obstacle_name, goal_name in src/model/mjcf.h): drone
//   n is the scene file's n-th [[drone]] (C++ index n - 1), obstacle k its k-th [[obstacle]]:
//     body "drone<n>"        drone n's airframe (free joint "drone<n>_joint")
//     geom "drone<n>_hull"   its one collision geom (a box covering the rotor discs)
//     geom "obstacle<k>"     obstacle k, a static sphere in the world body
//     geom "ground"          the ground plane z = scene.lower.z
//     site "goal<n>"         drone n's goal marker (visual only)
//   and, in scene.xml only (the model flown, and given to on_frame, leaves them out for speed):
//     site "drone<n>_rotor<r>", r = 0..3 (the template models/quadrotor.xml's own rotor names):
//                            its rotor discs, which the thrust motors "drone<n>_thrust<r>" act
//                            on (the model flown has no actuators: swarmsim applies the rotors'
//                            and the drag's wrench to the free joint, d->qfrc_applied), with the
//                            arm, fuselage and drag parts
//     site "wp<n>_<j>"       waypoint j of drone n's planned path, j = 1 its start (visual only)
//     site "leg<n>_<j>"      planned segment from waypoint j to j + 1 (visual only)
//     site "bounds_edge<e>", e = 1..12: edges of the flying space (visual only)
//   Plan markers and bounds are sites of group 2, drone parts group 1 (both shown by default).
//   Marker sizes are scaled to the scene (docs/flight.md), not physical.
// - Positions are in metres in the scene's own frame (the MJCF world frame is the scene frame).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "fly/airframe_limits.h"  // check_airframe_can_fly, check_thrust_at_height
#include "fly/disturbance.h"      // describe(DisturbanceSettings)
#include "fly/flight_log.h"
#include "model/mjcf.h"
#include "plan/cost.h"
#include "scene/scene.h"

namespace swarmsim {

struct ExternalControlStep;  // fly/external_control.h

struct FlightOptions {
  double log_interval = 0.1;  // Simulated time between flight.csv rows (s), >= one step.
  double max_time = 0;        // Simulated time limit (s); 0 = from the paths (docs/flight.md).
  // The schedule: each drone's departure (s, finite, >= 0; paths.json's "departure"). A drone's
  // reference holds its start until then, so it hovers there. Empty: every drone at 0.
  std::vector<double> departures;
  double departure(int drone) const { return departures.empty() ? 0.0 : departures[drone]; }
  double frame_interval = 0;  // Simulated seconds between frames, 0 = none.
  // Fly MuJoCo's per-rotor model (four site motors a drone and MuJoCo's ellipsoid drag, the
  // MjcfKind::kFlownActuated model) instead of the O(n) wrench model; for checking one against
  // the other (docs/flight.md).
  bool actuated = false;
  std::function<void(const mjModel*, const mjData*, double sim_time)> on_frame;
  // Called every 2000 steps with the simulated time and the time limit (s), for a progress line.
  std::function<void(double sim_time, double max_time)> on_progress;
  // Seed of the scene's random disturbances (docs/disturbance.md); unset = [disturbance] seed.
  std::optional<std::uint64_t> disturbance_seed;
  bool keep_log = true;   // Fill FlightResult::log (flight.csv); validate needs only the summary.
  bool keep_mjcf = true;  // Fill FlightResult::mjcf (scene.xml).
  int profile_bins = 0;   // > 0: fill DroneSummary::cross_track_profile with this many bins.
  // Run MuJoCo's collision detection only in steps where some drone's bounding sphere comes
  // within a guard distance of an obstacle, the ground or another drone (docs/flight.md): the
  // same numbers, a third less time a step. False: every step (to check the first against).
  bool gate_collisions = true;
  // The model flown, compiled once by compile_flight_model(scene, paths, actuated) for many
  // flights of the same scene and paths (validate); null = fly compiles it. Only read.
  const mjModel* model = nullptr;
  // Threads sharing each step's per-drone work (trackers, references, measurements; MuJoCo's
  // step stays on one): >= 1, the numbers the same for any count. fly --threads chooses it by
  // the swarm's size (default_flight_threads, fly/step_pool.h); validate and campaign run one
  // flight a thread instead.
  int threads = 1;
  // Drones in each part of a swarm flown in parts (fly/flight_parts.h): 0 = kDronesPerPart
  // (125, so from 250 drones on); 1 flies every drone in a model of its own (for tests).
  int drones_per_part = 0;
  // When set and true, the flight stops at the next step with FlightResult::error "cancelled".
  const std::atomic<bool>* cancel = nullptr;
  // Bring your own controller (fly/external_control.h): when set, called at every control step
  // with every drone's state, governed reference and the tracker's rotor thrusts, which it may
  // replace; the flight applies what it leaves in ExternalControlStep::rotors. Unset: the
  // tracker flies, as always.
  std::function<void(ExternalControlStep&)> external_control;
};

struct FlightResult {
  std::string mjcf;           // The generated MJCF (scene.xml).
  FlightLog log;              // Rows of flight.csv.
  FlightSummary summary;      // summary.json.
  double sim_time = 0;        // Simulated time flown (s).
  long long steps = 0;        // Physics steps taken.
  double wall_seconds = 0;    // Wall time of the stepping loop (s).
  int parts = 1;              // MuJoCo models the swarm was flown in (fly/flight_parts.h) ...
  double merged_time = -1;    // ... and when they merged into one, two drones of two parts near
                              // enough to touch (s); -1: never.
  // Empty when the flight ran to its end; else why it stopped (MuJoCo warning such as bad qacc,
  // or a non-finite drone state), naming the simulated time and the drone. The log and summary
  // then hold the flight up to that instant and the verdict is fail.
  std::string error;
};

// The model fly() flies for `scene` and `paths` (FlightOptions::model).
ModelPtr compile_flight_model(const Scene& scene, const std::vector<Path>& paths, bool actuated);

// Flies `paths` (one per drone, start to goal) in `scene`. Throws InputError for paths that do
// not fit the scene (count, ends); an unstable simulation is reported in FlightResult::error.
FlightResult fly(const Scene& scene, const std::vector<Path>& paths, const FlightOptions& options);

}  // namespace swarmsim
