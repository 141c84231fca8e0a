// swarmsim campaign CAMPAIGN.toml [--out DIR] [--threads N]
// Runs every (scene, planner, seed) job of a campaign file on local threads, or under
// `mpirun -n K` on K ranks (docs/campaigns.md). Exit codes: 0 done (failed jobs are results, not
// errors), 2 bad input (nothing written), 6 an output that cannot be written (jobs.log mid-run,
// results.csv or summary.md at the end: finished jobs kept), 130 interrupted (finished jobs
// kept; run the same command again to go on).
//
// Rank 0 reads the campaign and schedules it (experiment/scheduler.h): its own threads and each
// worker rank's threads (experiment/ranks.h) take the jobs, the largest first, one at a time.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>

#include "cli/args.h"
#include "cli/commands.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "common/number_format.h"
#include "common/stopwatch.h"
#include "common/text_file.h"
#include "common/version.h"
#include "experiment/campaign.h"
#include "experiment/campaign_store.h"
#include "experiment/figures.h"
#include "experiment/local_transport.h"
#include "experiment/rank_messages.h"
#include "experiment/ranks.h"
#include "experiment/scheduler.h"

namespace swarmsim {
namespace {

using Clock = std::chrono::steady_clock;

std::atomic<bool> g_interrupted{false};
extern "C" void on_campaign_interrupt(int) { g_interrupted.store(true); }

// The default threads of a rank: every core, shared among the ranks of this node.
int default_threads() {
  const int cores = std::max(1u, std::thread::hardware_concurrency());
  int local = 1;
  if (const char* s = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE")) local = std::max(1, std::atoi(s));
  return std::max(1, cores / local);
}

const std::vector<OptionSpec>& option_specs() {
  static const std::vector<OptionSpec> specs = {
      {"--out", true, "output directory (default renders/campaign-NAME); run again to resume"},
      {"--threads", true, "jobs at once on this process (default: every core; under MPI, the "
                          "cores of the node shared among its ranks)"},
      {"--help", false, "this text (also -h)"}};
  return specs;
}

int threads_option(const Args& args) {
  return static_cast<int>(args.get_int("--threads", default_threads(), 1, 1024));
}

// Rank 0's campaign: read and checked, and its directory prepared, before any job runs.
struct Campaign {
  CampaignWork work;
  std::string out;
  int threads = 1;
  std::unique_ptr<CampaignStore> store;
};

// Reads the command line and the campaign. False for --help (printed). Throws InputError.
bool read_campaign(int argc, char** argv, Campaign& c) {
  const Args args(argc, argv, 2, option_specs());
  if (args.has("--help")) {
    std::fputs(usage("swarmsim campaign CAMPAIGN.toml [options]\n"
                     "       mpirun -n K swarmsim campaign CAMPAIGN.toml [options]",
                     option_specs()).c_str(), stdout);
    return false;
  }
  if (args.positional().size() != 1)
    throw InputError("command line", "CAMPAIGN", "exactly one campaign file is expected, got " +
                                                     std::to_string(args.positional().size()));
  const std::string file = args.positional()[0];
  const std::string text = read_input_file(file, "campaign");
  c.threads = threads_option(args);
  c.work.spec = parse_campaign(text, file);
  c.work.scenes = materialize_scenes(c.work.spec);
  c.work.jobs = make_jobs(c.work.spec, c.work.scenes);
  c.out = args.get("--out", "renders/campaign-" + file_safe(c.work.spec.name));
  c.store = std::make_unique<CampaignStore>(c.out, c.work.spec, c.work.scenes, c.work.jobs, kVersion);
  c.store->prepare();
  return true;
}

// The job runner every slot uses.
std::function<JobOutcome(int)> job_runner(const CampaignWork& w) {
  return [&w](int i) { return run_job(w.spec, w.scenes, w.jobs[i], &g_interrupted); };
}

// A worker rank: rebuilds the campaign from rank 0's setup and runs the jobs it is handed.
int serve_campaign(Ranks& ranks, const std::string& setup, int argc, char** argv) {
  if (setup == "help") return 0;
  if (setup.empty()) return 2;  // Rank 0 says why.
  const Args args(argc, argv, 2, option_specs());
  const CampaignWork work = work_from_setup(setup);
  auto previous = std::signal(SIGINT, on_campaign_interrupt);
  serve_jobs(*ranks.coordinator(), threads_option(args), job_runner(work));
  std::signal(SIGINT, previous);
  return g_interrupted.load() ? 130 : 0;
}

// Rank 0: the campaign's progress line and bookkeeping.
struct Progress {
  Clock::time_point start = Clock::now(), next = Clock::now();
  int total = 0, done = 0, failed = 0, done_before = 0;
  double job_seconds = 0, bookkeeping_seconds = 0;
  TimeLeft time_left;
  void add_done(const CampaignJob& j, double seconds) {
    time_left.finished(j.planner, j.weight, seconds);
    job_seconds += seconds;
  }
  void report(bool force) {
    if (!force && Clock::now() < next) return;
    next = Clock::now() + std::chrono::seconds(2);
    const double elapsed = seconds_since(start);
    const std::string left = time_left.known()
                                 ? format_text("~%.0f s left", time_left.seconds(elapsed))
                                 : std::string("time left known once a job ends");
    std::fprintf(stderr, "  campaign: %d of %d jobs, %d failed, %.0f s elapsed, %s\n", done, total,
                 failed, elapsed, left.c_str());
  }
};

// The jobs still to run, the largest first (ties in job order).
std::vector<int> pending_jobs(const Campaign& c) {
  std::vector<int> pending;
  for (const CampaignJob& j : c.work.jobs)
    if (!c.store->done(j.index)) pending.push_back(j.index);
  std::stable_sort(pending.begin(), pending.end(), [&](int a, int b) {
    return c.work.jobs[a].weight > c.work.jobs[b].weight;
  });
  return pending;
}

// Rank 0: runs the pending jobs on its own threads and the other ranks, recording each.
Progress run_jobs(Campaign& c, Ranks& ranks, const std::vector<int>& pending) {
  const CampaignWork& w = c.work;
  Progress progress;
  progress.total = static_cast<int>(w.jobs.size());
  progress.done = progress.done_before = c.store->done_count();
  for (int i : pending) progress.time_left.pending(w.jobs[i].planner, w.jobs[i].weight);
  ScheduleHooks hooks;
  hooks.record = [&](const JobOutcome& o) {
    if (o.cancelled) return;
    c.store->append(w.jobs[o.index], o);
    ++progress.done;
    progress.failed += o.failed;
    progress.add_done(w.jobs[o.index], o.seconds);
  };
  hooks.round = [&](double seconds) {
    progress.bookkeeping_seconds += seconds;
    progress.report(false);
  };
  g_interrupted.store(false);
  auto previous = std::signal(SIGINT, on_campaign_interrupt);
  {
    LocalTransport local(c.threads, job_runner(w));
    const std::unique_ptr<Transport> remote = ranks.workers();
    std::vector<Transport*> transports = {&local};
    if (remote) transports.push_back(remote.get());
    schedule_jobs(pending, transports, g_interrupted, hooks);
  }
  std::signal(SIGINT, previous);
  progress.report(true);
  return progress;
}

// Writes one of the closing files; a file that cannot be written (an unwritable folder, a full
// disk, a directory in its place) is an OutputError (exit 6) saying that the finished jobs are
// kept in jobs.log and that the same command writes the file once the cause is gone.
void write_closing_file(const Campaign& c, const std::string& name, const std::string& content,
                        std::size_t finished) {
  try {
    write_file_atomic((std::filesystem::path(c.out) / name).string(), content);
  } catch (const InputError& e) {
    throw OutputError(std::string(e.what()) + "; the " + std::to_string(finished) +
                      " finished jobs are kept in " + c.out + "/jobs.log: run the same command "
                      "again, once it can be written, to write it");
  }
}

// results.csv, summary.md and the figures, from every finished job, in job order; the closing
// lines and the exit code.
int finish_campaign(const Campaign& c, const Progress& progress, int ranks) {
  const CampaignSpec& spec = c.work.spec;
  const std::vector<std::string> rows = c.store->rows_in_order();
  std::string csv = results_header() + "\n";
  for (const std::string& r : rows) csv += r + "\n";
  write_closing_file(c, "results.csv", csv, progress.done);
  std::string summary = campaign_summary(spec, rows);
  if (progress.done < progress.total)
    summary.insert(summary.find("\n\n") + 2,
                   "**Incomplete: " + std::to_string(progress.done) + " of " +
                       std::to_string(progress.total) + " jobs finished.** Run the same command "
                       "again to go on; this summary is of the finished jobs only.\n\n");
  write_closing_file(c, "summary.md",
                     summary + "\nProgram: swarmsim " + kVersion + "; campaign file: campaign.toml "
                     "(a copy of " + spec.source + ").\n",
                     progress.done);
  const FigureOutcome figures = write_campaign_figures(spec, rows, c.out);
  const double wall = seconds_since(progress.start);
  std::printf("  %d of %d jobs done (%d failed) in %.1f s on %d rank(s): %.3f jobs/s; "
              "bookkeeping %.3f s (%.2f %% of job time)\n",
              progress.done, progress.total, progress.failed, wall, ranks,
              wall > 0 ? (progress.done - progress.done_before) / wall : 0.0,
              progress.bookkeeping_seconds,
              progress.job_seconds > 0 ? 100 * progress.bookkeeping_seconds / progress.job_seconds : 0.0);
  std::printf("  wrote %s/{results.csv, summary.md%s}\n", c.out.c_str(),
              figures.drawn ? ", success_vs_drones.png, plan_time_vs_drones.png" : "");
  if (!figures.drawn) std::printf("  figures not drawn: %s\n", figures.message.c_str());
  if (g_interrupted.load() || progress.done < progress.total) {
    std::fprintf(stderr, "swarmsim campaign: interrupted: %d of %d jobs done; run the same command "
                 "again to go on\n", progress.done, progress.total);
    return 130;
  }
  return 0;
}

}  // namespace

int run_campaign(int argc, char** argv) {
  const std::unique_ptr<Ranks> ranks = join_ranks(argc, argv);
  // 1 - Everything is read and checked on rank 0 before anything is written; the other ranks
  //     learn of a failure through the setup message ("help", empty on bad input) and exit with
  //     the same code.
  Campaign c;
  std::exception_ptr error;
  bool help = false;
  if (ranks->rank() == 0) {
    try {
      help = !read_campaign(argc, argv, c);
    } catch (const InputError&) {
      error = std::current_exception();
    }
  }
  const std::string setup =
      ranks->share_setup(help ? "help" : error ? std::string() : ranks->size() > 1 ? setup_message(c.work) : "");
  if (ranks->rank() != 0) return serve_campaign(*ranks, setup, argc, argv);
  if (help) return 0;
  if (error) std::rethrow_exception(error);

  // 2 - The jobs still to run, the largest first, on every rank's threads.
  const std::vector<int> pending = pending_jobs(c);
  const CampaignSpec& spec = c.work.spec;
  std::printf("swarmsim campaign: %s, %zu scenes x %zu planners x %llu seeds = %zu jobs (%s), "
              "%zu to run, %d done before; %d rank(s) x %d thread(s); out %s\n",
              spec.name.c_str(), c.work.scenes.size(), spec.planners.size(),
              static_cast<unsigned long long>(spec.seed_last - spec.seed_first + 1),
              c.work.jobs.size(), to_string(spec.action), pending.size(), c.store->done_count(),
              ranks->size(), c.threads, c.out.c_str());
  std::fflush(stdout);
  const Progress progress = run_jobs(c, *ranks, pending);

  // 3 - The outputs, from every finished job.
  return finish_campaign(c, progress, ranks->size());
}

}  // namespace swarmsim
