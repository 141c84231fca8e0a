// The scene generator: determinism, each family's guarantees on the parsed scene (measured here
// with the test's own loops), hand-derived layouts, and bad input (exit 2, nothing written).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>

#include "common/error.h"
#include "scene/generate.h"
#include "test_util.h"

namespace swarmsim {
namespace {

namespace fs = std::filesystem;
using testing::run_swarmsim;

GenerateOptions options(const std::string& family, int drones, int obstacles,
                        std::uint64_t seed = 1) {
  GenerateOptions o;
  o.family = family;
  o.drones = drones;
  o.obstacles = obstacles;
  o.seed = seed;
  return o;
}

Scene generated(const GenerateOptions& o) {
  return parse_scene(generate_scene_toml(o), o.family + ".toml");
}

TEST(SceneGenerateTest, FamilyNames) {
  EXPECT_EQ(scene_family_names(),
            (std::vector<std::string>{"lanes", "crossing", "converging", "dense", "urban", "hub"}));
}

TEST(SceneGenerateTest, SameSeedSameBytesDifferentSeedDifferentFile) {
  for (const std::string& f : scene_family_names()) {
    const std::string a = generate_scene_toml(options(f, 12, 15, 7));
    EXPECT_EQ(a, generate_scene_toml(options(f, 12, 15, 7))) << f;
    EXPECT_NE(a, generate_scene_toml(options(f, 12, 15, 8))) << f;
    EXPECT_NE(a.find("seed 7"), std::string::npos) << f;
    EXPECT_NE(a.find("--family " + f + " --drones 12 --obstacles 15 --seed 7"), std::string::npos);
  }
}

// Each family, several swarm sizes up to 100 drones and up to 400 obstacles: the guarantees of
// scene/generate.h on the scene as load_scene reads it.
struct Size {
  int drones, obstacles;
};
void PrintTo(const Size& s, std::ostream* os) { *os << s.drones << " drones, " << s.obstacles << " obstacles"; }
class SceneGenerateGuarantees
    : public ::testing::TestWithParam<std::tuple<std::string, Size>> {};

TEST_P(SceneGenerateGuarantees, HoldOnTheParsedScene) {
  const auto& [family, size] = GetParam();
  for (std::uint64_t seed : {1, 2, 3}) {
    const Scene s = generated(options(family, size.drones, size.obstacles, seed));
    ASSERT_EQ(static_cast<int>(s.drones.size()), size.drones);
    ASSERT_EQ(static_cast<int>(s.obstacles.size()), size.obstacles);
    EXPECT_EQ(s.lower, (Vec3{0, 0, 0}));
    EXPECT_EQ(s.upper, (Vec3{2000, 2000, 400}));
    const double sd = s.planner.safety_distance;
    EXPECT_GE(sd, 12);
    EXPECT_LE(sd, 100);  // 5 % of the 2000 m extent.
    for (std::size_t i = 0; i < s.drones.size(); ++i) {
      for (const Vec3 p : {s.drones[i].start, s.drones[i].goal}) {
        for (int a = 0; a < 3; ++a) {
          EXPECT_GE(p[a] - s.lower[a], 12) << family << " drone " << i;
          EXPECT_GE(s.upper[a] - p[a], 12) << family << " drone " << i;
        }
        for (std::size_t k = 0; k < s.obstacles.size(); ++k)
          EXPECT_GE(distance(p, s.obstacles[k].center) - s.obstacles[k].radius, 2 * sd)
              << family << " seed " << seed << " drone " << i << " obstacle " << k;
      }
      for (std::size_t j = 0; j < i; ++j) {
        EXPECT_GT(distance(s.drones[i].start, s.drones[j].start), sd) << family << " " << i << " " << j;
        EXPECT_GT(distance(s.drones[i].goal, s.drones[j].goal), sd) << family << " " << i << " " << j;
      }
    }
    // Obstacle surfaces at least 12 m apart, but for the spheres of one urban building (same
    // column: the same x and y).
    for (std::size_t k = 0; k < s.obstacles.size(); ++k)
      for (std::size_t l = 0; l < k; ++l) {
        const Obstacle &a = s.obstacles[k], &b = s.obstacles[l];
        if (family == "urban" && a.center.x == b.center.x && a.center.y == b.center.y) continue;
        EXPECT_GE(distance(a.center, b.center) - a.radius - b.radius, 12) << family << " " << k << " " << l;
      }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Families, SceneGenerateGuarantees,
    ::testing::Combine(::testing::Values("lanes", "crossing", "converging", "dense", "urban", "hub"),
                       ::testing::Values(Size{1, 0}, Size{2, 1}, Size{10, 10}, Size{30, 60},
                                         Size{100, 0}, Size{100, 100}, Size{50, 400})),
    [](const auto& info) {
      return std::get<0>(info.param) + "_" + std::to_string(std::get<1>(info.param).drones) +
             "d_" + std::to_string(std::get<1>(info.param).obstacles) + "m";
    });

// Hub in the default space: s = max(18, 0.02 x 2000) = 40 m, sd = max(12, floor(40 / 4)) = 12 m;
// 20 drones use 10 pads, which fit one ring (a ring of at most 0.12 x 2000 = 240 m holds
// floor(pi / asin(40 / 480)) = 37) of radius 40 / (2 sin(pi / 10)) = 64.72 m at z = 0.4 x 400 =
// 160 m about (1000, 1000); outer ends 0.95-1 x 900 m from the centre (0.45 x 2000), one in each
// of 20 slots 18 degrees apart (within a tenth of a slot). Drones alternate: 2k outbound from
// pad k, 2k + 1 inbound to it, so each pad is one drone's start and the next one's goal.
TEST(SceneGenerateTest, HubLayoutByHand) {
  const Scene s = generated(options("hub", 20, 0));
  EXPECT_EQ(s.planner.safety_distance, 12);
  // A pad being a start and a goal, the file asks for deconfliction in time; the other families
  // keep the default.
  EXPECT_EQ(s.planner.deconfliction, Deconfliction::kTime);
  EXPECT_EQ(generated(options("lanes", 20, 0)).planner.deconfliction, Deconfliction::kSpace);
  std::vector<double> angles;
  for (int k = 0; k < 10; ++k) {
    const Drone &out = s.drones[2 * k], &in = s.drones[2 * k + 1];
    EXPECT_EQ(out.start, in.goal) << "pad " << k + 1;
    const Vec3 pad = out.start;
    EXPECT_NEAR(std::hypot(pad.x - 1000, pad.y - 1000), 64.72, 0.02) << k;
    EXPECT_EQ(pad.z, 160);
    for (const Vec3 rim : {out.goal, in.start}) {
      const double r = std::hypot(rim.x - 1000, rim.y - 1000);
      EXPECT_GE(r, 0.95 * 900 - 0.01) << k;
      EXPECT_LE(r, 900 + 0.01) << k;
      EXPECT_EQ(rim.z, 160);
      angles.push_back(std::atan2(rim.y - 1000, rim.x - 1000));
    }
  }
  // One outer end in each slot: sorted round the circle, neighbours 18 +- 3.6 degrees apart.
  std::sort(angles.begin(), angles.end());
  for (std::size_t k = 0; k < angles.size(); ++k) {
    const double next = k + 1 < angles.size() ? angles[k + 1] : angles[0] + 2 * M_PI;
    EXPECT_NEAR(next - angles[k], 2 * M_PI / 20, 0.2 * 2 * M_PI / 20 + 1e-3) << k;
  }
  // An odd count leaves the last pad without an inbound drone.
  const Scene odd = generated(options("hub", 7, 0));
  EXPECT_EQ(odd.drones.size(), 7u);
  EXPECT_FALSE(odd.drones[6].start == odd.drones[5].goal);
}

// Lanes in the default 2000 x 2000 x 400 m space: starts at x = 50 (2.5 % of 2000), goals at
// x = 1950, lanes over y = 50-1950 m, 1900 / 9 = 211.1 m apart for 10 drones, each end within a
// tenth of that of its lane, all at z = 0.4 x 400 = 160 m; sd = floor(211.1 / 4) = 52 m.
TEST(SceneGenerateTest, LanesLayoutByHand) {
  const Scene s = generated(options("lanes", 10, 5));
  EXPECT_EQ(s.planner.safety_distance, 52);
  EXPECT_EQ(s.name, "lanes-n10-m5-s1");
  for (int i = 0; i < 10; ++i) {
    const double lane = 50 + i * 1900.0 / 9;
    EXPECT_EQ(s.drones[i].start.x, 50);
    EXPECT_EQ(s.drones[i].goal.x, 1950);
    EXPECT_EQ(s.drones[i].start.z, 160);
    EXPECT_EQ(s.drones[i].goal.z, 160);
    EXPECT_LE(std::fabs(s.drones[i].start.y - lane), 211.12 / 10) << i;
    EXPECT_LE(std::fabs(s.drones[i].goal.y - lane), 211.12 / 10) << i;
  }
  // Obstacles over x = 400-1600 m, at 160 m give or take half their radius.
  for (const Obstacle& o : s.obstacles) {
    EXPECT_GE(o.center.x, 400);
    EXPECT_LE(o.center.x, 1600);
    EXPECT_LE(std::fabs(o.center.z - 160), 0.5 * o.radius + 0.01);
    EXPECT_GE(o.radius, 8);
    EXPECT_LE(o.radius, 100);
  }
}

// Crossing, 10 drones: 5 along +x at z = 0.3 x 400 = 120 m, 5 along +y a level higher, at
// 120 + max(2 sd, 40) m; the flows' lanes over the middle 60 % (400-1600 m), 300 m apart, so
// sd = 75 m and the upper level is at 270 m.
TEST(SceneGenerateTest, CrossingFlowsByHand) {
  const Scene s = generated(options("crossing", 10, 0));
  EXPECT_EQ(s.planner.safety_distance, 75);
  int along_x = 0, along_y = 0;
  for (const Drone& d : s.drones) {
    if (d.start.x == 50 && d.goal.x == 1950) {
      ++along_x;
      EXPECT_EQ(d.start.z, 120);
      EXPECT_EQ(d.goal.z, 120);
      EXPECT_GE(d.start.y, 400 - 30);
      EXPECT_LE(d.start.y, 1600 + 30);
    } else {
      ++along_y;
      EXPECT_EQ(d.start.y, 50);
      EXPECT_EQ(d.goal.y, 1950);
      EXPECT_EQ(d.start.z, 270);
      EXPECT_GE(d.start.x, 400 - 30);
      EXPECT_LE(d.start.x, 1600 + 30);
    }
  }
  EXPECT_EQ(along_x, 5);
  EXPECT_EQ(along_y, 5);
}

// Converging, 100 drones: goal spacing max(18, 2 % of 2000) = 40 m; a ring of at most 240 m
// holds floor(pi / asin(40 / 480)) = 37 goals, so 3 rings (34, 33, 33) at 160 - 40, 160 and
// 160 + 40 m; the 34-goal ring has radius 40 / (2 sin(pi / 34)) = 216.76 m. Starts at 855-900 m
// from the centre (1000, 1000) on their goal's radius and altitude.
TEST(SceneGenerateTest, ConvergingGoalAreaByHand) {
  const Scene s = generated(options("converging", 100, 20));
  EXPECT_EQ(s.planner.safety_distance, 12);
  const Vec3 c{1000, 1000, 0};
  std::map<double, int> per_level;
  for (const Drone& d : s.drones) {
    ++per_level[d.goal.z];
    EXPECT_EQ(d.start.z, d.goal.z);
    const Vec3 g{d.goal.x - c.x, d.goal.y - c.y, 0}, st{d.start.x - c.x, d.start.y - c.y, 0};
    EXPECT_LE(norm(g), 216.77);
    EXPECT_GE(norm(st), 855 - 0.01);
    EXPECT_LE(norm(st), 900 + 0.01);
    // Same direction from the centre (within the centimetre rounding).
    EXPECT_NEAR(dot(g, st) / (norm(g) * norm(st)), 1, 1e-6);
  }
  EXPECT_EQ(per_level, (std::map<double, int>{{120, 34}, {160, 33}, {200, 33}}));
}

// Urban: M counts spheres; each building a column of equal spheres of radius r with centres at
// r (j + 1/2), j = 0, 1, ...; columns on a grid of 4 r lots in x = 400-1600 m.
TEST(SceneGenerateTest, UrbanBuildingsAreColumnsOfSpheres) {
  const Scene s = generated(options("urban", 20, 137));
  ASSERT_EQ(s.obstacles.size(), 137u);
  const double r = s.obstacles[0].radius;
  std::map<std::pair<double, double>, std::vector<double>> columns;
  for (const Obstacle& o : s.obstacles) {
    EXPECT_EQ(o.radius, r);
    EXPECT_GE(o.center.x, 400);
    EXPECT_LE(o.center.x, 1600);
    columns[{o.center.x, o.center.y}].push_back(o.center.z);
  }
  int taller_than_cruise = 0;
  for (auto& [xy, z] : columns) {
    std::sort(z.begin(), z.end());
    for (std::size_t j = 0; j < z.size(); ++j) EXPECT_NEAR(z[j], r * (j + 0.5), 0.011);
    taller_than_cruise += z.back() + r > 140;  // Cruise at 0.35 x 400 m.
  }
  EXPECT_GT(columns.size(), 10u);
  EXPECT_GT(taller_than_cruise, 0);
  for (const Drone& d : s.drones) EXPECT_EQ(d.start.z, 140);
}

TEST(SceneGenerateTest, ImpossibleNumbersThrowNamingTheOption) {
  GenerateOptions o = options("lanes", 100, 0);
  o.space = Vec3{200, 200, 100};  // 100 lanes over 176 m: 1.8 m apart.
  try {
    generate_scene_toml(o);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--drones");
  }
  o = options("dense", 10, 400);
  o.space = Vec3{300, 300, 100};
  try {
    generate_scene_toml(o);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--obstacles");
  }
  EXPECT_THROW(generate_scene_toml(options("forest", 10, 10)), InputError);
  EXPECT_THROW(generate_scene_toml(options("lanes", 0, 10)), InputError);
  EXPECT_THROW(generate_scene_toml(options("lanes", 1001, 10)), InputError);
  EXPECT_THROW(generate_scene_toml(options("lanes", 10, 401)), InputError);
}

TEST(SceneGenerateCliTest, WritesTheSameBytesAsTheLibrary) {
  const std::string dir = testing::temp_dir("generate_cli");
  const auto r = run_swarmsim("scene generate --family urban --drones 30 --obstacles 40 --seed 5 "
                              "--out " + dir + "/sub/city.toml");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("seed 0x5"), std::string::npos) << r.output;
  EXPECT_EQ(testing::read_text(dir + "/sub/city.toml"),
            generate_scene_toml(options("urban", 30, 40, 5)));
  const Scene s = load_scene(dir + "/sub/city.toml");
  EXPECT_EQ(s.drones.size(), 30u);
}

struct BadCase {
  const char* name;
  std::string args;
  const char* expect;  // The option the one line names.
};
void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }
class SceneGenerateBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(SceneGenerateBadInput, ExitsTwoWithOneLineAndNothingWritten) {
  const BadCase& c = GetParam();
  const std::string dir = testing::temp_dir(std::string("generate_bad_") + c.name);
  testing::write_text(dir + "/file", "x");
  std::string args = c.args;
  if (const auto at = args.find("DIR"); at != std::string::npos) args.replace(at, 3, dir);
  const auto r = run_swarmsim("scene generate " + args);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(c.expect), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/out.toml"));
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.path().filename() != "file";
  EXPECT_EQ(files, 0u);
}

TEST(SceneGenerateTest, CrossingOnOneLevelPutsBothFlowsAtOneHeightAndSaysHowItWasMade) {
  GenerateOptions o = options("crossing", 20, 0);
  o.levels = 1;
  const std::string text = generate_scene_toml(o);
  const Scene s = parse_scene(text, "c.toml");
  for (const Drone& d : s.drones) {
    EXPECT_EQ(d.start.z, s.drones[0].start.z);
    EXPECT_EQ(d.goal.z, s.drones[0].start.z);
  }
  EXPECT_NE(text.find("--levels 1"), std::string::npos);
  // Two levels (the default) are as before: no --levels in the command.
  const std::string two = generate_scene_toml(options("crossing", 20, 0));
  EXPECT_EQ(two.find("--levels"), std::string::npos);
  EXPECT_NE(parse_scene(two, "c2.toml").drones[1].start.z, s.drones[0].start.z);
}

TEST(SceneGenerateTest, AThousandDronesOnLanes) {
  GenerateOptions o = options("lanes", 1000, 10);
  o.space = Vec3{20000, 20000, 400};
  const Scene s = parse_scene(generate_scene_toml(o), "l.toml");
  EXPECT_EQ(s.drones.size(), 1000u);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SceneGenerateBadInput,
    ::testing::Values(
        BadCase{"unknown_family", "--family forest --out DIR/out.toml", "'--family': unknown family 'forest'"},
        BadCase{"no_family", "--drones 3 --out DIR/out.toml", "'--family': is required"},
        BadCase{"no_out", "--family lanes", "'--out': is required"},
        BadCase{"zero_drones", "--family lanes --drones 0 --out DIR/out.toml", "'--drones': must be in [1, 1000]"},
        BadCase{"many_drones", "--family lanes --drones 1001 --out DIR/out.toml", "'--drones'"},
        BadCase{"three_levels", "--family crossing --levels 3 --out DIR/out.toml", "'--levels'"},
        BadCase{"levels_of_lanes", "--family lanes --levels 1 --out DIR/out.toml", "'--levels': applies to the crossing family only"},
        BadCase{"negative_obstacles", "--family dense --obstacles -1 --out DIR/out.toml", "'--obstacles'"},
        BadCase{"many_obstacles", "--family dense --obstacles 401 --out DIR/out.toml", "'--obstacles': must be in [0, 400]"},
        BadCase{"space_two_values", "--family lanes --space 2000,2000 --out DIR/out.toml", "'--space'"},
        BadCase{"space_text", "--family lanes --space a,b,c --out DIR/out.toml", "'--space'"},
        BadCase{"space_small", "--family lanes --space 2000,2000,10 --out DIR/out.toml", "'--space'"},
        BadCase{"bad_seed", "--family lanes --seed -3 --out DIR/out.toml", "'--seed'"},
        BadCase{"out_under_a_file", "--family lanes --out DIR/file/out.toml", "'--out'"},
        BadCase{"out_a_directory", "--family lanes --out DIR", "'--out'"},
        BadCase{"lanes_in_a_tiny_space", "--family lanes --drones 100 --space 200,200,100 --out DIR/out.toml",
                "'--drones': 100 lanes over 176 m of width"},
        BadCase{"dense_field_too_full", "--family dense --drones 10 --obstacles 400 --space 300,300,100 "
                "--out DIR/out.toml", "'--obstacles': the dense family could not place 400"},
        BadCase{"stray_argument", "--family lanes extra --out DIR/out.toml", "'extra'"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(SceneGenerateCliTest, HelpAndSceneWithoutSubcommand) {
  const auto help = run_swarmsim("scene generate -h");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("--family"), std::string::npos);
  const auto none = run_swarmsim("scene");
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.output.find("generate"), std::string::npos);
}

}  // namespace
}  // namespace swarmsim
