// The registry of planners: every name `--algo` accepts and how to build it. It sits above plan/
// (the paper's optimisers) and peers/ (pagmo2 and OMPL wrappers), the one place that knows them
// all; the commands, the bench and programs that embed the planner ask it for an algorithm.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "plan/algorithm.h"
#include "scene/scene.h"

namespace swarmsim {

// The algorithm names `make_algorithm` knows, in the paper's order.
const std::vector<std::string>& algorithm_names();

// The peer baselines built in (pagmo-*, ompl-rrtstar; docs/peers.md): empty without pagmo/OMPL.
const std::vector<std::string>& peer_algorithm_names();

// Every other name `make_algorithm` knows: random, isca-origin-free, recommended (the tangent
// planner under the name of the best), tangent, cmaes-shortcut, then the peers.
const std::vector<std::string>& extra_algorithm_names();

// The population and iterations the named algorithm runs with (cmaes-shortcut has its own,
// planner.recommended_*), for what the commands print.
std::pair<int, int> population_and_iterations(const std::string& name, const PlannerSettings& s);

// The budget the named algorithm runs with, as the commands print it: "N = 300, T = 150, D = 10"
// for the population-based ones; RRT*'s iterations or time a drone; the tangent planner's rescue.
std::string budget_text(const std::string& name, const PlannerSettings& s);

// Builds the named algorithm with the scene's planner settings. Throws InputError (field
// "--algo") for an unknown name.
// An unknown name is an InputError naming the command-line `field` it came from.
std::unique_ptr<Algorithm> make_algorithm(const std::string& name, const PlannerSettings& settings,
                                          const std::string& field = "--algo");

// The planner `recommended` builds, the best of them (docs/planners.md): "tangent".
const char* recommended_planner();

// The optimiser inside cmaes-shortcut (docs/peers.md says why): pagmo-cmaes, or pso in a build
// without pagmo.
const char* shortcut_optimiser();

}  // namespace swarmsim
