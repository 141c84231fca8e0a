// The scene reader's table of planner settings (scene/planner_settings.h) and its input files:
// every setting in the table is read into its member and held to its range by validate_scene,
// and a directory given as an input file is refused as a directory.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <string>

#include "common/error.h"
#include "scene/planner_settings.h"
#include "scene/scene.h"
#include "test_util.h"

namespace swarmsim {
namespace {

using testing::run_swarmsim;
using testing::small_scene;
using testing::temp_dir;

// A value inside both of a setting's ranges.
double value_inside(const PlannerSetting& s) {
  if (s.type == PlannerSetting::Type::kInteger) return s.read.lo + 1;
  const SettingRange& r = s.valid;
  if (std::isfinite(r.lo) && std::isfinite(r.hi)) return (r.lo + r.hi) / 2;
  if (std::isfinite(r.lo)) return r.lo + 0.75;
  return 0.25;
}

// A value outside a setting's validation range.
double value_outside(const PlannerSetting& s) {
  const SettingRange& r = s.valid;
  if (std::isfinite(r.lo)) return r.lo_open ? r.lo : r.lo - 1;
  return r.hi_open ? r.hi : r.hi + 1;
}

std::string number_text(const PlannerSetting& s, double v) {
  if (s.type == PlannerSetting::Type::kInteger) return std::to_string(static_cast<long long>(v));
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  std::string t = buf;
  if (t.find_first_of(".e") == std::string::npos) t += ".0";
  return t;
}

TEST(PlannerSettingsTable, KeysAreUniqueAndEveryOneIsDocumented) {
  std::set<std::string> keys;
  for (const PlannerSetting& s : planner_settings()) {
    EXPECT_TRUE(keys.insert(s.key).second) << s.key << " twice";
    EXPECT_NE(std::string(s.doc), "") << s.key;
    const bool integer = s.type == PlannerSetting::Type::kInteger;
    const bool number = s.type == PlannerSetting::Type::kNumber;
    EXPECT_EQ(integer, s.integer != nullptr) << s.key;
    EXPECT_EQ(number, s.number != nullptr) << s.key;
  }
  EXPECT_EQ(keys.size(), 37u);
}

TEST(PlannerSettingsTable, EveryNumericSettingIsReadIntoItsMember) {
  // The keys small_scene gives are left out (a key given twice is a TOML error).
  const std::set<std::string> given = {"waypoints", "alpha", "safety_distance", "population",
                                       "iterations", "beta", "gamma", "mu", "failure_threshold"};
  std::string planner;
  for (const PlannerSetting& s : planner_settings())
    if ((s.integer || s.number) && !given.count(s.key))
      planner += std::string(s.key) + " = " + number_text(s, value_inside(s)) + "\n";
  const Scene scene = parse_scene(small_scene(planner), "t.toml");
  for (const PlannerSetting& s : planner_settings()) {
    const std::string key = s.key;
    if (!(s.integer || s.number) || given.count(key)) continue;
    const double read = s.integer ? scene.planner.*s.integer : scene.planner.*s.number;
    EXPECT_EQ(read, value_inside(s)) << key;
  }
}

TEST(PlannerSettingsTable, AScenesOwnDefaultsAreTheStructsDefaults) {
  std::string text = small_scene();
  text.resize(text.find("[planner]"));
  const Scene scene = parse_scene(text, "t.toml");
  const PlannerSettings defaults;
  for (const PlannerSetting& s : planner_settings()) {
    if (s.integer) EXPECT_EQ(scene.planner.*s.integer, defaults.*s.integer) << s.key;
    if (s.number) EXPECT_EQ(scene.planner.*s.number, defaults.*s.number) << s.key;
  }
}

TEST(PlannerSettingsTable, ValidationHoldsEverySettingToItsRange) {
  const Scene good = parse_scene(small_scene(), "t.toml");
  int rules = 0;
  for (const PlannerSetting& s : planner_settings()) {
    if (!s.rule) continue;
    ++rules;
    Scene bad = good;
    if (s.integer) bad.planner.*s.integer = static_cast<int>(value_outside(s));
    else bad.planner.*s.number = value_outside(s);
    try {
      validate_scene(bad);
      ADD_FAILURE() << s.key << " = " << value_outside(s) << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), std::string("planner.") + s.key);
      EXPECT_EQ(e.rule(), s.rule);
    }
    if (s.number) {  // Not a number is outside every range.
      bad = good;
      bad.planner.*s.number = std::nan("");
      EXPECT_THROW(validate_scene(bad), InputError) << s.key << " = NaN accepted";
    }
  }
  EXPECT_GE(rules, 14);
}

TEST(PlannerSettingsTable, AnIntegerOutsideItsReadRangeNamesTheRange) {
  testing::expect_scene_rejected(small_scene("recommended_population = 4\n"), "t.toml",
                                 "field 'planner.recommended_population': must be in [5, 1000000], got 4");
  testing::expect_scene_rejected(small_scene("abc_limit = -1\n"), "t.toml",
                                 "field 'planner.abc_limit': must be in [0, 100000000], got -1");
}

TEST(PlannerSettingsTable, PaperCostIsReportOrSkip) {
  EXPECT_EQ(parse_scene(small_scene(), "t.toml").planner.paper_cost, PaperCost::kReport);
  EXPECT_EQ(parse_scene(small_scene("paper_cost = \"skip\"\n"), "t.toml").planner.paper_cost,
            PaperCost::kSkip);
  testing::expect_scene_rejected(small_scene("paper_cost = \"never\"\n"), "t.toml",
                                 "field 'planner.paper_cost': must be \"report\" or \"skip\", got \"never\"");
}

TEST(SceneFile, ADirectoryIsRefusedAsADirectory) {
  const std::string dir = temp_dir("scene_dir");
  try {
    load_scene(dir);
    ADD_FAILURE() << "a directory read as a scene";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir + ": is a directory, not a scene file");
  }
}

TEST(SceneFile, ADirectoryOnTheCommandLineIsOneLineExitTwo) {
  namespace fs = std::filesystem;
  const std::string dir = temp_dir("scene_dir_cli");
  const std::string out = dir + "/out";
  struct Case {
    std::string args, expected;
  };
  for (const Case& c : {Case{"plan " + dir + " --out " + out, dir + ": is a directory, not a scene file"},
                        Case{"campaign " + dir + " --out " + out,
                             dir + ": is a directory, not a campaign file"}}) {
    const auto r = run_swarmsim(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
}

}  // namespace
}  // namespace swarmsim
