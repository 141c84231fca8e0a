// Faults during a flight: a diverging simulation, and a video encoder dying mid-way. The logs
// must survive, say what they are, and the exit code must tell the caller.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "test_util.h"

namespace swarmsim {
namespace {

namespace fs = std::filesystem;

// One drone, a 500 m leg; `flight_extra` goes into [flight].
std::string scene(const std::string& flight_extra, const std::string& obstacles = "") {
  return R"(name = "fault"
[space]
lower = [0, 0, 0]
upper = [1000, 1000, 1000]
)" + obstacles + R"([[drone]]
start = [100, 500, 50]
goal = [600, 500, 50]
)" + testing::planner_table() + "[flight]\nmax_time = 60\n" + flight_extra;
}

const char* kPaths = R"({"drones": [{"waypoints": [[100, 500, 50], [600, 500, 50]]}]})";

TEST(FlyFaultTest, AbsurdGainIsRejectedAsBadInputByDefault) {
  const std::string dir = testing::temp_dir("fault_checked");
  testing::write_text(dir + "/s.toml", scene("attitude_bandwidth = 5000.0\n"));
  testing::write_text(dir + "/p.json", kPaths);
  const auto r = testing::run_swarmsim("fly " + dir + "/s.toml --paths " + dir + "/p.json --out " +
                                       dir + "/o");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("flight.attitude_bandwidth"), std::string::npos) << r.output;
}

TEST(FlyFaultTest, DivergingFlightStopsWithIncompleteLogAndExitFour) {
  const std::string dir = testing::temp_dir("fault_diverge");
  // Rotor commands are clamped and the body rate set-point capped, so no gain alone makes the
  // physics blow up (attitude bandwidths of 50-5000 rad/s, position bandwidths of 10-1000 rad/s
  // and steps of 0.3-1 s all tumble the drone onto the ground and end in a verdict). A 1 s step
  // in 10 m/s of crosswind does: the drone tumbles in the wind, and the drag wrench, applied
  // explicitly once a second, grows step by step until MuJoCo reports a bad acceleration (5 s).
  testing::write_text(dir + "/s.toml",
                      scene("attitude_bandwidth = 50.0\ntimestep = 1.0\ncheck_gains = false\n"
                            "[disturbance]\nwind = [0, 10, 0]\n"));
  testing::write_text(dir + "/p.json", kPaths);
  fs::create_directories(dir + "/o");
  testing::write_text(dir + "/o/flight.csv", "stale file of an earlier run\n");
  const auto r = testing::run_swarmsim("fly " + dir + "/s.toml --paths " + dir + "/p.json --out " +
                                       dir + "/o");
  ASSERT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("flight stopped at t = "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("drone 1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("incomplete"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/o/flight.csv")) << "a stale complete-looking log survived";
  ASSERT_TRUE(fs::exists(dir + "/o/flight.incomplete.csv"));
  const std::string csv = testing::read_text(dir + "/o/flight.incomplete.csv");
  EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 1) << "no rows before the divergence";
  const auto summary = nlohmann::json::parse(testing::read_text(dir + "/o/summary.json"));
  EXPECT_EQ(summary["complete"], false);
  EXPECT_EQ(summary["verdict"], "fail");
  EXPECT_TRUE(summary["error"].is_string());
  // The stop time is that of the failing step, a multiple of 1 s, not MuJoCo's reset clock.
  const double t = std::stod(r.output.substr(r.output.find("t = ") + 4));
  EXPECT_GT(t, 1.5) << r.output;
  EXPECT_NEAR(std::fmod(t + 1e-9, 1.0), 0.0, 1e-6) << r.output;
}

TEST(FlyFaultTest, EncoderDyingMidwayKeepsTheFlightLogs) {
  const std::string dir = testing::temp_dir("fault_ffmpeg");
  testing::write_text(dir + "/s.toml", scene(""));
  testing::write_text(dir + "/p.json", kPaths);
  // An "ffmpeg" that takes a little of the stream and dies.
  fs::create_directories(dir + "/bin");
  testing::write_text(dir + "/bin/ffmpeg", "#!/bin/sh\nhead -c 200000 >/dev/null\nexit 1\n");
  ::chmod((dir + "/bin/ffmpeg").c_str(), 0755);
  const auto [code, out] = testing::run_swarmsim(
      "fly " + dir + "/s.toml --paths " + dir + "/p.json --out " + dir + "/o2 --video " + dir +
          "/g.mp4 --width 320 --height 240 --timelapse 5 --fps 10",
      "PATH=" + dir + "/bin:/usr/bin:/bin");
  EXPECT_EQ(code, 5) << out;
  EXPECT_TRUE(fs::exists(dir + "/o2/flight.csv")) << out;
  EXPECT_TRUE(fs::exists(dir + "/o2/summary.json")) << out;
  EXPECT_FALSE(fs::exists(dir + "/g.mp4")) << "a broken video was left under the final name";
}

}  // namespace
}  // namespace swarmsim
