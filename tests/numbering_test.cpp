// One numbering across the commands: drone n is the scene file's n-th [[drone]] and obstacle k
// its k-th [[obstacle]] in plan's table, paths.json, flight.csv, summary.json, the verdict's
// reasons, trials.csv, validation.json, scene.xml's names and --camera chase:n. And seeds: the
// largest, 2^64 - 1, survives --seed -> paths.json -> fly --paths and runs.csv -> plan --seed.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/numbering.h"
#include "common/rng.h"
#include "model/mjcf.h"
#include "plan/paths_io.h"
#include "record/record_options.h"
#include "scene/scene.h"
#include "test_util.h"

namespace swarmsim {
namespace {

using testing::run_swarmsim;

// Three drones flying +x side by side in a 1000 m box, three obstacles. Obstacle 3 sits on
// drone 2's straight line (centre 5 m off it, radius 10 m): flown straight, drone 2 hits
// obstacle 3 at about x = 190 m. Drone 3 flies 20 m beside drone 2 (15 m clear of obstacle 3's
// surface), closer than sd = 50 m: no plan can certify drones 2 and 3, each for the other.
// Obstacles 1 and 2 are far from every straight line.
const std::string kScene = R"(name = "numbering"
[space]
lower = [0, 0, 0]
upper = [1000, 1000, 1000]
[[obstacle]]
center = [800, 800, 300]
radius = 20
[[obstacle]]
center = [800, 100, 300]
radius = 20
[[obstacle]]
center = [200, 495, 100]
radius = 10
[[drone]]
start = [100, 300, 100]
goal = [300, 300, 100]
[[drone]]
start = [100, 500, 100]
goal = [300, 500, 100]
[[drone]]
start = [100, 520, 100]
goal = [300, 520, 100]
)" + testing::planner_table();

// Straight paths, in the scene's order; written with the numbering of this version.
const char* kStraight = R"({"algorithm": "straight", "seed": "0x2a", "drones": [
 {"drone": 1, "waypoints": [[100, 300, 100], [300, 300, 100]]},
 {"drone": 2, "waypoints": [[100, 500, 100], [300, 500, 100]]},
 {"drone": 3, "waypoints": [[100, 520, 100], [300, 520, 100]]}]})";

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> f(1);
  for (char c : line) {
    if (c == ',') f.emplace_back();
    else f.back() += c;
  }
  return f;
}

std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::istringstream in(testing::read_text(path));
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) rows.push_back(split(line));
  return rows;
}

// Column `name` of a CSV header row.
std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t k = 0; k < header.size(); ++k)
    if (header[k] == name) return k;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

nlohmann::json read_json(const std::string& path) {
  return nlohmann::json::parse(testing::read_text(path));
}

class NumberingTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::temp_dir("numbering");
    scene_ = dir_ + "/numbering.toml";
    testing::write_text(scene_, kScene);
    straight_ = dir_ + "/straight.json";
    testing::write_text(straight_, kStraight);
  }
  std::string dir_, scene_, straight_;
};

TEST_F(NumberingTest, PlanTableAndPathsJsonNameTheSameDrones) {
  const auto r = run_swarmsim("plan " + scene_ + " --algo pso --seed 3 --out " + dir_ + "/plan");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = read_json(dir_ + "/plan/paths.json");
  ASSERT_EQ(j["drones"].size(), 3u);
  std::istringstream out(r.output);
  std::map<int, double> table_fv;  // Plan's table: drone number -> FV.
  for (std::string line; std::getline(out, line);) {
    std::istringstream ls(line);
    int n = 0;
    double fv = 0;
    if (ls >> n >> fv) table_fv[n] = fv;
  }
  ASSERT_EQ(table_fv.size(), 3u) << r.output;
  for (int n = 1; n <= 3; ++n) {
    const auto& d = j["drones"][n - 1];
    EXPECT_EQ(d["drone"], n);
    // The table prints 5 decimals of the FV paths.json holds for the same number.
    EXPECT_NEAR(table_fv.at(n), d["cost"]["total"].get<double>(), 5e-6) << n;
    // Each path starts at the scene's n-th [[drone]] start.
    EXPECT_EQ(d["waypoints"][0][1].get<double>(), n == 1 ? 300 : n == 2 ? 500 : 520) << n;
  }
  // Drones 2 and 3 are 20 m apart at both ends: each uncertified for the other, by number.
  EXPECT_FALSE(j["drones"][1]["certified"].get<bool>());
  EXPECT_FALSE(j["drones"][2]["certified"].get<bool>());
  EXPECT_EQ(j["drones"][1]["feasibility"]["closest_drone"], 3);
  EXPECT_EQ(j["drones"][2]["feasibility"]["closest_drone"], 2);
  EXPECT_NE(r.output.find("    drone 2: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("    drone 3: "), std::string::npos) << r.output;
  // The paper's criterion is named as the paper's, after the certificate.
  EXPECT_NE(r.output.find("paper FV<1.13"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("; paper's criterion FV < 1.13: "), std::string::npos) << r.output;
  EXPECT_FALSE(j["drones"][0].contains("success"));
  EXPECT_TRUE(j["drones"][0].contains("paper_fv_below_threshold"));
  // convergence.csv: drones 1..3.
  const auto conv = read_csv(dir_ + "/plan/convergence.csv");
  std::set<std::string> drones;
  for (std::size_t k = 1; k < conv.size(); ++k) drones.insert(conv[k][0]);
  EXPECT_EQ(drones, (std::set<std::string>{"1", "2", "3"}));
}

TEST_F(NumberingTest, FlightAndValidationNameDroneTwoAndObstacleThree) {
  // 1 - fly: drone 2 hits obstacle 3.
  const std::string fly = dir_ + "/fly";
  const auto r = run_swarmsim("fly " + scene_ + " --paths " + straight_ + " --max-time 40 --out " + fly);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("    - drone 2 hit obstacle 3 at t = "), std::string::npos) << r.output;
  // The terminal table: drone 1's row first, drone 2's clearance names obstacle 3.
  std::istringstream out(r.output);
  std::map<int, std::string> rows;
  for (std::string line; std::getline(out, line);) {
    std::istringstream ls(line);
    int n = 0;
    std::string cert;
    if (ls >> n >> cert && (cert == "yes" || cert == "no")) rows[n] = line;
  }
  ASSERT_EQ(rows.size(), 3u) << r.output;
  EXPECT_NE(rows[2].find("(obs 3)"), std::string::npos) << rows[2];
  EXPECT_NE(rows[2].find("(drone 3)"), std::string::npos) << rows[2];
  EXPECT_NE(rows[3].find("(drone 2)"), std::string::npos) << rows[3];

  const auto s = read_json(fly + "/summary.json");
  EXPECT_EQ(s["verdict"], "fail");
  ASSERT_EQ(s["drones"].size(), 3u);
  for (int n = 1; n <= 3; ++n) EXPECT_EQ(s["drones"][n - 1]["drone"], n);
  const auto& d2 = s["drones"][1];
  EXPECT_GE(d2["contacts"]["drone_obstacle"].get<int>(), 1);
  EXPECT_EQ(d2["contacts"]["first_obstacle"], 3);
  EXPECT_EQ(d2["min_clearance"]["obstacle"], 3);
  EXPECT_LT(d2["min_clearance"]["value"].get<double>(), 0);
  EXPECT_EQ(d2["min_separation"]["drone"], 3);
  EXPECT_FALSE(d2["certified"].get<bool>());
  EXPECT_NE(d2["uncertified_because"].get<std::string>().find("obstacle 3"), std::string::npos);
  EXPECT_EQ(s["drones"][0]["contacts"]["drone_obstacle"], 0);
  EXPECT_EQ(s["drones"][2]["contacts"]["drone_obstacle"], 0);
  ASSERT_FALSE(s["contact_events"].empty());
  EXPECT_EQ(s["contact_events"][0]["drone"], 2);
  EXPECT_EQ(s["contact_events"][0]["with"], "obstacle3");
  bool reason = false;
  for (const auto& why : s["reasons"])
    reason |= why.get<std::string>().rfind("drone 2 hit obstacle 3 at t = ", 0) == 0;
  EXPECT_TRUE(reason) << s["reasons"];
  // The plan it flew, as the paths file names it.
  EXPECT_EQ(s["plan"]["algorithm"], "straight");
  EXPECT_EQ(s["plan"]["seed"], "0x2a");

  // flight.csv: drone 2's rows are the ones along y = 500 that come inside obstacle 3, and
  // their nearest drone is drone 3.
  const auto csv = read_csv(fly + "/flight.csv");
  ASSERT_GT(csv.size(), 30u);
  const std::size_t c_drone = column(csv[0], "drone"), c_y = column(csv[0], "y"),
                    c_clear = column(csv[0], "clearance"), c_near = column(csv[0], "nearest_drone");
  std::set<std::string> numbers;
  double drone2_clearance = 1e9;
  for (std::size_t k = 1; k < csv.size(); ++k) {
    numbers.insert(csv[k][c_drone]);
    const double y = std::stod(csv[k][c_y]);
    if (csv[k][c_drone] == "1") EXPECT_NEAR(y, 300, 5);
    if (csv[k][c_drone] == "2") {
      EXPECT_NEAR(y, 500, 5);
      EXPECT_EQ(csv[k][c_near], "3");
      drone2_clearance = std::min(drone2_clearance, std::stod(csv[k][c_clear]));
    }
    if (csv[k][c_drone] == "3") EXPECT_NEAR(y, 520, 5);
  }
  EXPECT_EQ(numbers, (std::set<std::string>{"1", "2", "3"}));
  EXPECT_LT(drone2_clearance, 0.5);  // Against the obstacle's surface.

  // scene.xml: names from 1, in the scene's order.
  const std::string xml = testing::read_text(fly + "/scene.xml");
  for (const char* name : {"\"drone1\"", "\"drone3\"", "\"drone2_hull\"", "\"obstacle1\"",
                           "\"obstacle3\"", "\"goal1\"", "\"goal3\"", "\"wp2_1\"", "\"wp2_2\"",
                           "\"leg2_1\"", "\"bounds_edge12\""})
    EXPECT_NE(xml.find(name), std::string::npos) << name;
  for (const char* name : {"\"drone0\"", "\"obstacle0\"", "\"goal0\"", "\"wp1_0\"",
                           "\"drone4\"", "\"obstacle4\"", "\"bounds_edge0\""})
    EXPECT_EQ(xml.find(name), std::string::npos) << name;
  // obstacle3 is the scene's third [[obstacle]].
  EXPECT_NE(xml.find("name=\"obstacle3\" type=\"sphere\" pos=\"200 495 100\""), std::string::npos);

  // 2 - validate: the same drone fails in every trial, for the same obstacle.
  const std::string val = dir_ + "/validate";
  const auto v = run_swarmsim("validate " + scene_ + " --paths " + straight_ +
                              " --trials 2 --threads 1 --out " + val);
  ASSERT_EQ(v.exit_code, 0) << v.output;
  const auto trials = read_csv(val + "/trials.csv");
  ASSERT_EQ(trials.size(), 1u + 2 * 3);
  const std::size_t t_trial = column(trials[0], "trial"), t_drone = column(trials[0], "drone"),
                    t_verdict = column(trials[0], "verdict"), t_reasons = column(trials[0], "reasons"),
                    t_seed = column(trials[0], "seed");
  for (std::size_t k = 1; k < trials.size(); ++k) {
    EXPECT_EQ(trials[k][t_trial], std::to_string((k - 1) / 3 + 1));
    EXPECT_EQ(trials[k][t_drone], std::to_string((k - 1) % 3 + 1));
    EXPECT_EQ(trials[k][t_seed].substr(0, 2), "0x");
    const bool is_drone2 = trials[k][t_drone] == "2";
    EXPECT_EQ(trials[k][t_verdict], is_drone2 ? "fail" : "pass") << k;
    EXPECT_EQ(trials[k][t_reasons].find("obstacle_contact") != std::string::npos, is_drone2) << k;
  }
  const auto vj = read_json(val + "/validation.json");
  EXPECT_EQ(vj["drones"][1]["drone"], 2);
  EXPECT_EQ(vj["drones"][1]["p_contact"]["count"], 2);
  EXPECT_EQ(vj["drones"][0]["p_contact"]["count"], 0);
  EXPECT_EQ(vj["worst_trial"]["drone"], 2);
  EXPECT_GE(vj["worst_trial"]["trial"].get<int>(), 1);
  bool worst_reason = false;
  for (const auto& why : vj["worst_trial"]["reasons"])
    worst_reason |= why.get<std::string>().rfind("drone 2 hit obstacle 3", 0) == 0;
  EXPECT_TRUE(worst_reason) << vj["worst_trial"];
}

TEST_F(NumberingTest, ChaseCameraNumbersAsTheOutputs) {
  // chase:1 follows index 0, whose body is "drone1", the scene's first [[drone]].
  EXPECT_EQ(parse_camera("chase:1", 3).drone, 0);
  EXPECT_EQ(parse_camera("chase:3", 3).drone, 2);
  const Scene scene = parse_scene(kScene, "numbering.toml");
  const std::vector<Path> paths = read_paths(straight_, scene);
  const ModelPtr m = compile_mjcf(scene_mjcf(scene, paths));
  const int body = mj_name2id(m.get(), mjOBJ_BODY, drone_name(0).c_str());
  ASSERT_GE(body, 0);
  EXPECT_EQ(drone_name(0), "drone1");
  for (int a = 0; a < 3; ++a) EXPECT_DOUBLE_EQ(m->body_pos[3 * body + a], scene.drones[0].start[a]);
  // chase:0 and chase:4 are refused before anything is written, saying how drones are numbered.
  for (const char* bad : {"chase:0", "chase:4"}) {
    const std::string out = dir_ + "/chase_" + std::string(bad).substr(6);
    const auto r = run_swarmsim("fly " + scene_ + " --paths " + straight_ + " --camera " + bad +
                                " --out " + out);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("chase:N needs a drone number N from 1 to 3 (drone 1 is the scene's "
                            "first [[drone]]"),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << bad;
  }
}

TEST_F(NumberingTest, SceneErrorsNumberDronesAndObstaclesFromOne) {
  auto with = [](const std::string& from, const std::string& to) {
    std::string s = kScene;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  struct Case {
    std::string text, field;
  };
  for (const Case& c : {Case{with("radius = 10\n", "radius = -1\n"), "field 'obstacle[3].radius'"},
                        Case{with("start = [100, 500, 100]", "start = [100, 5000, 100]"),
                             "field 'drone[2].start'"},
                        Case{with("start = [100, 500, 100]", "start = [200, 495, 100]"),
                             "field 'drone[2].start': lies inside obstacle[3]"}}) {
    testing::write_text(dir_ + "/bad.toml", c.text);
    const auto r = run_swarmsim("plan " + dir_ + "/bad.toml --out " + dir_ + "/bad");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(c.field), std::string::npos) << r.output;
  }
  // A paths file whose second path starts elsewhere: named as drone 2.
  std::string paths = kStraight;
  paths.replace(paths.find("[100, 500, 100]"), 15, "[110, 500, 100]");
  testing::write_text(dir_ + "/badpaths.json", paths);
  const auto r = run_swarmsim("fly " + scene_ + " --paths " + dir_ + "/badpaths.json --out " +
                              dir_ + "/badfly");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("field 'drone[2].waypoints[0]': must equal drone 2's start"),
            std::string::npos)
      << r.output;
}

// Seeds: 2^64 - 1 and its text.
constexpr std::uint64_t kMaxSeed = UINT64_MAX;

TEST(SeedText, RoundTripsAndRefusesWhatIsNotASeed) {
  EXPECT_EQ(seed_text(0), "0x0");
  EXPECT_EQ(seed_text(42), "0x2a");
  EXPECT_EQ(seed_text(kMaxSeed), "0xffffffffffffffff");
  for (std::uint64_t v : {std::uint64_t{0}, std::uint64_t{1}, std::uint64_t{1} << 63,
                          (std::uint64_t{1} << 53) + 1, kMaxSeed})
    EXPECT_EQ(parse_seed_text(seed_text(v)), v);
  EXPECT_EQ(parse_seed_text("18446744073709551615"), kMaxSeed);
  EXPECT_EQ(parse_seed_text("0XFFFFFFFFFFFFFFFF"), kMaxSeed);
  EXPECT_EQ(parse_seed_text("007"), 7u);
  for (const char* bad : {"", "0x", "-1", "+1", " 1", "1 ", "18446744073709551616",
                          "0x10000000000000000", "1e3", "0x1g", "1.0", "99999999999999999999"})
    EXPECT_FALSE(parse_seed_text(bad).has_value()) << bad;
}

TEST_F(NumberingTest, LargestSeedSurvivesPlanPathsAndFly) {
  // 1 - --seed in decimal and in the written form give the same plan, written as "0x...".
  const std::string a = dir_ + "/seed_dec", b = dir_ + "/seed_hex";
  const auto ra = run_swarmsim("plan " + scene_ + " --algo pso --seed 18446744073709551615 --out " + a);
  const auto rb = run_swarmsim("plan " + scene_ + " --algo pso --seed 0xffffffffffffffff --out " + b);
  ASSERT_EQ(ra.exit_code, 0) << ra.output;
  ASSERT_EQ(rb.exit_code, 0) << rb.output;
  EXPECT_NE(ra.output.find("seed 0xffffffffffffffff,"), std::string::npos) << ra.output;
  const std::string text = testing::read_text(a + "/paths.json");
  EXPECT_EQ(text, testing::read_text(b + "/paths.json"));
  EXPECT_NE(text.find("\"seed\": \"0xffffffffffffffff\""), std::string::npos);
  // A double-precision reader keeps the string; 2^64 - 1 as a double would be 2^64.
  EXPECT_TRUE(nlohmann::json::parse(text)["seed"].is_string());
  // 2 - fly --paths records the plan's seed as it was.
  const auto f = run_swarmsim("fly " + scene_ + " --paths " + a + "/paths.json --max-time 5 --out " +
                              dir_ + "/seed_fly");
  ASSERT_EQ(f.exit_code, 0) << f.output;
  EXPECT_NE(f.output.find("(algorithm pso, seed 0xffffffffffffffff)"), std::string::npos) << f.output;
  const auto s = read_json(dir_ + "/seed_fly/summary.json");
  EXPECT_EQ(s["plan"]["seed"], "0xffffffffffffffff");
  EXPECT_EQ(parse_seed_text(s["plan"]["seed"].get<std::string>()), kMaxSeed);
  // 3 - A bad seed on the command line: exit 2, one line naming --seed.
  const auto bad = run_swarmsim("plan " + scene_ + " --seed 18446744073709551616 --out " + dir_ + "/no");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("field '--seed': must be a seed"), std::string::npos) << bad.output;
}

TEST_F(NumberingTest, RunsCsvSeedsReplayWithPlan) {
  // bench with base seed 2^64 - 1: run r's seed derive_seed(2^64 - 1, r), written "0x...",
  // replays run r with plan --seed.
  const std::string out = dir_ + "/bench";
  const auto r = run_swarmsim("bench " + scene_ + " --runs 2 --algos pso --threads 1 --seed "
                              "18446744073709551615 --no-figures --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = read_csv(out + "/runs.csv");
  ASSERT_EQ(rows.size(), 1u + 2 * 3);
  const std::size_t c_run = column(rows[0], "run"), c_seed = column(rows[0], "seed"),
                    c_drone = column(rows[0], "drone"), c_fv = column(rows[0], "fv"),
                    c_cert = column(rows[0], "certified");
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const int run = std::stoi(rows[k][c_run]);
    EXPECT_EQ(rows[k][c_seed], seed_text(derive_seed(kMaxSeed, static_cast<std::uint64_t>(run))));
    EXPECT_EQ(rows[k][c_drone], std::to_string((k - 1) % 3 + 1));
    // Drones 2 and 3 are never certified (20 m apart at both ends).
    if (rows[k][c_drone] != "1") EXPECT_EQ(rows[k][c_cert], "0");
  }
  const std::string seed = rows[4][c_seed];  // run 2, drone 1
  ASSERT_EQ(rows[4][c_run], "2");
  const auto p = run_swarmsim("plan " + scene_ + " --algo pso --seed " + seed + " --out " + dir_ +
                              "/replay");
  ASSERT_EQ(p.exit_code, 0) << p.output;
  const auto j = read_json(dir_ + "/replay/paths.json");
  EXPECT_EQ(j["seed"], seed);
  for (int d = 0; d < 3; ++d)
    EXPECT_NEAR(j["drones"][d]["cost"]["total"].get<double>(), std::stod(rows[4 + d][c_fv]), 1e-9);
  // tables.md: not the paper's scene, so no paper values, and the base seed as written.
  const std::string t = testing::read_text(out + "/tables.md");
  EXPECT_NE(t.find("base seed 0xffffffffffffffff"), std::string::npos);
  EXPECT_NE(t.find("Not the paper's scene"), std::string::npos);
  EXPECT_EQ(t.find("paper FAMI"), std::string::npos);
  EXPECT_EQ(t.find("SCENARIO"), std::string::npos);
  EXPECT_NE(t.find("3 drones planned in order"), std::string::npos);
  EXPECT_LT(t.find("## Certified paths"), t.find("## AFV"));
}

}  // namespace
}  // namespace swarmsim
