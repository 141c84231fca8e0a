// swarmsim bench SCENE [--runs 40] [--algos LIST] [--threads N] [--seed S] [--out DIR]
// The paper's Monte-Carlo comparison (docs/results.md). Exit codes: 0 done, 2 bad input,
// 130 stopped by Ctrl-C (the finished runs' rows are in DIR/runs.partial.csv).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <thread>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/scene_options.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "common/numbering.h"
#include "experiment/csv_output.h"
#include "experiment/figures.h"
#include "experiment/protocol.h"
#include "experiment/summary.h"
#include "experiment/tables.h"
#include "experiment/statistics.h"
#include "experiment/validation.h"
#include "fly/flight.h"
#include "plan/paths_io.h"
#include "planners/registry.h"

namespace swarmsim {
namespace {

namespace fs = std::filesystem;

std::atomic<bool> g_stop{false};  // Raised by SIGINT; lock-free, so safe in a handler.
static_assert(std::atomic<bool>::is_always_lock_free, "the stop flag must be lock-free");

extern "C" void on_sigint(int) { g_stop.store(true); }

// Comma-separated algorithm names, each known, none twice.
std::vector<std::string> parse_algorithms(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream ss(list);
  std::string name;
  std::vector<std::string> known = algorithm_names();
  for (const auto& n : extra_algorithm_names()) known.push_back(n);  // random, recommended, peers
  std::string all;
  for (const auto& n : known) all += (all.empty() ? "" : ",") + n;
  while (std::getline(ss, name, ',')) {
    if (std::find(known.begin(), known.end(), name) == known.end())
      throw InputError("command line", "--algos",
                       "unknown algorithm '" + name + "' (a comma-separated list of " + all + ")");
    if (std::find(out.begin(), out.end(), name) != out.end())
      throw InputError("command line", "--algos", "algorithm '" + name + "' is listed twice");
    out.push_back(name);
  }
  if (out.empty()) throw InputError("command line", "--algos", "the list is empty");
  return out;
}

// The progress line: on a terminal rewritten in place twice a second, else a line each 10 %.
class ProgressLine {
 public:
  ProgressLine() : tty_(isatty(fileno(stderr)) != 0) {}
  void operator()(int done, int total, double elapsed) {
    const bool last = done == total;
    if (tty_) {
      if (!last && elapsed - printed_at_ < 0.5) return;
    } else {
      const int decile = total > 0 ? 10 * done / total : 10;
      if (decile == decile_ && !last) return;
      decile_ = decile;
    }
    if (last && finished_) return;
    finished_ = last;
    printed_at_ = elapsed;
    char remaining[32] = "?";  // unknown until a run has finished
    if (done > 0) std::snprintf(remaining, sizeof remaining, "~%.1f s", elapsed / done * (total - done));
    std::fprintf(stderr, "%s  runs %d/%d (%.0f %%), elapsed %.1f s, remaining %s%s",
                 tty_ ? "\r" : "", done, total, total ? 100.0 * done / total : 100.0, elapsed,
                 remaining, tty_ ? (last ? "\n" : "   ") : "\n");
    std::fflush(stderr);
  }
  void end_line() {
    if (tty_ && !finished_) std::fputc('\n', stderr);
  }

 private:
  bool tty_;
  bool finished_ = false;
  int decile_ = -1;
  double printed_at_ = -1;
};

// bench --fly: every run's plan flown once, run r under the disturbance seed
// trial_seed(fly_seed, r - 1) for every algorithm (common random numbers); flown.csv and
// flown.md with the pass rate and its 95 % Wilson interval per algorithm.
void fly_bench_plans(const Scene& scene, const ProtocolConfig& config, const ProtocolResult& result,
                     std::uint64_t fly_seed, const fs::path& dir, const std::string& level) {
  std::vector<std::vector<Path>> plans;
  std::vector<std::vector<double>> departures;  // Each plan's schedule (deconfliction "time").
  std::vector<std::uint64_t> seeds;
  for (const RunRecord& r : result.records) {
    plans.push_back(r.plan.paths());
    departures.push_back(r.plan.departures());
    seeds.push_back(trial_seed(fly_seed, r.run - 1));
  }
  std::printf("  flying %zu plans under %s turbulence (%s), base seed %s\n", plans.size(),
              level.c_str(), describe(scene.disturbance).c_str(), seed_text(fly_seed).c_str());
  std::fflush(stdout);
  ProgressLine line;
  const auto start = std::chrono::steady_clock::now();
  const std::vector<TrialRecord> flown = fly_plans(
      scene, plans, departures, seeds, config.threads, [&](int done, int total, int) {
        line(done, total, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      });
  line.end_line();
  std::string csv = "algorithm,run,seed,certified,verdict,min_clearance,reasons\n";
  std::string md = "# Plans flown under " + level + " turbulence\n\nScene " + scene.name +
                   ", disturbance: " + describe(scene.disturbance) + "; base seed " +
                   seed_text(fly_seed) +
                   ". Each run's plan flown once; run r flies the same disturbance for every "
                   "algorithm.\n\n| algorithm | plans | certified | flown pass | pass rate (95 % "
                   "CI) |\n|---|---:|---:|---:|---|\n";
  std::printf("  algorithm     certified  flown pass  pass rate (95 %% CI)\n");
  for (std::size_t a = 0; a < config.algorithms.size(); ++a) {
    int pass = 0, certified = 0, n = 0;
    for (std::size_t k = 0; k < flown.size(); ++k) {
      const RunRecord& r = result.records[k];
      if (r.algorithm != static_cast<int>(a)) continue;
      const TrialRecord& t = flown[k];
      bool all_certified = true;
      for (bool c : r.certified) all_certified &= c;
      double clearance = std::numeric_limits<double>::infinity();
      std::string reasons;
      for (const DroneSummary& d : t.drones) {
        clearance = std::min(clearance, d.min_clearance);
        for (const std::string& c : d.failures)
          if (reasons.find(c) == std::string::npos) reasons += (reasons.empty() ? "" : ";") + c;
      }
      if (!t.error.empty()) reasons += (reasons.empty() ? "" : ";") + std::string("stopped");
      ++n;
      pass += t.pass;
      certified += all_certified;
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.6g", clearance);
      csv += config.algorithms[a] + "," + std::to_string(r.run) + "," + seed_text(t.seed) +
             "," + (all_certified ? "1" : "0") + "," + (t.pass ? "pass" : "fail") + "," +
             (std::isfinite(clearance) ? buf : "") + "," + reasons + "\n";
    }
    const Interval ci = wilson_interval(pass, n);
    char row[256];
    std::snprintf(row, sizeof row, "| %s | %d | %d | %d | %.2f (%.2f-%.2f) |\n",
                  config.algorithms[a].c_str(), n, certified, pass, n ? double(pass) / n : 0.0,
                  ci.lower, ci.upper);
    md += row;
    std::printf("  %-12s  %4d/%-4d  %4d/%-4d   %.2f (%.2f-%.2f)\n", config.algorithms[a].c_str(),
                certified, n, pass, n, n ? double(pass) / n : 0.0, ci.lower, ci.upper);
  }
  write_file_atomic((dir / "flown.csv").string(), csv);
  write_file_atomic((dir / "flown.md").string(), md);
  std::printf("  wrote %s/flown.csv, flown.md\n", dir.string().c_str());
}

// bench's options: its own, then the scene's.
std::vector<OptionSpec> bench_specs() {
  std::vector<OptionSpec> specs = {
      {"--runs", true, "Monte-Carlo runs per algorithm (default 40)"},
      {"--algos", true, "comma-separated algorithms (default sca,isca,rcn,cl,pso,ipso,abc)"},
      {"--threads", true, "worker threads (default: the number of cores)"},
      {"--out", true, "output directory (default renders/bench-SCENE)"},
      {"--no-figures", false, "skip the gnuplot figures"},
      {"--fly", true,
       "none|light|moderate|severe: also fly every run's plan once under this turbulence (and "
       "the scene's other disturbances) and report the flown pass rate (flown.csv, flown.md)"},
      {"--fly-seed", true, "base disturbance seed of --fly: run r flies with a seed derived from "
                           "it and r, the same for every algorithm (default disturbance.seed)"},
      {"--help", false, "this text"}};
  for (auto& s : scene_option_specs()) specs.push_back(s);
  return specs;
}

// The protocol asked for on the command line: algorithms, runs, threads and seed.
ProtocolConfig protocol_config_of(const Args& args, const Scene& scene) {
  ProtocolConfig config;
  std::string default_algos;
  for (const auto& n : algorithm_names()) default_algos += (default_algos.empty() ? "" : ",") + n;
  config.algorithms = parse_algorithms(args.get("--algos", default_algos));
  config.runs = static_cast<int>(args.get_int("--runs", 40, 1, 100000));
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  config.threads = static_cast<int>(args.get_int("--threads", cores, 1, 1024));
  config.seed = seed_of(args, scene);
  return config;
}

// Run, Ctrl-C asking the workers to stop (a second Ctrl-C ends the process at once).
ProtocolResult run_stoppable(const Scene& scene, const ProtocolConfig& config) {
  g_stop.store(false);
  struct sigaction sa = {}, old = {};
  sa.sa_handler = on_sigint;
  sa.sa_flags = SA_RESETHAND;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &old);
  ProgressLine line;
  ProtocolResult result =
      run_protocol(scene, config, g_stop, [&](int d, int t, double e) { line(d, t, e); });
  sigaction(SIGINT, &old, nullptr);
  line.end_line();
  return result;
}

// Complete: every output, each written whole.
void write_bench_outputs(const Scene& scene, const ProtocolConfig& config,
                         const ProtocolResult& result,
                         const std::vector<AlgorithmSummary>& summaries,
                         const std::string& command, const fs::path& dir) {
  BenchInfo info{command, result.seconds, config.threads};
  write_file_atomic((dir / "runs.csv").string(), runs_csv(scene, config, result));
  write_file_atomic((dir / "curves.csv").string(), curves_csv(summaries));
  write_file_atomic((dir / "tables.md").string(), tables_markdown(scene, config, summaries, info));
  for (std::size_t a = 0; a < config.algorithms.size(); ++a)
    write_file_atomic((dir / ("paths-run1-" + config.algorithms[a] + ".json")).string(),
                      paths_json(result.records[result.index(static_cast<int>(a), 1, config.runs)].plan,
                                 scene));
  fs::remove(dir / "runs.partial.csv");  // a stale one from an earlier stopped run
}

// The certificate first (runs whose every path is certified), then the paper's measures:
// AFV, its failure criterion (FV >= planner.failure_threshold) and FAMI.
void print_bench_summaries(const PlannerSettings& p, const ProtocolConfig& config,
                           const ProtocolResult& result,
                           const std::vector<AlgorithmSummary>& summaries, const std::string& out) {
  long long evaluations = 0;
  char paper_failures[32];
  std::snprintf(paper_failures, sizeof paper_failures, "paper FV>=%g", p.failure_threshold);
  std::printf("  algorithm     certified runs  formation AFV  %13s      FAMI  mean time\n",
              paper_failures);
  for (const auto& s : summaries) {
    char fami[32];
    std::snprintf(fami, sizeof fami, "%s%.1f", s.formation_ami_censored ? ">=" : "",
                  s.formation_ami);
    std::printf("  %-12s  %6d/%-7d  %13.5f  %6d/%-6d  %8s  %.3f s\n", s.name.c_str(),
                s.certified_runs, s.runs, s.formation_afv, s.failure_total, s.runs * s.drones,
                fami, s.mean_seconds);
    evaluations += static_cast<long long>(s.mean_evaluations * s.runs);
  }
  std::printf("  %lld evaluations, wall time %.2f s on %d threads\n", evaluations, result.seconds,
              config.threads);
  std::printf("  wrote %s/runs.csv, curves.csv, tables.md, paths-run1-*.json\n", out.c_str());
}

}  // namespace

int run_bench(int argc, char** argv) {
  const std::vector<OptionSpec> specs = bench_specs();
  const Args args(argc, argv, 2, specs);
  if (args.has("--help")) {
    std::fputs(usage("swarmsim bench SCENE [options]", specs).c_str(), stdout);
    return 0;
  }
  // 1 - Everything is checked before anything runs or is written.
  const Scene scene = load_scene_with_overrides(args);
  if (scene.planner.paper_cost == PaperCost::kSkip)
    throw InputError(scene.source, "planner.paper_cost",
                     "must be \"report\" for bench: it compares the paper's FV");
  Scene flown_scene = scene;
  const bool fly_plans_too = args.has("--fly");
  if (fly_plans_too) {
    apply_turbulence_level(args.get("--fly", ""), flown_scene.disturbance);
    check_airframe_can_fly(flown_scene);
  }
  const std::uint64_t fly_seed = args.get_seed("--fly-seed", scene.disturbance.seed);
  const ProtocolConfig config = protocol_config_of(args, scene);
  const std::string out = args.get("--out", "renders/bench-" + file_safe(scene.name));
  ensure_output_dir(out);
  std::string command = "swarmsim";
  for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];

  const PlannerSettings& p = scene.planner;
  std::printf("swarmsim bench: scene %s, %zu algorithms x %d runs x %zu drones, seed %s, "
              "N = %d, T = %d, D = %d, cost %s, %d threads\n",
              scene.name.c_str(), config.algorithms.size(), config.runs, scene.drones.size(),
              seed_text(config.seed).c_str(), p.population, p.iterations, p.waypoints,
              to_string(p.cost), config.threads);
  std::fflush(stdout);

  // 2 - Run.
  const ProtocolResult result = run_stoppable(scene, config);

  // 3 - Stopped: only the finished runs' rows, under a name that says so.
  const fs::path dir(out);
  const int total = static_cast<int>(result.records.size());
  if (result.stopped) {
    write_file_atomic((dir / "runs.partial.csv").string(), runs_csv(scene, config, result));
    std::fprintf(stderr,
                 "swarmsim bench: stopped by Ctrl-C after %d of %d runs; their rows are in "
                 "%s/runs.partial.csv (incomplete: no tables, curves or figures written)\n",
                 result.finished, total, out.c_str());
    return 130;
  }

  // 4 - Complete: every output, the summary lines, the flown plans and the figures.
  const std::vector<AlgorithmSummary> summaries = summarize(scene, config, result);
  write_bench_outputs(scene, config, result, summaries, command, dir);
  print_bench_summaries(p, config, result, summaries, out);
  if (fly_plans_too) fly_bench_plans(flown_scene, config, result, fly_seed, dir, args.get("--fly", ""));
  if (!args.has("--no-figures")) {
    const FigureOutcome f = write_figures(scene, config, summaries, result, (dir / "figures").string());
    if (f.drawn)
      std::printf("  wrote %zu figures in %s/figures\n", f.files.size(), out.c_str());
    else
      std::fprintf(stderr, "swarmsim bench: warning: figures not drawn: %s\n", f.message.c_str());
  }
  return 0;
}

}  // namespace swarmsim
