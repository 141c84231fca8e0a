// What a flight records: one row per drone per logged instant (flight.csv) and a summary per
// drone with the physical contacts and a verdict (summary.json). Drone and obstacle fields here
// are 0-based indices; the texts written number them from 1 (src/common/numbering.h,
// docs/formats.md).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "common/vec3.h"
#include "plan/feasibility.h"

namespace swarmsim {

struct LogRow {
  double time = 0;          // Simulated time (s).
  int drone = 0;            // Drone index (0-based; flight.csv writes its number, index + 1).
  Vec3 position;            // Airframe centre of mass (m).
  Vec3 velocity;            // Its velocity (m/s).
  Vec3 reference;           // Tracker reference position (m).
  double tracking_error = 0;  // |position - reference| (m).
  double cross_track = 0;     // Distance to the planned polyline (m).
  double clearance = 0;       // Distance to the nearest obstacle surface, < 0 inside (m).
  double separation = 0;      // Distance to the nearest other drone, +inf when alone (m).
  int nearest_drone = -1;     // That drone's index, -1 when alone.
  double ground_clearance = 0;  // Height above the ground less the drone radius (m).
  double tilt_deg = 0;          // Angle of the body z axis from vertical (degrees).
  Vec3 wind;                    // Wind at the drone: mean + turbulence + gusts (m/s, world).
  double estimate_error = 0;    // |position - the tracker's estimate of it| (m), 0 with ideal
                                // sensors.
  bool waiting = false;         // Its departure not yet come: the drone waits at its start.
  double schedule_slip = NAN;   // Under deconfliction "time": its distance from its scheduled
                                // position (m); NaN (flight.csv: empty) otherwise.
};

using FlightLog = std::vector<LogRow>;

// Physical contacts MuJoCo reported, counted once per pair and contact episode (a pair touching
// over consecutive steps counts once).
struct ContactCounts {
  int drone_obstacle = 0;
  int drone_drone = 0;
  int drone_ground = 0;
};

struct ContactEvent {
  double time = 0;       // First step of the episode (s).
  int drone = 0;         // Drone index.
  std::string other;     // The other geom's MJCF name: "obstacle<k>", "drone<n>" (numbers, from
                         // 1) or "ground".
};

struct DroneSummary {
  bool reached_goal = false;   // Within goal_tolerance of the goal once its reference had come
                               // there, and still at the end of the flight.
  double departure = 0;        // Its scheduled departure (s): it waited at its start until then.
  double arrival_time = -1;    // First time within goal_tolerance (s), -1 if never.
  double closest_goal_distance = 0;  // Closest approach to the goal (m).
  double final_goal_distance = 0;    // Distance to the goal at the end of the flight (m).
  double flown_length = 0;     // Length of the flown trajectory (m).
  double planned_length = 0;   // Length of the planned polyline (m).
  double max_tracking = 0, rms_tracking = 0;        // Tracking error (m).
  double max_cross_track = 0, rms_cross_track = 0;  // Cross-track error (m).
  double min_clearance = 0;    // Minimum obstacle clearance (m); +inf without obstacles.
  double min_clearance_time = 0;
  Vec3 min_clearance_position;
  int min_clearance_obstacle = -1;  // Its index, -1 without obstacles.
  double min_separation = 0;   // Minimum distance to another drone (m); +inf when alone.
  double min_separation_time = 0;
  int min_separation_drone = -1;    // Its index, -1 when alone.
  ContactCounts contacts;      // Contacts this drone took part in.
  // First contact time with each kind (s), -1 if none.
  double first_obstacle_contact = -1, first_ground_contact = -1, first_drone_contact = -1;
  int first_contact_obstacle = -1;  // Index of the obstacle of the first obstacle contact, or -1.
  int first_contact_drone = -1;     // Index of the drone of the first drone contact, or -1.
  double min_ground_clearance = 0;  // Minimum height above the ground less the drone radius (m).
  double min_ground_clearance_time = 0;
  double max_tilt_deg = 0;          // Largest tilt of the body z axis from vertical (degrees).
  double max_tilt_time = 0;
  double corridor_exit_time = -1;   // First time farther than the corridor from the plan (s).
  double corridor_exit_distance = 0;  // Cross-track error then (m).
  double flip_time = -1;            // First time tilted beyond the tilt limit (s).
  double crash_time = -1;           // When it was frozen as crashed (in contact with the ground
                                    // or an obstacle for 1 s on end, or upside down after such a
                                    // contact), -1 if never (s).
  double space_exit_time = -1;      // First time outside the flying space (s).
  Vec3 space_exit_position;
  // Under deconfliction "time": the largest distance from its scheduled position (m), when, and
  // the first time beyond the schedule's allowance (s, -1 if never).
  double max_schedule_slip = 0, max_schedule_slip_time = 0, schedule_loss_time = -1;
  // The plan's certificate (plan/feasibility.h) of the path flown.
  bool certified = false;
  std::string uncertified_because;  // The first rule it breaks, empty when certified.
  // The verdict's rules this drone broke, as codes: obstacle_contact, ground_contact,
  // drone_contact, clearance, ground_clearance, tilt, corridor, space, separation, not_arrived.
  std::vector<std::string> failures;
  // Largest cross-track error (m) in each of FlightOptions::profile_bins equal parts of the
  // planned path's length, by the nearest point of the path; empty unless asked for.
  std::vector<double> cross_track_profile;
};

// The rules the verdict applies (docs/flight.md).
struct VerdictLimits {
  double corridor = 0;        // Largest cross-track error (m).
  // Under deconfliction "time" (scheduled): the largest distance from the scheduled position,
  // and the least distance between two drones, the schedule's separation less two allowances (m).
  bool scheduled = false;
  double schedule_allowance = 0, schedule_separation = 0;
  double tilt_limit_deg = 0;  // Largest tilt (degrees).
  Vec3 space_lower, space_upper;  // The flying space, widened by the corridor (m).
};


// Where the paths flown came from (summary.json "plan"), as the paths file says.
struct PlanSource {
  std::string paths_file;       // The paths.json flown; empty when planned by this command.
  std::string algorithm;        // Its "algorithm", empty when unknown.
  bool has_seed = false;        // It names the seed that planned it.
  std::uint64_t seed = 0;       // That seed.
};

struct FlightSummary {
  std::string scene;
  PlanSource plan;
  double goal_tolerance = 0;     // (m)
  double timestep = 0;           // Physics step (s).
  double control_interval = 0;   // Tracker update interval (s).
  double sim_time = 0;           // Simulated time flown (s).
  double wall_seconds = 0;       // Wall time of the stepping loop (s).
  bool drag = true;
  double drone_radius = 0;       // Bounding radius of a drone's hull (m): clearance is from it.
  std::string force_model;       // "wrench" (rotor and drag wrench by swarmsim) or "actuators".
  bool disturbed = false;        // The scene's [disturbance] has anything on.
  std::uint64_t disturbance_seed = 0;  // The seed its random parts were drawn from.
  std::string disturbance;       // One line naming what was on ("none" when nothing).
  VerdictLimits limits;
  CertificateRules certificate;  // The rules the paths flown were certified by.
  bool all_certified = false;    // Every path flown is certified.
  std::vector<DroneSummary> drones;
  ContactCounts contacts;        // Whole swarm (a drone-drone contact counted once).
  std::vector<ContactEvent> contact_events;  // The first few (at most 100).
  bool pass = false;
  std::vector<std::string> reasons;  // Why it failed (empty when pass).
  std::string error;                 // Non-empty when the flight stopped early.
  // Why the flight ended: "settled" (every drone at rest at its goal), "every drone not at its
  // goal lies on the ground", "time limit", or "stopped (error)".
  std::string ended;
};

// flight.csv text: a header and one line per row.
std::string flight_csv(const FlightLog& log);

// The log's fields in flight.csv's order without "drone" (time first): the columns of the binary
// log and of the Python module's Flight.log.
constexpr int kLogFields = 23;
const std::vector<std::string>& log_fields();
// A row's values in that order; nearest_drone is the drone's number (from 1), NaN when alone.
std::array<double, kLogFields> log_values(const LogRow& row);

// flight.bin (docs/formats.md, "flight.bin"): the log of a flight of `drones` drones, whose rows
// come instant by instant with every drone in order (as a flight writes them), in a compact
// binary form for large swarms: a header naming the fields, then per instant the time (float64)
// and every drone's other fields (float32), little-endian: about half of flight.csv's size.
std::string flight_bin(const FlightLog& log, int drones);

// summary.json text.
std::string summary_json(const FlightSummary& summary);

// The few lines the terminal prints: a table of the drones (of a large swarm, the first 25 and
// up to 25 more that are uncertified or not at their goal, then how many were left out) and the
// verdict's reasons (the first 40, then how many more); summary.json has them all.
std::string summary_text(const FlightSummary& summary);

}  // namespace swarmsim
