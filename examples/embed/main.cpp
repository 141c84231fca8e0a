// Loads a scene, plans it with the recommended planner and prints each drone's certificate.
// Exit 0 when every path is certified, 1 when one is not, 2 on bad input.
#include <cstddef>
#include <cstdio>
#include <exception>

#include "common/error.h"
#include "common/version.h"
#include "plan/swarm_planner.h"
#include "planners/registry.h"
#include "scene/scene.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: embed SCENE.toml\n");
    return 2;
  }
  try {
    // 1 - The scene, and the planner built by name with the scene's planner settings.
    const swarmsim::Scene scene = swarmsim::load_scene(argv[1]);
    const auto planner = swarmsim::make_algorithm("recommended", scene.planner);
    // 2 - Every drone, in order, from the scene's seed.
    const swarmsim::SwarmPlan plan = swarmsim::plan_swarm(scene, *planner, scene.planner.seed);
    // 3 - The certificate of each path (src/plan/feasibility.h).
    std::printf("swarmsim %s: scene %s, %s, seed %llu\n", swarmsim::kVersion, plan.scene.c_str(),
                plan.algorithm.c_str(), static_cast<unsigned long long>(plan.seed));
    int certified = 0;
    for (std::size_t d = 0; d < plan.feasibility.size(); ++d) {
      const swarmsim::DroneFeasibility& f = plan.feasibility[d];
      certified += f.certified;
      std::printf("  drone %zu: %s, clearance %.2f m, separation %.1f m%s%s\n", d + 1,
                  f.certified ? "certified" : "not certified", f.min_clearance, f.min_separation,
                  f.certified ? "" : ": ", f.why.c_str());
    }
    std::printf("  %d of %zu certified\n", certified, plan.feasibility.size());
    return certified == static_cast<int>(plan.feasibility.size()) ? 0 : 1;
  } catch (const swarmsim::InputError& e) {
    std::fprintf(stderr, "embed: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "embed: internal error: %s\n", e.what());
    return 1;
  }
}
