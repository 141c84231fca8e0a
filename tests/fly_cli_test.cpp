// The fly command end to end: outputs, the log checked against distances recomputed here from
// the logged positions, exit codes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "test_util.h"

namespace swarmsim {
namespace {

namespace fs = std::filesystem;
using testing::run_swarmsim;

// Three drones crossing near two obstacles in a 1000 m box.
const std::string kScene = R"(name = "three"
[space]
lower = [0, 0, 0]
upper = [1000, 1000, 1000]
[[obstacle]]
center = [250, 520, 100]
radius = 10
[[obstacle]]
center = [200, 440, 130]
radius = 15
[[drone]]
start = [100, 500, 100]
goal = [400, 500, 100]
[[drone]]
start = [100, 470, 100]
goal = [400, 530, 100]
[[drone]]
start = [250, 400, 100]
goal = [250, 600, 120]
)" + testing::planner_table();

const char* kPaths = R"({"drones": [
 {"drone": 0, "waypoints": [[100, 500, 100], [250, 500, 100], [400, 500, 100]]},
 {"drone": 1, "waypoints": [[100, 470, 100], [400, 530, 100]]},
 {"drone": 2, "waypoints": [[250, 400, 100], [250, 600, 120]]}]})";

struct Row {
  double t;
  int drone;
  double x, y, z, clearance, separation, ground;
};

std::vector<Row> read_csv(const std::string& path) {
  std::istringstream in(testing::read_text(path));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.substr(0, 16), "time,drone,x,y,z");
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) f.push_back(c);
    // 24 columns, the last (schedule_slip) empty without a schedule: getline gives 23 fields.
    EXPECT_EQ(f.size(), 23u);
    EXPECT_EQ(line.back(), ',');
    // Still air and ideal sensors: no wind at any drone, no estimate error; nobody waits.
    for (int k = 18; k < 23 && k < static_cast<int>(f.size()); ++k) EXPECT_EQ(std::stod(f[k]), 0.0);
    rows.push_back({std::stod(f[0]), std::stoi(f[1]), std::stod(f[2]), std::stod(f[3]),
                    std::stod(f[4]), std::stod(f[13]), std::stod(f[14]), std::stod(f[16])});
  }
  return rows;
}

TEST(FlyCliTest, LogAgreesWithDistancesFromLoggedPositions) {
  const std::string dir = testing::temp_dir("fly_log");
  testing::write_text(dir + "/s.toml", kScene);
  testing::write_text(dir + "/p.json", kPaths);
  const auto r = run_swarmsim("fly " + dir + "/s.toml --paths " + dir + "/p.json --out " + dir + "/o");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto summary = nlohmann::json::parse(testing::read_text(dir + "/o/summary.json"));
  const double radius = summary["drone_radius"];
  EXPECT_NEAR(radius, std::sqrt(0.27 * 0.27 + 0.31 * 0.31 + 0.04 * 0.04), 1e-9);  // hull box
  const std::vector<Row> rows = read_csv(dir + "/o/flight.csv");
  ASSERT_GT(rows.size(), 300u);
  // Rows grouped by instant: three drones each, at 10 Hz.
  std::map<double, std::vector<Row>> at;
  for (const Row& row : rows) at[row.t].push_back(row);
  const double centres[2][4] = {{250, 520, 100, 10}, {200, 440, 130, 15}};
  double min_clear[3] = {1e9, 1e9, 1e9};
  for (const auto& [t, group] : at) {
    ASSERT_EQ(group.size(), 3u) << "t = " << t;
    for (const Row& a : group) {
      double clear = 1e18, sep = 1e18;
      for (const auto& c : centres)
        clear = std::min(clear, std::hypot(a.x - c[0], a.y - c[1], a.z - c[2]) - c[3] - radius);
      for (const Row& b : group)
        if (b.drone != a.drone) sep = std::min(sep, std::hypot(a.x - b.x, a.y - b.y, a.z - b.z));
      // The CSV has 4 decimals: positions within 5e-5 m, distances within 2e-4 m.
      EXPECT_NEAR(a.clearance, clear, 3e-4) << "t = " << t << " drone " << a.drone;
      EXPECT_NEAR(a.separation, sep, 3e-4) << "t = " << t << " drone " << a.drone;
      // Ground clearance: height above the ground z = 0 less the radius.
      EXPECT_NEAR(a.ground, a.z - radius, 3e-4) << "t = " << t << " drone " << a.drone;
      min_clear[a.drone - 1] = std::min(min_clear[a.drone - 1], clear);  // Drones from 1.
    }
  }
  // The summary's minimum is over every step, so never above the logged rows' minimum.
  for (int i = 0; i < 3; ++i)
    EXPECT_LE(summary["drones"][i]["min_clearance"]["value"].get<double>(), min_clear[i] + 3e-4);
  // Drone 1's path passes 20 m from obstacle 1's centre: clearance about 20 - 10 - 0.41 m.
  EXPECT_NEAR(min_clear[0], 20 - 10 - radius, 1.0);
}

TEST(FlyCliTest, StrictFailExitsThree) {
  const std::string dir = testing::temp_dir("fly_strict");
  testing::write_text(dir + "/s.toml", testing::small_scene());  // obstacle on the straight line
  testing::write_text(dir + "/p.json",
                      R"({"drones": [{"drone": 0, "waypoints": [[100, 500, 500], [900, 500, 500]]}]})");
  const std::string cmd = "fly " + dir + "/s.toml --paths " + dir + "/p.json --max-time 30 --out " + dir;
  const auto lax = run_swarmsim(cmd + "/a");
  EXPECT_EQ(lax.exit_code, 0) << lax.output;
  EXPECT_NE(lax.output.find("FAIL"), std::string::npos) << lax.output;
  const auto strict = run_swarmsim(cmd + "/b --strict");
  EXPECT_EQ(strict.exit_code, 3) << strict.output;
  const auto summary = nlohmann::json::parse(testing::read_text(dir + "/b/summary.json"));
  EXPECT_EQ(summary["verdict"], "fail");
  EXPECT_GE(summary["contacts"]["drone_obstacle"].get<int>(), 1);
}

TEST(FlyCliTest, WithoutPathsPlansFirstAndWritesThem) {
  const std::string dir = testing::temp_dir("fly_plan");
  testing::write_text(dir + "/s.toml", testing::small_scene());
  const auto r = run_swarmsim("fly " + dir + "/s.toml --seed 5 --out " + dir + "/o");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("seed 0x5"), std::string::npos) << r.output;
  for (const char* f : {"paths.json", "scene.xml", "flight.csv", "summary.json"})
    EXPECT_TRUE(fs::exists(dir + "/o/" + f)) << f;
  const auto paths = nlohmann::json::parse(testing::read_text(dir + "/o/paths.json"));
  EXPECT_EQ(paths["algorithm"], "isca");
  EXPECT_EQ(paths["seed"], "0x5");  // Seeds as "0x..." strings (src/common/numbering.h).
  // summary.json names the plan flown.
  const auto summary = nlohmann::json::parse(testing::read_text(dir + "/o/summary.json"));
  EXPECT_EQ(summary["plan"]["algorithm"], "isca");
  EXPECT_EQ(summary["plan"]["seed"], "0x5");
}

TEST(FlyCliTest, SceneXmlLoadsInMujocosOwnTools) {
  // scene.xml as written must load in MuJoCo 2.2.2's own XML loader, the one its simulate
  // program uses: Debian's mujoco-compile (libmujoco-samples) compiles it to a binary model.
  if (testing::run_shell("command -v mujoco-compile").exit_code != 0)
    GTEST_SKIP() << "mujoco-compile not installed (apt-get install libmujoco-samples)";
  const std::string dir = testing::temp_dir("fly_xml");
  testing::write_text(dir + "/s.toml", kScene);
  const auto fly = run_swarmsim("fly " + dir + "/s.toml --out " + dir + "/o");
  ASSERT_EQ(fly.exit_code, 0) << fly.output;
  const auto r = testing::run_shell("mujoco-compile " + dir + "/o/scene.xml " + dir +
                                    "/o/scene.mjb 2>&1");
  // mujoco-compile exits 0 even when loading fails; it prints "Error: ..." and writes nothing.
  EXPECT_EQ(r.output.find("Error"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Done"), std::string::npos) << r.output;
  ASSERT_TRUE(fs::exists(dir + "/o/scene.mjb")) << r.output;
  EXPECT_GT(fs::file_size(dir + "/o/scene.mjb"), 1000u);
}

TEST(FlyCliTest, BadPathsExitTwoWithoutOutput) {
  const std::string dir = testing::temp_dir("fly_bad");
  testing::write_text(dir + "/s.toml", testing::small_scene());
  testing::write_text(dir + "/p.json",
                      R"({"drones": [{"drone": 0, "waypoints": [[1, 2, 3], [900, 500, 500]]}]})");
  const auto r = run_swarmsim("fly " + dir + "/s.toml --paths " + dir + "/p.json --out " + dir + "/o");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("p.json"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/o/flight.csv"));
}

TEST(FlyCliTest, SettingsBeyondTheAirframeExitTwoBeforePlanning) {
  // Without --paths fly plans first: a cruise speed the airframe cannot fly is refused before
  // the plan, so no paths.json (or anything) is written.
  const std::string dir = testing::temp_dir("fly_airframe");
  testing::write_text(dir + "/s.toml", testing::small_scene() + "[flight]\ncruise_speed = 25\n");
  const auto r = run_swarmsim("fly " + dir + "/s.toml --out " + dir + "/o");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("field 'flight.cruise_speed'"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/o/paths.json"));
  EXPECT_FALSE(fs::exists(dir + "/o/flight.csv"));
}

}  // namespace
}  // namespace swarmsim
