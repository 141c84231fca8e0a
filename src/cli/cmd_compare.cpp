// swarmsim compare SCENE [--algos A,B] [--seed S] [--out DIR] [--video FILE.mp4]
//                        [--poster FILE.png] [--timelapse S] [--width W] [--height H] [--fps F]
//                        [--max-time S] [--no-drag] [--disturbance-seed S] [--turbulence LEVEL]
// Plans the scene with two planners (default the paper's iSCA and the recommended planner), flies
// both plans (at once, on two threads) and writes each flight's outputs into DIR/A and DIR/B as
// fly does; then renders both flights side by side into one video and one poster, each pane
// labelled with its planner and its verdict.
// Exit codes: 0 both flights ran (whatever their verdicts: showing them is the point), 2 bad
// input, 4 a simulation diverged (as fly), 5 a requested video or poster could not be made.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <sstream>
#include <thread>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/scene_options.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "common/numbering.h"
#include "fly/flight.h"
#include "plan/paths_io.h"
#include "plan/swarm_planner.h"
#include "planners/registry.h"
#include "record/record_options.h"
#include "record/side_by_side.h"

namespace swarmsim {
namespace {

constexpr double kTapeInterval = 0.5;     // Simulated time between taped states (s), at most.
constexpr double kDefaultVideoSeconds = 40;  // Length of the video without --timelapse (s).

// A pane's heading: the planner as a reader knows it.
std::string heading_of(const std::string& algo) {
  if (algo == "isca") return "iSCA, the paper's planner";
  if (algo == "recommended") return std::string("recommended planner (") + recommended_planner() + ")";
  return algo;
}

// The verdict in a few short lines: "PASS: ..." or "FAIL: drone 1 hit obstacle 3, ..." and a
// line for each other drone that failed (the summary's reasons in brief, by its failure codes).
std::vector<std::string> verdict_lines(const FlightSummary& s) {
  const int n = static_cast<int>(s.drones.size());
  if (s.pass) {
    int arrived = 0;
    for (const DroneSummary& d : s.drones) arrived += d.reached_goal;
    return {"PASS: " + std::to_string(arrived) + " of " + std::to_string(n) +
            " drones at their goals, no contact"};
  }
  std::vector<std::string> lines;
  if (!s.error.empty()) lines.push_back("stopped: " + s.error.substr(0, 60));
  for (int i = 0; i < n; ++i) {
    const DroneSummary& d = s.drones[i];
    if (d.failures.empty()) continue;
    auto has = [&](const char* code) {
      for (const std::string& f : d.failures)
        if (f == code) return true;
      return false;
    };
    std::vector<std::string> what;
    if (has("obstacle_contact"))
      what.push_back("hit obstacle " + std::to_string(number_of(d.first_contact_obstacle)));
    else if (has("clearance"))
      what.push_back("inside obstacle " + std::to_string(number_of(d.min_clearance_obstacle)));
    if (has("ground_contact")) what.push_back("hit the ground");
    else if (has("ground_clearance")) what.push_back("below the ground");
    if (has("drone_contact"))
      what.push_back("hit drone " + std::to_string(number_of(d.first_contact_drone)));
    else if (has("separation"))
      what.push_back("near drone " + std::to_string(number_of(d.min_separation_drone)));
    if (has("tilt")) what.push_back("flipped");
    if (has("corridor")) what.push_back("left corridor");
    if (has("space")) what.push_back("left the space");
    if (has("not_arrived")) what.push_back("not at goal");
    std::string line = "drone " + std::to_string(number_of(i));
    for (size_t k = 0; k < what.size(); ++k) line += (k ? ", " : " ") + what[k];
    lines.push_back(line);
  }
  if (lines.empty()) lines.push_back("see summary.json");
  lines[0] = "FAIL: " + lines[0];
  for (size_t k = 1; k < lines.size(); ++k) lines[k] = "      " + lines[k];
  return lines;
}

// One planner's run: its plan, flight and tape.
struct Run {
  std::string algo;
  std::string out;  // DIR/algo.
  SwarmPlan plan;
  std::vector<Path> paths;
  FlightResult result;
  FlightTape tape;
  std::exception_ptr error;
};

namespace fs = std::filesystem;

// compare's options: its own, then the flight's (before --help), then the scene's.
std::vector<OptionSpec> compare_specs() {
  std::vector<OptionSpec> specs = {
      {"--algos", true, "the two planners, left pane first (default isca,recommended)"},
      {"--out", true, "output directory (default renders/compare-SCENE): DIR/A and DIR/B as fly's"},
      {"--video", true, "record both flights side by side as one H.264 MP4 (docs/video.md)"},
      {"--poster", true, "write one PNG of both flights side by side at their end"},
      {"--timelapse", true,
       "simulated seconds per video second (default: the longer flight in 40 s of video)"},
      {"--width", true, "frame width in pixels, both panes (default 1280, a multiple of 4)"},
      {"--height", true, "frame height in pixels (default 720)"},
      {"--fps", true, "video frames per second (default 30)"},
      {"--help", false, "this text"}};
  const std::vector<OptionSpec> flight = flight_option_specs();
  specs.insert(specs.end() - 1, flight.begin(), flight.end());  // Before --help.
  for (auto& s : scene_option_specs()) specs.push_back(s);
  return specs;
}

// The two planners of --algos, A,B, different.
void read_algos(const Args& args, Run (&runs)[2]) {
  const std::string algos = args.get("--algos", "isca,recommended");
  const size_t comma = algos.find(',');
  if (comma == std::string::npos || algos.find(',', comma + 1) != std::string::npos)
    throw InputError("command line", "--algos", "must name two planners as A,B, got '" + algos + "'");
  runs[0].algo = algos.substr(0, comma);
  runs[1].algo = algos.substr(comma + 1);
  if (runs[0].algo == runs[1].algo)
    throw InputError("command line", "--algos", "must name two different planners, got '" + algos + "'");
}

// The recording asked for on the command line, checked against the scene and the two panes.
RecordOptions compare_record_options(const Args& args, const Scene& scene) {
  RecordOptions record;
  record.video = args.get("--video", "");
  record.poster = args.get("--poster", "");
  record.timelapse = args.get_double("--timelapse", record.timelapse, 1e-6, 1e6);
  record.width = static_cast<int>(args.get_int("--width", record.width, 16, 4096));
  record.height = static_cast<int>(args.get_int("--height", record.height, 16, 4096));
  record.fps = static_cast<int>(args.get_int("--fps", record.fps, 1, 240));
  validate_record_options(record);
  if (record.any()) check_frame_interval(record, scene.flight.timestep);
  if (record.width % 4 != 0)
    throw InputError("command line", "--width",
                     "must be a multiple of 4 (two panes of even width), got " +
                         std::to_string(record.width));
  return record;
}

// Plan and fly each run on its own thread, taping the states; returns the wall time (s).
double plan_and_fly_both(const Scene& scene, std::unique_ptr<Algorithm> (&algorithms)[2],
                         std::uint64_t seed, const FlightOptions& options, Run (&runs)[2]) {
  const auto wall_start = std::chrono::steady_clock::now();
  std::thread threads[2];
  for (int k = 0; k < 2; ++k) {
    threads[k] = std::thread([&, k] {
      Run& r = runs[k];
      try {
        r.plan = plan_swarm(scene, *algorithms[k], seed);
        r.paths = r.plan.paths();
        FlightOptions own = options;
        own.departures = r.plan.departures();  // A plan separated in time flies its schedule.
        own.on_frame = [&r](const mjModel* m, const mjData* d, double t) { r.tape.on_frame(m, d, t); };
        r.result = fly(scene, r.paths, own);
      } catch (...) {
        r.error = std::current_exception();
      }
    });
  }
  for (std::thread& t : threads) t.join();
  for (const Run& r : runs)
    if (r.error) std::rethrow_exception(r.error);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
}

// One flight's outputs, as fly writes them, and its summary; false when it stopped early.
bool write_run_outputs(Run& r, const Scene& scene, std::uint64_t seed) {
  FlightResult& res = r.result;
  PlanSource source;
  source.paths_file = (fs::path(r.out) / "paths.json").string();
  source.algorithm = r.algo, source.has_seed = true, source.seed = seed;
  res.summary.plan = source;
  write_file_atomic(source.paths_file, paths_json(r.plan, scene));
  write_file_atomic((fs::path(r.out) / "scene.xml").string(), res.mjcf);
  const bool ok = res.error.empty();
  const fs::path log_path = fs::path(r.out) / (ok ? "flight.csv" : "flight.incomplete.csv");
  if (!ok) fs::remove(fs::path(r.out) / "flight.csv");
  write_file_atomic(log_path.string(), flight_csv(res.log));
  write_file_atomic((fs::path(r.out) / "summary.json").string(), summary_json(res.summary));
  std::printf("\n%s (plan %.1f s): simulated %.1f s in %lld steps, wall %.3f s\n", r.algo.c_str(),
              r.plan.seconds, res.sim_time, res.steps, res.wall_seconds);
  std::fputs(summary_text(res.summary).c_str(), stdout);
  std::printf("  wrote %s/{paths.json, scene.xml, %s, summary.json}\n", r.out.c_str(),
              log_path.filename().c_str());
  if (!ok)
    std::fprintf(stderr, "swarmsim compare: error: %s: %s; the log up to then is %s (incomplete)\n",
                 r.algo.c_str(), res.error.c_str(), log_path.string().c_str());
  return ok;
}

// Side by side: the video at the chosen time-lapse, the poster; false when one could not be made.
bool record_both(const Args& args, const Scene& scene, RecordOptions record, Run (&runs)[2]) {
  if (!args.has("--timelapse")) {
    const double longest = std::max(runs[0].result.sim_time, runs[1].result.sim_time);
    record.timelapse = std::max(1.0, std::ceil(longest / kDefaultVideoSeconds));
  }
  ComparedFlight panes[2];
  for (int k = 0; k < 2; ++k) {
    panes[k].tape = &runs[k].tape;
    panes[k].space = FlyingSpace{scene.lower, scene.upper, runs[k].paths, runs[k].plan.departures()};
    panes[k].heading = heading_of(runs[k].algo);
    panes[k].verdict_lines = verdict_lines(runs[k].result.summary);
    panes[k].pass = runs[k].result.summary.pass;
  }
  return record_side_by_side(panes[0], panes[1], record, scene.name, stderr);
}

}  // namespace

int run_compare(int argc, char** argv) {
  const std::vector<OptionSpec> specs = compare_specs();
  const Args args(argc, argv, 2, specs);
  if (args.has("--help")) {
    std::fputs(usage("swarmsim compare SCENE [options]", specs).c_str(), stdout);
    return 0;
  }

  // 1 - Everything is checked before anything is written.
  const Scene scene = load_scene_to_fly(args);
  Run runs[2];
  read_algos(args, runs);
  std::unique_ptr<Algorithm> algorithms[2];
  for (int k = 0; k < 2; ++k) algorithms[k] = make_algorithm(runs[k].algo, scene.planner, "--algos");
  FlightOptions options = flight_options_of(args, scene);  // The same air for both.
  const std::string out = args.get("--out", "renders/compare-" + file_safe(scene.name));
  const RecordOptions record = compare_record_options(args, scene);
  prepare_record_outputs(record);  // Refuses a poster or video over a device before any folder.
  for (Run& r : runs) {
    r.out = (fs::path(out) / r.algo).string();
    ensure_output_dir(r.out);
  }

  // 2 - Plan and fly each, on its own thread; the recording tapes the states.
  const std::uint64_t seed = seed_of(args, scene);
  for (const Run& r : runs) {
    std::printf("swarmsim compare: scene %s, %s, seed %s, %s -> %s\n", scene.name.c_str(),
                r.algo.c_str(), seed_text(seed).c_str(), budget_text(r.algo, scene.planner).c_str(),
                r.out.c_str());
  }
  std::fflush(stdout);
  options.frame_interval =
      args.has("--timelapse") ? std::min(kTapeInterval, record.frame_interval()) : kTapeInterval;
  const double flights_wall = plan_and_fly_both(scene, algorithms, seed, options, runs);

  // 3 - Each flight's outputs, as fly writes them, and its summary.
  bool complete = true;
  for (Run& r : runs) complete = write_run_outputs(r, scene, seed) && complete;
  std::printf("\nswarmsim compare: planned and flown in %.1f s of wall time\n", flights_wall);
  for (const Run& r : runs)
    std::printf("  %-12s %s\n", r.algo.c_str(), verdict_lines(r.result.summary)[0].c_str());
  std::fflush(stdout);

  // 4 - Side by side: the video at the chosen time-lapse, the poster.
  const bool recorded = !record.any() || record_both(args, scene, record, runs);
  if (!complete) return 4;
  return recorded ? 0 : 5;
}

}  // namespace swarmsim
