#include "experiment/protocol.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

#include "common/rng.h"
#include "experiment/segment_check.h"
#include "planners/registry.h"

namespace swarmsim {

std::uint64_t run_seed(std::uint64_t base, int run) {
  return derive_seed(base, static_cast<std::uint64_t>(run));
}

ProtocolResult run_protocol(const Scene& scene, const ProtocolConfig& config,
                            const std::atomic<bool>& stop, const ProtocolProgress& progress,
                            double interval) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  // 1 - Build every algorithm first: a bad name fails before any work.
  std::vector<std::unique_ptr<Algorithm>> algorithms;
  for (const auto& name : config.algorithms)
    algorithms.push_back(make_algorithm(name, scene.planner));
  const int runs = config.runs;
  const int total = static_cast<int>(algorithms.size()) * runs;

  ProtocolResult result;
  result.records.resize(static_cast<std::size_t>(total));

  // 2 - Workers take the next job index until none is left or a stop is asked.
  std::atomic<int> next{0};
  std::mutex mutex;
  std::condition_variable changed;
  int done = 0, active = 0;
  std::atomic<bool> failed{false};  // a worker threw: the others stop too
  std::exception_ptr error;
  auto worker = [&]() {
    try {
      for (;;) {
        if (stop.load() || failed.load()) break;
        const int job = next.fetch_add(1);
        if (job >= total) break;
        RunRecord rec;
        rec.algorithm = job / runs;
        rec.run = job % runs + 1;
        rec.plan = plan_swarm(scene, *algorithms[rec.algorithm], run_seed(config.seed, rec.run));
        for (const auto& d : rec.plan.drones)
          rec.crossings.push_back(segment_crossings(scene, d.path));
        for (const auto& f : rec.plan.feasibility) rec.certified.push_back(f.certified);
        rec.done = true;
        result.records[static_cast<std::size_t>(job)] = std::move(rec);  // own slot: no race
        std::lock_guard<std::mutex> lock(mutex);
        ++done;
        changed.notify_all();
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!error) error = std::current_exception();
      failed.store(true);
    }
    std::lock_guard<std::mutex> lock(mutex);
    --active;
    changed.notify_all();
  };
  const int n_threads = std::max(1, std::min(config.threads, total));
  std::vector<std::thread> pool;
  active = n_threads;
  for (int i = 0; i < n_threads; ++i) pool.emplace_back(worker);

  // 3 - Report progress from this thread until every worker has left.
  auto elapsed = [&]() { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  {
    std::unique_lock<std::mutex> lock(mutex);
    while (active > 0) {
      changed.wait_for(lock, std::chrono::duration<double>(interval));
      if (progress && active > 0) {
        const int d = done;
        lock.unlock();
        progress(d, total, elapsed());
        lock.lock();
      }
    }
  }
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);

  result.finished = done;
  result.stopped = done < total;
  result.seconds = elapsed();
  if (progress) progress(done, total, result.seconds);
  return result;
}

}  // namespace swarmsim
