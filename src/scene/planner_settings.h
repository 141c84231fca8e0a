// The planner's settings ([planner] of a scene file, and a campaign's [[planner]] overrides),
// each declared once in a table (scene/planner_settings.cpp): its key, type, the range the reader
// and validate_scene hold it to, and what it is. A new setting is a member here and a row there;
// the reader and the validation take it from the table.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace swarmsim {

// What happens to a coordinate an update moves outside the bounds.
enum class BoundaryHandling {
  kClamp,    // Set it to the violated bound (Mirjalili's SCA code does this).
  kReflect,  // Mirror it back into the box.
};

// How the swarm is kept apart (docs/schedule.md).
enum class Deconfliction {
  kSpace,  // Paths apart everywhere, whenever the drones pass (the certificate's separation).
  kTime,   // Scheduled positions apart at every instant: departures delayed where needed.
};

// Whether the paper's cost is reported for the paths of planners that do not minimise it.
enum class PaperCost {
  kReport,  // F_pl, F_oc, F_mc and F for every drone (F_mc: every pair of waypoints of two drones).
  kSkip,    // F_pl only: F_oc, F_mc and F not computed (NaN; null in paths.json).
};

// Which cost the planner minimises.
enum class CostModel {
  kPaper,    // Eqs 6-11 as printed: obstacle and member terms on waypoints only.
  kSegment,  // Segment-aware variant (docs/feasibility.md).
};

struct PlannerSettings {
  int waypoints = 10;             // D: waypoints per path, start and goal included (>= 3).
  double alpha = 1.0;             // alpha of eqs 8 and 10, in (0, 1].
  double safety_distance = 200;   // sd of eq. 10 (m), > 0.
  int population = 300;           // N (>= 2).
  int iterations = 150;           // T = Max_iteration (>= 1).
  double beta = 2.0;              // beta of eqs 24, 25 (and a of SCA's eq. 19).
  double gamma = 1.0;             // gamma of eq. 24.
  double mu = 4.0;                // Logistic map coefficient of eq. 20, in [3.57, 4].
  double failure_threshold = 1.13;  // FV >= this counts as a failure.
  BoundaryHandling boundary = BoundaryHandling::kClamp;
  CostModel cost = CostModel::kPaper;
  std::uint64_t seed = 1;         // Default seed of a run (the CLI's --seed overrides it).
  double drone_radius = 0.5;      // Drone radius used as margin by the segment cost and the
                                  // feasibility check (m), >= 0.
  double clearance_margin = 0;    // Obstacle clearance asked beyond the corridor and the drone
                                  // radius (m), >= 0: the certificate's obstacle margin grows by
                                  // it, and the segment cost sees each obstacle this much larger.

  // PSO (Table 3): inertia from w_start to w_end linearly, acceleration c1, c2.
  double pso_w_start = 0.8, pso_w_end = 0.4, pso_c1 = 1.47, pso_c2 = 1.47;
  double pso_vmax = 1.0;          // Velocity limit as a fraction of each variable's range.
  // IPSO (Shao et al. 2020): inertia 0.9 -> 0.4, mutation 0.9 -> 0.05, Vmax 0.3 of the range.
  double ipso_w_start = 0.9, ipso_w_end = 0.4, ipso_c1 = 1.47, ipso_c2 = 1.47;
  double ipso_mutation_start = 0.9, ipso_mutation_end = 0.05, ipso_vmax = 0.3;
  // ABC (Karaboga): a source is abandoned once its trial counter exceeds limit; 0 = SN * dim.
  int abc_limit = 0;
  // OMPL RRT* peer (docs/peers.md): time budget per drone (s), by default iSCA's measured
  // planning time per drone on the paper scene.
  double ompl_seconds = 0.022;
  // When > 0, RRT* stops after this many iterations instead of the time budget: the same path on
  // any machine and under any load (campaigns require it).
  int ompl_iterations = 0;
  // The tangent planner's rescue (docs/planners.md): RRT* iterations for a drone its graph
  // finds no free path for; 0 = none.
  int tangent_rescue = 2000;
  // cmaes-shortcut, the recommended planner before tangent (docs/peers.md): its optimiser's
  // population and iterations.
  int recommended_population = 20;
  int recommended_iterations = 150;
  // Separation in space (the paper's) or in space and time (departure delays, docs/schedule.md),
  // and the longest delay the latter may give a drone (s).
  Deconfliction deconfliction = Deconfliction::kSpace;
  double max_delay = 600;
  // How far a drone may be from its scheduled position (m): the 4-D certificate's margin and the
  // verdict's limit. 0 = half the corridor (the tracker's cross-track bound); larger values also
  // cover along-track lag, which the corridor does not bound (docs/schedule.md).
  double schedule_allowance = 0;
  // Under "time" in turbulence: the headwind, in sigma_u of the turbulence beyond the mean
  // wind, a drone keeps in hand at its scheduled speed; the cruise speed is lowered until the
  // airframe has it (and in a mean wind until the airframe rule holds at the airspeed of a
  // headwind; docs/schedule.md). 0 = the cruise speed as given, whatever the air.
  double schedule_headroom = 6;
  // The paper's cost of the paths of tangent and ompl-rrtstar, which do not minimise it
  // (docs/planners.md): its F_mc sums over every pair of drones and F_oc over every drone and
  // obstacle, O(n^2), most of a 1000-drone plan's time; "skip" reports F_pl alone. Planners
  // that minimise F report it either way.
  PaperCost paper_cost = PaperCost::kReport;
};

// A range of values: [lo, hi], either end open or unbounded.
struct SettingRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
};

// One [planner] setting.
struct PlannerSetting {
  enum class Type {
    kInteger,   // int member; refused at reading outside `read` ("must be in [lo, hi], got v").
    kNumber,    // double member: a finite number.
    kSeed,      // the seed: an integer >= 0.
    kBoundary,  // "clamp" | "reflect".
    kCost,      // "paper" | "segment".
    kDeconfliction,  // "space" | "time".
    kPaperCost,      // "report" | "skip".
  };
  const char* key;
  Type type;
  int PlannerSettings::*integer = nullptr;   // kInteger: the member.
  double PlannerSettings::*number = nullptr;  // kNumber: the member.
  SettingRange read;   // kInteger: the range the reader holds it to.
  SettingRange valid;  // The range validate_scene holds it to (unbounded: no rule),
  const char* rule;    // and its message when outside ("must be > 0").
  const char* doc;     // What it is, with its unit.
};

// Every setting, in the order the reader reads them (the first bad one is the one reported).
const std::vector<PlannerSetting>& planner_settings();

// The rule of a setting of two named values, a or b, given `got`: must be "a" or "b", got "got".
std::string choice_rule(const char* a, const char* b, const std::string& got);

// Checks `p` against every setting's `valid` range. Throws InputError naming `file` and the field
// planner.KEY with the setting's rule.
void validate_planner_settings(const PlannerSettings& p, const std::string& file);

}  // namespace swarmsim
