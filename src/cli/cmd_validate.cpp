// swarmsim validate SCENE [--paths P] [--algo A] [--trials K] [--seed S] [--threads N]
//                         [--turbulence LEVEL] [--out DIR]
// K flights of one plan under the scene's [disturbance], each with its own seed (docs/
// disturbance.md). Exit codes: 0 done, 2 bad input (nothing written), 130 interrupted (Ctrl-C:
// the finished trials are written, validation.json says "complete": false).
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <string>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/scene_options.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "common/number_format.h"
#include "common/numbering.h"
#include "experiment/validation.h"
#include "fly/flight.h"
#include "plan/paths_io.h"
#include "plan/swarm_planner.h"
#include "planners/registry.h"

namespace swarmsim {
namespace {

std::atomic<bool> g_interrupted{false};
extern "C" void on_interrupt(int) { g_interrupted.store(true); }

namespace fs = std::filesystem;

// Without --paths: plan with the scene's planner seed and write the plan to OUT/paths.json;
// returns the paths and names their file in paths_file.
std::vector<Path> plan_to_validate(const Scene& scene, const std::string& algo_name,
                                   const Algorithm& algorithm, const std::string& out,
                                   std::string& paths_file, std::vector<double>& departures) {
  const std::uint64_t seed = scene.planner.seed;
  std::printf("swarmsim validate: planning scene %s with %s, seed %s\n", scene.name.c_str(),
              algo_name.c_str(), seed_text(seed).c_str());
  const SwarmPlan plan = plan_swarm(scene, algorithm, seed);
  paths_file = (fs::path(out) / "paths.json").string();
  write_file_atomic(paths_file, paths_json(plan, scene));
  departures = plan.departures();
  return plan.paths();
}

// The trials, with a progress line on stderr and Ctrl-C keeping the finished ones.
ValidationRun run_trials(const Scene& scene, const std::vector<Path>& paths,
                         ValidationOptions& options) {
  std::printf("swarmsim validate: scene %s, %zu drones, %d trials, base seed %s, disturbance: "
              "%s\n",
              scene.name.c_str(), scene.drones.size(), options.trials,
              seed_text(options.seed).c_str(), describe(scene.disturbance).c_str());
  std::fflush(stdout);
  const auto wall_start = std::chrono::steady_clock::now();
  double next_report = 0;
  options.on_progress = [&](int done, int total, int failed) {
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    if (wall < next_report && done < total) return;
    next_report = wall + 2;
    const std::string left = done > 0 ? format_text("~%.0f s left", wall / done * (total - done))
                                      : std::string("time left known once a trial ends");
    std::fprintf(stderr, "  validating: %d of %d trials, %d failed, %.0f s elapsed, %s\n", done,
                 total, failed, wall, left.c_str());
  };
  options.cancel = &g_interrupted;
  g_interrupted.store(false);
  auto previous = std::signal(SIGINT, on_interrupt);
  ValidationRun run;
  try {
    run = validate_plan(scene, paths, options);
  } catch (...) {
    std::signal(SIGINT, previous);
    throw;
  }
  std::signal(SIGINT, previous);
  return run;
}

// Outputs, each written whole or not at all, and the run's lines on stdout.
void write_validate_outputs(const Scene& scene, const ValidationRun& run,
                            const ValidationOptions& options, const std::string& out,
                            const std::string& paths_file, bool planned_here) {
  write_file_atomic((fs::path(out) / "trials.csv").string(), trials_csv(run));
  write_file_atomic((fs::path(out) / "validation.json").string(),
                    validation_json(scene, run, options, paths_file));
  const FigureOutcome figures = write_validation_figures(run, options, scene, out);
  std::printf("  %zu trials in %.1f s on %d thread(s): %.2f flights/s\n", run.trials.size(),
              run.wall_seconds, run.threads,
              run.wall_seconds > 0 ? run.trials.size() / run.wall_seconds : 0.0);
  std::fputs(validation_text(scene, run).c_str(), stdout);
  std::printf("  wrote %s/{%strials.csv, validation.json%s}\n", out.c_str(),
              planned_here ? "paths.json, " : "",
              figures.drawn ? ", clearance_cdf.png, cross_track_envelope.png" : "");
  if (!figures.drawn) std::printf("  figures not drawn: %s\n", figures.message.c_str());
}

}  // namespace

int run_validate(int argc, char** argv) {
  const std::vector<OptionSpec> specs = {
      {"--paths", true, "paths.json to validate (default: plan first with --algo, written to --out)"},
      {"--algo", true, "planner when no --paths is given (default recommended)"},
      {"--trials", true, "number of flights K (default 100)"},
      {"--seed", true, "base disturbance seed S; trial n flies with a seed derived from S and n "
                       "(default: the scene's disturbance.seed)"},
      {"--threads", true, "worker threads (default: every core); results do not depend on it"},
      turbulence_option(),
      {"--out", true, "output directory (default renders/validate-SCENE)"},
      {"--help", false, "this text (also -h)"}};
  const Args args(argc, argv, 2, specs);
  if (args.has("--help")) {
    std::fputs(usage("swarmsim validate SCENE [options]", specs).c_str(), stdout);
    return 0;
  }
  // 1 - Everything is checked before anything is written.
  if (args.positional().size() != 1)
    throw InputError("command line", "SCENE", "exactly one scene file is expected, got " +
                                                  std::to_string(args.positional().size()));
  Scene scene = load_scene(args.positional()[0]);
  apply_turbulence_option(args, scene);  // And the schedule's speed in it.
  check_airframe_can_fly(scene);
  ValidationOptions options;
  options.trials = static_cast<int>(args.get_int("--trials", 100, 1, 1000000));
  options.seed = args.get_seed("--seed", scene.disturbance.seed);
  options.threads = static_cast<int>(args.get_int("--threads", 0, 1, 1024));  // Unset: 0, every core.
  const std::string out = args.get("--out", "renders/validate-" + file_safe(scene.name));
  const bool planned_here = !args.has("--paths");
  if (!planned_here && args.has("--algo"))
    throw InputError("command line", "--algo",
                     "plans the paths validated, so it cannot go with --paths (give one of them)");
  const std::string algo_name = args.get("--algo", "recommended");
  const auto algorithm = make_algorithm(algo_name, scene.planner);
  std::vector<Path> paths;
  std::string paths_file = args.get("--paths", "");
  if (!planned_here) {
    PathsFileInfo from;
    paths = read_paths(paths_file, scene, &from);
    options.departures = from.departures;
  }
  ensure_output_dir(out);

  // 2 - Without --paths: plan with the scene's planner seed.
  if (planned_here) paths = plan_to_validate(scene, algo_name, *algorithm, out, paths_file, options.departures);

  // A schedule in turbulence: how much headwind the airframe has in hand at the cruise speed.
  if (!options.departures.empty())
    if (const std::string note = headroom_note(scene); !note.empty())
      std::printf("swarmsim validate: schedule: %s\n", note.c_str());

  // 3 - The trials; 4 - their outputs.
  const ValidationRun run = run_trials(scene, paths, options);
  write_validate_outputs(scene, run, options, out, paths_file, planned_here);
  if (run.cancelled) {
    std::fprintf(stderr, "swarmsim validate: interrupted: kept %zu of %d trials\n",
                 run.trials.size(), options.trials);
    return 130;
  }
  return 0;
}

}  // namespace swarmsim
