#include "peers/ompl_rrtstar.h"

#include <algorithm>
#include <mutex>
#include <stdexcept>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "plan/cost.h"
#include "plan/feasibility.h"
#include "plan/swarm_planner.h"

namespace swarmsim {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// Margin added to every clearance test so that a path accepted here passes check_feasibility
// after rounding (m).
constexpr double kEpsilon = 1e-6;

// The free space of one drone: outside every inflated sphere, at least sd from every prior
// segment. Counts its checks.
struct FreeSpace {
  std::vector<Obstacle> spheres;   // Radii inflated by the certificate's obstacle margin (m).
  double floor = 0;                // Lowest z a segment may reach: ground + ground margin (m).
  std::vector<std::pair<Vec3, Vec3>> prior_segments;
  double sd = 0;                   // Safety distance (m).
  mutable long long checks = 0;

  bool segment_free(Vec3 a, Vec3 b) const {
    ++checks;
    if (std::min(a.z, b.z) < floor + kEpsilon) return false;
    for (const auto& o : spheres)
      if (point_segment_distance(o.center, a, b) < o.radius + kEpsilon) return false;
    for (const auto& [p, q] : prior_segments)
      if (segment_segment_distance(a, b, p, q) < sd + kEpsilon) return false;
    return true;
  }
};

Vec3 to_vec(const ob::State* s) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  return {v->values[0], v->values[1], v->values[2]};
}

class Validity final : public ob::StateValidityChecker {
 public:
  Validity(const ob::SpaceInformationPtr& si, const FreeSpace& f) : ob::StateValidityChecker(si), f_(f) {}
  bool isValid(const ob::State* s) const override {
    const Vec3 p = to_vec(s);
    return si_->satisfiesBounds(s) && f_.segment_free(p, p);
  }

 private:
  const FreeSpace& f_;
};

// Exact motion check: the whole segment, not samples along it.
class Motion final : public ob::MotionValidator {
 public:
  Motion(const ob::SpaceInformationPtr& si, const FreeSpace& f) : ob::MotionValidator(si), f_(f) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    return f_.segment_free(to_vec(s1), to_vec(s2));
  }
  // Reports s1 as the last valid state of a blocked motion (no bisection: RRT* does not use it).
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    if (checkMotion(s1, s2)) return true;
    if (last_valid.first) si_->copyState(last_valid.first, s1);
    last_valid.second = 0;
    return false;
  }

 private:
  const FreeSpace& f_;
};

// Uniform sampling in the box from a local engine with an explicit seed.
class SeededSampler final : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint_fast32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

// RRT* whose own engine (goal bias) is seeded explicitly.
class SeededRrtStar final : public og::RRTstar {
 public:
  SeededRrtStar(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed) : og::RRTstar(si) {
    rng_.setLocalSeed(seed);
  }
};

// OMPL's global seed may be set once, before any of its engines exists; ours are all local, so
// this only fixes what OMPL might draw elsewhere, and keeps its log quiet.
void init_ompl_once(std::uint_fast32_t seed) {
  static std::once_flag once;
  std::call_once(once, [seed] {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(seed == 0 ? 1 : seed);
  });
}

std::uint_fast32_t draw_seed(Rng& rng) {
  const auto s = static_cast<std::uint_fast32_t>(rng.next_u64() >> 32);
  return s == 0 ? 1 : s;  // OMPL rejects a zero seed
}

}  // namespace

OptimizeResult OmplRrtStar::optimize(const Problem&, Rng&) const {
  throw std::logic_error("ompl-rrtstar plans geometry (plan_drone), not a decision vector");
}

DronePlan OmplRrtStar::plan_drone(const Scene& scene, int drone, const std::vector<Path>& prior,
                                  Rng& rng) const {
  // 1 - Seeds, and the drone's free space.
  const std::uint_fast32_t sampler_seed = draw_seed(rng), planner_seed = draw_seed(rng);
  init_ompl_once(sampler_seed);
  // The certificate's rules (plan/feasibility.h), so that a path found here is certified.
  const CertificateRules rules = certificate_rules(scene);
  FreeSpace free;
  for (Obstacle o : scene.obstacles) {
    o.radius += rules.obstacle_margin;
    free.spheres.push_back(o);
  }
  free.floor = scene.lower.z + rules.ground_margin;
  for (const Path& p : prior)
    for (std::size_t j = 0; j + 1 < p.size(); ++j) free.prior_segments.emplace_back(p[j], p[j + 1]);
  free.sd = rules.separation;
  const Vec3 start = scene.drones[drone].start, goal = scene.drones[drone].goal;
  DronePlan dp;
  auto finish = [&] {  // Its cost parts, evaluations and one-point curve.
    dp.cost = reported_cost(scene, drone, dp.path, prior);
    dp.evaluations = free.checks;
    dp.curve = {dp.cost.total};
    return dp;
  };
  // A start or goal that is not free (an earlier path passes within the separation, as over a
  // hub's pad) leaves RRT* nothing to search: the straight segment, and why.
  for (const auto& [name, p] : {std::pair<const char*, Vec3>{"start", start}, {"goal", goal}})
    if (!free.segment_free(p, p)) {
      dp.path = {start, goal};
      dp.note = std::string("RRT* not run: its ") + name +
                " is not free of the obstacles, the ground or an earlier path";
      return finish();
    }

  // 2 - The box, the checks, start and goal.
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds bounds(3);
  for (int a = 0; a < 3; ++a) bounds.setLow(a, scene.lower[a]), bounds.setHigh(a, scene.upper[a]);
  space->setBounds(bounds);
  space->setStateSamplerAllocator([sampler_seed](const ob::StateSpace* s) {
    return std::make_shared<SeededSampler>(s, sampler_seed);
  });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<Validity>(si, free));
  si->setMotionValidator(std::make_shared<Motion>(si, free));
  si->setup();
  ob::ScopedState<ob::RealVectorStateSpace> s0(space), s1(space);
  for (int a = 0; a < 3; ++a) s0[a] = start[a], s1[a] = goal[a];
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(s0, s1);
  pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));

  // 3 - RRT* for the time or iteration budget (it keeps improving the path until then).
  auto planner = std::make_shared<SeededRrtStar>(si, planner_seed);
  planner->setProblemDefinition(pdef);
  planner->setup();
  const ob::PlannerStatus status =
      s_.ompl_iterations > 0
          ? planner->solve(ob::PlannerTerminationCondition(
                [&planner, n = static_cast<unsigned>(s_.ompl_iterations)] { return planner->numIterations() >= n; }))
          : planner->solve(ob::timedPlannerTerminationCondition(s_.ompl_seconds));

  // 4 - The path, or the straight segment when RRT* found none.
  if (status == ob::PlannerStatus::EXACT_SOLUTION) {
    const auto& path = *pdef->getSolutionPath()->as<og::PathGeometric>();
    for (std::size_t i = 0; i < path.getStateCount(); ++i) dp.path.push_back(to_vec(path.getState(i)));
    dp.path.front() = start, dp.path.back() = goal;  // exactly, not through the state copies
  } else {
    dp.path = {start, goal};
  }
  return finish();
}

}  // namespace swarmsim
