// Campaign files, jobs and their results (docs/campaigns.md).
#include "experiment/campaign.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "common/error.h"
#include "common/numbering.h"
#include "experiment/figures.h"
#include "experiment/statistics.h"
#include "experiment/validation.h"
#include "fly/flight.h"
#include "plan/feasibility.h"
#include "plan/swarm_planner.h"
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

std::string fmt(const char* f, double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (std::isnan(v)) return "nan";
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}
std::string g6(double v) { return fmt("%.6g", v); }
std::string f3(double v) { return fmt("%.3f", v); }

// A CSV field, quoted when it holds a comma, a quote or a line break (RFC 4180).
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string o = "\"";
  for (char c : s) {
    if (c == '"') o += '"';
    o += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return o + "\"";
}

double polyline_length(const Path& p) {
  double L = 0;
  for (std::size_t j = 0; j + 1 < p.size(); ++j) L += distance(p[j + 1], p[j]);
  return L;
}

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string o;
  for (std::size_t i = 0; i < v.size(); ++i) o += (i ? sep : "") + v[i];
  return o;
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

  // Scenes.
  const toml::array* scenes = top.array_of_tables("scenes", true);
  if (scenes->empty()) top.fail("scenes", "at least one [[scenes]] entry is required");
  const auto& families = scene_family_names();
  for (std::size_t i = 0; i < scenes->size(); ++i) {
    TableReader r(*scenes->get(i)->as_table(), "scenes[" + std::to_string(i + 1) + "]", source);
    SceneSourceSpec s;
    if (const toml::node* files = r.find("files")) {
      const toml::array* a = files->as_array();
      if (!a || a->empty()) r.fail("files", "must be a non-empty array of scene file names", files);
      for (const auto& f : *a) {
        if (!f.is_string() || f.as_string()->get().empty())
          r.fail("files", "every entry must be a non-empty string (a scene file)", &f);
        s.files.push_back(f.as_string()->get());
      }
      if (r.find("family")) r.fail("family", "a [[scenes]] entry has files or a family, not both");
    } else {
      s.family = r.string("family");
      if (std::find(families.begin(), families.end(), s.family) == families.end())
        r.fail("family", "unknown family '" + s.family + "' (one of " + join(families, ", ") + ")",
               r.find("family"));
      s.drones = read_int_list(r, "drones", 1, 1000);
      s.obstacles = read_int_list(r, "obstacles", 0, 100000);
      if (s.obstacles.size() != 1 && s.obstacles.size() != s.drones.size())
        r.fail("obstacles", "must be one count, or one per entry of drones (" +
                                std::to_string(s.drones.size()) + ")", r.find("obstacles"));
      read_seed_range(r, "seeds", s.seed_first, s.seed_last, 100000);
      if (r.find("space")) {
        const Vec3 v = r.vec3("space");
        if (!(v.x > 0 && v.y > 0 && v.z > 0)) r.fail("space", "every size must be > 0", r.find("space"));
        s.space = v;
      }
    }
    r.reject_unknown();
    spec.scenes.push_back(s);
  }

  // Planners.
  const toml::array* planners = top.array_of_tables("planner", true);
  if (planners->empty()) top.fail("planner", "at least one [[planner]] is required");
  std::set<std::string> labels;
  for (std::size_t i = 0; i < planners->size(); ++i) {
    const toml::table& t = *planners->get(i)->as_table();
    const std::string path = "planner[" + std::to_string(i + 1) + "]";
    TableReader r(t, path, source);
    PlannerSpec p;
    p.algorithm = r.string("name");
    p.label = r.string_or("label", p.algorithm);
    if (p.label.empty() || p.label.find_first_of(",\"\n/") != std::string::npos)
      r.fail("label", "must be non-empty, without commas, quotes, slashes or line breaks",
             r.find("label") ? r.find("label") : r.find("name"));
    if (!labels.insert(p.label).second)
      r.fail("label", "planner '" + p.label + "' is listed twice: give each a distinct label",
             r.find("label") ? r.find("label") : r.find("name"));
    try {
      (void)make_algorithm(p.algorithm, PlannerSettings{});
    } catch (const InputError& e) {
      r.fail("name", e.rule(), r.find("name"));
    }
    // Every other key is a [planner] key of a scene file: checked now on the defaults.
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
    spec.planners.push_back(p);
  }

  // Jobs.
  if (const toml::table* jobs = top.subtable("jobs", true)) {
    TableReader r(*jobs, "jobs", source);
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
  top.reject_unknown();
  return spec;
}

std::vector<CampaignScene> materialize_scenes(const CampaignSpec& spec) {
  namespace fs = std::filesystem;
  std::vector<CampaignScene> out;
  std::set<std::string> ids;
  const fs::path base = fs::path(spec.source).parent_path();
  for (std::size_t i = 0; i < spec.scenes.size(); ++i) {
    const SceneSourceSpec& s = spec.scenes[i];
    const std::string field = "scenes[" + std::to_string(i + 1) + "]";
    auto add = [&](CampaignScene c) {
      std::string id = c.id;
      for (int k = 2; !ids.insert(c.id).second; ++k) c.id = id + "-" + std::to_string(k);
      out.push_back(std::move(c));
    };
    for (const std::string& f : s.files) {
      const fs::path p = fs::path(f).is_absolute() ? fs::path(f) : base / f;
      std::ifstream in(p, std::ios::binary);
      if (!in) throw InputError(spec.source, field + ".files", "cannot open scene file " + p.string());
      std::ostringstream ss;
      ss << in.rdbuf();
      CampaignScene c;
      c.family = "file";
      c.origin = f;
      c.text = ss.str();
      try {
        c.id = file_safe(parse_scene(c.text, p.string()).name);
      } catch (const InputError& e) {
        throw InputError(spec.source, field + ".files", std::string("scene ") + e.what());
      }
      add(std::move(c));
    }
    for (std::size_t k = 0; k < s.drones.size(); ++k) {
      for (std::uint64_t seed = s.seed_first;; ++seed) {
        GenerateOptions g;
        g.family = s.family;
        g.drones = s.drones[k];
        g.obstacles = s.obstacles.size() == 1 ? s.obstacles[0] : s.obstacles[k];
        g.seed = seed;
        g.space = s.space;
        CampaignScene c;
        c.family = s.family;
        c.seed = seed;
        c.id = s.family + "-n" + std::to_string(g.drones) + "-m" + std::to_string(g.obstacles) +
               "-s" + std::to_string(seed);
        c.origin = generate_command(g);
        try {
          c.text = generate_scene_toml(g);
        } catch (const InputError& e) {
          throw InputError(spec.source, field, e.rule() + " (" + c.origin + ")");
        }
        add(std::move(c));
        if (seed == s.seed_last) break;
      }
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
  return scene;
}

std::vector<CampaignJob> make_jobs(const CampaignSpec& spec, const std::vector<CampaignScene>& scenes) {
  std::vector<CampaignJob> jobs;
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    for (std::size_t p = 0; p < spec.planners.size(); ++p) {
      CampaignJob probe;
      probe.scene = static_cast<int>(s), probe.planner = static_cast<int>(p);
      Scene scene;
      try {
        scene = job_scene(spec, scenes, probe);
        validate_scene(scene);
        if (spec.action != CampaignAction::kPlan) check_airframe_can_fly(scene);
      } catch (const InputError& e) {
        throw InputError(spec.source, "planner[" + std::to_string(p + 1) + "]",
                         "with scene " + scenes[s].id + ": " + e.what());
      }
      // The cost of a job grows with the evaluations of every drone, each against the paths
      // before it, and with the flights. Factors measured on the headline campaign's first jobs
      // (docs/campaigns.md): a segment-cost evaluation costs about 20 waypoint-cost ones, and a
      // drone's flight about 2e5 of them.
      const std::string& algorithm = spec.planners[p].algorithm;
      const auto [pop, iters] = population_and_iterations(algorithm, scene.planner);
      const double n = static_cast<double>(scene.drones.size());
      double evals = static_cast<double>(pop) * iters;
      if (algorithm == "ompl-rrtstar") evals = 50.0 * scene.planner.ompl_iterations;
      else if (algorithm == "recommended" || scene.planner.cost == CostModel::kSegment) evals *= 20;
      const double flights = spec.action == CampaignAction::kValidate ? spec.trials
                             : spec.action == CampaignAction::kFly    ? 1 : 0;
      const double weight = n * evals * (1 + 0.05 * n) * (1 + 0.02 * scene.obstacles.size()) +
                            flights * n * 2e5;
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

TimeLeft::Class& TimeLeft::of(int planner) {
  if (planner < 0) throw std::invalid_argument("TimeLeft: negative planner index");
  if (planners_.size() <= static_cast<std::size_t>(planner)) planners_.resize(planner + 1);
  return planners_[planner];
}

void TimeLeft::pending(int planner, double weight) { of(planner).left_weight += weight; }

void TimeLeft::finished(int planner, double weight, double seconds) {
  Class& c = of(planner);
  c.done_weight += weight, c.done_seconds += seconds, c.left_weight -= weight;
}

double TimeLeft::seconds(double elapsed) const {
  double weight = 0, seconds = 0;
  for (const Class& c : planners_) weight += c.done_weight, seconds += c.done_seconds;
  if (weight <= 0 || seconds <= 0) return 0;
  double left = 0;  // Job seconds still to run.
  for (const Class& c : planners_)
    left += std::max(0.0, c.left_weight) *
            (c.done_weight > 0 ? c.done_seconds / c.done_weight : seconds / weight);
  return left * elapsed / seconds;
}

const std::string& results_header() {
  static const std::string h =
      "job,scene,family,scene_seed,drones,obstacles,planner,algorithm,seed,action,status,reason,"
      "drone,certified,uncertified_because,fv,f_pl,f_oc,f_mc,evaluations,planned_length,"
      "straight_length,length_ratio,plan_clearance,plan_separation,flights,formation_pass,"
      "drone_pass,failures,reached_goal,arrival_time,min_clearance,min_separation,"
      "max_cross_track,max_tilt_deg,plan_seconds,fly_seconds";
  return h;
}

namespace {

class JobStopped : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Per drone, what the flights of the job gave (one flight for fly, K for validate).
struct DroneFlown {
  int flights = 0, passed = 0, reached = 0;
  std::set<std::string> failures;
  double arrival_time = -1, min_clearance = INFINITY, min_separation = INFINITY;
  double max_cross_track = 0, max_tilt = 0;
};

void add_flight(std::vector<DroneFlown>& out, const std::vector<DroneSummary>& drones) {
  out.resize(drones.size());
  for (std::size_t i = 0; i < drones.size(); ++i) {
    const DroneSummary& d = drones[i];
    DroneFlown& f = out[i];
    ++f.flights;
    if (d.failures.empty()) ++f.passed;
    if (d.reached_goal) ++f.reached;
    f.failures.insert(d.failures.begin(), d.failures.end());
    if (d.arrival_time >= 0) f.arrival_time = std::max(f.arrival_time, d.arrival_time);
    f.min_clearance = std::min(f.min_clearance, d.min_clearance);
    f.min_separation = std::min(f.min_separation, d.min_separation);
    f.max_cross_track = std::max(f.max_cross_track, d.max_cross_track);
    f.max_tilt = std::max(f.max_tilt, d.max_tilt_deg);
  }
}

}  // namespace

JobOutcome run_job(const CampaignSpec& spec, const std::vector<CampaignScene>& scenes,
                   const CampaignJob& job, const std::atomic<bool>* cancel) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const auto deadline = t0 + std::chrono::duration_cast<clock::duration>(
                                 std::chrono::duration<double>(spec.timeout));
  JobOutcome out;
  out.index = job.index;
  std::atomic<bool> stop{false};
  std::string stop_reason;
  // Raises `stop` (for flights) when the caller cancels or the job's time is up.
  auto check = [&]() -> bool {
    if (stop.load()) return true;
    if (cancel && cancel->load()) stop_reason = "cancelled", stop.store(true);
    else if (clock::now() > deadline)
      stop_reason = "timeout: over " + g6(spec.timeout) + " s of wall time", stop.store(true);
    return stop.load();
  };

  SwarmPlan plan;
  bool planned = false;
  double plan_seconds = 0, fly_seconds = 0;
  int flights = 0, formation_pass = 0;
  std::vector<DroneFlown> flown;
  Scene scene;
  try {
    scene = job_scene(spec, scenes, job);
    const auto algorithm = make_algorithm(spec.planners[job.planner].algorithm, scene.planner);
    const auto tp = clock::now();
    plan = plan_swarm(scene, *algorithm, job.seed, [&](int, const DronePlan&) {
      if (check()) throw JobStopped(stop_reason);
    });
    plan_seconds = std::chrono::duration<double>(clock::now() - tp).count();
    planned = true;
    const auto tf = clock::now();
    if (spec.action == CampaignAction::kFly) {
      FlightOptions fo;
      fo.keep_log = false, fo.keep_mjcf = false;
      fo.cancel = &stop;
      fo.on_progress = [&](double, double) { check(); };
      const FlightResult r = fly(scene, plan.paths(), fo);
      if (stop.load()) throw JobStopped(stop_reason);
      if (!r.error.empty()) throw std::runtime_error("flight stopped: " + r.error);
      flights = 1;
      formation_pass = r.summary.pass ? 1 : 0;
      add_flight(flown, r.summary.drones);
    } else if (spec.action == CampaignAction::kValidate) {
      ValidationOptions vo;
      vo.trials = spec.trials;
      vo.seed = scene.disturbance.seed;
      vo.threads = 1;
      vo.cancel = &stop;
      vo.on_progress = [&](int, int, int) { check(); };
      const ValidationRun run = validate_plan(scene, plan.paths(), vo);
      if (stop.load() || run.cancelled) throw JobStopped(stop_reason.empty() ? "cancelled" : stop_reason);
      for (const TrialRecord& t : run.trials) {
        if (!t.error.empty())
          throw std::runtime_error("trial " + std::to_string(t.trial + 1) + " flight stopped: " + t.error);
        ++flights;
        if (t.pass) ++formation_pass;
        add_flight(flown, t.drones);
      }
    }
    fly_seconds = std::chrono::duration<double>(clock::now() - tf).count();
  } catch (const JobStopped& e) {
    out.cancelled = std::string(e.what()) == "cancelled";
    out.failed = !out.cancelled;
    out.reason = e.what();
  } catch (const std::exception& e) {
    out.failed = true;
    out.reason = e.what();
  }
  out.seconds = std::chrono::duration<double>(clock::now() - t0).count();
  if (out.cancelled) return out;

  // The rows: one per drone (one without a drone when the plan did not finish).
  const CampaignScene& cs = scenes[job.scene];
  const PlannerSpec& ps = spec.planners[job.planner];
  const std::string head =
      std::to_string(job.index + 1) + "," + csv_field(cs.id) + "," + cs.family + "," +
      (cs.family == "file" ? std::string() : seed_text(cs.seed)) + "," + std::to_string(job.drones) + "," +
      std::to_string(job.obstacles) + "," + csv_field(ps.label) + "," + ps.algorithm + "," +
      seed_text(job.seed) + "," + to_string(spec.action) + "," +
      (out.failed ? "failed" : "ok") + "," + csv_field(out.reason) + ",";
  const std::string timing = "," + f3(plan_seconds) + "," + f3(fly_seconds) + "\n";
  if (!planned) {
    out.rows = head + std::string(24, ',') + timing;
    return out;
  }
  for (std::size_t i = 0; i < plan.drones.size(); ++i) {
    const DronePlan& dp = plan.drones[i];
    const DroneFeasibility& fe = plan.feasibility[i];
    const double straight = distance(scene.drones[i].goal, scene.drones[i].start);
    const double length = polyline_length(dp.path);
    std::string r = head + std::to_string(i + 1) + "," + (fe.certified ? "1" : "0") + "," +
                    csv_field(fe.why) + "," + g6(dp.cost.total) + "," + g6(dp.cost.pl) + "," +
                    g6(dp.cost.oc) + "," + g6(dp.cost.mc) + "," + std::to_string(dp.evaluations) +
                    "," + f3(length) + "," + f3(straight) + "," +
                    g6(straight > 0 ? length / straight : 1) + "," + g6(fe.min_clearance) + "," +
                    g6(fe.min_separation) + ",";
    const bool has_flight = !out.failed && flights > 0 && i < flown.size();
    if (has_flight) {
      const DroneFlown& f = flown[i];
      r += std::to_string(flights) + "," + std::to_string(formation_pass) + "," +
           std::to_string(f.passed) + "," +
           csv_field(join(std::vector<std::string>(f.failures.begin(), f.failures.end()), ";")) +
           "," + std::to_string(f.reached) + "," + g6(f.arrival_time) + "," + g6(f.min_clearance) +
           "," + g6(f.min_separation) + "," + g6(f.max_cross_track) + "," + g6(f.max_tilt);
    } else {
      r += "0,,,,,,,,,";
    }
    out.rows += r + timing;
  }
  return out;
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') cur += '"', ++i;
      else if (c == '"') quoted = false;
      else cur += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(cur), cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

namespace {

// One job, read back from its rows.
struct JobRow {
  std::string family, planner;
  int drones = 0;
  bool failed = false;
  std::string reason, key;
  int flights = 0, formation_pass = 0;
  int drone_rows = 0, certified = 0;
  // Drones by plan certificate and flight: [certified][flown safe in every flight].
  int cert_flight[2][2] = {{0, 0}, {0, 0}};
  std::map<std::string, int> failure_codes;  // Drones that failed in flight, by verdict code.
  double plan_seconds = 0;
  double length_ratio_sum = 0;
};

std::vector<JobRow> read_jobs(const std::vector<std::string>& rows) {
  static const std::vector<std::string> cols = split_csv_line(results_header());
  auto col = [&](const char* name) {
    return static_cast<std::size_t>(std::find(cols.begin(), cols.end(), name) - cols.begin());
  };
  const std::size_t c_job = col("job"), c_family = col("family"), c_planner = col("planner"),
                    c_drones = col("drones"), c_status = col("status"), c_reason = col("reason"),
                    c_drone = col("drone"), c_cert = col("certified"), c_flights = col("flights"),
                    c_fpass = col("formation_pass"), c_dpass = col("drone_pass"),
                    c_ratio = col("length_ratio"), c_plan_s = col("plan_seconds"),
                    c_scene = col("scene"), c_seed = col("seed"), c_failures = col("failures");
  std::map<std::string, JobRow> jobs;
  std::vector<std::string> order;
  for (const std::string& line : rows) {
    const auto f = split_csv_line(line);
    if (f.size() != cols.size()) continue;
    const std::string& id = f[c_job];
    auto it = jobs.find(id);
    if (it == jobs.end()) {
      JobRow j;
      j.family = f[c_family], j.planner = f[c_planner];
      j.drones = std::atoi(f[c_drones].c_str());
      j.failed = f[c_status] == "failed";
      j.reason = f[c_reason];
      j.key = f[c_scene] + "/" + f[c_planner] + "/" + f[c_seed];
      j.flights = std::atoi(f[c_flights].c_str());
      j.formation_pass = std::atoi(f[c_fpass].c_str());
      j.plan_seconds = std::atof(f[c_plan_s].c_str());
      it = jobs.emplace(id, j).first;
      order.push_back(id);
    }
    JobRow& j = it->second;
    if (f[c_drone].empty()) continue;
    ++j.drone_rows;
    j.certified += f[c_cert] == "1";
    const int flights = std::atoi(f[c_flights].c_str()), passed = std::atoi(f[c_dpass].c_str());
    if (flights > 0) {
      ++j.cert_flight[f[c_cert] == "1"][passed == flights];
      std::stringstream codes(f[c_failures]);
      for (std::string code; std::getline(codes, code, ';');)
        if (!code.empty()) ++j.failure_codes[code];
    }
    j.length_ratio_sum += std::atof(f[c_ratio].c_str());
  }
  std::vector<JobRow> out;
  for (const auto& id : order) out.push_back(jobs[id]);
  return out;
}

std::string percent_ci(long long k, long long n) {
  if (n == 0) return "-";
  const Interval ci = wilson_interval(k, n);
  char b[96];
  std::snprintf(b, sizeof b, "%.1f %% [%.1f, %.1f] (%lld/%lld)", 100.0 * k / n, 100 * ci.lower,
                100 * ci.upper, k, n);
  return b;
}

struct Group {
  long long jobs = 0, failed = 0, flights = 0, formation_pass = 0;
  long long drone_rows = 0, certified = 0, certified_formations = 0;
  long long cert_flight[2][2] = {{0, 0}, {0, 0}};  // Drones: [certified][flown safe].
  std::map<std::string, long long> failure_codes;
  std::vector<double> plan_seconds;
  double ratio_sum = 0;
  void add(const JobRow& j) {
    ++jobs;
    for (int c = 0; c < 2; ++c)
      for (int f = 0; f < 2; ++f) cert_flight[c][f] += j.cert_flight[c][f];
    for (const auto& [code, n] : j.failure_codes) failure_codes[code] += n;
    if (j.failed) ++failed;
    flights += j.flights;
    formation_pass += j.formation_pass;
    drone_rows += j.drone_rows;
    certified += j.certified;
    if (!j.failed && j.drone_rows > 0 && j.certified == j.drone_rows) ++certified_formations;
    if (!j.failed) plan_seconds.push_back(j.plan_seconds);
    ratio_sum += j.length_ratio_sum;
  }
  long long drones_safe() const { return cert_flight[0][1] + cert_flight[1][1]; }
  long long drones_failed() const { return cert_flight[0][0] + cert_flight[1][0]; }
  long long drones_flown() const { return drones_safe() + drones_failed(); }
};

std::string group_row(const std::string& a, const std::string& b, const Group& g, bool flown) {
  std::string r = "| " + a + " | " + b + " | " + std::to_string(g.jobs) + " | " +
                  std::to_string(g.failed) + " | ";
  if (flown)
    r += percent_ci(g.formation_pass, g.flights) + " | " +
         (g.drones_flown() ? fmt("%.1f %%", 100.0 * g.drones_safe() / g.drones_flown()) : "-") + " | ";
  r += percent_ci(g.certified_formations, g.jobs) + " | " +
       (g.drone_rows ? fmt("%.1f %%", 100.0 * g.certified / g.drone_rows) : "-") + " | ";
  if (g.plan_seconds.empty()) r += "- | - | ";
  else r += f3(median(g.plan_seconds)) + " | " + f3(quantile(g.plan_seconds, 0.9)) + " | ";
  r += (g.drone_rows ? fmt("%.3f", g.ratio_sum / g.drone_rows) : "-") + " |\n";
  return r;
}

// Per planner: how the plan certificate foretold the flight, drone by drone, and why drones
// failed in flight (a drone counts once under each verdict code it received).
std::string flight_tables(const std::vector<std::string>& planners, std::map<std::string, Group>& by_planner) {
  std::ostringstream o;
  o << "\n## Plan certificate against flight (drones)\n\n"
       "A certified drone that fails in flight is the tracker's or the physics' doing (or a "
       "conflict in time the certificate does not see); an uncertified one that flies safe was "
       "lucky, or the certificate's margins are wider than the flight needed.\n\n"
       "| planner | drones flown | certified, flown safe | certified, failed in flight | "
       "not certified, flown safe | not certified, failed in flight |\n|---|---|---|---|---|---|\n";
  auto share = [](long long k, long long n) {
    return std::to_string(k) + (n ? fmt(" (%.1f %%)", 100.0 * k / n) : "");
  };
  std::set<std::string> codes;
  for (const std::string& p : planners) {
    if (!by_planner.count(p)) continue;
    const Group& g = by_planner[p];
    const long long n = g.drones_flown();
    o << "| " << p << " | " << n << " | " << share(g.cert_flight[1][1], n) << " | "
      << share(g.cert_flight[1][0], n) << " | " << share(g.cert_flight[0][1], n) << " | "
      << share(g.cert_flight[0][0], n) << " |\n";
    for (const auto& [code, n] : g.failure_codes) codes.insert(code);
  }
  if (codes.empty()) return o.str();
  // The verdict's codes (docs/flight.md), contacts first; any other code after them.
  std::vector<std::string> order;
  for (const char* c : {"obstacle_contact", "ground_contact", "drone_contact", "clearance",
                        "ground_clearance", "separation", "corridor", "tilt", "space", "not_arrived"})
    if (codes.erase(c)) order.push_back(c);
  order.insert(order.end(), codes.begin(), codes.end());
  o << "\n## Why drones failed in flight\n\nDrones that failed in a flight, by the verdict's "
       "codes (docs/flight.md); one drone usually has several (a contact, then a tilt and no "
       "arrival).\n\n| planner | drones failed |";
  for (const std::string& c : order) o << " " << c << " |";
  o << "\n|---|---|";
  for (std::size_t i = 0; i < order.size(); ++i) o << "---|";
  o << "\n";
  for (const std::string& p : planners) {
    if (!by_planner.count(p)) continue;
    const Group& g = by_planner[p];
    o << "| " << p << " | " << g.drones_failed() << " |";
    for (const std::string& c : order) {
      const auto it = g.failure_codes.find(c);
      o << " " << (it == g.failure_codes.end() ? 0 : it->second) << " |";
    }
    o << "\n";
  }
  return o.str();
}

}  // namespace

std::string campaign_summary(const CampaignSpec& spec, const std::vector<std::string>& rows) {
  const std::vector<JobRow> jobs = read_jobs(rows);
  const bool flown = spec.action != CampaignAction::kPlan;
  std::map<std::pair<std::string, std::string>, Group> by_family, by_size;
  std::map<std::tuple<std::string, std::string, int>, Group> by_cell;  // planner, family, drones
  std::map<std::string, Group> by_planner;
  std::vector<std::string> planners, families;
  for (const PlannerSpec& p : spec.planners) planners.push_back(p.label);
  std::map<std::string, std::set<int>> sizes;
  for (const JobRow& j : jobs) {
    by_family[{j.planner, j.family}].add(j);
    by_size[{j.planner, std::to_string(j.drones)}].add(j);
    by_cell[{j.planner, j.family, j.drones}].add(j);
    by_planner[j.planner].add(j);
    if (std::find(families.begin(), families.end(), j.family) == families.end())
      families.push_back(j.family);
    sizes[j.planner].insert(j.drones);
  }
  std::set<int> all_sizes;
  for (const auto& [p, s] : sizes) all_sizes.insert(s.begin(), s.end());

  std::ostringstream o;
  o << "# Campaign " << spec.name << "\n\n"
    << jobs.size() << " jobs, action " << to_string(spec.action)
    << (spec.action == CampaignAction::kValidate ? " (" + std::to_string(spec.trials) + " flights a job" +
                                                        (spec.turbulence.empty() ? "" : ", turbulence " + spec.turbulence) + ")"
        : spec.action == CampaignAction::kFly && !spec.turbulence.empty() ? " (turbulence " + spec.turbulence + ")"
        : "")
    << ", planning seeds " << spec.seed_first << " to " << spec.seed_last << ".\n\n";
  const std::string head =
      std::string(flown ? "| jobs | failed jobs | formation flown safe, 95 % CI | drones flown safe | "
                        : "| jobs | failed jobs | ") +
      "formation certified, 95 % CI | drones certified | plan time p50 (s) | p90 (s) | length ratio |\n";
  const std::string rule = flown ? "|---|---|---|---|---|---|---|---|---|---|---|\n"
                                 : "|---|---|---|---|---|---|---|---|---|\n";
  o << "Formation flown safe: every drone of the formation passes the flight verdict "
       "(docs/flight.md); a job's flights are one (fly) or its trials (validate). Certified: "
       "every path meets the plan certificate. Drones flown safe: drones that pass in every "
       "flight of their job. Plan time is per job (the whole formation). "
       "Length ratio: planned length over the straight start-goal distance, mean over drones. "
       "Failed jobs (exception, divergence, timeout) count as neither.\n\n";
  o << "## By planner\n\n| planner | families | " << head.substr(2) << rule;
  for (const std::string& p : planners)
    if (by_planner.count(p)) o << group_row(p, "all", by_planner[p], flown);
  o << "\n## By planner and family\n\n| planner | family | " << head.substr(2) << rule;
  for (const std::string& f : families)
    for (const std::string& p : planners)
      if (by_family.count({p, f})) o << group_row(p, f, by_family[{p, f}], flown);
  o << "\n## By planner and swarm size\n\n| planner | drones | " << head.substr(2) << rule;
  for (int n : all_sizes)
    for (const std::string& p : planners)
      if (by_size.count({p, std::to_string(n)}))
        o << group_row(p, std::to_string(n), by_size[{p, std::to_string(n)}], flown);
  // Every (family, swarm size) at a glance: the success the figure shows, as numbers.
  std::vector<std::pair<std::string, int>> cells;
  for (const std::string& f : families)
    for (int n : all_sizes)
      for (const std::string& p : planners)
        if (by_cell.count({p, f, n})) {
          cells.push_back({f, n});
          break;
        }
  o << "\n## " << (flown ? "Formation flown safe" : "Formation certified")
    << " by family and swarm size\n\nSuccesses of jobs (and %), failed jobs left out.\n\n| planner |";
  for (const auto& [f, n] : cells) o << " " << f << " " << n << " |";
  o << "\n|---|";
  for (std::size_t i = 0; i < cells.size(); ++i) o << "---|";
  o << "\n";
  for (const std::string& p : planners) {
    o << "| " << p << " |";
    for (const auto& [f, n] : cells) {
      const auto it = by_cell.find({p, f, n});
      if (it == by_cell.end()) {
        o << " - |";
        continue;
      }
      const Group& g = it->second;
      const long long k = flown ? g.formation_pass : g.certified_formations;
      const long long m = flown ? g.flights : g.jobs - g.failed;
      o << " " << k << "/" << m << (m ? fmt(" (%.0f %%)", 100.0 * k / m) : "") << " |";
    }
    o << "\n";
  }
  if (flown) o << flight_tables(planners, by_planner);
  int failed = 0;
  for (const JobRow& j : jobs) failed += j.failed;
  if (failed > 0) {
    o << "\n## Failed jobs\n\n";
    int shown = 0;
    for (const JobRow& j : jobs)
      if (j.failed && shown++ < 30) o << "- " << j.key << ": " << j.reason << "\n";
    if (failed > 30) o << "- ... and " << failed - 30 << " more (results.csv, status = failed)\n";
  }
  return o.str();
}

FigureOutcome write_campaign_figures(const CampaignSpec& spec, const std::vector<std::string>& rows,
                                     const std::string& dir) {
  // Failed jobs count as neither success nor failure (as in summary.md): they are left out.
  std::vector<JobRow> jobs = read_jobs(rows);
  jobs.erase(std::remove_if(jobs.begin(), jobs.end(), [](const JobRow& j) { return j.failed; }), jobs.end());
  const bool flown = spec.action != CampaignAction::kPlan;
  std::vector<std::string> planners, families;
  std::map<std::tuple<std::string, std::string, int>, Group> g;
  for (const JobRow& j : jobs) {
    if (std::find(planners.begin(), planners.end(), j.planner) == planners.end()) planners.push_back(j.planner);
    if (std::find(families.begin(), families.end(), j.family) == families.end()) families.push_back(j.family);
    g[{j.family, j.planner, j.drones}].add(j);
  }
  if (jobs.empty()) return {false, {}, "no job finished without failing"};
  // One panel per family, then every family together (when there are several).
  const std::string all = "all families";
  if (families.size() > 1) {
    for (const JobRow& j : jobs) g[{all, j.planner, j.drones}].add(j);
    families.push_back(all);
  }
  // One data block per (family, planner): drones, success %, its CI, median plan time.
  std::set<int> sizes;
  for (const JobRow& j : jobs) sizes.insert(j.drones);
  const double jitter = 0.012 * std::max(1, *sizes.rbegin() - *sizes.begin() + 2);
  auto pi_of = [&](const std::string& p) {
    return std::find(planners.begin(), planners.end(), p) - planners.begin();
  };
  std::string xtics;
  for (int n : sizes) xtics += (xtics.empty() ? "" : ", ") + std::to_string(n);
  std::ostringstream data;
  for (const std::string& f : families)
    for (const std::string& p : planners) {
      data << "# " << f << " " << p << "\n";
      for (const auto& [k, v] : g) {
        if (std::get<0>(k) != f || std::get<1>(k) != p) continue;
        const long long kk = flown ? v.formation_pass : v.certified_formations;
        const long long nn = flown ? v.flights : v.jobs;
        const Interval ci = nn ? wilson_interval(kk, nn) : Interval{0, 0};
        // Planners side by side around each swarm size, so that their intervals do not hide
        // one another.
        const double shift = (static_cast<double>(pi_of(p)) - (planners.size() - 1) / 2.0) * jitter;
        data << std::get<2>(k) + shift << " " << (nn ? 100.0 * kk / nn : 0) << " " << 100 * ci.lower << " "
             << 100 * ci.upper << " " << std::max(1e-3, median(v.plan_seconds)) << "\n";
      }
      data << "\n\n";
    }
  std::ofstream(std::filesystem::path(dir) / "campaign.dat") << data.str();
  // The panels, then one slot for the legend shared by all of them.
  const std::size_t slots = families.size() + 1;
  const int cols = static_cast<int>(std::min<std::size_t>(slots, 3));
  const int rws = static_cast<int>((slots + cols - 1) / cols);
  std::ostringstream gp;
  gp << "# Generated by swarmsim campaign; run `gnuplot campaign.gp` in this folder.\n"
     << "set terminal pngcairo size " << 480 * cols << "," << 380 * rws + 40 << " font 'sans,10'\n"
     << "unset key\nset grid\nset xtics (" << xtics << ")\n"
     << "set xrange [" << *sizes.begin() - 0.5 - 0.05 * (*sizes.rbegin() - *sizes.begin()) << ":"
     << *sizes.rbegin() + 0.5 + 0.05 * (*sizes.rbegin() - *sizes.begin()) << "]\n";
  auto panels = [&](const std::string& name, const std::string& ylabel, const std::string& setup,
                    const std::string& using_cols, const std::string& style) {
    gp << "set output '" << name << ".png.part'\n" << setup
       << "set multiplot layout " << rws << "," << cols << " title '" << ylabel << "'\n";
    for (std::size_t fi = 0; fi < families.size(); ++fi) {
      gp << "set title '" << families[fi] << "'\nset xlabel 'drones'\nplot ";
      for (std::size_t pi = 0; pi < planners.size(); ++pi) {
        const std::size_t index = fi * planners.size() + pi;
        gp << (pi ? ", " : "") << "'campaign.dat' index " << index << " using " << using_cols
           << " " << style << " lw 2 pt 7 lc " << pi + 1 << " title '" << planners[pi] << "'";
      }
      gp << "\n";
    }
    // The legend: the planners' styles, drawn with no data in a frameless panel.
    gp << "set key center center font ',11' spacing 1.4\nunset border\nunset tics\nunset grid\n"
          "unset title\nunset xlabel\nunset ylabel\nset yrange [0:1]\nunset logscale y\nplot ";
    for (std::size_t pi = 0; pi < planners.size(); ++pi)
      gp << (pi ? ", " : "") << "NaN with linespoints lw 2 pt 7 lc " << pi + 1 << " title '"
         << planners[pi] << "'";
    gp << "\nunset multiplot\nset output\nunset key\nset border\nset tics\nset grid\n"
       << "set xtics (" << xtics << ")\nset xlabel 'drones'\n";
  };
  panels("success_vs_drones", "formation flown safe (certified when plan only), % with 95 % CI",
         "set yrange [0:105]\nunset logscale y\nset ylabel '%'\n", "1:2:3:4",
         "with yerrorlines");
  panels("plan_time_vs_drones", "median planning time per job (s)",
         "set autoscale y\nset logscale y\nset ylabel 's'\n", "1:5", "with linespoints");
  std::ofstream(std::filesystem::path(dir) / "campaign.gp") << gp.str();
  return run_gnuplot(dir, "campaign.gp", {"success_vs_drones", "plan_time_vs_drones"});
}

}  // namespace swarmsim
