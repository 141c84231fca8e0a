// Hostile scene files: each is rejected with one line naming the file (and field where there is
// one), never a crash or a hang.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "common/error.h"
#include "common/rng.h"
#include "scene/scene.h"
#include "test_util.h"

namespace swarmsim {
namespace {

std::string error_of(const std::string& text) { return testing::scene_error_of(text, "hostile.toml"); }

void expect_rejected(const std::string& text, const std::string& piece) {
  testing::expect_scene_rejected(text, "hostile.toml", piece);
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  if (p == std::string::npos) throw std::logic_error("test text not found: " + from);
  return s.replace(p, from.size(), to);
}

TEST(SceneRobustnessTest, Empty) { expect_rejected("", "empty scene"); }
TEST(SceneRobustnessTest, OnlyComments) { expect_rejected("# nothing\n\n", "empty scene"); }

TEST(SceneRobustnessTest, TruncatedAtEveryLength) {
  // Every prefix of a valid scene either parses (it may be complete) or gives one clean line.
  const std::string full = testing::read_text(testing::source_path("scenes/paper.toml"));
  int rejected = 0;
  for (std::size_t n = 0; n < full.size(); n += 7) {
    const std::string msg = error_of(full.substr(0, n));
    if (!msg.empty()) {
      ++rejected;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
      EXPECT_EQ(msg.rfind("hostile.toml", 0), 0u) << msg;
    }
  }
  EXPECT_GT(rejected, 0);
}

TEST(SceneRobustnessTest, BinaryGarbage) {
  Rng rng(13);
  std::string junk(4096, '\0');
  for (char& c : junk) c = static_cast<char>(rng.below(256));
  expect_rejected(junk, "hostile.toml");
  junk.erase(std::remove(junk.begin(), junk.end(), '\0'), junk.end());  // Without NUL bytes too.
  expect_rejected(junk, "hostile.toml");
}

TEST(SceneRobustnessTest, WrongTypes) {
  expect_rejected(replace(testing::small_scene(), "lower = [0, 0, 0]", "lower = \"origin\""),
                  "space.lower");
  expect_rejected(replace(testing::small_scene(), "lower = [0, 0, 0]", "lower = [0, 0]"),
                  "space.lower");
  expect_rejected(replace(testing::small_scene(), "lower = [0, 0, 0]", "lower = [0, true, 0]"),
                  "space.lower[1]");
  expect_rejected(replace(testing::small_scene(), "name = \"small\"", "name = 3"), "name");
  expect_rejected(replace(testing::small_scene(), "[planner]", "planner = 5\n[other]"), "planner");
}

TEST(SceneRobustnessTest, DuplicateKeys) {
  expect_rejected(replace(testing::small_scene(), "alpha = 1.0", "alpha = 1.0\nalpha = 0.5"),
                  "TOML syntax");
  expect_rejected(testing::small_scene() + "[space]\nlower = [1, 1, 1]\n", "TOML syntax");
}

TEST(SceneRobustnessTest, HugeNumbers) {
  expect_rejected(replace(testing::small_scene(), "radius = 100", "radius = 1e300"),
                  "obstacle[1].radius");
  expect_rejected(replace(testing::small_scene(), "population = 20",
                          "population = 99999999999999999999"),
                  "TOML syntax");
  expect_rejected(replace(testing::small_scene(), "iterations = 10", "iterations = 1000000000"),
                  "planner.iterations");
}

TEST(SceneRobustnessTest, NanAndInfinity) {
  expect_rejected(replace(testing::small_scene(), "radius = 100", "radius = nan"),
                  "obstacle[1].radius");
  expect_rejected(replace(testing::small_scene(), "center = [500, 500, 500]",
                          "center = [500, -inf, 500]"),
                  "obstacle[1].center[1]");
}

TEST(SceneRobustnessTest, ObstacleSwallowsStartOrGoal) {
  const std::string two = replace(testing::small_scene(), "[[drone]]",
                                  "[[obstacle]]\ncenter = [150, 500, 500]\nradius = 80\n[[drone]]");
  expect_rejected(two, "drone[1].start");
}

TEST(SceneRobustnessTest, ZeroDrones) {
  std::string s = testing::small_scene();
  s = replace(s, "[[drone]]\nstart = [100, 500, 500]\ngoal = [900, 500, 500]\n", "");
  expect_rejected(s, "drone");
  expect_rejected("drone = []\n" + s, "at least one");
}

TEST(SceneRobustnessTest, ThousandsOfDrones) {
  std::string s = testing::small_scene();
  std::string many;
  for (int i = 0; i < 5000; ++i) many += "[[drone]]\nstart = [100, 100, 100]\ngoal = [900, 900, 900]\n";
  expect_rejected(s + many, "at most 1000 drones");
}

TEST(SceneRobustnessTest, StartEqualsGoal) {
  expect_rejected(replace(testing::small_scene(), "goal = [900, 500, 500]", "goal = [100, 500, 500]"),
                  "drone[1].goal");
}

TEST(SceneRobustnessTest, InvertedOrEmptyBounds) {
  expect_rejected(replace(testing::small_scene(), "lower = [0, 0, 0]", "lower = [2000, 0, 0]"),
                  "space.upper[0]");
  expect_rejected(replace(testing::small_scene(), "lower = [0, 0, 0]", "lower = [0, 1000, 0]"),
                  "space.upper[1]");
}

TEST(SceneRobustnessTest, UnknownKeysWithSuggestion) {
  expect_rejected(testing::small_scene() + "polulation = 3\n", "did you mean 'planner.population'");
  expect_rejected("colour = 1\n" + testing::small_scene(), "unknown key");
  expect_rejected(replace(testing::small_scene(), "radius = 100", "radius = 100\nradios = 3"),
                  "did you mean 'obstacle[1].radius'");
  expect_rejected(testing::small_scene() + "[flihgt]\ncruise_speed = 3\n", "did you mean 'flight'");
}

TEST(SceneRobustnessTest, NegativeSizes) {
  expect_rejected(replace(testing::small_scene(), "safety_distance = 50.0", "safety_distance = -1"),
                  "planner.safety_distance");
  expect_rejected(testing::small_scene() + "drone_radius = -0.1\n", "planner.drone_radius");
  expect_rejected(testing::small_scene() + "[flight]\ncruise_speed = -15\n", "flight.cruise_speed");
  expect_rejected(testing::small_scene() + "[flight]\ncorridor = -1\n", "flight.corridor");
  expect_rejected(testing::small_scene() + "[flight]\ncorridor = 0\n", "flight.corridor");
  expect_rejected(testing::small_scene() + "[flight]\nmax_descent_rate = 20\n",
                  "flight.max_descent_rate");
  expect_rejected(testing::small_scene() + "[flight]\nmax_climb_rate = 0\n", "flight.max_climb_rate");
  expect_rejected(testing::small_scene() + "[flight]\ntilt_limit_deg = 200\n", "flight.tilt_limit_deg");
  expect_rejected(testing::small_scene() + "[flight]\nmax_tilt_rate_deg = 10\n",
                  "flight.max_tilt_rate_deg");
  expect_rejected(testing::small_scene() + "[flight]\nmax_tilt_rate_deg = 2000\n",
                  "flight.max_tilt_rate_deg");
  expect_rejected(testing::small_scene() + "[flight]\nreference_smoothing = -0.1\n",
                  "flight.reference_smoothing");
  expect_rejected(testing::small_scene() + "[flight]\nreference_smoothing = 6\n",
                  "flight.reference_smoothing");
  expect_rejected(testing::small_scene("deconfliction = \"sometimes\"\n"), "deconfliction");
  expect_rejected(testing::small_scene("max_delay = -1\n"), "planner.max_delay");
  for (const char* bad : {"-1", "21", "nan", "\"high\""})
    expect_rejected(testing::small_scene(std::string("schedule_headroom = ") + bad + "\n"),
                    "planner.schedule_headroom");
  expect_rejected(testing::small_scene() + "[disturbance]\nwind = [100, 0, 0]\n", "disturbance.wind");
  expect_rejected(testing::small_scene() + "[disturbance]\nwind = [1, 0]\n", "disturbance.wind");
  // The wind's old place names its new one.
  expect_rejected(testing::small_scene() + "[flight]\nwind = [1, 0, 0]\n", "flight.wind");
}

// [disturbance]: every rule of docs/disturbance.md's table, one line naming the field.
TEST(SceneRobustnessTest, DisturbanceSettingsAreChecked) {
  const std::string base = testing::small_scene() + "[disturbance]\n";
  expect_rejected(base + "turbulence = \"stormy\"\n", "disturbance.turbulence");
  expect_rejected(base + "turbulence = 3\n", "disturbance.turbulence");
  expect_rejected(base + "turbulence = \"light\"\nturbulence_w20 = 5\n", "disturbance.turbulence_w20");
  expect_rejected(base + "turbulence_w20 = -1\n", "disturbance.turbulence_w20");
  expect_rejected(base + "turbulence_w20 = nan\n", "disturbance.turbulence_w20");
  expect_rejected(base + "turbulence_min_airspeed = 0\n", "disturbance.turbulence_min_airspeed");
  expect_rejected(base + "motor_time_constant = -0.01\n", "disturbance.motor_time_constant");
  expect_rejected(base + "motor_time_constant = inf\n", "disturbance.motor_time_constant");
  expect_rejected(base + "thrust_scatter = -0.1\n", "disturbance.thrust_scatter");
  expect_rejected(base + "mass_scatter = 0.5\n", "disturbance.mass_scatter");
  expect_rejected(base + "air_density = \"thin\"\n", "disturbance.air_density");
  expect_rejected(base + "ground_altitude = 12000\n", "disturbance.ground_altitude");
  expect_rejected(base + "seed = -3\n", "disturbance.seed");
  expect_rejected(base + "gusts = 1\n", "disturbance.gusts");
  expect_rejected(base + "[disturbance.sensor_noise]\nposition = -1\n",
                  "disturbance.sensor_noise.position");
  expect_rejected(base + "[disturbance.sensor_noise]\ngnss_rate = 0\n",
                  "disturbance.sensor_noise.gnss_rate");
  expect_rejected(base + "[disturbance.sensor_noise]\nrate = nan\n", "disturbance.sensor_noise.rate");
  expect_rejected(base + "[disturbance.sensor_noise]\nposition_noise = 1\n",
                  "disturbance.sensor_noise.position_noise");
  expect_rejected(base + "[disturbance.gust]\namplitude = 5\n", "disturbance.gust.amplitude");
  expect_rejected(base + "[disturbance.gust]\namplitude = 5\ntimes = [-1]\n",
                  "disturbance.gust.times[0]");
  expect_rejected(base + "[disturbance.gust]\namplitude = 5\ntimes = [1]\nrate = 0.1\n",
                  "disturbance.gust.rate");
  expect_rejected(base + "[disturbance.gust]\namplitude = 5\nrate = 0.1\nlength = 0\n",
                  "disturbance.gust.length");
  // The air acts through the drag model: with it off, wind, turbulence and gusts are refused.
  const std::string still = testing::small_scene() + "[flight]\ndrag = false\n[disturbance]\n";
  expect_rejected(still + "wind = [3, 0, 0]\n", "disturbance.wind");
  expect_rejected(still + "turbulence = \"light\"\n", "disturbance.turbulence");
  expect_rejected(still + "[disturbance.gust]\namplitude = 5\ntimes = [1]\n",
                  "disturbance.gust.amplitude");
  // A valid section reads back as written.
  const Scene s = parse_scene(base + "turbulence = \"moderate\"\nmotor_time_constant = 0.03\n"
                                     "air_density = \"isa\"\nground_altitude = 400\nseed = 9\n"
                                     "[disturbance.gust]\namplitude = 6\ntimes = [30, 10]\n"
                                     "[disturbance.sensor_noise]\nposition = 1.5\n",
                              "t.toml");
  EXPECT_DOUBLE_EQ(s.disturbance.turbulence_w20, 30 * 0.514444);
  EXPECT_EQ(s.disturbance.turbulence, "moderate");
  EXPECT_DOUBLE_EQ(s.disturbance.motor_time_constant, 0.03);
  EXPECT_TRUE(s.disturbance.isa_density);
  EXPECT_EQ(s.disturbance.seed, 9u);
  ASSERT_EQ(s.disturbance.gust.times.size(), 2u);
  EXPECT_EQ(s.disturbance.gust.times[0], 10);  // sorted
  EXPECT_DOUBLE_EQ(s.disturbance.sensor_noise.position, 1.5);
  EXPECT_TRUE(s.disturbance.random());
  // Nothing on without the section.
  EXPECT_FALSE(parse_scene(testing::small_scene(), "t.toml").disturbance.any());
}

}  // namespace
}  // namespace swarmsim

namespace swarmsim {
namespace {

TEST(SceneRobustnessTest, FuzzRegressions) {
  // Inputs the fuzzer (fuzz/scene_fuzzer.cpp) once found troublesome: each must be one clean
  // error line through the real reader.
  int seen = 0;
  for (const auto& entry : std::filesystem::directory_iterator(
           testing::source_path("tests/fuzz_regressions"))) {
    if (entry.path().extension() != ".toml") continue;
    ++seen;
    const std::string msg = error_of(testing::read_text(entry.path().string()));
    EXPECT_FALSE(msg.empty()) << entry.path();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
  EXPECT_GE(seen, 1);
}

}  // namespace
}  // namespace swarmsim

namespace swarmsim {
namespace {

TEST(SceneRobustnessTest, CodePointsTheParserMishandles) {
  // UTF-8 is fine in comments and strings.
  EXPECT_EQ(error_of("# \u2014 \u4E2D\u6587 \U0001F681\n" +
                     replace(testing::small_scene(), "name = \"small\"", "name = \"\u4E2D\"")),
            "");
  // So are U+0422 (Cyrillic), U+00FC and U+FEF6, in toml++'s broken range: the parser is given
  // them as escapes or placeholders (scene_utf8_test.cpp). Where a value belongs they are
  // rejected with their line.
  EXPECT_EQ(error_of("# f\xC3\xBCr \xD0\xA2\n" + testing::small_scene() + "# \xEF\xBB\xB6\n"), "");
  expect_rejected(replace(testing::small_scene(), "lower = [0, 0, 0]", "lower = [0, 0, \xD0\xA2]"),
                  "hostile.toml:3: character U+0422");
}

}  // namespace
}  // namespace swarmsim
