// Hostile command lines: each refused in one line naming the option and the rule, exit 2,
// nothing written, nothing replaced.
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "test_util.h"

namespace swarmsim {
namespace {

using testing::read_text;
using testing::run_swarmsim;
using testing::source_path;
using testing::temp_dir;
using testing::write_text;
namespace fs = std::filesystem;

// Expects exit 2 and one line of output holding `expect`.
void expect_refused(const std::string& args, const std::string& expect) {
  const auto r = run_swarmsim(args);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(expect), std::string::npos) << args << "\n" << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << args << "\n" << r.output;
}

// A named pipe stands for a device node such as /dev/null (which a regression would replace for
// the whole machine): an output that exists and is not a regular file.
std::string make_fifo(const std::string& dir, const std::string& name) {
  const std::string path = dir + "/" + name;
  EXPECT_EQ(::mkfifo(path.c_str(), 0644), 0);
  return path;
}

TEST(CliInput, OutputOverADeviceOrPipeIsRefusedAndLeftAlone) {
  const std::string dir = temp_dir("cli_fifo");
  const std::string fifo = make_fifo(dir, "scene.toml");
  expect_refused("scene generate --family lanes --drones 3 --out " + fifo,
                 "field '--out': '" + fifo + "' exists and is not a regular file");
  EXPECT_TRUE(fs::is_fifo(fifo));
  // A directory is no file either.
  expect_refused("scene generate --family lanes --drones 3 --out " + dir, "exists and is a directory");
  // Posters and videos: refused before anything is planned or flown.
  const std::string png = make_fifo(dir, "p.png");
  expect_refused("fly " + source_path("scenes/paper.toml") + " --algo random --out " + dir +
                     "/fly --poster " + png,
                 "field '--poster': '" + png + "' exists and is not a regular file");
  EXPECT_TRUE(fs::is_fifo(png));
  EXPECT_FALSE(fs::exists(dir + "/fly"));
}

TEST(CliInput, AFrameRateThatAsksForEndlessFramesIsRefused) {
  const std::string dir = temp_dir("cli_frames");
  // 1e-6 simulated s per video second at 1 fps: a frame every 1e-6 s of a 5 ms physics step.
  expect_refused("compare " + source_path("scenes/paper.toml") + " --out " + dir +
                     "/c --video " + dir + "/v.mp4 --timelapse 0.000001 --width 16 --height 16 --fps 1",
                 "shorter than the 0.005 s physics step (frames would repeat): at least 0.005 at 1 fps");
  EXPECT_FALSE(fs::exists(dir + "/c"));
  // One frame a physics step is the limit, and is accepted by the check (the flight runs).
  expect_refused("fly " + source_path("scenes/paper.toml") + " --video " + dir +
                     "/v.mp4 --timelapse 0.14 --fps 30 --out " + dir + "/f",
                 "at least 0.15 at 30 fps");
}

TEST(CliInput, AnOptionGivenTwiceIsRefused) {
  const std::string dir = temp_dir("cli_twice");
  expect_refused("scene generate --family lanes --drones 3 --drones 4 --out " + dir + "/s.toml",
                 "field '--drones': given twice");
  EXPECT_FALSE(fs::exists(dir + "/s.toml"));
  expect_refused("plan " + source_path("scenes/paper.toml") + " --seed 1 --seed=2 --out " + dir,
                 "field '--seed': given twice");
}

TEST(CliInput, ValidateRefusesNoThreadsAndAPlannerBesideAPathsFile) {
  const std::string dir = temp_dir("cli_validate");
  const std::string scene = source_path("scenes/paper.toml");
  expect_refused("validate " + scene + " --threads 0 --out " + dir + "/v", "field '--threads': must be in [1, 1024], got 0");
  write_text(dir + "/paths.json", "{}");
  expect_refused("validate " + scene + " --paths " + dir + "/paths.json --algo pso --out " + dir + "/v",
                 "field '--algo': plans the paths validated, so it cannot go with --paths");
  EXPECT_FALSE(fs::exists(dir + "/v"));
}

TEST(CliInput, NoTimeLimitIsRefusedAndLeavingItOutIsTheDefault) {
  const std::string dir = temp_dir("cli_max_time");
  expect_refused("fly " + source_path("scenes/paper.toml") + " --max-time 0 --out " + dir + "/f",
                 "field '--max-time': must be more than 0 s (leave it out for the default from the paths)");
  EXPECT_FALSE(fs::exists(dir + "/f"));
}

TEST(CliInput, LogIntervalSetsTheRowsOfFlightCsvAndBelowAStepIsRefused) {
  const std::string dir = temp_dir("cli_log_interval");
  expect_refused("fly " + source_path("scenes/paper.toml") + " --log-interval 0.001 --out " + dir + "/f",
                 "field '--log-interval': must be at least one physics step");
  EXPECT_FALSE(fs::exists(dir + "/f"));
  // 20 s of the paper's 5 drones, a row every 2 s: t = 0, 2, ..., 20 and the final state once
  // more at 20 s is not a new row (it is logged at 20 s already): 11 rows a drone.
  const auto r = run_swarmsim("fly " + source_path("scenes/paper.toml") +
                              " --algo recommended --max-time 20 --log-interval 2 --out " + dir + "/g");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string csv = testing::read_text(dir + "/g/flight.csv");
  const long rows = std::count(csv.begin(), csv.end(), '\n') - 1;  // less the header
  EXPECT_EQ(rows, 11 * 5);
}

TEST(CliInput, NoDragWithTurbulenceOrWindIsRefusedNotIgnored) {
  // Turbulence and wind act only through the drag model; --no-drag after them would leave them
  // silently without effect.
  const std::string dir = temp_dir("cli_no_drag");
  expect_refused("fly " + source_path("scenes/paper.toml") + " --no-drag --turbulence light --out " +
                     dir + "/f",
                 "field 'disturbance.turbulence': acts on the drones only through the drag model");
  write_text(dir + "/windy.toml", read_text(source_path("scenes/paper.toml")) +
                                      "\n[disturbance]\nwind = [4, 0, 0]\n");
  expect_refused("fly " + dir + "/windy.toml --no-drag --out " + dir + "/f",
                 "windy.toml: field 'disturbance.wind': acts on the drones only through the drag");
  EXPECT_FALSE(fs::exists(dir + "/f"));
}

TEST(CliInput, ANegativeDepartureIsRefusedWithNothingWritten) {
  // The schedule of paths.json: a departure before the flight's start is one line naming the
  // drone and the field, for fly and validate alike, and no output folder appears.
  const std::string dir = temp_dir("cli_departure");
  const std::string scene = source_path("scenes/paper.toml");
  ASSERT_EQ(run_swarmsim("plan " + scene + " --algo pso --population 10 --iterations 2 --out " +
                         dir + "/plan").exit_code, 0);
  std::string paths = read_text(dir + "/plan/paths.json");
  const std::size_t at = paths.find("\"waypoints\"", paths.find("\"drone\": 3"));
  ASSERT_NE(at, std::string::npos);
  paths.insert(at, "\"departure\": -5, ");
  write_text(dir + "/timed.json", paths);
  for (const std::string cmd : {"fly", "validate"}) {
    expect_refused(cmd + " " + scene + " --paths " + dir + "/timed.json --out " + dir + "/" + cmd,
                   "timed.json: field 'drone[3].departure': must be in [0, 1e7] s");
    EXPECT_FALSE(fs::exists(dir + "/" + cmd)) << cmd;
  }
}

TEST(CliInput, AnUnknownPlannerInCompareNamesAlgos) {
  const std::string dir = temp_dir("cli_algos");
  expect_refused("compare " + source_path("scenes/paper.toml") + " --algos isca,nope --out " + dir + "/c",
                 "field '--algos': unknown algorithm 'nope'");
  EXPECT_FALSE(fs::exists(dir + "/c"));
}

}  // namespace
}  // namespace swarmsim
