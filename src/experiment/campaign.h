// Campaigns (swarmsim campaign): many scenes x planners x planning seeds, each job planned, and
// flown or validated, with results appended per job so that a campaign killed at any moment
// resumes where it stopped (docs/campaigns.md).
//
// A campaign file (TOML) names
//   [[scenes]]   scene sources: `files = [...]` (relative to the campaign file), or a generated
//                family (`family`, `drones = [..]`, `obstacles`, `seeds = [first, last]`, `space`)
//   [[planner]]  planners: `name` (an algorithm of the registry), `label` (default the name) and
//                any [planner] key of a scene file, applied over each scene's own settings
//   [jobs]       `action` (plan | fly | validate), planning `seeds = [first, last]`, `timeout`
//                (s of wall time per job), `trials` and `turbulence` (validate; turbulence also fly)
// One job = (scene, planner, planning seed). A job's outcome depends on those alone: results are
// the same, every column but the timings, for any number of ranks and threads.
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/vec3.h"
#include "scene/scene.h"

namespace swarmsim {

enum class CampaignAction { kPlan, kFly, kValidate };
const char* to_string(CampaignAction a);

// One [[scenes]] entry.
struct SceneSourceSpec {
  std::vector<std::string> files;  // Scene files as written (relative to the campaign file).
  std::string family;              // Or a generated family (scene generate).
  std::vector<int> drones;         // Swarm sizes, each with
  std::vector<int> obstacles;      // its obstacle count (one value for every size, or one each).
  std::uint64_t seed_first = 1, seed_last = 1;  // Scene seeds, inclusive.
  std::optional<Vec3> space;       // --space of scene generate.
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

struct JobOutcome {
  int index = 0;
  bool cancelled = false;  // Stopped by the caller's cancel: not a result, run it again.
  bool failed = false;     // Exception, divergence or timeout: recorded with `reason`.
  std::string reason;
  std::string rows;        // results.csv lines of this job (no header), '\n'-terminated.
  double seconds = 0;      // Wall time of the job (s).
};

// The wall time a campaign has left, for its progress line: the weights of the jobs still to
// run (make_jobs), priced per planner by the seconds its finished jobs took per unit of weight
// (a planner with none finished yet at the mean price of all finished jobs), then divided by
// the parallelism seen so far (finished job seconds per elapsed second). Weights are a model;
// the prices correct it for each planner as soon as one of its jobs ends.
class TimeLeft {
 public:
  void pending(int planner, double weight);
  void finished(int planner, double weight, double seconds);
  double seconds(double elapsed) const;  // 0 until a job has finished.

 private:
  struct Class {
    double done_weight = 0, done_seconds = 0, left_weight = 0;
  };
  Class& of(int planner);
  std::vector<Class> planners_;
};

// Runs one job: plan, then fly or validate. Never throws; a failure is in the outcome.
JobOutcome run_job(const CampaignSpec& spec, const std::vector<CampaignScene>& scenes,
                   const CampaignJob& job, const std::atomic<bool>* cancel);

// The header of results.csv (its columns are documented in docs/formats.md).
const std::string& results_header();

// summary.md from the rows of results.csv (header excluded); and the figures
// (success_vs_drones.png, plan_time_vs_drones.png, with their data file and gnuplot script) in
// `dir`, from the jobs that did not fail.
std::string campaign_summary(const CampaignSpec& spec, const std::vector<std::string>& rows);
struct FigureOutcome;
FigureOutcome write_campaign_figures(const CampaignSpec& spec, const std::vector<std::string>& rows,
                                     const std::string& dir);

// Splits one CSV line of results.csv (RFC 4180 quoting).
std::vector<std::string> split_csv_line(const std::string& line);

}  // namespace swarmsim
