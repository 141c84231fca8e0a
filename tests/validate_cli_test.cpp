// The validate command end to end: outputs that do not depend on the thread count, a worst
// trial that `fly --disturbance-seed` replays, hand-derived odds, and bad input refused before
// anything is written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "test_util.h"

namespace swarmsim {
namespace {

namespace fs = std::filesystem;
using testing::run_swarmsim;

// Two drones in a 300 m box, one turning a corner past an obstacle; light turbulence and noisy
// GNSS, so that every trial differs (about 25 s simulated a trial).
const std::string kSceneHead = R"(name = "vcli"
[space]
lower = [0, 0, 0]
upper = [300, 200, 120]
[[obstacle]]
center = [140, 90, 60]
radius = 12
[[drone]]
start = [20, 60, 60]
goal = [200, 160, 60]
[[drone]]
start = [20, 140, 40]
goal = [260, 140, 40]
)" + testing::planner_table();

const std::string kDisturbance = R"([disturbance]
turbulence = "light"
seed = 4
[disturbance.sensor_noise]
position = 0.2
velocity = 0.05
)";

const char* kPaths = R"({"drones": [
 {"drone": 0, "waypoints": [[20, 60, 60], [200, 60, 60], [200, 160, 60]]},
 {"drone": 1, "waypoints": [[20, 140, 40], [260, 140, 40]]}]})";

const char* kHeader =
    "trial,seed,drone,reached,arrival_time,min_clearance,min_ground_clearance,min_separation,"
    "max_cross_track,max_tilt_deg,contacts,verdict,reasons,max_schedule_slip";

// Comma-separated fields, empty ones kept.
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> f(1);
  for (char c : line) {
    if (c == ',') f.emplace_back();
    else f.back() += c;
  }
  return f;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// Runs swarmsim with stdout and stderr apart.
struct Split {
  int exit_code;
  std::string out, err;
};
Split run_split(const std::string& args, const std::string& dir) {
  const std::string err_file = dir + "/stderr.txt";
  const auto r = testing::run_shell(std::string(SWARMSIM_BINARY) + " " + args + " 2>" + err_file);
  return {r.exit_code, r.output, testing::read_text(err_file)};
}

class ValidateCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::temp_dir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    scene_ = dir_ + "/s.toml";
    paths_ = dir_ + "/p.json";
    testing::write_text(scene_, kSceneHead + kDisturbance);
    testing::write_text(paths_, kPaths);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string dir_, scene_, paths_;
};

TEST_F(ValidateCliTest, OutputsDoNotDependOnThreadsAndTheWorstTrialReplays) {
  const std::string common = "validate " + scene_ + " --paths " + paths_ + " --trials 3 --seed 7";
  const auto one = run_swarmsim(common + " --threads 1 --out " + dir_ + "/d1");
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const auto two = run_swarmsim(common + " --threads 2 --out " + dir_ + "/d2");
  ASSERT_EQ(two.exit_code, 0) << two.output;

  const std::string csv = testing::read_text(dir_ + "/d1/trials.csv");
  EXPECT_EQ(csv, testing::read_text(dir_ + "/d2/trials.csv"));
  auto j1 = nlohmann::json::parse(testing::read_text(dir_ + "/d1/validation.json"));
  auto j2 = nlohmann::json::parse(testing::read_text(dir_ + "/d2/validation.json"));
  EXPECT_EQ(j1["threads"], 1);
  EXPECT_EQ(j2["threads"], 2);
  for (const char* key : {"wall_seconds", "flights_per_second", "drone_seconds_per_second", "threads"}) {
    EXPECT_TRUE(j1.contains(key)) << key;
    j1.erase(key);
    j2.erase(key);
  }
  EXPECT_EQ(j1, j2) << j1.dump(1) << "\n---\n" << j2.dump(1);
  EXPECT_EQ(j1["trials_asked"], 3);
  EXPECT_EQ(j1["trials_finished"], 3);
  EXPECT_EQ(j1["complete"], true);
  EXPECT_EQ(j1["seed"], "0x7");

  // trials.csv: the header, then 3 trials x 2 drones.
  const std::vector<std::string> rows = lines(csv);
  ASSERT_EQ(rows.size(), 1u + 3 * 2);
  EXPECT_EQ(rows[0], kHeader);
  std::map<int, std::vector<std::vector<std::string>>> by_trial;
  std::map<int, std::string> seed_of;
  double smallest = 1e300;
  int smallest_trial = -1;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const std::vector<std::string> f = split(rows[k]);
    ASSERT_EQ(f.size(), 14u) << rows[k];
    EXPECT_EQ(f[13], "") << rows[k];         // no schedule under deconfliction "space"
    const int trial = std::stoi(f[0]);
    EXPECT_EQ(std::stoi(f[2]), static_cast<int>(by_trial[trial].size()) + 1) << rows[k];  // From 1.
    by_trial[trial].push_back(f);
    if (seed_of.count(trial)) EXPECT_EQ(seed_of[trial], f[1]);
    seed_of[trial] = f[1];
    EXPECT_EQ(f[3], "1") << rows[k];         // reached
    EXPECT_EQ(f[10], "0") << rows[k];        // contacts
    EXPECT_EQ(f[11], "pass") << rows[k];
    EXPECT_EQ(f[12], "") << rows[k];
    // The closest call: to an obstacle or to the ground.
    const double clearance = std::min(std::stod(f[5]), std::stod(f[6]));
    if (clearance < smallest) smallest = clearance, smallest_trial = trial;
  }
  // Trials numbered 1 to 3.
  ASSERT_EQ(by_trial.size(), 3u);
  EXPECT_EQ(by_trial.begin()->first, 1);
  EXPECT_EQ(by_trial.rbegin()->first, 3);
  // Three different seeds, three different flights.
  EXPECT_NE(seed_of[1], seed_of[2]);
  EXPECT_NE(seed_of[2], seed_of[3]);
  EXPECT_NE(by_trial[1][0][8], by_trial[2][0][8]);  // max_cross_track

  // The worst trial of a passing run without contacts is the one of the closest call.
  const auto& worst = j1["worst_trial"];
  EXPECT_EQ(worst["drones_in_contact"], 0);
  EXPECT_EQ(worst["trial"], smallest_trial);
  const std::string seed = worst["seed"];
  EXPECT_EQ(seed, seed_of[smallest_trial]);
  EXPECT_NEAR(worst["clearance"].get<double>(), smallest, 1e-9);
  EXPECT_NE(worst["replay"].get<std::string>().find("--disturbance-seed " + seed), std::string::npos);

  // Replay it with fly: the same clearances, to the CSV's 10 significant digits.
  const auto fly = run_swarmsim("fly " + scene_ + " --paths " + paths_ + " --disturbance-seed " + seed +
                                " --out " + dir_ + "/d3");
  ASSERT_EQ(fly.exit_code, 0) << fly.output;
  const auto summary = nlohmann::json::parse(testing::read_text(dir_ + "/d3/summary.json"));
  EXPECT_EQ(summary["disturbance"]["seed"], seed);
  ASSERT_EQ(summary["drones"].size(), 2u);
  for (int i = 0; i < 2; ++i) {
    const auto& d = summary["drones"][i];
    const std::vector<std::string>& f = by_trial[smallest_trial][i];
    EXPECT_NEAR(d["min_clearance"]["value"].get<double>(), std::stod(f[5]), 1e-6) << i;
    EXPECT_NEAR(d["cross_track_error"]["max"].get<double>(), std::stod(f[8]), 1e-6) << i;
    EXPECT_NEAR(d["max_tilt_deg"]["value"].get<double>(), std::stod(f[9]), 1e-6) << i;
  }
  // Another trial's seed gives another flight (the replay is not trivially the same).
  const int other = smallest_trial % 3 + 1;
  EXPECT_GT(std::fabs(summary["drones"][1]["cross_track_error"]["max"].get<double>() -
                      std::stod(by_trial[other][1][8])),
            1e-6);

  // The odds of a 3-of-3 passing run, by hand (Wilson, z = 1.959964, z^2 = 3.841459): every
  // trial passes, lower = n / (n + z^2) = 3 / 6.841459 = 0.438503; no trial touches anything,
  // upper = z^2 / (n + z^2) = 0.561497.
  const auto& f = j1["formation"];
  EXPECT_EQ(f["p_pass"]["value"], 1.0);
  EXPECT_EQ(f["p_pass"]["count"], 3);
  EXPECT_EQ(f["p_pass"]["of"], 3);
  EXPECT_NEAR(f["p_pass"]["ci95"][0].get<double>(), 0.438503, 1e-6);
  EXPECT_NEAR(f["p_pass"]["ci95"][1].get<double>(), 1.0, 1e-12);
  EXPECT_EQ(f["p_reach_goal"]["count"], 3);
  EXPECT_EQ(f["p_contact"]["value"], 0.0);
  EXPECT_NEAR(f["p_contact"]["ci95"][0].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(f["p_contact"]["ci95"][1].get<double>(), 0.561497, 1e-6);
  EXPECT_NEAR(f["min_clearance"]["min"].get<double>(), smallest, 1e-9);
  ASSERT_EQ(j1["drones"].size(), 2u);
  EXPECT_EQ(j1["drones"][0]["p_pass"]["count"], 3);
  EXPECT_EQ(j1["failed_trials"].size(), 0u);
}

// Under deconfliction "time" trials.csv gives each drone's largest distance from its scheduled
// position: two flows crossing at one level (one drone delayed), flown in light turbulence. A
// drone that passes kept within the schedule's allowance, half the 5 m corridor (the verdict's
// rule); a gust moves every drone off its schedule by something.
TEST_F(ValidateCliTest, UnderTimeTrialsCsvGivesEachDronesScheduleSlip) {
  const std::string scene = dir_ + "/t.toml";
  testing::write_text(scene, testing::timed_crossing_scene() + kDisturbance);
  ASSERT_EQ(run_swarmsim("plan " + scene + " --algo tangent --out " + dir_ + "/plan").exit_code, 0);
  const auto r = run_swarmsim("validate " + scene + " --paths " + dir_ + "/plan/paths.json --trials 2 --out " + dir_ + "/v");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<std::string> rows = lines(testing::read_text(dir_ + "/v/trials.csv"));
  ASSERT_EQ(rows.size(), 1u + 2 * 2);
  EXPECT_EQ(rows[0], kHeader);
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const std::vector<std::string> f = split(rows[k]);
    ASSERT_EQ(f.size(), 14u) << rows[k];
    ASSERT_FALSE(f[13].empty()) << rows[k];
    const double slip = std::stod(f[13]);
    EXPECT_GT(slip, 0.0) << rows[k];
    if (f[11] == "pass") EXPECT_LE(slip, 2.5) << rows[k];
    else EXPECT_NE(f[12].find("schedule"), std::string::npos) << rows[k];
  }
}

TEST_F(ValidateCliTest, BadInputIsOneLineNamingTheFieldAndWritesNothing) {
  struct Case {
    std::string what, scene_text, options, field;
  };
  const std::string base = kSceneHead + "[disturbance]\n";
  const std::vector<Case> cases = {
      {"--trials 0", "", "--trials 0", "--trials"},
      {"--trials -1", "", "--trials -1", "--trials"},
      {"--threads -1", "", "--threads -1", "--threads"},
      {"--turbulence stormy", "", "--turbulence stormy", "--turbulence"},
      {"turbulence = stormy", base + "turbulence = \"stormy\"\n", "", "disturbance.turbulence"},
      {"motor_time_constant = -1", base + "motor_time_constant = -1\n", "",
       "disturbance.motor_time_constant"},
      {"sensor_noise position = nan", base + "[disturbance.sensor_noise]\nposition = nan\n", "",
       "disturbance.sensor_noise.position"},
  };
  int k = 0;
  for (const Case& c : cases) {
    std::string scene = scene_;
    if (!c.scene_text.empty()) {
      scene = dir_ + "/bad" + std::to_string(k) + ".toml";
      testing::write_text(scene, c.scene_text);
    }
    const std::string out = dir_ + "/out" + std::to_string(k++);
    const Split r = run_split("validate " + scene + " --paths " + paths_ + " --trials 2 --threads 1 " +
                                  c.options + " --out " + out,
                              dir_);
    EXPECT_EQ(r.exit_code, 2) << c.what << ": " << r.out << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.what << ": " << r.err;
    EXPECT_NE(r.err.find("field '" + c.field + "'"), std::string::npos) << c.what << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.what;
  }
}

void expect_help(const std::string& flag) {
  const auto r = run_swarmsim("validate " + flag);
  EXPECT_EQ(r.exit_code, 0) << flag << ": " << r.output;
  EXPECT_NE(r.output.find("usage: swarmsim validate"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--trials"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--threads"), std::string::npos) << r.output;
}

TEST_F(ValidateCliTest, HelpExitsZero) { expect_help("--help"); }

// -h is --help for every command (src/cli/args.cpp).
TEST_F(ValidateCliTest, ShortHelpExitsZero) {
  EXPECT_NE(run_swarmsim("validate --help").output.find("(also -h)"), std::string::npos)
      << "validate's help no longer offers -h";
  expect_help("-h");
  for (const char* cmd : {"plan -h", "fly -h", "bench -h"})
    EXPECT_EQ(run_swarmsim(cmd).exit_code, 0) << cmd;
}

}  // namespace
}  // namespace swarmsim
