// paths.json as input of the flight: every malformed or misfitting file is one clean error.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>

#include "common/error.h"
#include "plan/paths_io.h"
#include "planners/registry.h"
#include "plan/swarm_planner.h"
#include <nlohmann/json.hpp>
#include "test_util.h"

namespace swarmsim {
namespace {

Scene two_drone_scene() {
  return parse_scene(testing::small_scene() + "[[drone]]\nstart = [100, 100, 100]\n"
                                              "goal = [900, 100, 100]\n",
                     "two.toml");
}

std::string error_of(const std::string& json) {
  try {
    parse_paths(json, "paths.json", two_drone_scene());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* kGood = R"({"drones": [
  {"waypoints": [[100, 500, 500], [500, 800, 500], [900, 500, 500]]},
  {"waypoints": [[100, 100, 100], [900, 100, 100]]}]})";

TEST(PathsIoTest, GoodFileReads) {
  const auto paths = parse_paths(kGood, "paths.json", two_drone_scene());
  ASSERT_EQ(paths.size(), 2u);
  EXPECT_EQ(paths[0][1].y, 800);
  EXPECT_EQ(paths[1].size(), 2u);
}

void expect_error(const std::string& json, const std::string& piece) {
  const std::string msg = error_of(json);
  ASSERT_FALSE(msg.empty()) << json;
  EXPECT_EQ(msg.rfind("paths.json", 0), 0u) << msg;
  EXPECT_NE(msg.find(piece), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

std::string with(const std::string& from, const std::string& to) {
  std::string s = kGood;
  return s.replace(s.find(from), from.size(), to);
}

TEST(PathsIoTest, Rejections) {
  expect_error("{\"drones\": [", "malformed JSON");
  expect_error("[1, 2]", "JSON object");
  expect_error("{}", "drones");
  expect_error(with(R"(,
  {"waypoints": [[100, 100, 100], [900, 100, 100]]})", ""), "has 1 paths, the scene has 2");
  expect_error(with("[500, 800, 500]", "[500, 1800, 500]"), "drone[1].waypoints[1]");
  expect_error(with("[500, 800, 500]", "[500, 800]"), "drone[1].waypoints[1]");
  expect_error(with("[500, 800, 500]", "[500, \"x\", 500]"), "numbers");
  expect_error(with("[100, 500, 500], [500", "[101, 500, 500], [500"), "start");
  expect_error(with("[900, 500, 500]]", "[900, 500, 501]]"), "goal");
  expect_error(with("[[100, 100, 100], [900, 100, 100]]", "[[100, 100, 100]]"),
               "at least two waypoints");
  // A second "drones" would silently replace the first: refused, as is a key twice anywhere.
  expect_error(std::string(kGood).replace(std::string(kGood).rfind('}'), 1,
                                          R"(, "drones": [])" "}"),
               "field 'drones': appears twice in one object (duplicate key)");
  expect_error(with(R"({"waypoints": [[100, 100, 100])",
                    R"({"waypoints": [[1, 1, 1]], "waypoints": [[100, 100, 100])"),
               "field 'waypoints': appears twice");
}

TEST(PathsIoTest, DeparturesAreReadAndDefaultToZero) {
  PathsFileInfo info;
  parse_paths(kGood, "paths.json", two_drone_scene(), &info);
  EXPECT_EQ(info.departures, (std::vector<double>{0, 0}));
  parse_paths(with(R"({"waypoints": [[100, 100, 100])", R"({"departure": 12.5, "waypoints": [[100, 100, 100])"),
              "paths.json", two_drone_scene(), &info);
  EXPECT_EQ(info.departures, (std::vector<double>{0, 12.5}));
  const std::string head = R"({"waypoints": [[100, 100, 100])";
  expect_error(with(head, R"({"departure": -1, "waypoints": [[100, 100, 100])"),
               "field 'drone[2].departure': must be in [0, 1e7] s");
  expect_error(with(head, R"({"departure": 2e7, "waypoints": [[100, 100, 100])"),
               "field 'drone[2].departure': must be in [0, 1e7] s");
  expect_error(with(head, R"({"departure": "soon", "waypoints": [[100, 100, 100])"),
               "field 'drone[2].departure': must be a number of seconds");
}

// The schedule's bad input (issue: negative, non-finite, not monotone, inconsistent with the
// paths): one line naming the drone and the field. Drone 2 flies 800 m in a straight line; at
// the default cruise of 15 m/s it cannot arrive sooner than 53.33 s after its departure.
TEST(PathsIoTest, ScheduleRejections) {
  const std::string head = R"({"waypoints": [[100, 100, 100])";
  expect_error(with("[500, 800, 500]", "[500, 1e999, 500]"),
               "field 'drone[1].waypoints[1][1]': must be a finite number");
  expect_error(with(head, R"({"departure": 1e999, "waypoints": [[100, 100, 100])"),
               "field 'drone[2].departure': must be a finite number");
  expect_error(with(head, R"({"departure": 10, "schedule": {"delay": 11}, "waypoints": [[100, 100, 100])"),
               "field 'drone[2].schedule.delay': must be in [0, 10] s");
  expect_error(with(head, R"({"departure": 10, "schedule": {"delay": -1}, "waypoints": [[100, 100, 100])"),
               "field 'drone[2].schedule.delay'");
  // Arrival before departure (not monotone), and sooner than cruise speed allows.
  expect_error(with(head, R"({"departure": 10, "schedule": {"arrival": 5}, "waypoints": [[100, 100, 100])"),
               "field 'drone[2].schedule.arrival': is 5 s, before 63.3333 s");
  expect_error(with(head, R"({"departure": 10, "schedule": {"arrival": 63.3}, "waypoints": [[100, 100, 100])"),
               "field 'drone[2].schedule.arrival': is 63.3 s, before 63.3333 s");
  EXPECT_EQ(error_of(with(head, R"({"departure": 10, "schedule": {"delay": 10, "arrival": 63.34}, "waypoints": [[100, 100, 100])")), "");
  expect_error(with(head, R"({"departure": 10, "schedule": [], "waypoints": [[100, 100, 100])"),
               "field 'drone[2].schedule': must be an object");
  // A plan separated in time, read by a scene that separates in space, and a timed plan with a
  // drone without departure.
  const std::string timed = std::string(kGood).replace(1, 0, R"("schedule": {"deconfliction": "time"}, )");
  expect_error(timed, "field 'schedule.deconfliction': is \"time\" but the scene's "
                      "planner.deconfliction is \"space\"");
  expect_error(std::string(kGood).replace(1, 0, R"("schedule": {"deconfliction": "later"}, )"),
               "field 'schedule.deconfliction': must be \"space\" or \"time\"");
  Scene time_scene = two_drone_scene();
  time_scene.planner.deconfliction = Deconfliction::kTime;
  try {
    parse_paths(timed, "paths.json", time_scene);
    ADD_FAILURE() << "a timed plan without departures was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("field 'drone[1].departure': is missing"), std::string::npos)
        << e.what();
  }
}

// A head-on pair planned under "time" (the tangent planner's straight lines, then deconflict):
// paths.json carries the second drone's path moved up, says so, and reads back to the path flown.
TEST(PathsIoTest, APathMovedAsideIsWrittenAndReadBack) {
  const Scene s = testing::head_on_scene({0, 0, 0}, {1000, 1000, 300}, Deconfliction::kTime);
  const SwarmPlan plan = plan_swarm(s, *make_algorithm("tangent", s.planner), 1);
  const nlohmann::json j = nlohmann::json::parse(paths_json(plan, s));
  EXPECT_EQ(j["schedule"]["moved_aside_drones"], 1);
  EXPECT_EQ(j["schedule"]["unresolved_drones"], 0);
  EXPECT_TRUE(j["drones"][0]["schedule"]["moved_aside"].is_null());
  EXPECT_EQ(j["drones"][1]["schedule"]["moved_aside"], "up");
  EXPECT_EQ(j["drones"][1]["certified"], true);
  const std::vector<Path> back = parse_paths(paths_json(plan, s), "paths.json", s);
  const Path up = {{800, 500, 100}, {800, 500, 125}, {100, 500, 125}, {100, 500, 100}};
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1], up);
}

// A schedule says the speed it was made for; read against a flight at another speed (its
// cruise lowered for turbulence, apply_schedule_speed) it is refused, naming both; a malformed
// speed is refused; files without one read as before (their arrivals still checked).
TEST(PathsIoTest, AScheduleIsReadOnlyAtTheSpeedItWasMadeFor) {
  const Scene s = testing::head_on_scene({0, 0, 0}, {1000, 1000, 300}, Deconfliction::kTime);
  const std::string text = paths_json(plan_swarm(s, *make_algorithm("tangent", s.planner), 1), s);
  EXPECT_EQ(nlohmann::json::parse(text)["schedule"]["cruise_speed"], 15.0);
  PathsFileInfo info;
  parse_paths(text, "paths.json", s, &info);
  EXPECT_EQ(info.schedule_speed, 15.0);
  Scene slower = s;
  slower.flight.asked_cruise_speed = 15, slower.flight.cruise_speed = 13.25;
  auto error = [](const std::string& json, const Scene& scene) -> std::string {
    try {
      parse_paths(json, "paths.json", scene);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  const std::string e = error(text, slower);
  EXPECT_NE(e.find("field 'schedule.cruise_speed': is 15 m/s but this flight's cruise speed is "
                   "13.25 m/s (flight.cruise_speed 15 lowered for this wind and turbulence"),
            std::string::npos)
      << e;
  nlohmann::json j = nlohmann::json::parse(text);
  j["schedule"]["cruise_speed"] = "fast";
  EXPECT_NE(error(j.dump(), s).find("'schedule.cruise_speed': must be a finite speed above 0"),
            std::string::npos);
  j["schedule"]["cruise_speed"] = -15;
  EXPECT_NE(error(j.dump(), s).find("'schedule.cruise_speed': must be a finite speed above 0"),
            std::string::npos);
  j["schedule"].erase("cruise_speed");
  EXPECT_EQ(error(j.dump(), s), "");
  // The certificate's rules: made with safety_distance 20 (S = 20 m), read with 30.
  Scene wider = s;
  wider.planner.safety_distance = 30;
  EXPECT_NE(error(text, wider).find("field 'schedule.separation': is 20 but this scene's is 30"),
            std::string::npos)
      << error(text, wider);
  Scene finer = s;
  finer.flight.timestep = 0.003;  // K = round(0.25 / 0.003) = 83 steps: h = 0.249 s.
  EXPECT_NE(error(text, finer).find("field 'schedule.knot': is 0.25 but this scene's is 0.249 "
                                    "(flight.timestep)"),
            std::string::npos)
      << error(text, finer);
  // The reference's speed law: a schedule made at max_accel 4 m/s^2 flown at 6 would run ahead.
  Scene harder = s;
  harder.flight.max_accel = 6;
  EXPECT_NE(error(text, harder).find("field 'schedule.max_accel': is 4 but this scene's is 6 "
                                     "(flight.max_accel)"),
            std::string::npos)
      << error(text, harder);
}

TEST(PathsIoTest, SeedAndAlgorithmReadInEveryForm) {
  // This version's form: a "0x..." string; decimal text; and the plain integer, 0-based "drone"
  // and "success" of earlier files (read the same: paths by the array's order).
  const std::string tail = std::string(kGood).substr(1);
  const std::pair<std::string, std::uint64_t> forms[] = {
      {R"("seed": "0xffffffffffffffff")", UINT64_MAX},
      {R"("seed": "18446744073709551615")", UINT64_MAX},
      {R"("seed": 18446744073709551615)", UINT64_MAX},
      {R"("seed": 7)", 7}};
  for (const auto& [seed, value] : forms) {
    PathsFileInfo info;
    const auto paths = parse_paths("{\"algorithm\": \"pso\", " + seed + ", " + tail,
                                   "paths.json", two_drone_scene(), &info);
    EXPECT_EQ(paths.size(), 2u);
    EXPECT_EQ(info.algorithm, "pso");
    EXPECT_TRUE(info.has_seed) << seed;
    EXPECT_EQ(info.seed, value) << seed;
  }
  const char* old = R"({"seed": 3, "drones": [
    {"drone": 0, "success": true, "waypoints": [[100, 500, 500], [900, 500, 500]]},
    {"drone": 1, "success": false, "waypoints": [[100, 100, 100], [900, 100, 100]]}]})";
  PathsFileInfo info;
  EXPECT_EQ(parse_paths(old, "old.json", two_drone_scene(), &info).size(), 2u);
  EXPECT_EQ(info.seed, 3u);
  PathsFileInfo none;
  parse_paths(kGood, "paths.json", two_drone_scene(), &none);
  EXPECT_FALSE(none.has_seed);
  for (const char* bad : {R"("seed": -1)", R"("seed": 1.5)", R"("seed": "0x")",
                          R"("seed": "18446744073709551616")", R"("seed": [1])"})
    expect_error("{" + std::string(bad) + ", " + tail, "field 'seed': must be a seed");
}

TEST(PathsIoTest, DirectoryIsNotAPathsFile) {
  const std::string dir = testing::temp_dir("paths_dir");
  try {
    read_paths(dir, two_drone_scene());
    FAIL() << "a directory was read as a paths file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory, not a paths file"), std::string::npos)
        << e.what();
  }
}

TEST(PathsIoTest, FuzzRegressions) {
  const Scene paper = load_scene(testing::source_path("scenes/paper.toml"));
  int seen = 0;
  for (const auto& entry : std::filesystem::directory_iterator(
           testing::source_path("tests/fuzz_regressions"))) {
    if (entry.path().extension() != ".json") continue;
    ++seen;
    EXPECT_THROW(parse_paths(testing::read_text(entry.path().string()), "f.json", paper),
                 InputError)
        << entry.path();
  }
  EXPECT_GE(seen, 1);
}

TEST(PathsIoTest, MissingFile) {
  EXPECT_THROW(read_paths("/nonexistent/paths.json", two_drone_scene()), InputError);
}

}  // namespace
}  // namespace swarmsim
