// The state of one flight (fly(), src/fly/flight.h), in named parts. A flight is a pipeline of
// stages run on (const FlightInput&, FlightState&), each saying in its opening line which parts
// it reads and writes:
//   set-up (src/fly/flight_setup.h)   input checks, physics, drones, clock, disturbance, summary
//   the loop (src/fly/flight_loop.h)  control (src/fly/flight_control.h), mj_step, the state
//                                     check, the monitor (src/fly/flight_monitor.h), contacts and
//                                     crashes (src/fly/flight_contacts.h)
//   the verdict (src/fly/flight_verdict.h)
// Drones are indices from 0 here; every text numbers them from 1 (src/common/numbering.h).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>
#include <mujoco/mujoco.h>

#include "common/vec3.h"
#include "fly/disturbance.h"
#include "fly/external_step.h"
#include "fly/flight.h"
#include "fly/fluid_drag.h"
#include "fly/metrics.h"
#include "fly/step_pool.h"
#include "plan/reference.h"
#include "plan/schedule.h"
#include "fly/tracker.h"
#include "model/mjcf.h"

namespace swarmsim {

// What the flight is given, read only from start to end.
struct FlightInput {
  const Scene& scene;
  const FlightSettings& settings;  // scene.flight
  const std::vector<Path>& paths;  // One polyline a drone, start to goal (m).
  const FlightOptions& options;
  int drones = 0;                  // Number of drones, scene.drones.size().
};

// What a geom is: a drone's hull, an obstacle, the ground, or nothing that collides.
struct GeomRole {
  enum Kind { kOther, kDrone, kObstacle, kGround } kind = kOther;
  int index = -1;  // Drone or obstacle index.
};

// One MuJoCo model flown and its data: the whole swarm's, or one part of it (fly/flight_parts.h).
// The flight writes into its model: collision detection is switched on and off per step (the
// monitor's guard), scattered masses are written into it, and crashed hulls are taken out of it.
struct PhysicsPart {
  ModelPtr model;
  DataPtr data;
  std::vector<int> drones;      // Its drones (indices into the scene's), in its body order.
  std::vector<GeomRole> roles;  // By its geom id.
  std::string warning_text;     // MuJoCo's text of the last warning its steps raised, if any.
  bool qpos_finite = false;     // Every qpos finite after its last step (false: not known).
};

// The MuJoCo models flown and their data (model/data split: the stages take them from here).
// A large swarm is flown in parts, each with some of the drones and the whole scene's ground and
// obstacles, stepped side by side; drones of two parts never come within touching distance of
// each other while the parts last (fly/flight_parts.h).
struct FlightPhysics {
  std::vector<PhysicsPart> parts;  // One (the whole swarm), or the swarm's parts.
  std::vector<int> part_of;        // Each drone's part.
  // While the swarm flies in parts: the whole swarm's model and a state of it, for frames (every
  // drone's state copied in) and for the merge; null until first needed.
  ModelPtr whole_model;
  DataPtr whole_data;
  std::vector<std::array<int, 2>> whole_address;  // Each drone's free joint in it: qpos, qvel.
  double dt = 0;         // Physics step, also the control interval (s).
  double gravity = 0;    // Magnitude of gravity (m/s^2).
  mjModel* model_of(int drone) const { return parts[part_of[drone]].model.get(); }
  mjData* data_of(int drone) const { return parts[part_of[drone]].data.get(); }
  double time() const { return parts[0].data->time; }  // Simulated time (s), every part's.
};

// Every drone's airframe, tracker and reference, by drone index.
struct FlightDrones {
  std::vector<Airframe> airframes;
  std::vector<TrackerGains> gains;
  std::vector<Reference> references;
  // Under deconfliction "time": each drone's scheduled position, its reference on the clock
  // (pace 1, not governed); empty otherwise.
  std::vector<Reference> schedules;
  // schedule_shared[i] (under "time"): drone i's reference has so far moved exactly as its
  // schedule would (at pace 1 every step, so by the same steps, bit for bit), and schedules[i] is
  // not stepped: the reference's state is the schedule's. The first step at another pace sets
  // schedules[i] from the reference, and from then on both are stepped (fly/flight_loop.cpp).
  std::vector<char> schedule_shared;
  const ReferenceState& schedule_state(int i) const {
    return schedule_shared[i] ? references[i].state() : schedules[i].state();
  }
  std::vector<TrackerState> tracker_states;
  std::vector<double> pace;   // Reference time per simulated time: the governor, in [0, 1], and
                              // on a schedule its catch-up, up to 1.1 (fly/flight_control.cpp).
  double radius = 0;          // Bounding radius of a hull (m): clearances are measured from it.
};

// How long the flight may run and how often it writes a row, and how it ran.
struct FlightClock {
  double max_time = 0;        // Time limit (s).
  long long max_steps = 0;    // The same in steps.
  long long log_every = 1;    // Steps between flight.csv rows.
  long long steps = 0;        // Steps taken.
  double wall_seconds = 0;    // Wall time of the stepping loop (s).
  bool stopped = false;       // Stopped early by an error (result.error).
};

// The scene's disturbances, drawn from the flight's seed, and the drag applied to each drone.
struct FlightDisturbance {
  std::uint64_t seed = 0;
  std::unique_ptr<Disturbances> model;
  EllipsoidFluid shared_drag;   // Of every drone in steady, constant air.
  bool per_drone_drag = false;  // Varying wind or air from altitude: each drone its own drag.
  std::vector<EllipsoidFluid> drags;             // Each drone's, when per_drone_drag.
  std::vector<Eigen::Vector3d> specific_force;   // Of the last step (m/s^2, world).
};

// Running statistics of one drone, beyond what DroneSummary holds.
struct DroneTally {
  double sum_tracking2 = 0, sum_cross2 = 0;  // Sums of squared errors (m^2).
  long long samples = 0;
  double closest_goal = kInfinity;  // (m)
  double min_cos_tilt = 2;          // Cosine of the largest tilt so far.
  Vec3 last;                        // Position of the last sample (m).
};

// The monitor's state: what it keeps between measurements.
struct MonitorState {
  double cos_tilt_limit = -1;      // Cosine of the verdict's tilt limit.
  std::vector<DroneTally> tally;
  std::vector<Vec3> positions;     // Every drone's position at the last measurement (m).
  NearestDrones nearest;
  bool contact_possible = true;    // Some hull may touch something in the coming step.
  double guard = 0;                // The last measurement's contact guard (m).
  std::vector<char> touch;         // Per drone, in the last measurement: its hull may touch.
  std::vector<char> near_drone;    // ... it may touch another drone's.
  std::vector<LogRow> rows;        // Per drone, the last measurement's flight.csv row.
};

// The contact and crash tracker's state.
struct ContactState {
  std::vector<int> hull_geom;    // Each drone's hull geom id in its part's model.
  // Pairs in contact: (part, geom, geom) with the smaller geom id first.
  std::set<std::array<int, 3>> touching, touching_now;
  std::vector<double> contact_since;  // Start of a drone's unbroken ground or obstacle contact
                                      // (s), or -1.
  std::vector<int> contact_steps;     // Its length in steps.
  std::vector<bool> frozen;           // Crashed and frozen.
  std::vector<std::array<double, 7>> frozen_qpos;  // Where it froze (qpos of its free joint).
  // Some drone has touched the ground or an obstacle (record_contacts): until then no drone can
  // have crashed or be in a contact episode, and update_crashes has nothing to do.
  bool touched_ground_or_obstacle = false;
};

// Everything a flight changes, stage by stage; result is what fly() returns.
// The step handed to FlightOptions::external_control, reused from step to step.
struct ExternalControlState {
  ExternalControlStep step;
  std::vector<Vec3> winds;  // The wind at each drone in this step (m/s).
};

struct FlightState {
  FlightPhysics physics;
  std::unique_ptr<StepPool> pool;  // options.threads > 1: the threads sharing a step's drones.
  // Under deconfliction "time": the 4-D certificate of the paths and departures flown, computed
  // once by set_time_limit (its arrivals give the time limit) and used by set_up_summary.
  std::optional<ScheduleReport> schedule;
  FlightDrones drones;
  FlightClock clock;
  FlightDisturbance disturbance;
  MonitorState monitor;
  ContactState contacts;
  FlightResult result;
  ExternalControlState external;
};

// part(begin, end) over the drones [0, n), on the step pool's threads when there is one. part
// must touch only the state of its own drones.
template <class Part>
void for_drone_parts(FlightState& s, int n, const Part& part) {
  if (s.pool) s.pool->run(n, part);
  else part(0, n);
}

// Drone airframe's position and velocity in d (m, m/s; world frame).
inline Vec3 drone_position(const mjData* d, const Airframe& a) {
  const double* q = d->qpos + a.qpos;
  return {q[0], q[1], q[2]};
}
inline Vec3 drone_velocity(const mjData* d, const Airframe& a) {
  const double* v = d->qvel + a.qvel;
  return {v[0], v[1], v[2]};
}

// Cosine of the drone's tilt, the angle of its body z axis from the vertical.
inline double cos_tilt(const mjData* d, const Airframe& a) {
  const double* q = d->qpos + a.qpos + 3;  // (w, x, y, z)
  return 1 - 2 * (q[1] * q[1] + q[2] * q[2]) / (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
}

}  // namespace swarmsim
