// A campaign file (docs/campaigns.md) as read: its scene sources, planners and what every job
// does. Reading it checks every key before anything is written.
//
//   [[scenes]]   scene sources: `files = [...]` (relative to the campaign file), or a generated
//                family (`family`, `drones = [..]`, `obstacles`, `seeds = [first, last]`, `space`)
//   [[planner]]  planners: `name` (an algorithm of the registry), `label` (default the name) and
//                any [planner] key of a scene file but `seed`, applied over each scene's settings
//   [jobs]       `action` (plan | fly | validate, default fly), planning `seeds = [first, last]`,
//                `timeout` (s of wall time per job), `trials` and `turbulence` (validate;
//                turbulence also fly)
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/vec3.h"

namespace swarmsim {

enum class CampaignAction { kPlan, kFly, kValidate };
const char* to_string(CampaignAction a);

// A campaign's size is bounded so that a slip of a digit in a seed range is refused with a
// line, not met by exhausting memory: every job's rows are held until the outputs are written.
constexpr std::uint64_t kMaxCampaignJobs = 1000000;
constexpr std::uint64_t kMaxCampaignScenes = 100000;

// One [[scenes]] entry.
struct SceneSourceSpec {
  std::vector<std::string> files;  // Scene files as written (relative to the campaign file).
  std::string family;              // Or a generated family (scene generate).
  std::vector<int> drones;         // Swarm sizes, each with
  std::vector<int> obstacles;      // its obstacle count (one value for every size, or one each).
  std::uint64_t seed_first = 1, seed_last = 1;  // Scene seeds, inclusive.
  std::optional<Vec3> space;       // --space of scene generate.
  int levels = 2;                  // --levels of scene generate (crossing: 1 puts both flows at
                                   // one flight level; scene ids then end in "-l1").
};

struct PlannerSpec {
  std::string label;      // Unique within the campaign; names the planner in every output.
  std::string algorithm;  // Registry name (make_algorithm).
  std::string overrides;  // [planner] keys as TOML text, applied over each scene's settings.
};

struct CampaignSpec {
  std::string name;       // Default: the campaign file's stem.
  std::string source;     // The campaign file (for errors, and to resolve scene files).
  std::string text;       // Its bytes (the copy kept in DIR, the identity of the campaign).
  std::vector<SceneSourceSpec> scenes;
  std::vector<PlannerSpec> planners;
  CampaignAction action = CampaignAction::kFly;
  std::uint64_t seed_first = 1, seed_last = 1;  // Planning seeds, inclusive.
  double timeout = 1800;  // Wall seconds per job; a job over it is recorded as failed.
  int trials = 20;        // Validate: flights per job.
  std::string turbulence; // Fly and validate: a turbulence level over each scene's (empty: keep).
};

// Parses a campaign file's text. Throws InputError naming the file, the field and the rule.
CampaignSpec parse_campaign(const std::string& text, const std::string& source);

}  // namespace swarmsim
