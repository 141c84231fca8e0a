// Videos and posters through ffmpeg: a short synthetic flight gives an H.264 MP4 that ffprobe
// reads with the expected size and frame count, and a PNG poster; without ffmpeg, or when ffmpeg
// dies mid-way, the flight goes on, the user is told in one line and no partial file is left.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>


#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "record/recorder.h"
#include "record/side_by_side.h"
#include "record_scene.h"

namespace swarmsim {
namespace {

namespace fs = std::filesystem;

// Output of a shell command (stdout).
std::string shell(const std::string& command) {
  std::string out = testing::run_shell(command).output;
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

// Everything written to a log FILE* so far.
std::string read_log(std::FILE* log) {
  std::fflush(log);
  std::rewind(log);
  std::string out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, log)) out.append(buf, n);
  return out;
}

// A flight of `frames` frames (every `options.frame_interval()` s) of the two test drones moving
// along +x at 20 m/s, recorded by `recorder`.
void fly_synthetic(Recorder& recorder, int frames) {
  const testing::ModelPtr m = testing::load_record_model();
  testing::DataPtr d(mj_makeData(m.get()));
  for (int k = 0; k < frames; ++k) {
    const double t = k * recorder.frame_interval();
    testing::place_drone(m.get(), d.get(), 0, testing::kDrone0Start + Vec3{20 * t, 0, 0});
    testing::place_drone(m.get(), d.get(), 1, testing::kDrone1Start + Vec3{20 * t, 0, 0});
    recorder.on_frame(m.get(), d.get(), t);
  }
}

// Sets PATH for the test's lifetime.
class ScopedPath {
 public:
  explicit ScopedPath(const std::string& path) : old_(std::getenv("PATH")) {
    setenv("PATH", path.c_str(), 1);
  }
  ~ScopedPath() { setenv("PATH", old_.c_str(), 1); }

 private:
  std::string old_;
};

RecordOptions small_options(const std::string& dir) {
  RecordOptions o;
  o.video = dir + "/flight.mp4";
  o.width = 320;
  o.height = 240;
  o.fps = 10;
  o.timelapse = 5;  // 0.5 s simulated per frame.
  return o;
}

TEST(Video, SyntheticFlightIsH264WithTheExpectedFrames) {
  const std::string dir = testing::temp_dir("video_ok");
  RecordOptions o = small_options(dir);
  o.poster = dir + "/poster.png";
  std::FILE* log = std::tmpfile();
  Recorder recorder(o, testing::record_space(), "record_test", log);
  EXPECT_DOUBLE_EQ(recorder.frame_interval(), 0.5);
  const int frames = 25;
  fly_synthetic(recorder, frames);
  ASSERT_TRUE(recorder.finish()) << read_log(log);
  EXPECT_EQ(recorder.stats().frames, frames);

  // ffprobe decodes every frame and reports codec, size, pixel format and count.
  const std::string probe = shell(
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=codec_name,width,height,pix_fmt,nb_read_frames -of csv=p=0 " + o.video);
  int width = 0, height = 0, read_frames = 0;
  char codec[32] = "", pix[32] = "";
  ASSERT_EQ(std::sscanf(probe.c_str(), "%31[^,],%d,%d,%31[^,],%d", codec, &width, &height, pix,
                        &read_frames), 5) << probe;
  EXPECT_STREQ(codec, "h264");
  EXPECT_EQ(width, 320);
  EXPECT_EQ(height, 240);
  EXPECT_STREQ(pix, "yuv420p");
  EXPECT_NEAR(read_frames, frames, 1);
  EXPECT_FALSE(fs::exists(o.video + ".partial"));

  // The poster is a PNG of the frame size.
  EXPECT_EQ(shell("ffprobe -v error -show_entries stream=codec_name,width,height -of csv=p=0 " +
                  o.poster), "png,320,240");
  EXPECT_NE(read_log(log).find("wrote video"), std::string::npos);
  std::fclose(log);
}

TEST(Video, WithoutFfmpegTheFlightGoesOnAndTheUserIsTold) {
  const std::string dir = testing::temp_dir("video_noffmpeg");
  const ScopedPath path(dir + "/empty-bin");
  RecordOptions o = small_options(dir);
  o.poster = dir + "/poster.png";
  std::FILE* log = std::tmpfile();
  Recorder recorder(o, testing::record_space(), "record_test", log);
  fly_synthetic(recorder, 5);
  EXPECT_FALSE(recorder.finish());
  const std::string text = read_log(log);
  EXPECT_NE(text.find("ffmpeg not found on PATH; install it with: apt-get install ffmpeg"),
            std::string::npos) << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;  // One line for both.
  EXPECT_FALSE(fs::exists(o.video));
  EXPECT_FALSE(fs::exists(o.poster));
  std::fclose(log);
}

TEST(Video, FfmpegDyingMidwayCostsTheVideoOnly) {
  const std::string dir = testing::temp_dir("video_dies");
  // An "ffmpeg" that reads 100 kB (less than one 320x240 frame of 230 kB) and fails.
  fs::create_directories(dir + "/bin");
  testing::write_text(dir + "/bin/ffmpeg", "#!/bin/sh\nhead -c 100000 >/dev/null\nexit 3\n");
  fs::permissions(dir + "/bin/ffmpeg", fs::perms::owner_all);
  const ScopedPath path(dir + "/bin:/usr/bin:/bin");
  RecordOptions o = small_options(dir);
  std::FILE* log = std::tmpfile();
  Recorder recorder(o, testing::record_space(), "record_test", log);
  fly_synthetic(recorder, 10);  // Would die of SIGPIPE if the pipe were not guarded.
  EXPECT_FALSE(recorder.finish());
  const std::string text = read_log(log);
  EXPECT_NE(text.find("ffmpeg stopped at frame 1"), std::string::npos) << text;
  EXPECT_NE(text.find("exit status 3"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(o.video));
  EXPECT_FALSE(fs::exists(o.video + ".partial"));
  std::fclose(log);
}

// One drone flying 200 m past an obstacle in a 1000 m box, along a given straight path.
const std::string kFlightScene = R"(name = "short"
[space]
lower = [0, 0, 0]
upper = [1000, 1000, 1000]
[[obstacle]]
center = [200, 560, 100]
radius = 20
[[drone]]
start = [100, 500, 100]
goal = [300, 500, 100]
)" + testing::planner_table();
const char* kFlightPaths =
    R"({"drones": [{"drone": 0, "waypoints": [[100, 500, 100], [200, 500, 100], [300, 500, 100]]}]})";

TEST(VideoCli, ShortFlightWithVideoIsH264WithOneFramePerInterval) {
  const std::string dir = testing::temp_dir("video_cli");
  testing::write_text(dir + "/s.toml", kFlightScene);
  testing::write_text(dir + "/p.json", kFlightPaths);
  // 320x240, 10 fps, 10 simulated seconds per video second: a frame every 1 s simulated.
  const auto r = testing::run_swarmsim("fly " + dir + "/s.toml --paths " + dir + "/p.json --out " +
                                       dir + "/o --video " + dir + "/v/f.mp4 --poster " + dir +
                                       "/v/p.png --width 320 --height 240 --fps 10 --timelapse 10");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  double simulated = 0;
  const size_t at = r.output.find("simulated ");
  ASSERT_NE(at, std::string::npos) << r.output;
  ASSERT_EQ(std::sscanf(r.output.c_str() + at, "simulated %lf s", &simulated), 1);
  ASSERT_GT(simulated, 10.0);  // 200 m at 15 m/s at most.
  // Frames at t = 0, every 1 s, and at the final state (flight.h's contract).
  const int expected = 1 + static_cast<int>(std::floor(simulated + 1e-9)) + 1;
  const std::string probe = shell(
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=codec_name,width,height,nb_read_frames -of csv=p=0 " + dir + "/v/f.mp4");
  int width = 0, height = 0, frames = 0;
  char codec[32] = "";
  ASSERT_EQ(std::sscanf(probe.c_str(), "%31[^,],%d,%d,%d", codec, &width, &height, &frames), 4)
      << probe;
  EXPECT_STREQ(codec, "h264");
  EXPECT_EQ(width, 320);
  EXPECT_EQ(height, 240);
  EXPECT_NEAR(frames, expected, 1) << "simulated " << simulated << " s";
  EXPECT_EQ(shell("ffprobe -v error -show_entries stream=codec_name,width,height -of csv=p=0 " +
                  dir + "/v/p.png"), "png,320,240");
}

TEST(VideoCli, WithoutFfmpegTheFlightIsLoggedAndExitIsFive) {
  const std::string dir = testing::temp_dir("video_cli_noffmpeg");
  testing::write_text(dir + "/s.toml", kFlightScene);
  testing::write_text(dir + "/p.json", kFlightPaths);
  // The binary alone runs with a PATH holding no ffmpeg.
  const auto [code, out] = testing::run_swarmsim(
      "fly " + dir + "/s.toml --paths " + dir + "/p.json --out " + dir + "/o --video " + dir +
          "/f.mp4 --width 320 --height 240 --timelapse 10 --fps 10",
      "PATH=" + dir + "/nobin");
  EXPECT_EQ(code, 5) << out;
  EXPECT_NE(out.find("ffmpeg not found on PATH; install it with: apt-get install ffmpeg"),
            std::string::npos) << out;
  EXPECT_TRUE(fs::exists(dir + "/o/flight.csv"));
  EXPECT_TRUE(fs::exists(dir + "/o/summary.json"));
  EXPECT_FALSE(fs::exists(dir + "/f.mp4"));
}

// The pixels of a PNG (rgb24, rows top first), decoded by ffmpeg; empty when it cannot.
std::vector<unsigned char> read_png(const std::string& png, int width, int height) {
  const std::string raw = png + ".rgb";
  testing::run_shell("ffmpeg -v error -y -i " + png + " -f rawvideo -pix_fmt rgb24 " + raw);
  const std::string bytes = testing::read_text(raw);
  if (bytes.size() != static_cast<size_t>(width) * height * 3) return {};
  return std::vector<unsigned char>(bytes.begin(), bytes.end());
}

// Pixels in the rectangle [col0, col1) x [row0, row1) for which `is` holds.
template <class Test>
int count_pixels(const std::vector<unsigned char>& img, int width, int col0, int col1, int row0,
                 int row1, Test is) {
  int n = 0;
  for (int row = row0; row < row1; ++row)
    for (int col = col0; col < col1; ++col) n += is(&img[(static_cast<size_t>(row) * width + col) * 3]);
  return n;
}

// A taped synthetic flight: `frames` states every `interval` s, the two test drones moving at
// `speed` (m/s) along +x.
void tape_synthetic(FlightTape& tape, int frames, double interval, double speed) {
  const testing::ModelPtr m = testing::load_record_model();
  testing::DataPtr d(mj_makeData(m.get()));
  for (int k = 0; k < frames; ++k) {
    const double t = k * interval;
    testing::place_drone(m.get(), d.get(), 0, testing::kDrone0Start + Vec3{speed * t, 0, 0});
    testing::place_drone(m.get(), d.get(), 1, testing::kDrone1Start + Vec3{speed * t, 0, 0});
    tape.on_frame(m.get(), d.get(), t);
  }
}

TEST(SideBySide, TapeKeepsTheDronesPositions) {
  FlightTape tape;
  tape_synthetic(tape, 4, 0.5, 20);
  ASSERT_EQ(tape.frames(), 4);
  ASSERT_EQ(tape.drones(), 2);
  EXPECT_DOUBLE_EQ(tape.time(3), 1.5);
  // At t = 1.5 s, 20 m/s: 30 m along +x from the start.
  EXPECT_EQ(tape.drone_position(3, 0), (testing::kDrone0Start + Vec3{30, 0, 0}));
  EXPECT_EQ(tape.drone_position(3, 1), (testing::kDrone1Start + Vec3{30, 0, 0}));
}

TEST(SideBySide, TwoPanesOneVideoAndPosterLabelledWithTheirVerdicts) {
  const std::string dir = testing::temp_dir("side_by_side");
  // Left: 11 states to t = 5 s at 20 m/s; right: 21 states to t = 10 s at 60 m/s.
  FlightTape left_tape, right_tape;
  tape_synthetic(left_tape, 11, 0.5, 20);
  tape_synthetic(right_tape, 21, 0.5, 60);
  ComparedFlight left, right;
  left.tape = &left_tape;
  right.tape = &right_tape;
  left.space = right.space = testing::record_space();
  left.heading = "left planner";
  left.verdict_lines = {"FAIL: drone 1 hit obstacle 1"};
  left.pass = false;
  right.heading = "right planner";
  right.verdict_lines = {"PASS: 2 of 2 drones at their goals, no contact"};
  right.pass = true;
  RecordOptions o;
  o.video = dir + "/both.mp4";
  o.poster = dir + "/both.png";
  o.width = 640;
  o.height = 240;
  o.fps = 10;
  o.timelapse = 10;  // A frame every 1 s simulated.
  std::FILE* log = std::tmpfile();
  SideBySideStats stats;
  ASSERT_TRUE(record_side_by_side(left, right, o, "record_test", log, &stats)) << read_log(log);

  // 1 - Frames at t = 0, 1, ..., 10 s (the longer flight's end is a whole interval): 11, the
  // full width of both panes.
  EXPECT_EQ(stats.frames, 11);
  const std::string probe = shell(
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=codec_name,width,height,nb_read_frames -of csv=p=0 " + o.video);
  int width = 0, height = 0, frames = 0;
  char codec[32] = "";
  ASSERT_EQ(std::sscanf(probe.c_str(), "%31[^,],%d,%d,%d", codec, &width, &height, &frames), 4)
      << probe;
  EXPECT_STREQ(codec, "h264");
  EXPECT_EQ(width, 640);
  EXPECT_EQ(height, 240);
  EXPECT_NEAR(frames, 11, 1);

  // 2 - The poster: the two panes differ (different flights), the divider between them is dark.
  const std::vector<unsigned char> img = read_png(o.poster, 640, 240);
  ASSERT_FALSE(img.empty());
  const int half = 320;
  int differing = 0;
  for (int row = 0; row < 240; ++row)
    for (int col = 0; col < half - 1; ++col)
      for (int c = 0; c < 3; ++c)
        differing += img[(row * 640 + col) * 3 + c] != img[(row * 640 + col + half + 1) * 3 + c];
  EXPECT_GT(differing, 1000);
  EXPECT_EQ(pane_of_column(0, 640), 0);
  EXPECT_EQ(pane_of_column(half - 1, 640), -1);
  EXPECT_EQ(pane_of_column(half, 640), -1);
  EXPECT_EQ(pane_of_column(half + 1, 640), 1);
  auto dark = [](const unsigned char* p) { return p[0] < 40 && p[1] < 40 && p[2] < 40; };
  EXPECT_EQ(count_pixels(img, 640, half - 1, half + 1, 0, 240, dark), 2 * 240);

  // 3 - The verdicts in their colours in the banner at the top left of each pane: red (fail) on
  // the left only, green (pass) on the right only. Nothing else drawn is saturated red or green.
  auto red = [](const unsigned char* p) { return p[0] > 200 && p[1] < 130 && p[2] < 130; };
  auto green = [](const unsigned char* p) { return p[1] > 200 && p[0] < 130 && p[2] < 130; };
  const int banner_rows = 80;
  EXPECT_GT(count_pixels(img, 640, 0, half - 1, 0, banner_rows, red), 30);
  EXPECT_EQ(count_pixels(img, 640, 0, half - 1, 0, banner_rows, green), 0);
  EXPECT_GT(count_pixels(img, 640, half + 1, 640, 0, banner_rows, green), 30);
  EXPECT_EQ(count_pixels(img, 640, half + 1, 640, 0, banner_rows, red), 0);
  // The heading, white on the dark plate, in both.
  auto white = [](const unsigned char* p) { return p[0] > 235 && p[1] > 235 && p[2] > 235; };
  EXPECT_GT(count_pixels(img, 640, 0, half - 1, 0, banner_rows / 2, white), 30);
  EXPECT_GT(count_pixels(img, 640, half + 1, 640, 0, banner_rows / 2, white), 30);
  const std::string text = read_log(log);
  EXPECT_NE(text.find("wrote video"), std::string::npos) << text;
  EXPECT_NE(text.find("wrote poster"), std::string::npos) << text;
  std::fclose(log);
}

TEST(CompareCli, TwoPlannersTwoFlightsOneVideo) {
  const std::string dir = testing::temp_dir("compare_cli");
  testing::write_text(dir + "/s.toml", kFlightScene);
  // 320x240 (two 160-pixel panes), 5 fps at 10 s simulated per video second: a frame every 2 s.
  const auto r = testing::run_swarmsim("compare " + dir + "/s.toml --algos pso,abc --out " + dir +
                                       "/o --video " + dir + "/v.mp4 --poster " + dir +
                                       "/p.png --width 320 --height 240 --fps 5 --timelapse 10");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* algo : {"pso", "abc"})
    for (const char* file : {"paths.json", "scene.xml", "flight.csv", "summary.json"})
      EXPECT_TRUE(fs::exists(dir + "/o/" + algo + "/" + file)) << algo << "/" << file;
  // Each flight's summary names its planner; the verdict of each is printed.
  EXPECT_NE(testing::read_text(dir + "/o/pso/summary.json").find("\"pso\""), std::string::npos);
  EXPECT_NE(testing::read_text(dir + "/o/abc/summary.json").find("\"abc\""), std::string::npos);
  EXPECT_NE(r.output.find("\n  pso          "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\n  abc          "), std::string::npos) << r.output;
  const std::string probe = shell("ffprobe -v error -select_streams v:0 -show_entries "
                                  "stream=codec_name,width,height -of csv=p=0 " + dir + "/v.mp4");
  EXPECT_EQ(probe, "h264,320,240");
  EXPECT_EQ(shell("ffprobe -v error -show_entries stream=codec_name,width,height -of csv=p=0 " +
                  dir + "/p.png"), "png,320,240");
}

TEST(CompareCli, BothFlightsFlyTheSameAirWithTheGivenTurbulenceAndSeed) {
  const std::string dir = testing::temp_dir("compare_cli_air");
  testing::write_text(dir + "/s.toml", kFlightScene);
  const auto r = testing::run_swarmsim("compare " + dir + "/s.toml --algos pso,abc --out " + dir +
                                       "/o --turbulence moderate --disturbance-seed 0x2a");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* algo : {"pso", "abc"}) {
    const auto j = nlohmann::json::parse(testing::read_text(dir + "/o/" + algo + "/summary.json"));
    EXPECT_EQ(j["disturbance"]["on"], true) << algo;
    EXPECT_EQ(j["disturbance"]["seed"], "0x2a") << algo;
    EXPECT_NE(j["disturbance"]["what"].get<std::string>().find("moderate"), std::string::npos)
        << algo << ": " << j["disturbance"]["what"];
  }
  const auto bad = testing::run_swarmsim("compare " + dir + "/s.toml --out " + dir +
                                         "/bad --turbulence gale");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("--turbulence"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(dir + "/bad"));
}

// Under deconfliction "time" each plan flies its own schedule: two flows crossing at one level,
// both planners' drone 2 delayed, and both flights pass (flown without the departures, the
// drones would meet at the crossing).
TEST(CompareCli, PlansSeparatedInTimeFlyTheirSchedules) {
  const std::string dir = testing::temp_dir("compare_cli_time");
  testing::write_text(dir + "/s.toml", testing::timed_crossing_scene());
  const auto r = testing::run_swarmsim("compare " + dir + "/s.toml --algos tangent,ompl-rrtstar --out " + dir + "/o");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* algo : {"tangent", "ompl-rrtstar"}) {
    const auto j = nlohmann::json::parse(testing::read_text(dir + "/o/" + algo + "/summary.json"));
    EXPECT_EQ(j["verdict"], "pass") << algo << ": " << j["reasons"];
    const auto p = nlohmann::json::parse(testing::read_text(dir + "/o/" + algo + "/paths.json"));
    EXPECT_EQ(j["drones"][1]["departure"], p["drones"][1]["departure"]) << algo;
  }
}

TEST(CompareCli, BadWidthIsBadInputAndWritesNothing) {
  const std::string dir = testing::temp_dir("compare_cli_bad");
  testing::write_text(dir + "/s.toml", kFlightScene);
  const auto r = testing::run_swarmsim("compare " + dir + "/s.toml --out " + dir +
                                       "/o --video " + dir + "/v.mp4 --width 322");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--width"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/o"));
  const auto same = testing::run_swarmsim("compare " + dir + "/s.toml --algos pso,pso --out " + dir + "/o");
  EXPECT_EQ(same.exit_code, 2) << same.output;
  EXPECT_FALSE(fs::exists(dir + "/o"));
}

}  // namespace
}  // namespace swarmsim
