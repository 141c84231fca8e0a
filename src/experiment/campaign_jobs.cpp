// A campaign's scenes (read or generated) and its jobs (docs/campaigns.md).
#include "experiment/campaign_jobs.h"

#include <filesystem>
#include <set>
#include <unordered_map>

#include "common/error.h"
#include "common/numbering.h"
#include "common/text_file.h"
#include "fly/flight.h"
#include "planners/registry.h"
#include "scene/generate.h"
#include "scene/toml_reader.h"

namespace swarmsim {
namespace {

namespace fs = std::filesystem;

// A scene file of entry `field`, its path relative to the campaign file.
CampaignScene scene_from_file(const CampaignSpec& spec, const std::string& field, const std::string& f) {
  const fs::path base = fs::path(spec.source).parent_path();
  const fs::path p = fs::path(f).is_absolute() ? fs::path(f) : base / f;
  // Read as every command reads a scene: a directory or a file that cannot be opened is said so
  // in one line, after the campaign file and the field that names it.
  CampaignScene c;
  try {
    c.text = read_input_file(p.string(), "scene");
  } catch (const InputError& e) {
    throw InputError(spec.source, field + ".files", std::string("scene ") + e.what());
  }
  c.family = "file";
  c.origin = f;
  try {
    c.id = file_safe(parse_scene(c.text, p.string()).name);
  } catch (const InputError& e) {
    throw InputError(spec.source, field + ".files", std::string("scene ") + e.what());
  }
  return c;
}

// The generated scene of a family entry at one size (index k of its drones) and scene seed.
CampaignScene generated_scene(const CampaignSpec& spec, const std::string& field,
                              const SceneSourceSpec& s, std::size_t k, std::uint64_t seed) {
  GenerateOptions g;
  g.family = s.family;
  g.drones = s.drones[k];
  g.obstacles = s.obstacles.size() == 1 ? s.obstacles[0] : s.obstacles[k];
  g.seed = seed;
  g.space = s.space;
  g.levels = s.levels;
  CampaignScene c;
  c.family = s.family;
  c.seed = seed;
  c.id = s.family + "-n" + std::to_string(g.drones) + "-m" + std::to_string(g.obstacles) + "-s" +
         std::to_string(seed) + (s.levels == 1 ? "-l1" : "");
  c.origin = generate_command(g);
  try {
    c.text = generate_scene_toml(g);
  } catch (const InputError& e) {
    throw InputError(spec.source, field, e.rule() + " (" + c.origin + ")");
  }
  return c;
}

}  // namespace

std::vector<CampaignScene> materialize_scenes(const CampaignSpec& spec) {
  std::vector<CampaignScene> out;
  std::vector<std::string> fields;  // The [[scenes]] entry of each scene, for errors.
  std::set<std::string> ids;
  std::unordered_multimap<std::size_t, std::size_t> by_text;  // Hash of a text -> its scenes.
  // A scene whose text is one met before would repeat that scene's jobs: refused. An id met
  // before (two files with one scene name) gets -2, -3, ... appended.
  auto add = [&](CampaignScene c, const std::string& field) {
    const std::size_t h = std::hash<std::string>{}(c.text);
    for (auto [it, end] = by_text.equal_range(h); it != end; ++it)
      if (out[it->second].text == c.text)
        throw InputError(spec.source, field, "scene " + c.origin + " is the same scene as " +
                         out[it->second].origin + " (" + fields[it->second] + "): list each scene "
                         "once, or its jobs run twice");
    by_text.emplace(h, out.size());
    const std::string id = c.id;
    for (int k = 2; !ids.insert(c.id).second; ++k) c.id = id + "-" + std::to_string(k);
    out.push_back(std::move(c));
    fields.push_back(field);
  };
  for (std::size_t i = 0; i < spec.scenes.size(); ++i) {
    const SceneSourceSpec& s = spec.scenes[i];
    const std::string field = "scenes[" + std::to_string(i + 1) + "]";
    for (const std::string& f : s.files) add(scene_from_file(spec, field, f), field + ".files");
    for (std::size_t k = 0; k < s.drones.size(); ++k)
      for (std::uint64_t seed = s.seed_first;; ++seed) {
        add(generated_scene(spec, field, s, k, seed), field + ".drones");
        if (seed == s.seed_last) break;
      }
  }
  return out;
}

Scene job_scene(const CampaignSpec& spec, const std::vector<CampaignScene>& scenes,
                const CampaignJob& job) {
  const CampaignScene& cs = scenes[job.scene];
  Scene scene = parse_scene(cs.text, cs.id + ".toml");
  const PlannerSpec& p = spec.planners[job.planner];
  const toml::table overrides = parse_toml(p.overrides, spec.source);
  TableReader r(overrides, "planner[" + std::to_string(job.planner + 1) + "]", spec.source);
  read_planner_settings(r, scene.planner);
  if (!spec.turbulence.empty()) set_turbulence_level(spec.turbulence, scene.disturbance);
  apply_schedule_speed(scene);
  return scene;
}

double job_weight(const std::string& algorithm, const Scene& scene, const CampaignSpec& spec) {
  // The cost of a job grows with the evaluations of every drone, each against the paths before
  // it, and with the flights. Factors measured on the headline campaign's first jobs
  // (docs/campaigns.md): a segment-cost evaluation costs about 20 waypoint-cost ones, and a
  // drone's flight about 2e5 of them.
  const auto [pop, iters] = population_and_iterations(algorithm, scene.planner);
  const double n = static_cast<double>(scene.drones.size());
  double evals = static_cast<double>(pop) * iters;
  if (algorithm == "ompl-rrtstar") evals = 50.0 * scene.planner.ompl_iterations;
  else if (algorithm == "cmaes-shortcut" || scene.planner.cost == CostModel::kSegment) evals *= 20;
  const double flights = spec.action == CampaignAction::kValidate ? spec.trials
                         : spec.action == CampaignAction::kFly    ? 1 : 0;
  return n * evals * (1 + 0.05 * n) * (1 + 0.02 * scene.obstacles.size()) + flights * n * 2e5;
}

std::vector<CampaignJob> make_jobs(const CampaignSpec& spec, const std::vector<CampaignScene>& scenes) {
  std::vector<CampaignJob> jobs;
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    for (std::size_t p = 0; p < spec.planners.size(); ++p) {
      CampaignJob probe;
      probe.scene = static_cast<int>(s), probe.planner = static_cast<int>(p);
      // The planner's settings on this scene, checked before any job runs.
      Scene scene;
      try {
        scene = job_scene(spec, scenes, probe);
        validate_scene(scene);
        if (spec.action != CampaignAction::kPlan) check_airframe_can_fly(scene);
      } catch (const InputError& e) {
        throw InputError(spec.source, "planner[" + std::to_string(p + 1) + "]",
                         "with scene " + scenes[s].id + ": " + e.what());
      }
      const double weight = job_weight(spec.planners[p].algorithm, scene, spec);
      for (std::uint64_t seed = spec.seed_first;; ++seed) {
        CampaignJob j = probe;
        j.index = static_cast<int>(jobs.size());
        j.seed = seed;
        j.drones = static_cast<int>(scene.drones.size());
        j.obstacles = static_cast<int>(scene.obstacles.size());
        j.weight = weight;
        j.key = scenes[s].id + "/" + spec.planners[p].label + "/" + seed_text(seed);
        jobs.push_back(j);
        if (seed == spec.seed_last) break;
      }
    }
  }
  return jobs;
}

}  // namespace swarmsim
