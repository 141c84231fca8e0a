#include "scene/planner_settings.h"

#include <string>
#include <utility>

#include "common/error.h"
#include "scene/scene.h"
#include "scene/toml_reader.h"

namespace swarmsim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

SettingRange closed(double lo, double hi) { return {lo, hi, false, false}; }
SettingRange at_least(double lo) { return {lo, kInf, false, false}; }
SettingRange above(double lo) { return {lo, kInf, true, false}; }
SettingRange above_to(double lo, double hi) { return {lo, hi, true, false}; }
const SettingRange kAny{};

using T = PlannerSetting::Type;
using P = PlannerSettings;

PlannerSetting integer(const char* key, int P::*m, SettingRange read, SettingRange valid,
                       const char* rule, const char* doc) {
  return {key, T::kInteger, m, nullptr, read, valid, rule, doc};
}
PlannerSetting number(const char* key, double P::*m, SettingRange valid, const char* rule,
                      const char* doc) {
  return {key, T::kNumber, nullptr, m, kAny, valid, rule, doc};
}
PlannerSetting other(const char* key, T type, const char* doc) {
  return {key, type, nullptr, nullptr, kAny, kAny, nullptr, doc};
}

std::vector<PlannerSetting> make_table() {
  return {
      // The paper's model and iSCA (eqs 6-11, 20, 24, 25).
      integer("waypoints", &P::waypoints, closed(3, 1000), at_least(3),
              "must be >= 3 (start, goal and one free waypoint)",
              "D: waypoints per path, start and goal included"),
      number("alpha", &P::alpha, above_to(0, 1), "must be in (0, 1]", "alpha of eqs 8 and 10"),
      number("safety_distance", &P::safety_distance, above(0), "must be > 0", "sd of eq. 10 (m)"),
      integer("population", &P::population, closed(2, 1000000), at_least(2), "must be >= 2",
              "N: candidate solutions"),
      integer("iterations", &P::iterations, closed(1, 1000000), at_least(1), "must be >= 1",
              "T: Max_iteration"),
      number("beta", &P::beta, above(0), "must be > 0", "beta of eqs 24, 25 (a of SCA's eq. 19)"),
      number("gamma", &P::gamma, above(0), "must be > 0", "gamma of eq. 24"),
      number("mu", &P::mu, closed(3.57, 4), "must be in [3.57, 4] (chaotic regime of eq. 20)",
             "logistic map coefficient of eq. 20"),
      number("failure_threshold", &P::failure_threshold, above(1),
             "must be > 1 (F_pl alone is >= 1)", "FV >= this counts as a failure"),
      other("seed", T::kSeed, "default seed of a run (--seed overrides it)"),
      number("drone_radius", &P::drone_radius, at_least(0), "must be >= 0",
             "margin of the segment cost and the certificate (m)"),
      number("clearance_margin", &P::clearance_margin, closed(0, 1e6), "must be in [0, 1e6] m",
             "obstacle clearance asked beyond the corridor and the drone radius (m)"),
      other("boundary", T::kBoundary, "\"clamp\" or \"reflect\": a coordinate moved out of bounds"),
      other("cost", T::kCost, "\"paper\" (eqs 6-11) or \"segment\" (docs/feasibility.md)"),
      // PSO (Table 3).
      number("pso_w_start", &P::pso_w_start, kAny, nullptr, "PSO inertia at the start"),
      number("pso_w_end", &P::pso_w_end, kAny, nullptr, "PSO inertia at the end"),
      number("pso_c1", &P::pso_c1, kAny, nullptr, "PSO acceleration c1"),
      number("pso_c2", &P::pso_c2, kAny, nullptr, "PSO acceleration c2"),
      number("pso_vmax", &P::pso_vmax, above(0), "must be > 0 (a fraction of each variable's range)",
             "PSO velocity limit, a fraction of each variable's range"),
      // IPSO (Shao et al. 2020).
      number("ipso_w_start", &P::ipso_w_start, kAny, nullptr, "IPSO inertia at the start"),
      number("ipso_w_end", &P::ipso_w_end, kAny, nullptr, "IPSO inertia at the end"),
      number("ipso_c1", &P::ipso_c1, kAny, nullptr, "IPSO acceleration c1"),
      number("ipso_c2", &P::ipso_c2, kAny, nullptr, "IPSO acceleration c2"),
      number("ipso_mutation_start", &P::ipso_mutation_start, closed(0, 1), "must be in [0, 1]",
             "IPSO mutation rate at the start"),
      number("ipso_mutation_end", &P::ipso_mutation_end, closed(0, 1), "must be in [0, 1]",
             "IPSO mutation rate at the end"),
      number("ipso_vmax", &P::ipso_vmax, above(0), "must be > 0 (a fraction of each variable's range)",
             "IPSO velocity limit, a fraction of each variable's range"),
      // ABC (Karaboga).
      integer("abc_limit", &P::abc_limit, closed(0, 100000000), kAny, nullptr,
              "trials before a source is abandoned; 0 = SN * dim"),
      // OMPL RRT* peer (docs/peers.md).
      number("ompl_seconds", &P::ompl_seconds, above_to(0, 3600), "must be in (0, 3600] s",
             "RRT* time budget per drone (s)"),
      integer("ompl_iterations", &P::ompl_iterations, closed(0, 100000000), kAny, nullptr,
              "RRT* iteration budget per drone instead of the time budget; 0 = none"),
      integer("tangent_rescue", &P::tangent_rescue, closed(0, 100000000), kAny, nullptr,
              "RRT* iterations for a drone the tangent planner's graph finds no free path for; 0 = none"),
      // cmaes-shortcut (docs/peers.md).
      integer("recommended_population", &P::recommended_population, closed(5, 1000000), kAny,
              nullptr, "its optimiser's population"),
      integer("recommended_iterations", &P::recommended_iterations, closed(2, 1000000), kAny,
              nullptr, "its optimiser's iterations"),
      // Separation in space and time (docs/schedule.md).
      other("deconfliction", T::kDeconfliction,
            "\"space\" (paths apart) or \"time\" (scheduled positions apart: departure delays)"),
      other("paper_cost", T::kPaperCost,
            "\"report\" or \"skip\": the paper's F_oc, F_mc and F of tangent's and "
            "ompl-rrtstar's paths (every pair of drones, every drone and obstacle)"),
      number("max_delay", &P::max_delay, closed(0, 1e6), "must be in [0, 1e6] s",
             "longest departure delay deconfliction \"time\" may give a drone (s)"),
      number("schedule_allowance", &P::schedule_allowance, closed(0, 1e4),
             "must be in [0, 1e4] m (0 = half of flight.corridor)",
             "how far a drone may be off its scheduled position under \"time\" (m); 0 = half "
             "the corridor"),
      number("schedule_headroom", &P::schedule_headroom, closed(0, 20),
             "must be in [0, 20] sigma_u (0 = the cruise speed as given)",
             "headwind in hand under \"time\" in turbulence, in sigma_u beyond the mean "
             "wind: the cruise speed is lowered until the airframe has it (and in a mean wind "
             "until the airframe rule holds in a headwind); 0 = none"),
  };
}

// A setting of two named values: the key's text, if given, over e (its value so far).
template <class E>
void read_choice(TableReader& r, const std::string& key, E& e, std::pair<const char*, E> a,
                 std::pair<const char*, E> b) {
  const std::string v = r.string_or(key, e == a.second ? a.first : b.first);
  if (v == a.first) e = a.second;
  else if (v == b.first) e = b.second;
  else r.fail(key, choice_rule(a.first, b.first, v), r.find(key));
}

// Reads one setting's key, if given, over its value in p.
void read_setting(TableReader& r, const PlannerSetting& s, PlannerSettings& p) {
  const std::string key = s.key;
  switch (s.type) {
    case T::kInteger: {
      const long long v = r.integer_or(key, p.*s.integer);
      if (!s.read.contains(static_cast<double>(v)))
        r.fail(key, "must be in [" + std::to_string(static_cast<long long>(s.read.lo)) + ", " +
                        std::to_string(static_cast<long long>(s.read.hi)) + "], got " +
                        std::to_string(v), r.find(key));
      p.*s.integer = static_cast<int>(v);
      break;
    }
    case T::kNumber: p.*s.number = r.number_or(key, p.*s.number); break;
    case T::kSeed: {
      const long long seed = r.integer_or(key, static_cast<long long>(p.seed));
      if (seed < 0) r.fail(key, "must be >= 0", r.find(key));
      p.seed = static_cast<std::uint64_t>(seed);
      break;
    }
    case T::kBoundary:
      read_choice(r, key, p.boundary, {"clamp", BoundaryHandling::kClamp},
                  {"reflect", BoundaryHandling::kReflect});
      break;
    case T::kCost:
      read_choice(r, key, p.cost, {"paper", CostModel::kPaper}, {"segment", CostModel::kSegment});
      break;
    case T::kDeconfliction:
      read_choice(r, key, p.deconfliction, {"space", Deconfliction::kSpace},
                  {"time", Deconfliction::kTime});
      break;
    case T::kPaperCost:
      read_choice(r, key, p.paper_cost, {"report", PaperCost::kReport}, {"skip", PaperCost::kSkip});
      break;
  }
}

}  // namespace

std::string choice_rule(const char* a, const char* b, const std::string& got) {
  return std::string("must be \"") + a + "\" or \"" + b + "\", got \"" + got + "\"";
}

const std::vector<PlannerSetting>& planner_settings() {
  static const std::vector<PlannerSetting> table = make_table();
  return table;
}

void read_planner_settings(TableReader& r, PlannerSettings& p) {
  for (const PlannerSetting& s : planner_settings()) read_setting(r, s, p);
  r.reject_unknown();
}

void validate_planner_settings(const PlannerSettings& p, const std::string& file) {
  for (const PlannerSetting& s : planner_settings()) {
    if (!s.rule) continue;
    const double v = s.type == T::kInteger ? p.*s.integer
                     : s.type == T::kNumber ? p.*s.number
                                            : 0;
    if (!s.valid.contains(v)) throw InputError(file, std::string("planner.") + s.key, s.rule);
  }
}

}  // namespace swarmsim
