// Reading a campaign file: [[scenes]], [[planner]] and [jobs], each key checked (docs/campaigns.md).
#include "experiment/campaign_spec.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "common/error.h"
#include "planners/registry.h"
#include "scene/generate.h"
#include "scene/toml_reader.h"

namespace swarmsim {

const char* to_string(CampaignAction a) {
  switch (a) {
    case CampaignAction::kPlan: return "plan";
    case CampaignAction::kFly: return "fly";
    case CampaignAction::kValidate: return "validate";
  }
  return "?";
}

namespace {

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string o;
  for (std::size_t i = 0; i < v.size(); ++i) o += (i ? sep : "") + v[i];
  return o;
}

// [first, last] of a `seeds` key: two integers >= 0, first <= last, at most `max_count` seeds.
void read_seed_range(TableReader& r, const std::string& key, std::uint64_t& first,
                     std::uint64_t& last, std::uint64_t max_count) {
  const toml::node& n = r.require(key);
  const toml::array* a = n.as_array();
  if (!a || a->size() != 2 || !a->get(0)->is_integer() || !a->get(1)->is_integer())
    r.fail(key, "must be [first, last], two integers (an inclusive range)", &n);
  const long long f = a->get(0)->as_integer()->get(), l = a->get(1)->as_integer()->get();
  if (f < 0 || l < 0) r.fail(key, "seeds must be >= 0", &n);
  if (l < f)
    r.fail(key, "empty seed range [" + std::to_string(f) + ", " + std::to_string(l) +
                    "]: first must be <= last", &n);
  if (static_cast<std::uint64_t>(l - f) >= max_count)
    r.fail(key, "at most " + std::to_string(max_count) + " seeds", &n);
  first = static_cast<std::uint64_t>(f), last = static_cast<std::uint64_t>(l);
}

// An integer or an array of integers in [lo, hi].
std::vector<int> read_int_list(TableReader& r, const std::string& key, long long lo, long long hi) {
  const toml::node& n = r.require(key);
  std::vector<const toml::node*> items;
  if (const toml::array* a = n.as_array()) {
    if (a->empty()) r.fail(key, "must not be empty", &n);
    for (const auto& v : *a) items.push_back(&v);
  } else {
    items.push_back(&n);
  }
  std::vector<int> out;
  for (const toml::node* v : items) {
    if (!v->is_integer()) r.fail(key, "must be an integer or an array of integers", v);
    const long long x = v->as_integer()->get();
    if (x < lo || x > hi)
      r.fail(key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                      std::to_string(x), v);
    out.push_back(static_cast<int>(x));
  }
  return out;
}

// `files = [...]`: non-empty names of scene files.
std::vector<std::string> read_scene_files(TableReader& r, const toml::node& files) {
  const toml::array* a = files.as_array();
  if (!a || a->empty()) r.fail("files", "must be a non-empty array of scene file names", &files);
  std::vector<std::string> out;
  for (const auto& f : *a) {
    if (!f.is_string() || f.as_string()->get().empty())
      r.fail("files", "every entry must be a non-empty string (a scene file)", &f);
    out.push_back(f.as_string()->get());
  }
  if (r.find("family")) r.fail("family", "a [[scenes]] entry has files or a family, not both");
  return out;
}

// A generated family: its name, sizes, obstacle counts, scene seeds and space.
void read_family(TableReader& r, SceneSourceSpec& s) {
  const auto& families = scene_family_names();
  s.family = r.string("family");
  if (std::find(families.begin(), families.end(), s.family) == families.end())
    r.fail("family", "unknown family '" + s.family + "' (one of " + join(families, ", ") + ")",
           r.find("family"));
  // The generator's own limits (scene generate --drones, --obstacles).
  s.drones = read_int_list(r, "drones", 1, kMaxGeneratedDrones);
  s.obstacles = read_int_list(r, "obstacles", 0, kMaxGeneratedObstacles);
  if (s.obstacles.size() != 1 && s.obstacles.size() != s.drones.size())
    r.fail("obstacles", "must be one count, or one per entry of drones (" +
                            std::to_string(s.drones.size()) + ")", r.find("obstacles"));
  read_seed_range(r, "seeds", s.seed_first, s.seed_last, 100000);
  if (r.find("space")) {
    const Vec3 v = r.vec3("space");
    if (!(v.x > 0 && v.y > 0 && v.z > 0)) r.fail("space", "every size must be > 0", r.find("space"));
    s.space = v;
  }
  if (r.find("levels")) {
    const long long levels = r.integer_or("levels", 2);
    if (levels != 1 && levels != 2) r.fail("levels", "must be 1 or 2", r.find("levels"));
    s.levels = static_cast<int>(levels);
  }
}

// 1 - [[scenes]]: scene files or generated families.
void read_scenes(TableReader& top, const std::string& source, CampaignSpec& spec) {
  const toml::array* scenes = top.array_of_tables("scenes", true);
  if (scenes->empty()) top.fail("scenes", "at least one [[scenes]] entry is required");
  for (std::size_t i = 0; i < scenes->size(); ++i) {
    TableReader r(*scenes->get(i)->as_table(), "scenes[" + std::to_string(i + 1) + "]", source);
    SceneSourceSpec s;
    if (const toml::node* files = r.find("files")) s.files = read_scene_files(r, *files);
    else read_family(r, s);
    r.reject_unknown();
    spec.scenes.push_back(s);
  }
}

// One [[planner]]: name, label, and [planner] keys of a scene file, checked on the defaults.
PlannerSpec read_planner(const toml::table& t, const std::string& path, const std::string& source,
                         std::set<std::string>& labels) {
  TableReader r(t, path, source);
  PlannerSpec p;
  p.algorithm = r.string("name");
  p.label = r.string_or("label", p.algorithm);
  const toml::node* label_node = r.find("label") ? r.find("label") : r.find("name");
  if (p.label.empty() || p.label.find_first_of(",\"\n/") != std::string::npos)
    r.fail("label", "must be non-empty, without commas, quotes, slashes or line breaks", label_node);
  if (!labels.insert(p.label).second)
    r.fail("label", "planner '" + p.label + "' is listed twice: give each a distinct label", label_node);
  // A campaign's planning seeds are [jobs] seeds: a planner's own seed would be ignored.
  if (const toml::node* seed = r.find("seed"))
    r.fail("seed", "a campaign plans with the seeds of [jobs] seeds = [first, last]; remove this "
           "key (it would be ignored)", seed);
  try {
    (void)make_algorithm(p.algorithm, PlannerSettings{});
  } catch (const InputError& e) {
    r.fail("name", e.rule(), r.find("name"));
  }
  toml::table overrides = t;
  overrides.erase("name");
  overrides.erase("label");
  TableReader o(overrides, path, source);
  PlannerSettings check;
  read_planner_settings(o, check);
  std::ostringstream os;
  os << overrides;
  p.overrides = os.str();
  if (p.algorithm == "ompl-rrtstar" && check.ompl_iterations <= 0)
    r.fail("ompl_iterations", "ompl-rrtstar in a campaign needs an iteration budget "
           "(ompl_iterations > 0): a time budget (ompl_seconds) gives results that depend on "
           "the machine's speed and load", r.find("name"));
  return p;
}

// 2 - [[planner]]: at least one, labels unique.
void read_planners(TableReader& top, const std::string& source, CampaignSpec& spec) {
  const toml::array* planners = top.array_of_tables("planner", true);
  if (planners->empty()) top.fail("planner", "at least one [[planner]] is required");
  std::set<std::string> labels;
  for (std::size_t i = 0; i < planners->size(); ++i)
    spec.planners.push_back(read_planner(*planners->get(i)->as_table(),
                                         "planner[" + std::to_string(i + 1) + "]", source, labels));
}

// 3 - [jobs]: action, planning seeds, timeout, trials, turbulence.
void read_jobs_table(const toml::table& jobs, const std::string& source, CampaignSpec& spec) {
  TableReader r(jobs, "jobs", source);
  const std::string action = r.string_or("action", "fly");
  if (action == "plan") spec.action = CampaignAction::kPlan;
  else if (action == "fly") spec.action = CampaignAction::kFly;
  else if (action == "validate") spec.action = CampaignAction::kValidate;
  else r.fail("action", "must be \"plan\", \"fly\" or \"validate\", got \"" + action + "\"",
              r.find("action"));
  read_seed_range(r, "seeds", spec.seed_first, spec.seed_last, 100000);
  spec.timeout = r.number_or("timeout", spec.timeout);
  if (!(spec.timeout > 0)) r.fail("timeout", "must be > 0 (seconds of wall time per job)", r.find("timeout"));
  const long long trials = r.integer_or("trials", spec.trials);
  if (trials < 1 || trials > 100000) r.fail("trials", "must be in [1, 100000]", r.find("trials"));
  spec.trials = static_cast<int>(trials);
  if (r.find("trials") && spec.action != CampaignAction::kValidate)
    r.fail("trials", "is used only by action = \"validate\"", r.find("trials"));
  spec.turbulence = r.string_or("turbulence", "");
  if (!spec.turbulence.empty()) {
    DisturbanceSettings d;
    if (!set_turbulence_level(spec.turbulence, d))
      r.fail("turbulence", "must be none, light, moderate or severe, got '" + spec.turbulence + "'",
             r.find("turbulence"));
    if (spec.action == CampaignAction::kPlan)
      r.fail("turbulence", "is used only by action = \"fly\" or \"validate\"", r.find("turbulence"));
  }
  r.reject_unknown();
}

// 4 - The campaign's size: scenes and jobs, refused over the limits before any is built.
void check_size(const CampaignSpec& spec) {
  // Counted in long double: a product of the ranges can overflow 64 bits.
  long double scenes = 0;
  for (const SceneSourceSpec& s : spec.scenes)
    scenes += s.files.size() +
              static_cast<long double>(s.drones.size()) * (s.seed_last - s.seed_first + 1);
  const long double seeds = static_cast<long double>(spec.seed_last - spec.seed_first + 1);
  const long double jobs = scenes * spec.planners.size() * seeds;
  auto count = [](long double v) {
    char b[48];
    std::snprintf(b, sizeof b, "%.0Lf", v);
    return std::string(b);
  };
  if (scenes > kMaxCampaignScenes)
    throw InputError(spec.source, "scenes", "the [[scenes]] entries make " + count(scenes) +
                     " scenes: at most " + std::to_string(kMaxCampaignScenes) + " a campaign");
  if (jobs > kMaxCampaignJobs)
    throw InputError(spec.source, "jobs", "the campaign has " + count(jobs) + " jobs (" +
                     count(scenes) + " scenes x " + std::to_string(spec.planners.size()) +
                     " planners x " + count(seeds) + " planning seeds): at most " +
                     std::to_string(kMaxCampaignJobs) + " a campaign; split it into several");
}

}  // namespace

CampaignSpec parse_campaign(const std::string& text, const std::string& source) {
  CampaignSpec spec;
  spec.source = source;
  spec.text = text;
  const toml::table root = parse_toml(text, source);
  TableReader top(root, "", source);
  const std::string stem = std::filesystem::path(source).stem().string();
  spec.name = top.string_or("name", stem.empty() ? "campaign" : stem);
  if (spec.name.empty()) top.fail("name", "must not be empty");
  read_scenes(top, source, spec);
  read_planners(top, source, spec);
  if (const toml::table* jobs = top.subtable("jobs", true)) read_jobs_table(*jobs, source, spec);
  top.reject_unknown();
  check_size(spec);
  return spec;
}

}  // namespace swarmsim
