// The tangent-graph planner, swarmsim's own: shortest paths among sphere obstacles for a whole
// swarm, certified by construction.
//
// Among spheres, a shortest path is straight tangent segments joined by great-circle arcs on the
// inflated spheres (Lozano-Perez and Wesley 1979 for polygons; the sphere case in Sharir and
// Schorr 1986): a visibility graph over those arcs is exact in the limit. Per drone:
//   1 - The straight segment start -> goal, when it is free (most drones of generated scenes:
//       microseconds).
//   2 - Otherwise a graph over points on great circles of the obstacles in the way (inflated by
//       the certificate's obstacle margin), each circle a regular k-gon circumscribed about it
//       so that every chord between neighbours stays outside the sphere; the circles lie in the
//       plane through start, goal and centre (where a single sphere's shortest path is) and in
//       planes about the start-goal direction. Prior paths in the way get rings of points around
//       them at the separation. The graph is searched by lazy A* (edges checked only when
//       popped, every check exact: plan/free_space.h), and obstacles that block the edges tried
//       are added to the graph until a path is found.
//   3 - The path is pulled taut: waypoints dropped where the chord is free, each moved towards
//       its neighbours' midpoint as far as the free space allows, long legs split and pulled
//       again; every move keeps every segment free, so the path stays certified.
// The swarm: drones are planned one after another against the paths before them (the
// certificate's separation); when drone k has no free path because of an earlier drone j, k is
// moved ahead of j and the swarm is re-planned from there (prioritised planning with priority
// revision, bounded by 2 n revisions). A drone that still has no free path gets its path
// against the obstacles alone, which the certificate then reports with the neighbour it comes
// too close to. The rescue: before that, a drone the graph finds no free path for is given to
// RRT* (when built with one: the registry's "tangent" gets OMPL's, with planner.tangent_rescue
// iterations) against the same earlier paths, and RRT*'s path, if every segment of it is free
// here, is pulled taut and kept. Deterministic: random numbers are drawn (from the seed) only for
// the drones rescued, and RRT* stops after a number of iterations.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "plan/free_space.h"
#include "plan/swarm_planner.h"

namespace swarmsim {

class TangentGraph final : public FormationPlanner {
 public:
  // rescue: the planner for a drone the graph finds no free path for (none: no rescue).
  explicit TangentGraph(const PlannerSettings& settings, std::unique_ptr<Algorithm> rescue = nullptr)
      : s_(settings), rescue_(std::move(rescue)) {}
  std::string name() const override { return "tangent"; }
  OptimizeResult optimize(const Problem& problem, Rng& rng) const override;
  // One drone against the paths before it: the free path found, or, when none is, the path
  // against the obstacles alone (or the straight segment), marked not free.
  DronePlan plan_drone(const Scene& scene, int drone, const std::vector<Path>& prior,
                       Rng& rng) const override;
  // `stop` is asked before each drone, each graph round and every few hundred edges searched.
  std::vector<DronePlan> plan_formation(const Scene& scene, Rng& rng, const PlanProgress& progress,
                                        const PlanStop& stop) const override;

 private:
  // The rescue's path for drone k against `prior` (as RRT* plans it) when every segment of it
  // is free in `free`, pulled taut there; empty otherwise or without a rescue. Its evaluations
  // are added to `checks`.
  Path rescued(const Scene& scene, int k, const std::vector<Path>& prior, const FreeSpace& free,
               Rng& rng, long long& checks) const;

  PlannerSettings s_;
  std::unique_ptr<Algorithm> rescue_;
};

// Length of a polyline (m).
double path_length(const Path& path);

}  // namespace swarmsim
