// The scene reader: the paper scene as SCENARIO.md states it, and every bad-input rule.
#include <gtest/gtest.h>

#include <cctype>

#include "common/error.h"
#include "scene/scene.h"
#include "test_util.h"

namespace swarmsim {
namespace {

using testing::small_scene;

TEST(SceneTest, PaperSceneMatchesTheStatedValues) {
  const Scene s = load_scene(testing::source_path("scenes/paper.toml"));
  EXPECT_EQ(s.name, "paper");
  EXPECT_EQ(s.upper.x, 16000);
  EXPECT_EQ(s.upper.z, 16000);
  ASSERT_EQ(s.drones.size(), 5u);
  for (int i = 0; i < 5; ++i) {  // Table 1.
    EXPECT_EQ(s.drones[i].start.x, 200);
    EXPECT_EQ(s.drones[i].start.y, 800 + 3000 * i);
    EXPECT_EQ(s.drones[i].goal.x, 16000);
    EXPECT_EQ(s.drones[i].goal.y, 4000 + 3000 * i);
    EXPECT_EQ(s.drones[i].goal.z, 350);
  }
  ASSERT_EQ(s.obstacles.size(), 4u);
  EXPECT_EQ(s.obstacles[1].center.y, 8180);
  EXPECT_EQ(s.obstacles[3].radius, 450);
  EXPECT_EQ(s.planner.population, 300);
  EXPECT_EQ(s.planner.iterations, 150);
  EXPECT_EQ(s.planner.waypoints, 10);
  EXPECT_DOUBLE_EQ(s.planner.failure_threshold, 1.13);
}

// Parses `text` and returns the error message (empty when it parsed).
std::string error_of(const std::string& text) {
  try {
    parse_scene(text, "bad.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneTest, SmallSceneParses) { EXPECT_EQ(error_of(small_scene()), ""); }

struct BadCase {
  const char* what;
  std::string text;
  const char* expect_field;
};

class BadSceneTest : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadSceneTest, RejectedWithFileFieldAndRule) {
  const std::string msg = error_of(GetParam().text);
  ASSERT_FALSE(msg.empty()) << GetParam().what << " was accepted";
  EXPECT_EQ(msg.rfind("bad.toml", 0), 0u) << msg;
  EXPECT_NE(msg.find(GetParam().expect_field), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << "not one line: " << msg;
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  if (p == std::string::npos) throw std::logic_error("test text not found: " + from);
  return s.replace(p, from.size(), to);
}

INSTANTIATE_TEST_SUITE_P(
    Rules, BadSceneTest,
    ::testing::Values(
        BadCase{"missing field", replace(small_scene(), "upper = [1000, 1000, 1000]\n", ""), "space.upper"},
        BadCase{"mistyped key", replace(small_scene(), "alpha = 1.0", "alhpa = 1.0"),
                "did you mean 'planner.alpha'"},
        BadCase{"wrong type", replace(small_scene(), "population = 20", "population = \"20\""),
                "planner.population"},
        BadCase{"zero radius", replace(small_scene(), "radius = 100", "radius = 0"),
                "obstacle[1].radius"},
        BadCase{"negative radius", replace(small_scene(), "radius = 100", "radius = -5"),
                "obstacle[1].radius"},
        BadCase{"start outside", replace(small_scene(), "start = [100,", "start = [-100,"),
                "drone[1].start"},
        BadCase{"goal inside obstacle", replace(small_scene(), "goal = [900, 500, 500]",
                                                "goal = [550, 500, 500]"),
                "drone[1].goal"},
        BadCase{"D < 3", replace(small_scene(), "waypoints = 5", "waypoints = 2"),
                "planner.waypoints"},
        BadCase{"N < 2", replace(small_scene(), "population = 20", "population = 1"),
                "planner.population"},
        BadCase{"T < 1", replace(small_scene(), "iterations = 10", "iterations = 0"),
                "planner.iterations"},
        BadCase{"nan", replace(small_scene(), "alpha = 1.0", "alpha = nan"), "planner.alpha"},
        BadCase{"infinity", replace(small_scene(), "radius = 100", "radius = inf"),
                "obstacle[1].radius"},
        BadCase{"syntax", replace(small_scene(), "[space]", "[space"), "TOML syntax"},
        BadCase{"inverted bounds", replace(small_scene(), "upper = [1000, 1000, 1000]",
                                           "upper = [1000, 1000, -1000]"),
                "space.upper[2]"}),
    [](const auto& info) {
      std::string n = info.param.what;
      for (char& ch : n) ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
      return n;
    });

TEST(SceneTest, LineNumberIsReported) {
  const std::string msg = error_of(replace(small_scene(), "radius = 100", "radius = -5"));
  // "radius" is on line 7 of small_scene().
  EXPECT_NE(msg.find("bad.toml:7:"), std::string::npos) << msg;
}

TEST(SceneTest, TranslationMovesEverything) {
  const Scene s = parse_scene(small_scene(), "s.toml");
  const Scene t = translated(s, {10, -20, 30});
  EXPECT_EQ(t.lower.y, -20);
  EXPECT_EQ(t.obstacles[0].center.z, 530);
  EXPECT_EQ(t.drones[0].goal.x, 910);
}

}  // namespace
}  // namespace swarmsim
