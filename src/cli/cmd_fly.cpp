// swarmsim fly SCENE [--paths paths.json] [--out DIR] [--strict] [--no-drag] [--max-time S]
//                    [--video FILE.mp4] [--poster FILE.png] [--camera overview|chase:N]
//                    [--timelapse S] [--width W] [--height H] [--fps F] [--log-interval S]
//                    [--log-format csv|binary] [--threads N]
// Exit codes: 0 the flight ran (whatever its verdict), 3 verdict fail with --strict, 2 bad input,
// 4 the simulation diverged (scene.xml, summary.json with "complete": false, and the rows up to
// that instant as flight.incomplete.csv (or .bin) are written; one line names the time and the drone),
// 5 a requested video or poster could not be made (the flight's outputs are written; one line says
// why and how to fix it).
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/scene_options.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "common/numbering.h"
#include "fly/flight.h"
#include "fly/flight_parts.h"
#include "fly/step_pool.h"
#include "plan/paths_io.h"
#include "plan/swarm_planner.h"
#include "planners/registry.h"
#include "record/record_options.h"
#include "record/recorder.h"

namespace swarmsim {

namespace {

namespace fs = std::filesystem;

// fly's options: its own, then the flight's (before --help), then the scene's.
std::vector<OptionSpec> fly_specs() {
  std::vector<OptionSpec> specs = {
      {"--paths", true, "paths.json to fly (default: plan first with --algo and write it to --out)"},
      {"--algo", true, "planner when no --paths is given (default isca; recommended = tangent: docs/planners.md)"},
      {"--out", true, "output directory (default renders/fly-SCENE)"},
      {"--strict", false, "exit 3 when the verdict is fail"},
      {"--video", true, "record the flight as an H.264 MP4 (docs/video.md)"},
      {"--poster", true, "write one PNG of the whole scene with all paths and trails"},
      {"--camera", true, "video camera: overview (default) or chase:N (drone N, 1-based)"},
      {"--timelapse", true, "simulated seconds per video second (default 30)"},
      {"--width", true, "frame width in pixels (default 1280)"},
      {"--height", true, "frame height in pixels (default 720)"},
      {"--fps", true, "video frames per second (default 30)"},
      {"--log-format", true,
       "csv (flight.csv, default) or binary (flight.bin: float32, half the size, for large swarms; "
       "docs/formats.md)"},
      {"--threads", true,
       "threads sharing each step's per-drone work (default: all from 300 drones on, else 1; "
       "the same numbers for any count)"},
      {"--help", false, "this text"}};
  const std::vector<OptionSpec> flight = flight_option_specs();
  specs.insert(specs.end() - 1, flight.begin(), flight.end());  // Before --help.
  for (auto& s : scene_option_specs()) specs.push_back(s);
  return specs;
}

// The recording asked for on the command line, checked against the scene.
RecordOptions fly_record_options(const Args& args, const Scene& scene) {
  RecordOptions record;
  record.video = args.get("--video", "");
  record.poster = args.get("--poster", "");
  record.camera = parse_camera(args.get("--camera", "overview"), static_cast<int>(scene.drones.size()));
  record.timelapse = args.get_double("--timelapse", record.timelapse, 1e-6, 1e6);
  record.width = static_cast<int>(args.get_int("--width", record.width, 16, 4096));
  record.height = static_cast<int>(args.get_int("--height", record.height, 16, 4096));
  record.fps = static_cast<int>(args.get_int("--fps", record.fps, 1, 240));
  validate_record_options(record);
  if (record.any()) check_frame_interval(record, scene.flight.timestep);
  return record;
}

// Without --paths: plan with the default algorithm and the scene's (or --seed's) seed, and
// write the plan to OUT/paths.json; returns the paths and records their source.
std::vector<Path> plan_to_fly(const Args& args, const Scene& scene, const std::string& algo_name,
                              const Algorithm& algorithm, const std::string& out,
                              PlanSource& source, std::vector<double>& departures) {
  const std::uint64_t seed = seed_of(args, scene);
  std::printf("swarmsim fly: planning scene %s with %s, seed %s, %s\n", scene.name.c_str(),
              algo_name.c_str(), seed_text(seed).c_str(), budget_text(algo_name, scene.planner).c_str());
  const SwarmPlan plan = plan_swarm(scene, algorithm, seed);
  source.paths_file = (fs::path(out) / "paths.json").string();
  source.algorithm = algo_name, source.has_seed = true, source.seed = seed;
  write_file_atomic(source.paths_file, paths_json(plan, scene));
  departures = plan.departures();
  return plan.paths();
}

// The flight's opening lines: scene, settings and disturbance.
void print_flight_header(const Scene& scene, const FlightOptions& options) {
  const FlightSettings& f = scene.flight;
  const int parts = flight_part_count(static_cast<int>(scene.drones.size()), options);
  const std::string threads = options.threads > 1 ? ", " + std::to_string(options.threads) + " threads" : "";
  const std::string models = parts > 1 ? ", flown in " + std::to_string(parts) + " MuJoCo models (parts of the swarm)" : "";
  std::printf("swarmsim fly: scene %s, %zu drones, cruise %.1f m/s, a_max %.1f m/s^2, "
              "step %.1f ms (control every step), drag %s%s%s\n"
              "  disturbance: %s (seed %s)\n",
              scene.name.c_str(), scene.drones.size(), f.cruise_speed, f.max_accel,
              f.timestep * 1e3, f.drag ? "on" : "off", threads.c_str(), models.c_str(),
              describe(scene.disturbance).c_str(), seed_text(*options.disturbance_seed).c_str());
  std::fflush(stdout);
}

// Fly, handing frames to the recorder (if any) and printing a progress line on stderr every
// 5 s of wall time, for long flights.
FlightResult fly_reporting(const Scene& scene, const std::vector<Path>& paths,
                           FlightOptions options, Recorder* recorder) {
  if (recorder) {
    options.frame_interval = recorder->frame_interval();
    options.on_frame = [recorder](const mjModel* m, const mjData* d, double t) {
      recorder->on_frame(m, d, t);
    };
  }
  const auto wall_start = std::chrono::steady_clock::now();
  double next_report = 5;  // (s of wall time)
  options.on_progress = [&](double t, double limit) {
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    if (wall < next_report) return;
    next_report = wall + 5;
    std::fprintf(stderr, "  flying: t = %.0f s simulated (limit %.0f s), %.0f s elapsed\n", t, limit,
                 wall);
  };
  return fly(scene, paths, options);
}

// Outputs, each written whole or not at all; returns the flight log's path. A flight that
// stopped early keeps its rows under a name that says so; a flight log left by an earlier run in
// the same folder (either name, either format) is removed so it cannot pass for this one.
fs::path write_fly_outputs(const FlightResult& r, const std::string& out, bool planned_here,
                           bool binary, int drones) {
  write_file_atomic((fs::path(out) / "scene.xml").string(), r.mjcf);
  const bool complete = r.error.empty();
  const std::string name = std::string(complete ? "flight" : "flight.incomplete") + (binary ? ".bin" : ".csv");
  const fs::path log_path = fs::path(out) / name;
  for (const char* stale : {"flight.csv", "flight.incomplete.csv", "flight.bin", "flight.incomplete.bin"})
    if (stale != name) fs::remove(fs::path(out) / stale);
  write_file_atomic(log_path.string(), binary ? flight_bin(r.log, drones) : flight_csv(r.log));
  write_file_atomic((fs::path(out) / "summary.json").string(), summary_json(r.summary));
  std::printf("  simulated %.1f s in %lld steps, wall %.3f s (%.0fx real time)\n", r.sim_time,
              r.steps, r.wall_seconds, r.wall_seconds > 0 ? r.sim_time / r.wall_seconds : 0.0);
  if (r.merged_time >= 0)
    std::printf("  the %d parts were merged into one model at t = %.3f s (drones of two parts "
                "near enough to touch)\n", r.parts, r.merged_time);
  std::fputs(summary_text(r.summary).c_str(), stdout);
  std::printf("  wrote %s/{%sscene.xml, %s, summary.json}\n", out.c_str(),
              planned_here ? "paths.json, " : "", log_path.filename().c_str());
  std::fflush(stdout);
  return log_path;
}

}  // namespace

int run_fly(int argc, char** argv) {
  const std::vector<OptionSpec> specs = fly_specs();
  const Args args(argc, argv, 2, specs);
  if (args.has("--help")) {
    std::fputs(usage("swarmsim fly SCENE [options]", specs).c_str(), stdout);
    return 0;
  }
  // 1 - Everything is checked before anything is written.
  const Scene scene = load_scene_to_fly(args);
  FlightOptions options = flight_options_of(args, scene);
  const std::string log_format = args.get("--log-format", "csv");
  if (log_format != "csv" && log_format != "binary")
    throw InputError("command line", "--log-format", "must be csv or binary");
  const bool binary_log = log_format == "binary";
  options.threads = static_cast<int>(
      args.get_int("--threads", default_flight_threads(static_cast<int>(scene.drones.size())), 1, 256));
  const std::string out = args.get("--out", "renders/fly-" + file_safe(scene.name));
  std::vector<Path> paths;
  const bool planned_here = !args.has("--paths");
  const std::string algo_name = args.get("--algo", "isca");
  const auto algorithm = make_algorithm(algo_name, scene.planner);
  PathsFileInfo from;  // What the paths file says of its plan (algorithm, seed).
  PlanSource source;
  if (!planned_here) {
    source.paths_file = args.get("--paths", "");
    paths = read_paths(source.paths_file, scene, &from);
    options.departures = from.departures;
    source.algorithm = from.algorithm, source.has_seed = from.has_seed, source.seed = from.seed;
  }
  const RecordOptions record = fly_record_options(args, scene);
  prepare_record_outputs(record);  // Refuses a poster or video over a device before any folder.
  ensure_output_dir(out);  // After every check: a refused --camera leaves no folder behind.

  // 2 - Without --paths: plan first; with them: say where they come from.
  if (planned_here) {
    paths = plan_to_fly(args, scene, algo_name, *algorithm, out, source, options.departures);
  } else {
    std::printf("swarmsim fly: paths %s (algorithm %s, seed %s)\n", source.paths_file.c_str(),
                source.algorithm.empty() ? "not named" : source.algorithm.c_str(),
                source.has_seed ? seed_text(source.seed).c_str() : "not named");
  }

  // 3 - Fly.
  print_flight_header(scene, options);
  if (!options.departures.empty())
    if (const std::string note = headroom_note(scene); !note.empty())
      std::printf("swarmsim fly: schedule: %s\n", note.c_str());
  std::unique_ptr<Recorder> recorder;
  if (record.any())
    recorder = std::make_unique<Recorder>(
        record, FlyingSpace{scene.lower, scene.upper, paths, options.departures}, scene.name);
  FlightResult r = fly_reporting(scene, paths, options, recorder.get());
  r.summary.plan = source;

  // 4 - Outputs, then the recording, then the exit code.
  const fs::path log_path = write_fly_outputs(r, out, planned_here, binary_log,
                                             static_cast<int>(scene.drones.size()));
  const bool recorded = !recorder || recorder->finish();  // After the logs: they never wait on it.
  if (!r.error.empty()) {
    std::fprintf(stderr, "swarmsim fly: error: %s; the log up to then is %s (incomplete)\n",
                 r.error.c_str(), log_path.string().c_str());
    return 4;
  }
  if (!recorded) return 5;
  return (!r.summary.pass && args.has("--strict")) ? 3 : 0;
}

}  // namespace swarmsim
