#include "planners/registry.h"

#include <cstdio>
#include <initializer_list>

#include "common/error.h"
#include "plan/bee_colony.h"
#include "plan/particle_swarm.h"
#include "plan/random_search.h"
#include "plan/cmaes_shortcut.h"
#include "plan/sine_cosine.h"
#include "plan/tangent_graph.h"
#ifdef SWARMSIM_HAVE_PAGMO
#include "peers/pagmo_algorithms.h"
#endif
#ifdef SWARMSIM_HAVE_OMPL
#include "peers/ompl_rrtstar.h"
#endif

namespace swarmsim {
namespace {

// Which list a name is in: the paper's seven, the project's own extras, the peer baselines.
enum class Group { kPaper, kExtra, kPeer };

using Built = std::unique_ptr<Algorithm>;

struct Entry {
  const char* name;
  Group group;
  Built (*make)(const PlannerSettings&);
};

// A constructor call A(variant..., settings) as a plain function for the table.
template <class A, auto... variant>
Built build(const PlannerSettings& s) {
  return std::make_unique<A>(variant..., s);
}

// cmaes-shortcut: its optimiser, built through this registry, inside it.
Built build_cmaes_shortcut(const PlannerSettings& s) {
  return std::make_unique<CmaesShortcut>(
      s, make_algorithm(shortcut_optimiser(), CmaesShortcut::optimiser_settings(s)));
}

// The planner `recommended` names.
Built build_recommended(const PlannerSettings& s) { return make_algorithm(recommended_planner(), s); }

// The tangent planner, with OMPL's RRT* (planner.tangent_rescue iterations) as its rescue where
// OMPL is built in and the rescue asked for.
Built build_tangent(const PlannerSettings& s) {
  std::unique_ptr<Algorithm> rescue;
#ifdef SWARMSIM_HAVE_OMPL
  if (s.tangent_rescue > 0) {
    PlannerSettings r = s;
    r.ompl_iterations = s.tangent_rescue;
    rescue = std::make_unique<OmplRrtStar>(r);
  }
#endif
  return std::make_unique<TangentGraph>(s, std::move(rescue));
}

// Every planner, one row each: a new planner is one more row. Within a group, the order of the
// rows is the order of the name lists (and of the bench's tables).
const std::vector<Entry>& table() {
  using SC = SineCosine::Variant;
  using PS = ParticleSwarm::Variant;
  static const std::vector<Entry> rows = {
      {"sca", Group::kPaper, build<SineCosine, SC::kSCA>},
      {"isca", Group::kPaper, build<SineCosine, SC::kISCA>},
      {"rcn", Group::kPaper, build<SineCosine, SC::kRCN>},
      {"cl", Group::kPaper, build<SineCosine, SC::kCL>},
      {"pso", Group::kPaper, build<ParticleSwarm, PS::kPSO>},
      {"ipso", Group::kPaper, build<ParticleSwarm, PS::kIPSO>},
      {"abc", Group::kPaper, build<BeeColony>},
      {"random", Group::kExtra, build<RandomSearch>},
      {"isca-origin-free", Group::kExtra, build<SineCosine, SC::kISCAOriginFree>},
      // `recommended` names whatever planner is best: recommended_planner().
      {"recommended", Group::kExtra, build_recommended},
      {"tangent", Group::kExtra, build_tangent},
      {"cmaes-shortcut", Group::kExtra, build_cmaes_shortcut},
#ifdef SWARMSIM_HAVE_PAGMO
      {"pagmo-pso", Group::kPeer, build<PagmoAlgorithm, PagmoAlgorithm::Kind::kPSO>},
      {"pagmo-abc", Group::kPeer, build<PagmoAlgorithm, PagmoAlgorithm::Kind::kABC>},
      {"pagmo-sade", Group::kPeer, build<PagmoAlgorithm, PagmoAlgorithm::Kind::kSADE>},
      {"pagmo-de", Group::kPeer, build<PagmoAlgorithm, PagmoAlgorithm::Kind::kDE>},
      {"pagmo-cmaes", Group::kPeer, build<PagmoAlgorithm, PagmoAlgorithm::Kind::kCMAES>},
#endif
#ifdef SWARMSIM_HAVE_OMPL
      {"ompl-rrtstar", Group::kPeer, build<OmplRrtStar>},
#endif
  };
  return rows;
}

// The names of the rows in `groups`, in table order of the groups given.
std::vector<std::string> names_of(std::initializer_list<Group> groups) {
  std::vector<std::string> names;
  for (const Group g : groups)
    for (const Entry& e : table())
      if (e.group == g) names.push_back(e.name);
  return names;
}

}  // namespace

const std::vector<std::string>& algorithm_names() {
  static const std::vector<std::string> names = names_of({Group::kPaper});
  return names;
}

const std::vector<std::string>& peer_algorithm_names() {
  static const std::vector<std::string> names = names_of({Group::kPeer});
  return names;
}

const std::vector<std::string>& extra_algorithm_names() {
  static const std::vector<std::string> names = names_of({Group::kExtra, Group::kPeer});
  return names;
}

std::unique_ptr<Algorithm> make_algorithm(const std::string& name, const PlannerSettings& s,
                                          const std::string& field) {
  for (const Entry& e : table())
    if (name == e.name) return e.make(s);
  std::string all;
  for (const auto& n : names_of({Group::kPaper, Group::kExtra, Group::kPeer}))
    all += (all.empty() ? "" : ", ") + n;
  throw InputError("command line", field,
                   "unknown algorithm '" + name + "' (one of " + all + ")");
}

std::pair<int, int> population_and_iterations(const std::string& name, const PlannerSettings& s) {
  if (name == "recommended") return population_and_iterations(recommended_planner(), s);
  if (name == "cmaes-shortcut") return {s.recommended_population, s.recommended_iterations};
  return {s.population, s.iterations};
}

std::string budget_text(const std::string& name, const PlannerSettings& s) {
  char buf[160];
  if (name == "recommended") return budget_text(recommended_planner(), s);
  if (name == "tangent") {
#ifdef SWARMSIM_HAVE_OMPL
    if (s.tangent_rescue > 0) {
      std::snprintf(buf, sizeof buf, "no iteration budget, RRT* rescue of %d iterations", s.tangent_rescue);
      return buf;
    }
#endif
    return "no iteration budget, no rescue";
  }
  if (name == "ompl-rrtstar") {
    if (s.ompl_iterations > 0) std::snprintf(buf, sizeof buf, "%d iterations a drone", s.ompl_iterations);
    else std::snprintf(buf, sizeof buf, "%g s a drone", s.ompl_seconds);
    return buf;
  }
  const auto [population, iterations] = population_and_iterations(name, s);
  std::snprintf(buf, sizeof buf, "N = %d, T = %d, D = %d", population, iterations, s.waypoints);
  return buf;
}

const char* recommended_planner() { return "tangent"; }

const char* shortcut_optimiser() {
#ifdef SWARMSIM_HAVE_PAGMO
  return "pagmo-cmaes";
#else
  return "pso";
#endif
}

}  // namespace swarmsim
