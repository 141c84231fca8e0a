// paths.json, the planner's output and the flight's input (docs/formats.md):
// {"scene", "algorithm", "seed": "0x...", "cost_model", "failure_threshold", "evaluations",
//  "certified_drones",
//  "drones": [{"drone": 1, "certified", "waypoints": [[x, y, z], ...],
//              "cost": {"pl", "oc", "mc", "total"}, "evaluations", "paper_fv_below_threshold",
//              "feasibility": {...}, "departure" (optional, s)}]}
// Drones are numbered from 1 in the scene file's order; the seed is a "0x..." string
// (src/common/numbering.h). Files of earlier versions (numeric seed, 0-based "drone", "success"
// for the paper's criterion) read the same: the reader takes the paths from the array's order.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "plan/swarm_planner.h"

namespace swarmsim {

// The JSON text of a plan (deterministic: no wall times).
std::string paths_json(const SwarmPlan& plan, const Scene& scene);

// convergence.csv: drone, iteration, best fitness so far.
std::string convergence_csv(const SwarmPlan& plan);

// What a paths file says beside its paths (for the flight's record of what it flew).
// Largest departure a schedule may give a drone (s).
constexpr double kMaxDeparture = 1e7;

struct PathsFileInfo {
  std::string algorithm;         // "algorithm", empty when absent.
  // Each drone's "departure" (s after the flight's start, in [0, kMaxDeparture]; 0 when absent): its
  // reference waits at the start until then (docs/formats.md, the schedule).
  std::vector<double> departures;
  // The schedule's "cruise_speed" (m/s), the one it was made for; 0 when the file has none.
  double schedule_speed = 0;
  bool has_seed = false;         // "seed" present: a "0x..." or decimal string, or (earlier
  std::uint64_t seed = 0;        // files) a non-negative integer.
};

// Empty when a schedule made at `speed` (m/s) runs at the scene's flight.cruise_speed (equal
// within 1e-9 of it), else the rule it breaks, naming both speeds (and the scene's own when
// apply_schedule_speed lowered it), for an InputError on "schedule.cruise_speed".
std::string schedule_speed_rule(const Scene& scene, double speed);

// Reads paths.json and checks it against the scene: one path per drone, each at least two
// waypoints, finite, inside the bounds, starting at its drone's start and ending at its goal
// (within 1e-6 m). Throws InputError naming the file and the field.
// A "seed" that is neither is refused. `info`, when given, receives the algorithm and seed.
std::vector<Path> read_paths(const std::string& file, const Scene& scene,
                             PathsFileInfo* info = nullptr);

// The same from JSON text; `source` names it in errors.
std::vector<Path> parse_paths(const std::string& text, const std::string& source,
                              const Scene& scene, PathsFileInfo* info = nullptr);

}  // namespace swarmsim
