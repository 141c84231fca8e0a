// A campaign's scenes and jobs: the scene files read and the families generated, then one job
// per (scene, planner, planning seed), in the campaign file's order.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "experiment/campaign_spec.h"
#include "scene/scene.h"

namespace swarmsim {

// One scene of the campaign, as every rank sees it (the text travels, not the file name).
struct CampaignScene {
  std::string id;        // Unique: the file's stem, or FAMILY-nN-mM-sS for a generated one.
  std::string family;    // "file" for a scene file.
  std::string origin;    // The file as written, or the generate command that made it.
  std::uint64_t seed = 0;  // Scene seed (0 for a file).
  std::string text;      // The scene file's text.
};

// Reads the scene files and generates the families, in file order. Throws InputError (a file
// that cannot be read or parsed, a family that cannot meet its guarantees), naming the campaign
// file and the [[scenes]] entry.
std::vector<CampaignScene> materialize_scenes(const CampaignSpec& spec);

struct CampaignJob {
  int index = 0;         // 0-based, in the campaign's order: scenes x planners x seeds.
  int scene = 0;         // Index into the scenes.
  int planner = 0;       // Index into spec.planners.
  std::uint64_t seed = 0;  // Planning seed.
  int drones = 0, obstacles = 0;
  double weight = 0;     // Estimated cost, for handing out the largest first.
  std::string key;       // "SCENE/PLANNER/SEED", unique.
};

// The campaign's jobs. Checks every planner against every scene (unknown algorithm, bad
// override, a scene the airframe cannot fly) and throws InputError naming the campaign file.
std::vector<CampaignJob> make_jobs(const CampaignSpec& spec, const std::vector<CampaignScene>& scenes);

// The scene of a job, with the planner's overrides and the campaign's turbulence applied.
Scene job_scene(const CampaignSpec& spec, const std::vector<CampaignScene>& scenes,
                const CampaignJob& job);

// The estimated cost of one job of `algorithm` on `scene` (arbitrary units, larger is longer),
// for handing out the largest first and for the time left.
double job_weight(const std::string& algorithm, const Scene& scene, const CampaignSpec& spec);

}  // namespace swarmsim
