// Helpers shared by the tests: scene text builders and running the swarmsim binary.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/error.h"
#include "plan/cost.h"
#include "scene/scene.h"

namespace swarmsim::testing {

// The one-line InputError parse_scene gives for `text` read as `source`; "" when it reads.
inline std::string scene_error_of(const std::string& text, const std::string& source) {
  try {
    parse_scene(text, source);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// `text` is refused with one line that starts with `source` and holds `piece`.
inline void expect_scene_rejected(const std::string& text, const std::string& source,
                                  const std::string& piece) {
  const std::string msg = scene_error_of(text, source);
  ASSERT_FALSE(msg.empty()) << "accepted: " << text.substr(0, 200);
  EXPECT_EQ(msg.rfind(source, 0), 0u) << msg;
  EXPECT_NE(msg.find(piece), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

inline std::string source_path(const std::string& rel) {
  return std::string(SWARMSIM_SOURCE_DIR) + "/" + rel;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// A fresh empty directory under the system temp dir.
inline std::string temp_dir(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path p = fs::temp_directory_path() / ("swarmsim_test_" + name + "_" +
                                                  std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

struct RunResult {
  int exit_code;
  std::string output;  // stdout and stderr together
};

// Runs a shell command line, collecting its stdout (add 2>&1 for stderr) and exit code.
inline RunResult run_shell(const std::string& command) {
  FILE* p = popen(command.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

// Runs the swarmsim binary with `args` (a shell-quoted string), stderr with stdout.
inline RunResult run_swarmsim(const std::string& args, const std::string& env = "") {
  return run_shell(env + (env.empty() ? "" : " ") + SWARMSIM_BINARY + " " + args + " 2>&1");
}

// The paper scene (scenes/paper.toml) with N and T reduced for a fast test.
inline Scene reduced_paper_scene(int population, int iterations) {
  Scene s = load_scene(source_path("scenes/paper.toml"));
  s.planner.population = population;
  s.planner.iterations = iterations;
  return s;
}

// The straight start-goal paths of drones 0..count-1, each with `waypoints` evenly spaced points.
inline std::vector<Path> straight_paths(const Scene& s, int count, int waypoints) {
  std::vector<Path> paths;
  for (int d = 0; d < count; ++d) {
    Path p;
    for (int j = 0; j < waypoints; ++j)
      p.push_back(s.drones[d].start +
                  (j / double(waypoints - 1)) * (s.drones[d].goal - s.drones[d].start));
    paths.push_back(p);
  }
  return paths;
}

// The [planner] table of the small test scenes: D = 3, N = 20, T = 10, the paper's other values.
inline std::string planner_table() {
  return "[planner]\nwaypoints = 3\nalpha = 1.0\nsafety_distance = 50.0\npopulation = 20\n"
         "iterations = 10\nbeta = 2.0\ngamma = 1.0\nmu = 4.0\nfailure_threshold = 1.13\n";
}

// Two straight flows crossing at right angles at one level, (500, 500, 100), with sd = 20 m and
// deconfliction "time": drone 2 must wait 2.0 s (tests/schedule_test.cpp derives it).
inline std::string timed_crossing_scene() {
  return R"(name = "crossing"
[space]
lower = [0, 0, 0]
upper = [1000, 1000, 300]
[[drone]]
start = [0, 500, 100]
goal = [1000, 500, 100]
[[drone]]
start = [500, 0, 100]
goal = [500, 1000, 100]
[planner]
waypoints = 3
safety_distance = 20
deconfliction = "time"
)";
}

// A minimal valid scene: a 1000 m box, one obstacle, one drone; `planner_extra` is appended to
// its [planner] table.
inline std::string small_scene(const std::string& planner_extra = "") {
  return R"(name = "small"
[space]
lower = [0, 0, 0]
upper = [1000, 1000, 1000]
[[obstacle]]
center = [500, 500, 500]
radius = 100
[[drone]]
start = [100, 500, 500]
goal = [900, 500, 500]
[planner]
waypoints = 5
alpha = 1.0
safety_distance = 50.0
population = 20
iterations = 10
beta = 2.0
gamma = 1.0
mu = 4.0
failure_threshold = 1.13
)" + planner_extra;
}

// A scene in the box [lower, upper] with one drone per path (start and goal its ends), D = 3 and
// the given safety distance; validated.
inline Scene box_scene(Vec3 lower, Vec3 upper, const std::vector<Path>& paths,
                       const std::vector<Obstacle>& obstacles = {}, double safety_distance = 1,
                       const std::string& name = "box") {
  Scene s;
  s.name = name;
  s.source = name + ".toml";
  s.lower = lower;
  s.upper = upper;
  s.obstacles = obstacles;
  for (const Path& p : paths) s.drones.push_back({p.front(), p.back()});
  s.planner.waypoints = 3;
  s.planner.safety_distance = safety_distance;
  validate_scene(s);
  return s;
}

// Two drones head-on on one line in the box [lower, upper]: A from (0, 500, 100) to
// (1000, 500, 100), B from (800, 500, 100) back to (100, 500, 100), ahead of A on its line; sd
// 20 m, max_delay 120 s, deconfliction as given.
inline Scene head_on_scene(Vec3 lower, Vec3 upper, Deconfliction deconfliction) {
  Scene s = box_scene(lower, upper,
                      {{{0, 500, 100}, {1000, 500, 100}}, {{800, 500, 100}, {100, 500, 100}}}, {},
                      20.0, "head-on");
  s.planner.deconfliction = deconfliction;
  s.planner.max_delay = 120;
  return s;
}

}  // namespace swarmsim::testing
