// swarmsim campaign CAMPAIGN.toml [--out DIR] [--threads N]
// Runs every (scene, planner, seed) job of a campaign file on local threads, or under
// `mpirun -n K` on K ranks (docs/campaigns.md). Exit codes: 0 done (failed jobs are results, not
// errors), 2 bad input (nothing written), 130 interrupted (finished jobs kept; run the same
// command again to go on).
//
// Scheduling. Rank 0 owns the campaign: it reads the files, keeps DIR, and hands out jobs, the
// largest first, one at a time to whichever worker slot is free: its own threads and each
// worker rank's threads. A worker rank receives the campaign file and the scene texts once (no
// shared file system is assumed), then job numbers, and sends back each job's rows. Only the
// main thread of a rank calls MPI (MPI_THREAD_FUNNELED); it polls with short sleeps, so that it
// does not take a core from the jobs.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <mutex>
#include <thread>

#include <nlohmann/json.hpp>

#ifdef SWARMSIM_HAVE_MPI
#define OMPI_SKIP_MPICXX 1
#include <mpi.h>
#endif

#include "cli/args.h"
#include "cli/commands.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "common/stopwatch.h"
#include "common/version.h"
#include "experiment/campaign.h"
#include "experiment/campaign_store.h"
#include "experiment/figures.h"

namespace swarmsim {
namespace {

using Clock = std::chrono::steady_clock;

std::atomic<bool> g_interrupted{false};
extern "C" void on_campaign_interrupt(int) { g_interrupted.store(true); }

// MPI when this process was started by mpirun/srun (their environment says so); else none, and
// the campaign runs on local threads without touching MPI.
struct MpiSession {
  int rank = 0, size = 1;
  bool active = false;
  MpiSession(int argc, char** argv) {
#ifdef SWARMSIM_HAVE_MPI
    if (!std::getenv("OMPI_COMM_WORLD_SIZE") && !std::getenv("PMI_SIZE") && !std::getenv("PMIX_RANK"))
      return;
    int provided = 0;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    active = true;
#else
    (void)argc, (void)argv;
    // Started as one of several ranks by a binary without MPI: every copy would think it is
    // rank 0 and run the whole campaign into the same DIR.
    for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
      if (const char* n = std::getenv(v); n && std::atoi(n) > 1)
        throw InputError("command line", "mpirun", std::string("this swarmsim was built without "
                         "MPI (SWARMSIM_WITH_MPI off: install libopenmpi-dev and rebuild), but ") +
                         v + " = " + n + " says it runs as one of several ranks");
#endif
  }
  ~MpiSession() {
#ifdef SWARMSIM_HAVE_MPI
    if (active) MPI_Finalize();
#endif
  }
};

// The default threads of a rank: every core, shared among the ranks of this node.
int default_threads() {
  const int cores = std::max(1u, std::thread::hardware_concurrency());
  int local = 1;
  if (const char* s = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE")) local = std::max(1, std::atoi(s));
  return std::max(1, cores / local);
}

#ifdef SWARMSIM_HAVE_MPI
enum Tag : int { kSetup = 1, kRequest = 2, kJob = 3, kResult = 4 };

void send_string(const std::string& s, int to, int tag) {
  MPI_Send(s.data(), static_cast<int>(s.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD);
}
std::string recv_string(int from, int tag, MPI_Status* status_out = nullptr) {
  MPI_Status st;
  MPI_Probe(from, tag, MPI_COMM_WORLD, &st);
  int n = 0;
  MPI_Get_count(&st, MPI_BYTE, &n);
  std::string s(static_cast<std::size_t>(n), '\0');
  MPI_Recv(s.data(), n, MPI_BYTE, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, &st);
  if (status_out) *status_out = st;
  return s;
}
#endif

std::string outcome_to_json(const JobOutcome& o) {
  return nlohmann::json{{"i", o.index}, {"c", o.cancelled}, {"f", o.failed}, {"r", o.reason},
                        {"rows", o.rows}, {"s", o.seconds}}.dump();
}
JobOutcome outcome_from_json(const std::string& s) {
  const auto j = nlohmann::json::parse(s);
  JobOutcome o;
  o.index = j.at("i"), o.cancelled = j.at("c"), o.failed = j.at("f");
  o.reason = j.at("r"), o.rows = j.at("rows"), o.seconds = j.at("s");
  return o;
}

// Local worker threads taking job numbers from a queue and leaving outcomes for the caller.
class ThreadPool {
 public:
  using Run = std::function<JobOutcome(int)>;
  ThreadPool(int threads, Run run) : run_(std::move(run)) {
    for (int t = 0; t < threads; ++t) workers_.emplace_back([this] { loop(); });
  }
  ~ThreadPool() {
    {
      std::lock_guard<std::mutex> l(m_);
      closing_ = true;
    }
    cv_.notify_all();
    for (auto& w : workers_) w.join();
  }
  void push(int job) {
    {
      std::lock_guard<std::mutex> l(m_);
      queue_.push_back(job);
      ++busy_;
    }
    cv_.notify_one();
  }
  // Finished outcomes since the last call.
  std::vector<JobOutcome> take() {
    std::lock_guard<std::mutex> l(m_);
    std::vector<JobOutcome> out;
    out.swap(done_);
    return out;
  }
  int busy() const {
    std::lock_guard<std::mutex> l(m_);
    return busy_;
  }
  // Waits until an outcome is ready or `timeout` passes.
  void wait(std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> l(m_);
    done_cv_.wait_for(l, timeout, [this] { return !done_.empty(); });
  }

 private:
  void loop() {
    for (;;) {
      int job;
      {
        std::unique_lock<std::mutex> l(m_);
        cv_.wait(l, [this] { return closing_ || !queue_.empty(); });
        if (queue_.empty()) return;
        job = queue_.front();
        queue_.pop_front();
      }
      JobOutcome o = run_(job);
      {
        std::lock_guard<std::mutex> l(m_);
        done_.push_back(std::move(o));
        --busy_;
      }
      done_cv_.notify_all();
    }
  }
  Run run_;
  mutable std::mutex m_;
  std::condition_variable cv_, done_cv_;
  std::deque<int> queue_;
  std::vector<JobOutcome> done_;
  int busy_ = 0;
  bool closing_ = false;
  std::vector<std::thread> workers_;
};

struct Campaign {
  CampaignSpec spec;
  std::vector<CampaignScene> scenes;
  std::vector<CampaignJob> jobs;
};

// What rank 0 sends every other rank once: the campaign file and the scene texts.
std::string setup_blob(const Campaign& c) {
  nlohmann::json j;
  j["source"] = c.spec.source;
  j["text"] = c.spec.text;
  auto& sc = j["scenes"] = nlohmann::json::array();
  for (const CampaignScene& s : c.scenes)
    sc.push_back({{"id", s.id}, {"family", s.family}, {"origin", s.origin}, {"seed", s.seed}, {"text", s.text}});
  return j.dump();
}
Campaign campaign_from_blob(const std::string& blob) {
  const auto j = nlohmann::json::parse(blob);
  Campaign c;
  c.spec = parse_campaign(j.at("text"), j.at("source"));
  for (const auto& s : j.at("scenes")) {
    CampaignScene cs;
    cs.id = s.at("id"), cs.family = s.at("family"), cs.origin = s.at("origin");
    cs.seed = s.at("seed"), cs.text = s.at("text");
    c.scenes.push_back(cs);
  }
  c.jobs = make_jobs(c.spec, c.scenes);
  return c;
}

// Rank 0: the campaign's progress line and bookkeeping.
struct Progress {
  Clock::time_point start = Clock::now(), next = Clock::now();
  int total = 0, done = 0, failed = 0;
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
    const double left = time_left.seconds(elapsed);
    std::fprintf(stderr, "  campaign: %d of %d jobs, %d failed, %.0f s elapsed, ~%.0f s left\n",
                 done, total, failed, elapsed, left);
  }
};

// Worker rank: takes jobs from rank 0 until told there are none.
int run_worker(const Campaign& c, int threads) {
#ifdef SWARMSIM_HAVE_MPI
  ThreadPool pool(threads, [&](int i) { return run_job(c.spec, c.scenes, c.jobs[i], &g_interrupted); });
  const int slots = threads;
  MPI_Send(&slots, 1, MPI_INT, 0, kRequest, MPI_COMM_WORLD);
  int closed = 0;
  while (closed < slots || pool.busy() > 0) {
    for (const JobOutcome& o : pool.take()) send_string(outcome_to_json(o), 0, kResult);
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(0, kJob, MPI_COMM_WORLD, &flag, &st);
    if (flag) {
      int job = -1;
      MPI_Recv(&job, 1, MPI_INT, 0, kJob, MPI_COMM_WORLD, &st);
      if (job < 0) ++closed;
      else pool.push(job);
      continue;
    }
    pool.wait(std::chrono::milliseconds(2));
  }
  for (const JobOutcome& o : pool.take()) send_string(outcome_to_json(o), 0, kResult);
#else
  (void)c, (void)threads;  // never called without MPI
#endif
  return g_interrupted.load() ? 130 : 0;
}

}  // namespace

int run_campaign(int argc, char** argv) {
  MpiSession mpi(argc, argv);
  const std::vector<OptionSpec> specs = {
      {"--out", true, "output directory (default renders/campaign-NAME); run again to resume"},
      {"--threads", true, "jobs at once on this process (default: every core; under MPI, the "
                          "cores of the node shared among its ranks)"},
      {"--help", false, "this text (also -h)"}};
  Campaign c;
  std::string out;
  int threads = 1;
  std::unique_ptr<CampaignStore> store;
  std::exception_ptr error;
  // 1 - Everything is read and checked on rank 0 before anything is written; the other ranks
  //     learn of a failure through the setup message and exit with the same code.
  int code = 0;
  if (mpi.rank == 0) {
    try {
      const Args args(argc, argv, 2, specs);
      if (args.has("--help")) {
        std::fputs(usage("swarmsim campaign CAMPAIGN.toml [options]\n"
                         "       mpirun -n K swarmsim campaign CAMPAIGN.toml [options]", specs).c_str(), stdout);
        code = -1;
      } else {
        if (args.positional().size() != 1)
          throw InputError("command line", "CAMPAIGN", "exactly one campaign file is expected, got " +
                                                           std::to_string(args.positional().size()));
        const std::string file = args.positional()[0];
        std::ifstream in(file, std::ios::binary);
        if (!in) throw InputError(file, "", "cannot open campaign file");
        std::ostringstream ss;
        ss << in.rdbuf();
        threads = static_cast<int>(args.get_int("--threads", default_threads(), 1, 1024));
        c.spec = parse_campaign(ss.str(), file);
        c.scenes = materialize_scenes(c.spec);
        c.jobs = make_jobs(c.spec, c.scenes);
        out = args.get("--out", "renders/campaign-" + file_safe(c.spec.name));
        store = std::make_unique<CampaignStore>(out, c.spec, c.scenes, c.jobs, kVersion);
        store->prepare();
      }
    } catch (const InputError&) {
      error = std::current_exception();
      code = 2;
    }
  }
#ifdef SWARMSIM_HAVE_MPI
  if (mpi.active) {
    if (mpi.rank == 0) {
      const std::string blob = code == -1 ? "help" : code != 0 ? std::string() : setup_blob(c);
      for (int r = 1; r < mpi.size; ++r) send_string(blob, r, kSetup);
    } else {
      const std::string blob = recv_string(0, kSetup);
      if (blob == "help") return 0;
      if (blob.empty()) return 2;  // Rank 0 says why.
      const Args args(argc, argv, 2, specs);
      threads = static_cast<int>(args.get_int("--threads", default_threads(), 1, 1024));
      c = campaign_from_blob(blob);
      auto previous = std::signal(SIGINT, on_campaign_interrupt);
      const int rc = run_worker(c, threads);
      std::signal(SIGINT, previous);
      return rc;
    }
  }
#endif
  if (code == -1) return 0;
  if (error) std::rethrow_exception(error);

  // 2 - The jobs still to run, the largest first (ties in job order).
  std::vector<int> pending;
  for (const CampaignJob& j : c.jobs)
    if (!store->done(j.index)) pending.push_back(j.index);
  std::stable_sort(pending.begin(), pending.end(),
                   [&](int a, int b) { return c.jobs[a].weight > c.jobs[b].weight; });
  std::printf("swarmsim campaign: %s, %zu scenes x %zu planners x %llu seeds = %zu jobs (%s), "
              "%zu to run, %d done before; %d rank(s) x %d thread(s); out %s\n",
              c.spec.name.c_str(), c.scenes.size(), c.spec.planners.size(),
              static_cast<unsigned long long>(c.spec.seed_last - c.spec.seed_first + 1),
              c.jobs.size(), to_string(c.spec.action), pending.size(), store->done_count(),
              mpi.size, threads, out.c_str());
  std::fflush(stdout);

  Progress progress;
  progress.total = static_cast<int>(c.jobs.size());
  progress.done = store->done_count();
  for (int i : pending) progress.time_left.pending(c.jobs[i].planner, c.jobs[i].weight);
  std::size_t next = 0;
  auto record = [&](const JobOutcome& o) {
    if (o.cancelled) return;
    store->append(c.jobs[o.index], o);
    ++progress.done;
    progress.failed += o.failed;
    progress.add_done(c.jobs[o.index], o.seconds);
  };
  g_interrupted.store(false);
  auto previous = std::signal(SIGINT, on_campaign_interrupt);
  auto next_job = [&]() -> int {
    return g_interrupted.load() || next >= pending.size() ? -1 : pending[next++];
  };

  // 3 - Rank 0's own threads and, under MPI, the other ranks' slots. The loop ends when no job
  //     is out (every job handed out has come back) and every slot has been told there is no
  //     more work: counting jobs out and back, not asking the pool whether it looks idle, which
  //     races with a job finishing between the two questions.
  {
    ThreadPool pool(threads, [&](int i) { return run_job(c.spec, c.scenes, c.jobs[i], &g_interrupted); });
    int out_local = 0;
    auto dispatch_local = [&] {
      const int j = next_job();
      if (j >= 0) pool.push(j), ++out_local;
    };
    for (int t = 0; t < threads; ++t) dispatch_local();
    int out_remote = 0, open_slots = 0, ranks_to_hear = mpi.active ? mpi.size - 1 : 0;
    for (;;) {
      const auto t = Clock::now();
      for (const JobOutcome& o : pool.take()) {
        --out_local;
        record(o);
        dispatch_local();
      }
      bool message = false;
#ifdef SWARMSIM_HAVE_MPI
      if (mpi.active) {
        int flag = 0;
        MPI_Status st;
        MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
        if (flag) {
          message = true;
          int slots = 0;
          if (st.MPI_TAG == kRequest) {
            MPI_Recv(&slots, 1, MPI_INT, st.MPI_SOURCE, kRequest, MPI_COMM_WORLD, &st);
            --ranks_to_hear;
            open_slots += slots;
          } else {
            record(outcome_from_json(recv_string(st.MPI_SOURCE, kResult)));
            --out_remote;
            slots = 1;
          }
          for (int s = 0; s < slots; ++s) {
            const int j = next_job();
            MPI_Send(&j, 1, MPI_INT, st.MPI_SOURCE, kJob, MPI_COMM_WORLD);
            if (j < 0) --open_slots;
            else ++out_remote;
          }
        }
      }
#endif
      progress.bookkeeping_seconds += seconds_since(t);
      progress.report(false);
      if (out_local == 0 && out_remote == 0 && open_slots == 0 && ranks_to_hear == 0) break;
      if (!message) pool.wait(std::chrono::milliseconds(2));
    }
  }
  std::signal(SIGINT, previous);
  progress.report(true);

  // 4 - results.csv, summary.md and the figures, from every finished job, in job order.
  namespace fs = std::filesystem;
  const std::vector<std::string> rows = store->rows_in_order();
  std::string csv = results_header() + "\n";
  for (const std::string& r : rows) csv += r + "\n";
  write_file_atomic((fs::path(out) / "results.csv").string(), csv);
  std::string summary = campaign_summary(c.spec, rows);
  if (progress.done < progress.total)
    summary.insert(summary.find("\n\n") + 2,
                   "**Incomplete: " + std::to_string(progress.done) + " of " +
                       std::to_string(progress.total) + " jobs finished.** Run the same command "
                       "again to go on; this summary is of the finished jobs only.\n\n");
  write_file_atomic((fs::path(out) / "summary.md").string(),
                    summary + "\nProgram: swarmsim " + kVersion + "; campaign file: campaign.toml "
                    "(a copy of " + c.spec.source + ").\n");
  const FigureOutcome figures = write_campaign_figures(c.spec, rows, out);
  const double wall = seconds_since(progress.start);
  std::printf("  %d of %d jobs done (%d failed) in %.1f s on %d rank(s): %.3f jobs/s; "
              "bookkeeping %.3f s (%.2f %% of job time)\n",
              progress.done, progress.total, progress.failed, wall, mpi.size,
              wall > 0 ? (progress.done - (progress.total - static_cast<int>(pending.size()))) / wall : 0.0,
              progress.bookkeeping_seconds,
              progress.job_seconds > 0 ? 100 * progress.bookkeeping_seconds / progress.job_seconds : 0.0);
  std::printf("  wrote %s/{results.csv, summary.md%s}\n", out.c_str(),
              figures.drawn ? ", success_vs_drones.png, plan_time_vs_drones.png" : "");
  if (!figures.drawn) std::printf("  figures not drawn: %s\n", figures.message.c_str());
  if (g_interrupted.load() || progress.done < progress.total) {
    std::fprintf(stderr, "swarmsim campaign: interrupted: %d of %d jobs done; run the same command "
                 "again to go on\n", progress.done, progress.total);
    return 130;
  }
  return 0;
}

}  // namespace swarmsim
