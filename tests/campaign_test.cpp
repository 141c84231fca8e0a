// swarmsim campaign: campaign files, job lists, results that do not depend on threads or MPI
// ranks, kill-and-resume, and bad input (one line, exit 2, nothing written).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "common/error.h"
#include "experiment/campaign.h"
#include "experiment/campaign_log.h"
#include "experiment/campaign_manifest.h"
#include "experiment/statistics.h"
#include "campaign_outputs.h"
#include "test_util.h"

namespace swarmsim {
namespace {

using testing::read_text;
using testing::run_shell;
using testing::run_swarmsim;
using testing::source_path;
using testing::temp_dir;
using testing::without_timings;
using testing::write_text;
namespace fs = std::filesystem;

const char* kTiny = R"(name = "tiny"
[[scenes]]
family = "lanes"
drones = [1, 2]
obstacles = 2
seeds = [3, 4]
space = [500, 500, 150]
[[planner]]
name = "cmaes-shortcut"
recommended_iterations = 20
[[planner]]
name = "pso"
label = "pso-small"
population = 10
iterations = 10
[jobs]
action = "plan"
seeds = [1, 3]
)";

TEST(CampaignFile, JobsAreScenesTimesPlannersTimesSeeds) {
  const CampaignSpec spec = parse_campaign(kTiny, "tiny.toml");
  ASSERT_EQ(spec.planners.size(), 2u);
  EXPECT_EQ(spec.planners[1].label, "pso-small");
  EXPECT_EQ(spec.action, CampaignAction::kPlan);
  const auto scenes = materialize_scenes(spec);
  // Two sizes x scene seeds 3..4.
  ASSERT_EQ(scenes.size(), 4u);
  EXPECT_EQ(scenes[0].id, "lanes-n1-m2-s3");
  EXPECT_EQ(scenes[3].id, "lanes-n2-m2-s4");
  const auto jobs = make_jobs(spec, scenes);
  ASSERT_EQ(jobs.size(), 4u * 2u * 3u);
  std::set<std::string> keys;
  for (const auto& j : jobs) keys.insert(j.key);
  EXPECT_EQ(keys.size(), jobs.size());
  EXPECT_EQ(jobs[0].key, "lanes-n1-m2-s3/cmaes-shortcut/0x1");
  EXPECT_EQ(jobs[5].key, "lanes-n1-m2-s3/pso-small/0x3");
  // The planner's keys are applied over the scene's own settings.
  const Scene s = job_scene(spec, scenes, jobs[3]);
  EXPECT_EQ(s.planner.population, 10);
  EXPECT_EQ(s.planner.iterations, 10);
  // A larger swarm is a larger job.
  EXPECT_GT(jobs[12].weight, jobs[0].weight);
}

TEST(CampaignProgress, TimeLeftPricesEachPlannerByItsFinishedJobs) {
  TimeLeft t;
  EXPECT_EQ(t.seconds(5), 0);  // Nothing finished: no estimate.
  EXPECT_FALSE(t.known());
  // Planner 0: three jobs of weight 10; planner 1: two of weight 4; planner 2: one of 10.
  for (int i = 0; i < 3; ++i) t.pending(0, 10);
  for (int i = 0; i < 2; ++i) t.pending(1, 4);
  t.pending(2, 10);
  // Finished: one of planner 0 in 5 s (0.5 s a unit), one of planner 1 in 8 s (2 s a unit),
  // 13 job seconds in 6.5 s elapsed: two jobs at a time.
  t.finished(0, 10, 5);
  t.finished(1, 4, 8);
  EXPECT_TRUE(t.known());
  // Left: 20 units of 0 at 0.5 = 10 s, 4 of 1 at 2 = 8 s, 10 of 2 at the mean 13/14 s a unit
  // = 9.2857 s; 27.2857 job seconds over a parallelism of 2.
  EXPECT_NEAR(t.seconds(6.5), (10 + 8 + 10 * 13.0 / 14) / 2, 1e-12);
}

// summary.md's tables from hand-made rows: three fly jobs of two drones each.
TEST(CampaignSummary, CountsFormationsDronesCertificatesAndFailureCodesByHand) {
  const std::vector<std::string> cols = split_csv_line(results_header());
  auto row = [&](int job, const std::string& family, const std::string& planner, int drone,
                 bool certified, int formation_pass, bool drone_pass, const std::string& failures) {
    std::vector<std::string> f(cols.size());
    auto set = [&](const char* name, const std::string& v) {
      f.at(std::find(cols.begin(), cols.end(), name) - cols.begin()) = v;
    };
    set("job", std::to_string(job)), set("scene", family + "-s1"), set("family", family);
    set("drones", "2"), set("planner", planner), set("seed", "0x1"), set("status", "ok");
    set("drone", std::to_string(drone)), set("certified", certified ? "1" : "0");
    set("flights", "1"), set("formation_pass", std::to_string(formation_pass));
    set("drone_pass", drone_pass ? "1" : "0"), set("failures", failures);
    set("length_ratio", "1"), set("plan_seconds", "1");
    std::string line;
    for (std::size_t i = 0; i < f.size(); ++i) line += (i ? "," : "") + f[i];
    return line;
  };
  const std::vector<std::string> rows = {
      // a, lanes: certified and safe + certified and failed (formation fails).
      row(1, "lanes", "a", 1, true, 0, true, ""),
      row(1, "lanes", "a", 2, true, 0, false, "obstacle_contact;tilt"),
      // a, lanes: two uncertified drones that fly safe (formation passes).
      row(2, "lanes", "a", 1, false, 1, true, ""), row(2, "lanes", "a", 2, false, 1, true, ""),
      // b, dense: uncertified and failed + certified and safe.
      row(3, "dense", "b", 1, false, 0, false, "ground_contact"),
      row(3, "dense", "b", 2, true, 0, true, "")};
  CampaignSpec spec;
  spec.name = "hand";
  spec.planners = {{"a", "pso", ""}, {"b", "isca", ""}};
  const std::string md = campaign_summary(spec, rows);
  auto has = [&](const std::string& line) {
    EXPECT_NE(md.find(line), std::string::npos) << line << "\n" << md;
  };
  // a: 1 of 2 formations, 3 of 4 drones flown safe, 2 of 4 drones certified (1 formation).
  has("| a | all | 2 | 0 | 50.0 % [");
  has("(1/2) | 75.0 % | 50.0 % [");
  has("| lanes 2 | dense 2 |");
  has("| a | 1/2 (50 %) | - |");
  has("| b | - | 0/1 (0 %) |");
  has("| a | 4 | 1 (25.0 %) | 1 (25.0 %) | 2 (50.0 %) | 0 (0.0 %) |");
  has("| b | 2 | 1 (50.0 %) | 0 (0.0 %) | 0 (0.0 %) | 1 (50.0 %) |");
  // The codes present, contacts first: obstacle_contact, ground_contact, then tilt.
  has("| planner | drones failed | obstacle_contact | ground_contact | tilt |");
  has("| a | 1 | 1 | 0 | 1 |");
  has("| b | 1 | 0 | 1 | 0 |");
}

// The column table gives the header documented in docs/formats.md, and every row, planned or
// not, has all of its fields. A job that failed before its plan was complete once had 39 fields
// (padding of 24 commas on top of the 12 of the job and the 2 of the timings), so the summary,
// which skips a row of the wrong width, counted neither the job nor its failure.
TEST(CampaignResults, EveryRowHasTheHeadersColumnsAndAFailedPlanIsCounted) {
  EXPECT_EQ(results_header(),
            "job,scene,family,scene_seed,drones,obstacles,planner,algorithm,seed,action,status,reason,"
            "drone,certified,uncertified_because,fv,f_pl,f_oc,f_mc,evaluations,planned_length,"
            "straight_length,length_ratio,plan_clearance,plan_separation,flights,formation_pass,"
            "drone_pass,failures,reached_goal,arrival_time,min_clearance,min_separation,"
            "max_cross_track,max_tilt_deg,delay,scheduled_arrival,plan_seconds,fly_seconds");
  ASSERT_EQ(result_columns().size(), 39u);
  ASSERT_EQ(kResultColumnsBeforeSchedule + 2, result_columns().size());
  ResultRow r;
  r.job = 2, r.scene = "lanes-n3-m2-s1", r.family = "lanes", r.scene_seed = 1, r.drones = 3;
  r.obstacles = 2, r.planner = "pso", r.algorithm = "pso", r.seed = 2, r.action = "plan";
  r.failed = true, r.reason = "timeout: over 1e-06 s of wall time";
  const std::string unplanned = write_result_row(r);
  EXPECT_EQ(unplanned, "2,lanes-n3-m2-s1,lanes,0x1,3,2,pso,pso,0x2,plan,failed,timeout: over 1e-06 "
                       "s of wall time,,,,,,,,,,,,,,,,,,,,,,,,,,0.000,0.000");
  EXPECT_EQ(split_csv_line(unplanned).size(), 39u);
  CampaignSpec spec;
  spec.name = "failed";
  spec.action = CampaignAction::kPlan;
  spec.planners = {{"pso", "pso", ""}};
  const std::string md = campaign_summary(spec, {unplanned});
  EXPECT_NE(md.find("1 jobs, action plan"), std::string::npos) << md;
  EXPECT_NE(md.find("| pso | all | 1 | 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("- lanes-n3-m2-s1/pso/0x2: timeout: over 1e-06 s of wall time"), std::string::npos) << md;

  // A flown drone's row, read back and written again, is the same text; its numbers read back.
  r.failed = false, r.reason = "", r.planned = true, r.drone = 3, r.certified = false;
  r.uncertified_because = "segment 2 within 5.50 m of obstacle 1, 3.2 m", r.fv = 1.0001;
  r.evaluations = 3020, r.planned_length = 591.648, r.straight_length = 570.135;
  r.length_ratio = 591.648 / 570.135, r.plan_clearance = INFINITY, r.flights = 1;
  r.formation_pass = 0, r.drone_pass = 0, r.failures = "obstacle_contact;tilt", r.reached_goal = 0;
  r.arrival_time = -1, r.max_tilt_deg = 94.5, r.plan_seconds = 0.5214, r.fly_seconds = 0.24;
  const std::string flown = write_result_row(r);
  EXPECT_NE(flown.find(",3,0,\"segment 2 within 5.50 m of obstacle 1, 3.2 m\",1.0001,"), std::string::npos) << flown;
  EXPECT_NE(flown.find(",3020,591.648,570.135,1.03773,inf,"), std::string::npos) << flown;
  EXPECT_NE(flown.find(",1,0,0,obstacle_contact;tilt,0,-1,"), std::string::npos) << flown;
  const auto back = read_result_row(flown);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(write_result_row(*back), flown);
  EXPECT_EQ(back->drone, 3);
  EXPECT_EQ(back->uncertified_because, r.uncertified_because);
  EXPECT_TRUE(std::isinf(back->plan_clearance));
  EXPECT_DOUBLE_EQ(back->max_tilt_deg, 94.5);
  EXPECT_EQ(back->seed, 2u);
  EXPECT_FALSE(read_result_row(flown + ",extra").has_value());
  // A row of a file written before the schedule's columns (37 fields) reads, unscheduled.
  const std::string timings = ",0.521,0.240";
  ASSERT_EQ(flown.substr(flown.size() - timings.size()), timings);
  const std::string before = flown.substr(0, flown.size() - timings.size() - 2) + timings;
  ASSERT_EQ(split_csv_line(before).size(), 37u);
  const auto old = read_result_row(before);
  ASSERT_TRUE(old.has_value());
  EXPECT_FALSE(old->scheduled);
  EXPECT_EQ(write_result_row(*old), flown);
  // A scheduled drone's delay and arrival, written and read back.
  r.scheduled = true, r.delay = 2.25, r.scheduled_arrival = 133.665;
  const std::string timed = write_result_row(r);
  EXPECT_NE(timed.find(",94.5,2.25,133.665,0.521,0.240"), std::string::npos) << timed;
  const auto timed_back = read_result_row(timed);
  ASSERT_TRUE(timed_back.has_value());
  EXPECT_TRUE(timed_back->scheduled);
  EXPECT_DOUBLE_EQ(timed_back->delay, 2.25);
  EXPECT_DOUBLE_EQ(timed_back->scheduled_arrival, 133.665);
}

// A failed job is counted in `jobs` and `failed jobs` and in no other column; planning times
// are given per swarm size, never pooled over sizes. Planner a: job 1 (2 drones, both certified,
// flown safe, 0.5 s), job 2 (2 drones certified, then its flight failed), job 3 (4 drones, 2
// certified, drone 4 failed in flight, 2.0 s). Of the two jobs that did not fail: formations
// flown safe 1 of 2, drones flown safe 5 of 6, formations certified 1 of 2, drones certified 4
// of 6. Counting the failed job, as the summary once did, gave 1 of 3 and 6 of 8.
TEST(CampaignSummary, FailedJobsAreInNoDenominatorAndPlanTimesArePerSize) {
  const std::vector<std::string> cols = split_csv_line(results_header());
  auto row = [&](int job, int drones, bool failed, int drone, bool certified, int flights,
                 int formation_pass, bool drone_pass, const std::string& plan_seconds) {
    std::vector<std::string> f(cols.size());
    auto set = [&](const char* name, const std::string& v) {
      f.at(std::find(cols.begin(), cols.end(), name) - cols.begin()) = v;
    };
    set("job", std::to_string(job)), set("scene", "lanes-s" + std::to_string(job)), set("family", "lanes");
    set("drones", std::to_string(drones)), set("planner", "a"), set("seed", "0x1");
    set("status", failed ? "failed" : "ok"), set("reason", failed ? "flight stopped: bad qacc" : "");
    set("drone", std::to_string(drone)), set("certified", certified ? "1" : "0");
    set("flights", std::to_string(flights));
    if (flights > 0) {
      set("formation_pass", std::to_string(formation_pass)), set("drone_pass", drone_pass ? "1" : "0");
      set("failures", drone_pass ? "" : "tilt");
    }
    set("length_ratio", "1"), set("plan_seconds", plan_seconds);
    std::string line;
    for (std::size_t i = 0; i < f.size(); ++i) line += (i ? "," : "") + f[i];
    return line;
  };
  const std::vector<std::string> rows = {
      row(1, 2, false, 1, true, 1, 1, true, "0.5"), row(1, 2, false, 2, true, 1, 1, true, "0.5"),
      row(2, 2, true, 1, true, 0, 0, false, "0.7"), row(2, 2, true, 2, true, 0, 0, false, "0.7"),
      row(3, 4, false, 1, true, 1, 0, true, "2"), row(3, 4, false, 2, true, 1, 0, true, "2"),
      row(3, 4, false, 3, false, 1, 0, true, "2"), row(3, 4, false, 4, false, 1, 0, false, "2")};
  CampaignSpec spec;
  spec.name = "failed";
  spec.planners = {{"a", "pso", ""}};
  const std::string md = campaign_summary(spec, rows);
  EXPECT_NE(md.find("| a | all | 3 | 1 | 50.0 % [9.5, 90.5] (1/2) | 83.3 % | 50.0 % [9.5, 90.5] (1/2) | "
                    "66.7 % | n=2: 0.500 / 0.500; n=4: 2.000 / 2.000 | 1.000 |"),
            std::string::npos) << md;
  EXPECT_NE(md.find("| a | 2 | 2 | 1 | 100.0 % [20.7, 100.0] (1/1) | 100.0 % | 100.0 % [20.7, 100.0] (1/1) | "
                    "100.0 % | n=2: 0.500 / 0.500 | 1.000 |"),
            std::string::npos) << md;
  EXPECT_NE(md.find("| a | 6 | 4 (66.7 %) | 0 (0.0 %) | 1 (16.7 %) | 1 (16.7 %) |"), std::string::npos) << md;
  EXPECT_NE(md.find("- lanes-s2/a/0x1: flight stopped: bad qacc"), std::string::npos) << md;
}

// The figures are written last: a directory they cannot be written to is said in the outcome,
// not thrown, so that results.csv and summary.md written before stand.
TEST(CampaignFigures, AnUnwritableDirectoryIsSaidNotThrown) {
  const std::vector<std::string> cols = split_csv_line(results_header());
  std::vector<std::string> f(cols.size());
  auto set = [&](const char* name, const std::string& v) {
    f.at(std::find(cols.begin(), cols.end(), name) - cols.begin()) = v;
  };
  set("job", "1"), set("scene", "lanes-s1"), set("family", "lanes"), set("drones", "2");
  set("planner", "a"), set("seed", "0x1"), set("status", "ok"), set("drone", "1");
  set("certified", "1"), set("flights", "1"), set("formation_pass", "1"), set("drone_pass", "1");
  set("plan_seconds", "0.5");
  std::string row;
  for (std::size_t i = 0; i < f.size(); ++i) row += (i ? "," : "") + f[i];
  CampaignSpec spec;
  spec.planners = {{"a", "pso", ""}};
  const FigureOutcome out = write_campaign_figures(spec, {row}, "/proc/swarmsim-no-such-dir");
  EXPECT_FALSE(out.drawn);
  EXPECT_EQ(out.message, "cannot write /proc/swarmsim-no-such-dir/campaign.dat");
  // No finished job: nothing to draw, said so.
  set("status", "failed");
  row.clear();
  for (std::size_t i = 0; i < f.size(); ++i) row += (i ? "," : "") + f[i];
  EXPECT_EQ(write_campaign_figures(spec, {row}, "/proc/swarmsim-no-such-dir").message,
            "no job finished without failing");
}

// A planner whose every job of a family failed still has its data block in campaign.dat (a
// missing point), so gnuplot's `index n` is the n-th (family, planner) series: an empty block is
// not counted by gnuplot, and the later series had taken the next one's data under its name.
// Planner a's only lanes job failed; b flew its lanes job safe, and both flew a crossing one.
TEST(CampaignFigures, APlannerWithNoFinishedJobInAFamilyKeepsItsBlock) {
  const std::vector<std::string> cols = split_csv_line(results_header());
  int job = 0;
  auto row = [&](const std::string& family, const std::string& planner, bool failed) {
    std::vector<std::string> f(cols.size());
    auto set = [&](const char* name, const std::string& v) {
      f.at(std::find(cols.begin(), cols.end(), name) - cols.begin()) = v;
    };
    set("job", std::to_string(++job)), set("scene", family + "-s1"), set("family", family), set("drones", "2");
    set("planner", planner), set("seed", "0x1"), set("status", failed ? "failed" : "ok");
    set("drone", "1"), set("certified", "1"), set("flights", failed ? "0" : "1");
    if (!failed) set("formation_pass", "1"), set("drone_pass", "1");
    set("plan_seconds", "0.5");
    std::string line;
    for (std::size_t i = 0; i < f.size(); ++i) line += (i ? "," : "") + f[i];
    return line;
  };
  CampaignSpec spec;
  spec.planners = {{"a", "pso", ""}, {"b", "pso", ""}};
  const std::string dir = testing::temp_dir("campaign_empty_block");
  write_campaign_figures(spec, {row("crossing", "a", false), row("crossing", "b", false),
                                row("lanes", "a", true), row("lanes", "b", false)}, dir);
  const std::string dat = testing::read_text(dir + "/campaign.dat");
  // Blocks are separated by two blank lines; every (family, planner) has one, with a row.
  std::vector<std::string> blocks;
  for (std::size_t at = 0, next; at < dat.size(); at = next + 3) {
    next = dat.find("\n\n\n", at);
    if (next == std::string::npos) break;
    blocks.push_back(dat.substr(at, next - at));
  }
  ASSERT_EQ(blocks.size(), 6u) << dat;  // crossing, lanes, all families x a, b
  for (const std::string& b : blocks) EXPECT_NE(b.find('\n'), std::string::npos) << "empty block: " << b;
  const auto lanes_a = std::find_if(blocks.begin(), blocks.end(),
                                    [](const std::string& b) { return b.rfind("# lanes a", 0) == 0; });
  ASSERT_NE(lanes_a, blocks.end()) << dat;
  EXPECT_NE(lanes_a->find("\nNaN NaN NaN NaN NaN"), std::string::npos) << *lanes_a;
  const auto lanes_b = lanes_a + 1;
  EXPECT_EQ(lanes_b->rfind("# lanes b\n2", 0), 0u) << *lanes_b;  // b's own row at 2 drones
}

// FNV-1a 64 as published (draft-eastlake-fnv test vectors): offset basis 14695981039346656037.
TEST(CampaignManifest, HashesAreStandardFnv1a64) {
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ULL);
  // The short basis (1469598103934665603) that manifests before this one used.
  EXPECT_EQ(fnv1a64_short_basis(""), 1469598103934665603ULL);
  EXPECT_EQ(fnv1a64_short_basis("a"), (1469598103934665603ULL ^ 'a') * 1099511628211ULL);
}

// A directory written with the short basis (the smoke campaign's manifest as the build before
// this fix wrote it, kept in tests/golden with the smoke.toml of then) is the same campaign;
// another job list is not.
TEST(CampaignManifest, ManifestsOfTheShortBasisStillMatch) {
  const std::string text = read_text(source_path("tests/golden/campaign-smoke/smoke-short-basis.toml"));
  const CampaignSpec spec = parse_campaign(text, "campaigns/smoke.toml");
  const auto scenes = materialize_scenes(spec);
  auto jobs = make_jobs(spec, scenes);
  const std::string old = read_text(source_path("tests/golden/campaign-smoke/manifest-short-basis.json"));
  ASSERT_NE(old.find("\"jobs_hash\": \"e961cd43f70cb383\""), std::string::npos);
  EXPECT_EQ(manifest_matches(old, spec, scenes, jobs), ManifestMatch::kSame);
  EXPECT_EQ(manifest_matches(campaign_manifest(spec, scenes, jobs, "0.1.0"), spec, scenes, jobs),
            ManifestMatch::kSame);
  EXPECT_EQ(manifest_matches("not json", spec, scenes, jobs), ManifestMatch::kUnreadable);
  jobs.pop_back();
  EXPECT_EQ(manifest_matches(old, spec, scenes, jobs), ManifestMatch::kOther);
  // Today's smoke campaign: the manifest the golden run keeps.
  const CampaignSpec now = parse_campaign(read_text(source_path("campaigns/smoke.toml")), "campaigns/smoke.toml");
  const auto now_scenes = materialize_scenes(now);
  EXPECT_EQ(campaign_manifest(now, now_scenes, make_jobs(now, now_scenes), "0.1.0"),
            read_text(source_path("tests/golden/campaign-smoke/manifest.json")));
}

TEST(CampaignFile, BadFilesNameTheFieldAndTheRule) {
  auto error_of = [](const std::string& text) -> std::string {
    try {
      const CampaignSpec spec = parse_campaign(text, "c.toml");
      make_jobs(spec, materialize_scenes(spec));
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  std::string t = kTiny;
  auto with = [&](const std::string& from, const std::string& to) {
    std::string s = t;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  EXPECT_NE(error_of(with("name = \"pso\"", "name = \"psoo\"")).find("planner[2].name"), std::string::npos);
  EXPECT_NE(error_of(with("seeds = [1, 3]", "seeds = [3, 1]")).find("empty seed range"), std::string::npos);
  EXPECT_NE(error_of(with("family = \"lanes\"", "family = \"highway\"")).find("unknown family"), std::string::npos);
  EXPECT_NE(error_of(with("population = 10", "populaton = 10")).find("population"), std::string::npos);
  EXPECT_NE(error_of(with("label = \"pso-small\"", "label = \"cmaes-shortcut\"")).find("listed twice"), std::string::npos);
  EXPECT_NE(error_of(with("action = \"plan\"", "action = \"dance\"")).find("jobs.action"), std::string::npos);
  EXPECT_NE(error_of(with("name = \"pso\"", "name = \"ompl-rrtstar\"")).find("ompl_iterations"), std::string::npos);
  EXPECT_NE(error_of(with("drones = [1, 2]", "drones = [1, 200]")).find("scenes[1]"), std::string::npos);
}

// Campaign files refused before anything is built: one that would exhaust memory (once
// std::bad_alloc, exit 1), a key that would be ignored, scenes that repeat, sizes the generator
// cannot make (each range said as the generator's own, src/scene/generate.h).
TEST(CampaignFile, RefusedBeforeAnyJobIsBuilt) {
  auto error_of = [](const std::string& text) -> std::string {
    try {
      const CampaignSpec spec = parse_campaign(text, "c.toml");
      make_jobs(spec, materialize_scenes(spec));
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  auto with = [](std::string s, const std::string& from, const std::string& to) {
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  const std::string t = kTiny;
  // 2 sizes x 50000 scene seeds = 100000 scenes (the limit), x 2 planners x 100000 planning seeds.
  EXPECT_EQ(error_of(with(with(t, "seeds = [3, 4]", "seeds = [1, 50000]"), "seeds = [1, 3]", "seeds = [1, 100000]")),
            "c.toml: field 'jobs': the campaign has 20000000000 jobs (100000 scenes x 2 planners x "
            "100000 planning seeds): at most 1000000 a campaign; split it into several");
  EXPECT_EQ(error_of(with(t, "seeds = [3, 4]", "seeds = [1, 60000]")),
            "c.toml: field 'scenes': the [[scenes]] entries make 120000 scenes: at most 100000 a campaign");
  // 2 sizes x 2 scene seeds x 2 planners x 3 planning seeds = 24 jobs, well inside.
  EXPECT_EQ(error_of(t), "");
  const std::string seed = error_of(with(t, "population = 10", "population = 10\nseed = 5"));
  EXPECT_NE(seed.find("field 'planner[2].seed'"), std::string::npos) << seed;
  EXPECT_NE(seed.find("would be ignored"), std::string::npos) << seed;
  EXPECT_NE(error_of(with(t, "drones = [1, 2]", "drones = [0]")).find("field 'scenes[1].drones': must be in [1, 1000], got 0"),
            std::string::npos);
  EXPECT_NE(error_of(with(t, "drones = [1, 2]", "drones = [1001]")).find("must be in [1, 1000], got 1001"),
            std::string::npos);
  EXPECT_NE(error_of(with(t, "obstacles = 2", "obstacles = 500")).find("field 'scenes[1].obstacles': must be in [0, 400], got 500"),
            std::string::npos);
  const std::string twice = error_of(with(t, "drones = [1, 2]", "drones = [2, 2]"));
  EXPECT_NE(twice.find("field 'scenes[1].drones': scene swarmsim scene generate --family lanes --drones 2"),
            std::string::npos) << twice;
  EXPECT_NE(twice.find("is the same scene as"), std::string::npos) << twice;
  // The same file twice, under two names.
  const std::string dir = temp_dir("campaign_same_file");
  write_text(dir + "/s.toml", read_text(source_path("scenes/paper.toml")));
  const std::string files = "[[scenes]]\nfiles = [\"s.toml\", \"./s.toml\"]\n[[planner]]\nname = \"pso\"\n"
                            "[jobs]\nseeds = [1, 1]\n";
  write_text(dir + "/c.toml", files);
  std::string same;
  try {
    const CampaignSpec spec = parse_campaign(files, dir + "/c.toml");
    materialize_scenes(spec);
  } catch (const std::exception& e) {
    same = e.what();
  }
  EXPECT_NE(same.find("field 'scenes[1].files': scene ./s.toml is the same scene as s.toml (scenes[1].files)"),
            std::string::npos) << same;
}

// jobs.log read by hand-made logs: every complete block kept, whatever else dropped and counted.
TEST(CampaignLog, KeepsEveryCompleteBlockAndCountsWhatItDrops) {
  std::vector<CampaignJob> jobs(3);
  jobs[0].key = "s/p/0x1", jobs[1].key = "s/p/0x2", jobs[2].key = "s/p/0x3";
  const std::string b1 = "#job 1 s/p/0x1\n1,a\n1,b\n#done 1\n", b2 = "#job 2 s/p/0x2\n2,a\n#done 2\n";
  // A repeated #done between two blocks, then job 3 torn mid-row.
  const JobLog stray = read_job_log(b1 + "#done 1\n" + b2 + "#job 3 s/p/0x3\n3,a", jobs);
  ASSERT_EQ(stray.rows.size(), 2u);
  EXPECT_EQ(stray.rows.at(0), (std::vector<std::string>{"1,a", "1,b"}));
  EXPECT_EQ(stray.rows.at(1), (std::vector<std::string>{"2,a"}));
  EXPECT_EQ(stray.kept, b1 + b2);
  EXPECT_EQ(stray.dropped_lines, 3u);  // "#done 1", "#job 3 ...", "3,a".
  EXPECT_EQ(stray.first_dropped_line, 5u);
  EXPECT_EQ(stray.first_dropped_text, "#done 1");
  EXPECT_FALSE(stray.torn_tail_only);
  EXPECT_EQ(job_log_notice(stray, "o/jobs.log"),
            "swarmsim campaign: o/jobs.log: 2 finished job(s) kept; dropped 3 line(s) that belong to "
            "no complete job record (the first, line 5: '#done 1'); a job whose record was dropped runs again");
  // Only a torn last block: the log is cut after the last complete one.
  const JobLog torn = read_job_log(b1 + b2 + "#job 3 s/p/0x3\n3,a\n", jobs);
  EXPECT_EQ(torn.rows.size(), 2u);
  EXPECT_TRUE(torn.torn_tail_only);
  EXPECT_EQ(torn.kept.size(), (b1 + b2).size());
  EXPECT_EQ(torn.dropped_lines, 2u);
  // A block of another job list, a #done naming another job, a job twice: each dropped alone.
  const JobLog other = read_job_log("#job 1 t/p/0x1\n1,a\n#done 1\n" + b2 + "#job 3 s/p/0x3\n3,a\n#done 2\n" +
                                        b2 + b1, jobs);
  EXPECT_EQ(other.rows.size(), 2u);
  EXPECT_EQ(other.kept, b2 + b1);
  EXPECT_EQ(other.dropped_lines, 3u + 3u + 3u);
  EXPECT_EQ(job_log_notice(read_job_log(b1 + b2, jobs), "o/jobs.log"), "");
}

// campaigns/smoke.toml (what CI runs): one process on one thread is the reference; two threads,
// two MPI ranks, and a run killed with SIGKILL then started again give the same rows.
// A campaign over flows at one level (levels = 1, scene ids ending in -l1), planned with the
// tangent planner under deconfliction "time": every row carries its drone's delay and its
// scheduled arrival, after the delay; the same planner under "space" leaves both empty.
TEST(CampaignResults, TimeDeconflictionWritesEachDronesDelayAndArrival) {
  const std::string dir = temp_dir("campaign_time");
  write_text(dir + "/c.toml", R"(name = "timed"
[[scenes]]
family = "crossing"
levels = 1
drones = [6]
obstacles = 0
seeds = [1, 1]
[[planner]]
name = "tangent"
label = "time"
deconfliction = "time"
[[planner]]
name = "tangent"
label = "space"
deconfliction = "space"
[jobs]
action = "plan"
seeds = [1, 1]
)");
  const auto r = run_swarmsim("campaign " + dir + "/c.toml --threads 1 --out " + dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::istringstream in(read_text(dir + "/out/results.csv"));
  std::string line;
  std::getline(in, line);
  int timed = 0, delayed = 0;
  while (std::getline(in, line)) {
    const auto row = read_result_row(line);
    ASSERT_TRUE(row.has_value()) << line;
    EXPECT_EQ(row->scene, "crossing-n6-m0-s1-l1");
    EXPECT_EQ(row->scheduled, row->planner == "time") << line;
    if (!row->scheduled) continue;
    ++timed;
    delayed += row->delay > 0;
    EXPECT_GE(row->delay, 0);
    EXPECT_GT(row->scheduled_arrival, row->delay + row->straight_length / 15.0 - 1e-6) << line;
    EXPECT_TRUE(row->certified) << row->uncertified_because;
  }
  EXPECT_EQ(timed, 6);
  EXPECT_GT(delayed, 0);  // Flows crossing at one level: some drone waits.
  // levels must be 1 or 2.
  write_text(dir + "/bad.toml", "[[scenes]]\nfamily = \"crossing\"\nlevels = 3\ndrones = [4]\n"
                                "obstacles = 0\nseeds = [1, 1]\n[[planner]]\nname = \"tangent\"\n");
  const auto bad = run_swarmsim("campaign " + dir + "/bad.toml --out " + dir + "/bad");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("levels"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("must be 1 or 2"), std::string::npos) << bad.output;
}

TEST(CampaignSmoke, SameRowsOnThreadsRanksAndAfterAKill) {
  const std::string dir = temp_dir("campaign");
  const std::string smoke = source_path("campaigns/smoke.toml");
  const auto ref = run_swarmsim("campaign " + smoke + " --threads 1 --out " + dir + "/ref");
  ASSERT_EQ(ref.exit_code, 0) << ref.output;
  const std::string reference = read_text(dir + "/ref/results.csv");

  // 1 - One row per job and drone: lanes 2 and 3 drones x scene seeds 1..2, crossing 4 drones x
  //     seed 1; 2 planners x planning seeds 1..2: (2 + 2 + 3 + 3 + 4) x 2 x 2 = 56 rows, 20 jobs.
  {
    std::istringstream in(reference);
    std::string header, line;
    std::getline(in, header);
    EXPECT_EQ(header, results_header());
    int rows = 0;
    std::set<std::string> jobs;
    while (std::getline(in, line)) {
      const auto f = split_csv_line(line);
      ASSERT_EQ(f.size(), split_csv_line(header).size()) << line;
      EXPECT_EQ(f[10], "ok") << line;
      jobs.insert(f[0]);
      ++rows;
    }
    EXPECT_EQ(rows, 56);
    EXPECT_EQ(jobs.size(), 20u);
    const std::string summary = read_text(dir + "/ref/summary.md");
    EXPECT_NE(summary.find("| cmaes-shortcut | lanes | 8 | 0 |"), std::string::npos) << summary;
    EXPECT_TRUE(fs::exists(dir + "/ref/success_vs_drones.png"));
    EXPECT_EQ(read_text(dir + "/ref/campaign.toml"), read_text(smoke));
  }

  // 2 - Two threads.
  const auto t2 = run_swarmsim("campaign " + smoke + " --threads 2 --out " + dir + "/t2");
  ASSERT_EQ(t2.exit_code, 0) << t2.output;
  EXPECT_EQ(without_timings(read_text(dir + "/t2/results.csv")), without_timings(reference));

  // 3 - Killed with SIGKILL once a few jobs are in the log, a block then torn by hand as a crash
  //     mid-write would leave it, and started again with the same command.
  const std::string out = dir + "/killed";
  const auto k = run_shell("( " SWARMSIM_BINARY " campaign " + smoke + " --threads 1 --out " + out +
                           " >/dev/null 2>&1 & pid=$!; "
                           "for i in $(seq 1 1200); do n=$(grep -c '^#done' " + out +
                           "/jobs.log 2>/dev/null || true); [ \"${n:-0}\" -ge 4 ] && break; sleep 0.05; done; "
                           "kill -9 $pid; wait $pid 2>/dev/null; true )");
  ASSERT_EQ(k.exit_code, 0);
  const std::string log = read_text(out + "/jobs.log");
  ASSERT_NE(log.find("#done"), std::string::npos);
  EXPECT_FALSE(fs::exists(out + "/results.csv"));  // Never written before the end.
  write_text(out + "/jobs.log", log + "#job 20 torn/block/0x1\n20,torn");
  const auto r = run_swarmsim("campaign " + smoke + " --threads 1 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("dropping an unfinished last record"), std::string::npos) << r.output;
  EXPECT_EQ(without_timings(read_text(out + "/results.csv")), without_timings(reference));
  // A third start has nothing left to do and gives the same file.
  const auto again = run_swarmsim("campaign " + smoke + " --threads 1 --out " + out);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("0 to run, 20 done before"), std::string::npos) << again.output;
  EXPECT_EQ(without_timings(read_text(out + "/results.csv")), without_timings(reference));

  // 4 - Two MPI ranks of one thread (as root, Open MPI needs to be told it may run). A build
  //     without MPI (SWARMSIM_WITH_MPI off) refuses to run as one of several ranks instead.
  //     Without mpirun, configure said so in one line (cmake/features.cmake).
  if (!SWARMSIM_TEST_MPIRUN) GTEST_SKIP() << "mpirun not installed (apt-get install openmpi-bin)";
  if (!SWARMSIM_TEST_MPI) {
    const auto no = run_shell("ASAN_OPTIONS=\"${ASAN_OPTIONS:-}:detect_leaks=0\" OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun -n 2 "
                              "--oversubscribe " SWARMSIM_BINARY " campaign " + smoke +
                              " --threads 1 --out " + dir + "/nompi 2>&1");
    EXPECT_NE(no.exit_code, 0);
    EXPECT_NE(no.output.find("built without MPI"), std::string::npos) << no.output;
    EXPECT_FALSE(fs::exists(dir + "/nompi"));
    GTEST_SKIP() << "built without MPI: the two-rank comparison needs SWARMSIM_WITH_MPI";
  }
  // Under the sanitizers (scripts/sanitize.sh), Open MPI's plugins keep allocations that
  // LeakSanitizer reports from unloaded modules, which no suppression can name: leak checks are
  // off for the ranks (every other run of this test keeps them).
  const auto mpi = run_shell("ASAN_OPTIONS=\"${ASAN_OPTIONS:-}:detect_leaks=0\" "
                             "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun -n 2 "
                             "--oversubscribe " SWARMSIM_BINARY " campaign " + smoke +
                             " --threads 1 --out " + dir + "/mpi 2>&1");
  ASSERT_EQ(mpi.exit_code, 0) << mpi.output;
  EXPECT_NE(mpi.output.find("2 rank(s) x 1 thread(s)"), std::string::npos) << mpi.output;
  EXPECT_EQ(without_timings(read_text(dir + "/mpi/results.csv")), without_timings(reference));
}

TEST(CampaignCli, ChangedCampaignAgainstItsDirectoryIsRefused) {
  const std::string dir = temp_dir("campaign_changed");
  write_text(dir + "/c.toml", kTiny);
  const auto first = run_swarmsim("campaign " + dir + "/c.toml --threads 1 --out " + dir + "/out");
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const std::string before = read_text(dir + "/out/jobs.log");
  std::string text = kTiny;
  text.replace(text.find("seeds = [1, 3]"), 14, "seeds = [1, 4]");
  write_text(dir + "/c.toml", text);
  const auto r = run_swarmsim("campaign " + dir + "/c.toml --out " + dir + "/out");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("holds another campaign"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_EQ(read_text(dir + "/out/jobs.log"), before);
}

TEST(CampaignCli, ASecondProcessOnTheSameDirectoryIsRefused) {
  const std::string dir = temp_dir("campaign_lock");
  const std::string smoke = source_path("campaigns/smoke.toml");
  const auto r = run_shell("( " SWARMSIM_BINARY " campaign " + smoke + " --threads 1 --out " + dir +
                           "/out >/dev/null 2>&1 & pid=$!; "
                           "for i in $(seq 1 600); do [ -f " + dir + "/out/jobs.log ] && break; sleep 0.05; done; " +
                           SWARMSIM_BINARY " campaign " + smoke + " --threads 1 --out " + dir +
                           "/out 2>&1; echo \"exit $?\"; kill -9 $pid; wait $pid 2>/dev/null; true )");
  EXPECT_NE(r.output.find("another swarmsim campaign is running"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("exit 2"), std::string::npos) << r.output;
}

TEST(CampaignCli, BadInputIsOneLineExitTwoNothingWritten) {
  const std::string dir = temp_dir("campaign_bad");
  auto check = [&](const std::string& text, const std::string& args, const std::string& expect) {
    write_text(dir + "/c.toml", text);
    const auto r = run_swarmsim("campaign " + dir + "/c.toml " + args);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(expect), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  };
  std::string t = kTiny;
  const std::string out = "--out " + dir + "/out";
  auto with = [&](const std::string& from, const std::string& to) {
    std::string s = t;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  check(with("name = \"pso\"", "name = \"nope\""), out, "unknown algorithm 'nope'");
  check(with("seeds = [1, 3]", "seeds = [2, 1]"), out, "empty seed range");
  check(with("family = \"lanes\"", "family = \"suburb\""), out, "unknown family 'suburb'");
  std::string huge = kTiny;  // 2e10 jobs (CampaignFile.RefusedBeforeAnyJobIsBuilt).
  huge.replace(huge.find("seeds = [3, 4]"), 14, "seeds = [1, 50000]");
  huge.replace(huge.find("seeds = [1, 3]"), 14, "seeds = [1, 100000]");
  check(huge, out, "at most 1000000 a campaign");
  // A directory named as a scene file is said to be one (it once read as an empty scene).
  fs::create_directories(dir + "/a_dir");
  check("[[scenes]]\nfiles = [\"a_dir\"]\n[[planner]]\nname = \"pso\"\n[jobs]\nseeds = [1, 1]\n", out,
        "field 'scenes[1].files': scene " + dir + "/a_dir: is a directory, not a scene file");
  EXPECT_FALSE(fs::exists(dir + "/out"));
  write_text(dir + "/file", "x");
  check(t, "--out " + dir + "/file/sub", "--out");
  check(t, "--out /proc/swarmsim-campaign", "--out");
}

// jobs.log holding a line that belongs to no complete block (a repeated #done) between
// finished jobs: every finished job is kept and the notice says so; the log is written again
// without that line. A block whose #done names another job is dropped alone, and only that job
// runs again. (The reader once stopped at the first such line, said it dropped "an unfinished
// last record" and ran every job after it again.)
TEST(CampaignCli, AStrayLineInTheLogDropsNoFinishedJob) {
  const std::string dir = temp_dir("campaign_stray");
  write_text(dir + "/c.toml", kTiny);
  const std::string run = "campaign " + dir + "/c.toml --threads 1 --out " + dir + "/o";
  ASSERT_EQ(run_swarmsim(run).exit_code, 0);
  const std::string log = read_text(dir + "/o/jobs.log");
  const std::string results = read_text(dir + "/o/results.csv");
  // The third block's #done, repeated.
  std::size_t pos = 0;
  for (int k = 0; k < 3; ++k) pos = log.find("#done ", pos + 1);
  const std::size_t eol = log.find('\n', pos) + 1;
  const std::string done_line = log.substr(pos, eol - pos);
  write_text(dir + "/o/jobs.log", log.substr(0, eol) + done_line + log.substr(eol));
  const auto r = run_swarmsim(run);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("24 finished job(s) kept; dropped 1 line(s) that belong to no complete "
                          "job record (the first, line "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("0 to run, 24 done before"), std::string::npos) << r.output;
  EXPECT_EQ(read_text(dir + "/o/jobs.log"), log);
  EXPECT_EQ(read_text(dir + "/o/results.csv"), results);  // No job ran again: timings too.

  // The third block's #done naming the fourth block's job: that block alone is dropped.
  const std::string n = done_line.substr(6, done_line.size() - 7);
  const std::size_t next = log.find("#done ", eol);
  const std::string other = log.substr(next + 6, log.find('\n', next) - next - 6);
  write_text(dir + "/o/jobs.log", log.substr(0, pos) + "#done " + other + "\n" + log.substr(eol));
  const auto r2 = run_swarmsim(run);
  ASSERT_EQ(r2.exit_code, 0) << r2.output;
  EXPECT_NE(r2.output.find("23 finished job(s) kept"), std::string::npos) << r2.output;
  EXPECT_NE(r2.output.find("1 to run, 23 done before"), std::string::npos) << r2.output;
  EXPECT_EQ(without_timings(read_text(dir + "/o/results.csv")), without_timings(results));
  EXPECT_NE(read_text(dir + "/o/jobs.log").find("#done " + n + "\n"), std::string::npos);
}

// A full disk mid-run (here a file size limit, which fails the same write with EFBIG): exit 6,
// one line saying how many finished jobs are kept and how to go on; the same command then
// resumes and gives the rows of an uninterrupted run.
TEST(CampaignCli, AFullDiskStopsWithExitSixAndTheSameCommandResumes) {
  const std::string dir = temp_dir("campaign_full");
  write_text(dir + "/c.toml", kTiny);
  ASSERT_EQ(run_swarmsim("campaign " + dir + "/c.toml --threads 1 --out " + dir + "/ref").exit_code, 0);
  const std::string run = SWARMSIM_BINARY " campaign " + dir + "/c.toml --threads 1 --out " + dir + "/o";
  const auto r = run_shell("bash -c 'trap \"\" XFSZ; ulimit -f 4; exec " + run + "' 2>&1");
  EXPECT_EQ(r.exit_code, 6) << r.output;
  const std::size_t at = r.output.find("swarmsim: error: cannot append job ");
  ASSERT_NE(at, std::string::npos) << r.output;
  const std::string line = r.output.substr(at, r.output.find('\n', at) - at);
  EXPECT_NE(line.find("run the same command again to resume"), std::string::npos) << line;
  // The jobs it says are kept are the complete blocks of the log.
  const std::size_t the = line.find("; the ") + 6;
  const int kept = std::atoi(line.c_str() + the);
  const std::string log = read_text(dir + "/o/jobs.log");
  int blocks = 0;
  for (std::size_t p = log.find("#done "); p != std::string::npos; p = log.find("#done ", p + 1)) ++blocks;
  EXPECT_GT(kept, 0);
  EXPECT_LT(kept, 24);
  EXPECT_EQ(kept, blocks) << line;
  const auto again = run_swarmsim(run.substr(std::string(SWARMSIM_BINARY).size() + 1));
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find(std::to_string(24 - kept) + " to run, " + std::to_string(kept) + " done before"),
            std::string::npos) << again.output;
  EXPECT_EQ(without_timings(read_text(dir + "/o/results.csv")), without_timings(read_text(dir + "/ref/results.csv")));
}

// A closing file that cannot be written (here a directory where results.csv goes, as an
// unwritable folder or a full disk would refuse it) is one line, exit 6, saying the finished
// jobs are kept; once the cause is gone the same command writes the same file.
TEST(CampaignCli, AClosingFileThatCannotBeWrittenKeepsTheJobsAndExitsSix) {
  const std::string dir = temp_dir("campaign_closing");
  write_text(dir + "/c.toml", kTiny);
  const std::string args = "campaign " + dir + "/c.toml --threads 1 --out " + dir + "/o";
  ASSERT_EQ(run_swarmsim(args).exit_code, 0);
  const std::string reference = read_text(dir + "/o/results.csv");
  std::filesystem::remove(dir + "/o/results.csv");
  std::filesystem::create_directory(dir + "/o/results.csv");
  const auto r = run_swarmsim(args);
  EXPECT_EQ(r.exit_code, 6) << r.output;
  EXPECT_NE(r.output.find("exists and is a directory"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("; the 24 finished jobs are kept in " + dir + "/o/jobs.log"), std::string::npos)
      << r.output;
  std::filesystem::remove(dir + "/o/results.csv");
  const auto again = run_swarmsim(args);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(without_timings(read_text(dir + "/o/results.csv")), without_timings(reference));
}

// Every job handed out comes back before the campaign ends. Rank 0 once decided it was done
// when its pool looked idle: a job finishing between "is the pool busy?" and "anything to
// take?" was recorded but its slot never given the next job, and the run ended early with
// exit 130 (measured: 2 of 60 runs of this tiny campaign on one thread). The race window is
// microseconds, so the campaign is run many times, on one thread and on two.
TEST(CampaignCli, EveryRunOfManyFinishesEveryJob) {
  const std::string dir = temp_dir("campaign_many");
  write_text(dir + "/c.toml", kTiny);
  const auto r = run_shell("cd " + dir + " && bad=0; for i in $(seq 1 40); do rm -rf o; " SWARMSIM_BINARY
                           " campaign c.toml --threads $((1 + i % 2)) --out o >/dev/null 2>&1 || "
                           "bad=$((bad+1)); [ \"$(grep -c '^#done' o/jobs.log)\" = 24 ] || bad=$((bad+1)); "
                           "done; echo \"bad $bad\"");
  EXPECT_NE(r.output.find("bad 0"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace swarmsim
