// The plan command end to end: outputs, determinism, and bad input (exit 2, no files).
#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "test_util.h"

namespace swarmsim {
namespace {

namespace fs = std::filesystem;
using testing::run_swarmsim;

TEST(PlanCliTest, WritesPathsAndConvergence) {
  const std::string out = testing::temp_dir("plan_out");
  const auto r = run_swarmsim("plan " + testing::source_path("scenes/paper.toml") +
                              " --population 20 --iterations 5 --algo pso --seed 9 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("seed 0x9"), std::string::npos) << r.output;
  const auto j = nlohmann::json::parse(testing::read_text(out + "/paths.json"));
  EXPECT_EQ(j["algorithm"], "pso");
  EXPECT_EQ(j["seed"], "0x9");
  ASSERT_EQ(j["drones"].size(), 5u);
  for (const auto& d : j["drones"]) {
    ASSERT_EQ(d["waypoints"].size(), 10u);
    const auto& c = d["cost"];
    EXPECT_NEAR(c["total"].get<double>(),
                c["pl"].get<double>() + c["oc"].get<double>() + c["mc"].get<double>(), 1e-12);
    EXPECT_GE(c["pl"].get<double>(), 1.0);
    EXPECT_EQ(d["evaluations"], 20 * 6);
  }
  EXPECT_EQ(j["drones"][0]["waypoints"][0][1], 800);
  // convergence.csv: header + 5 drones x 6 iterations (0..5).
  const std::string csv = testing::read_text(out + "/convergence.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 5 * 6);
}

TEST(PlanCliTest, SameSeedByteIdenticalOutput) {
  const std::string a = testing::temp_dir("plan_a"), b = testing::temp_dir("plan_b");
  const std::string common = "plan " + testing::source_path("scenes/paper.toml") +
                             " --population 20 --iterations 5 --seed 77 --out ";
  ASSERT_EQ(run_swarmsim(common + a).exit_code, 0);
  ASSERT_EQ(run_swarmsim(common + b).exit_code, 0);
  EXPECT_EQ(testing::read_text(a + "/paths.json"), testing::read_text(b + "/paths.json"));
}

struct CliCase {
  const char* name;
  std::string scene_text;  // empty: use the paper scene
  std::string args;
  const char* expect;      // a piece of the one-line error
};

class PlanCliBadInput : public ::testing::TestWithParam<CliCase> {};

TEST_P(PlanCliBadInput, ExitsTwoWithOneLineAndNoOutput) {
  const CliCase& c = GetParam();
  const std::string dir = testing::temp_dir(std::string("bad_") + c.name);
  std::string scene = testing::source_path("scenes/paper.toml");
  if (!c.scene_text.empty()) {
    scene = dir + "/scene.toml";
    testing::write_text(scene, c.scene_text);
  }
  const std::string out = dir + "/out";
  const auto r = run_swarmsim("plan " + scene + " " + c.args + " --out " + out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(c.expect), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(fs::exists(out + "/paths.json"));
}

std::string with(const std::string& from, const std::string& to) {
  std::string s = testing::small_scene();
  return s.replace(s.find(from), from.size(), to);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, PlanCliBadInput,
    ::testing::Values(
        CliCase{"unknown_algo", "", "--algo foo", "unknown algorithm 'foo'"},
        CliCase{"unknown_flag", "", "--speed 3", "--speed"},
        CliCase{"missing_value", "", "--seed", "needs a value"},
        CliCase{"bad_seed", "", "--seed -4", "--seed"},
        CliCase{"zero_population", "", "--population 1", "--population"},
        CliCase{"missing_field", with("lower = [0, 0, 0]\n", ""), "", "space.lower"},
        CliCase{"negative_radius", with("radius = 100", "radius = -1"), "", "obstacle[1].radius"},
        CliCase{"start_outside", with("start = [100,", "start = [5000,"), "", "drone[1].start"},
        CliCase{"start_in_obstacle", with("start = [100, 500, 500]", "start = [450, 500, 500]"),
                "", "inside obstacle[1]"},
        CliCase{"d_below_3", with("waypoints = 5", "waypoints = 2"), "", "planner.waypoints"},
        CliCase{"non_finite", with("beta = 2.0", "beta = inf"), "", "planner.beta"}),
    [](const auto& info) { return info.param.name; });

TEST(PlanCliTest, MissingSceneFile) {
  const auto r = run_swarmsim("plan /nonexistent/scene.toml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("/nonexistent/scene.toml"), std::string::npos);
}

}  // namespace
}  // namespace swarmsim

namespace swarmsim {
namespace {

TEST(PlanCliTest, ShiftTranslatesTheScene) {
  const std::string out = testing::temp_dir("plan_shift");
  const auto r = run_swarmsim("plan " + testing::source_path("scenes/paper.toml") +
                              " --population 10 --iterations 2 --shift 1000,-2000,0.5 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(testing::read_text(out + "/paths.json"));
  // Drone 1 starts at (200, 800, 350) in the paper scene.
  EXPECT_EQ(j["drones"][0]["waypoints"][0][0], 1200);
  EXPECT_EQ(j["drones"][0]["waypoints"][0][1], -1200);
  EXPECT_EQ(j["drones"][0]["waypoints"][0][2], 350.5);
  for (const auto& d : j["drones"]) {
    EXPECT_TRUE(d["feasibility"].contains("certified"));
    EXPECT_GE(d["feasibility"]["obstacle_crossings"].get<int>(), 0);
  }
}

TEST(PlanCliTest, BadShiftIsRejected) {
  const auto r = run_swarmsim("plan " + testing::source_path("scenes/paper.toml") + " --shift 1,2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--shift"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace swarmsim

namespace swarmsim {
namespace {

// An output directory that cannot be created (a regular file is in the way), for every command;
// root can write anywhere, so permissions cannot make this case.
TEST(CliRobustnessTest, UnwritableOutputDirectory) {
  const std::string dir = testing::temp_dir("cli_unwritable");
  testing::write_text(dir + "/afile", "x");
  const std::string scene = testing::source_path("scenes/paper.toml");
  for (const std::string cmd : {"plan", "bench", "fly"}) {
    const std::string extra = cmd == "bench" ? " --runs 1 --algos pso --population 4 --iterations 1"
                                             : " --population 4 --iterations 1";
    const auto r = run_swarmsim(cmd + " " + scene + extra + " --out " + dir + "/afile/sub");
    EXPECT_EQ(r.exit_code, 2) << cmd << ": " << r.output;
    EXPECT_NE(r.output.find("--out"), std::string::npos) << cmd << ": " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << cmd << ": " << r.output;
  }
}

TEST(CliRobustnessTest, FlyRejectsMalformedAndMisfittingPaths) {
  const std::string dir = testing::temp_dir("cli_paths");
  const std::string scene = testing::source_path("scenes/paper.toml");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{\"drones\": [", "malformed JSON"},
      {"{\"drones\": [{\"waypoints\": [[200, 800, 350], [16000, 4000, 350]]}]}", "5 drones"},
      {"", "malformed JSON"}};
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string file = dir + "/p" + std::to_string(i) + ".json";
    testing::write_text(file, cases[i].first);
    const auto r = run_swarmsim("fly " + scene + " --paths " + file + " --out " + dir + "/o");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(file), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(cases[i].second), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir + "/o/flight.csv"));
  }
}

TEST(CliRobustnessTest, UnknownCommandAndNoArguments) {
  EXPECT_EQ(run_swarmsim("").exit_code, 2);
  const auto r = run_swarmsim("launch x.toml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown command 'launch'"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace swarmsim

namespace swarmsim {
namespace {

// A scene of ten lines (space, obstacles, drones) plans, flies and records with the defaults;
// its name, taken from the file, and a hostile name (quotes, '&', '/', "--") make valid XML and
// one folder, never a nested one.
TEST(PlanCliTest, TenLineSceneAndHostileNames) {
  const std::string dir = testing::temp_dir("ten_lines");
  const std::string body = R"([space]
lower = [0, 0, 0]
upper = [4000, 4000, 1000]
[[obstacle]]
center = [2000, 2000, 300]
radius = 200
[[drone]]
start = [200, 2000, 300]
goal = [3800, 2000, 300]
)";
  testing::write_text(dir + "/own.toml", body);
  auto r = run_swarmsim("plan " + dir + "/own.toml --algo recommended --out " + dir + "/p");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("scene own"), std::string::npos) << r.output;
  r = run_swarmsim("fly " + dir + "/own.toml --paths " + dir + "/p/paths.json --out " + dir + "/f");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("verdict: pass"), std::string::npos) << r.output;

  testing::write_text(dir + "/h.toml", "name = 'a \"q\" & b/c -- d-'\n" + body);
  r = run_swarmsim("fly " + dir + "/h.toml --algo recommended --out " + dir + "/hf");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string xml = testing::read_text(dir + "/hf/scene.xml");
  EXPECT_NE(xml.find("model=\"swarmsim a &quot;q&quot; &amp; b/c -- d-\""), std::string::npos);
  EXPECT_EQ(xml.find("-- d-'"), std::string::npos) << "a '--' inside the XML comment";
  EXPECT_EQ(file_safe("a \"q\" & b/c -- d-"), "a__q____b_c_--_d-");
  EXPECT_EQ(file_safe("../up"), "_._up");
  EXPECT_EQ(file_safe(""), "scene");
  // Printable UTF-8 stays whole (Zurich with u-umlaut, two CJK characters, a 4-byte emoji);
  // a C1 control, a no-break space, a lone continuation byte, a truncated sequence and an
  // overlong encoding each become one '_'.
  EXPECT_EQ(file_safe("Z\xC3\xBCrich \xE5\x8C\x97\xE4\xBA\xAC \xF0\x9F\x9A\x81"),
            "Z\xC3\xBCrich_\xE5\x8C\x97\xE4\xBA\xAC_\xF0\x9F\x9A\x81");
  EXPECT_EQ(file_safe("a\xC2\x85" "b\xC2\xA0" "c\x80" "d\xE5\x8C"), "a_b_c_d__");
  EXPECT_EQ(file_safe("\xC0\xAFx"), "__x");
}

}  // namespace
}  // namespace swarmsim
