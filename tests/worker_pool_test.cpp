// The worker pool of bench, validate and campaign (experiment/worker_pool.h): every job runs
// exactly once, results land in job order whatever the thread count, a job's exception reaches
// the caller, a stop hands out no further job, and the hooks run on the calling thread.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <random>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include "experiment/worker_pool.h"

namespace swarmsim {
namespace {

// A short, job-dependent pause, so that jobs finish out of order on several threads.
void jitter(int job) {
  std::this_thread::sleep_for(std::chrono::microseconds((job * 7919) % 300));
}

TEST(WorkerPool, EveryJobRunsExactlyOnceOnOneAndManyThreads) {
  for (int threads : {1, 2, 7}) {
    const int count = 500;
    std::vector<std::atomic<int>> runs(count);
    for (auto& r : runs) r.store(0);
    std::vector<int> finished;
    RunEachHooks hooks;
    hooks.finished = [&](int job) { finished.push_back(job); };
    const int n = run_each(count, threads, [&](int job) { ++runs[job]; jitter(job); }, hooks);
    EXPECT_EQ(n, count) << threads << " threads";
    for (int k = 0; k < count; ++k) EXPECT_EQ(runs[k].load(), 1) << "job " << k << ", " << threads;
    std::sort(finished.begin(), finished.end());
    std::vector<int> all(count);
    for (int k = 0; k < count; ++k) all[k] = k;
    EXPECT_EQ(finished, all) << threads << " threads";
  }
}

TEST(WorkerPool, ResultsAreInJobOrderWhateverTheThreadCount) {
  // Each job draws from its own seeded engine, as a bench run or a trial does.
  auto run_with = [](int threads) {
    std::vector<std::uint64_t> out(200);
    run_each(200, threads, [&](int job) {
      std::mt19937_64 rng(1000 + job);
      jitter(job);
      out[job] = rng();
    });
    return out;
  };
  const std::vector<std::uint64_t> one = run_with(1);
  for (int k = 0; k < 200; ++k) EXPECT_EQ(one[k], std::mt19937_64(1000 + k)()) << k;
  EXPECT_EQ(run_with(3), one);
  EXPECT_EQ(run_with(8), one);
}

TEST(WorkerPool, AJobsExceptionReachesTheCallerAndStopsHandingOut) {
  // Jobs 0-4 return at once, job 5 throws, and every later job waits until the caller has seen
  // job 5's exception (the failed hook), so how the threads are scheduled changes nothing: a job
  // is handed out only when one comes back, jobs 0-4 coming back hand out at most jobs 4-8 beyond
  // the first `threads`, and after the exception none. With one thread exactly jobs 0-5 run; with
  // four at most 6 + 4 - 1 (the first four plus one for each of jobs 0-4).
  for (int threads : {1, 4}) {
    std::atomic<int> ran{0};
    std::atomic<bool> seen{false};
    RunEachHooks hooks;
    hooks.failed = [&](int job) {
      EXPECT_EQ(job, 5);
      seen.store(true);
    };
    try {
      run_each(
          1000, threads,
          [&](int job) {
            ++ran;
            if (job == 5) throw std::runtime_error("job 5 failed");
            while (job > 5 && !seen.load()) std::this_thread::yield();
          },
          hooks);
      ADD_FAILURE() << "no exception with " << threads << " threads";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "job 5 failed");
    }
    EXPECT_TRUE(seen.load()) << threads << " threads";
    EXPECT_GE(ran.load(), 6) << threads << " threads";
    EXPECT_LE(ran.load(), 6 + threads - 1) << threads << " threads";
  }
}

TEST(WorkerPool, AStopHandsOutNoFurtherJob) {
  std::atomic<bool> stop{false};
  std::atomic<int> ran{0};
  RunEachHooks hooks;
  hooks.stop = &stop;
  hooks.finished = [&](int) {
    if (ran.load() == 3) stop.store(true);
  };
  EXPECT_EQ(run_each(100, 1, [&](int) { ++ran; }, hooks), 3);
  EXPECT_EQ(ran.load(), 3);
}

TEST(WorkerPool, HooksRunOnTheCallingThread) {
  const std::thread::id caller = std::this_thread::get_id();
  std::set<std::thread::id> hook_threads, job_threads;
  std::mutex m;
  RunEachHooks hooks;
  hooks.tick_seconds = 0.001;
  hooks.finished = [&](int) { hook_threads.insert(std::this_thread::get_id()); };
  hooks.tick = [&] { hook_threads.insert(std::this_thread::get_id()); };
  run_each(20, 3, [&](int job) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2 + job % 3));
    std::lock_guard<std::mutex> l(m);
    job_threads.insert(std::this_thread::get_id());
  }, hooks);
  EXPECT_EQ(hook_threads, std::set<std::thread::id>{caller});
  EXPECT_EQ(job_threads.count(caller), 0u);
}

TEST(WorkerPool, TakeGivesEachFinishedJobOnceWithItsError) {
  WorkerPool pool(2, [](int job) {
    if (job % 3 == 0) throw std::invalid_argument("multiple of 3");
  });
  for (int j = 0; j < 30; ++j) pool.push(j);
  std::vector<int> seen;
  int errors = 0;
  while (seen.size() < 30) {
    pool.wait(std::chrono::milliseconds(50));
    for (const WorkerPool::Finished& f : pool.take()) {
      seen.push_back(f.job);
      if (f.error) {
        ++errors;
        EXPECT_EQ(f.job % 3, 0);
        EXPECT_THROW(std::rethrow_exception(f.error), std::invalid_argument);
      }
    }
  }
  std::sort(seen.begin(), seen.end());
  for (int j = 0; j < 30; ++j) EXPECT_EQ(seen[j], j);
  EXPECT_EQ(errors, 10);
  EXPECT_TRUE(pool.take().empty());
}

TEST(WorkerPool, NoJobsIsNoWork) {
  bool ran = false;
  EXPECT_EQ(run_each(0, 4, [&](int) { ran = true; }), 0);
  EXPECT_FALSE(ran);
}

}  // namespace
}  // namespace swarmsim
