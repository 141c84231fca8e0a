// One pool of worker threads for every command that runs independent jobs: bench (one job per
// algorithm and run), validate and bench --fly (one per flight) and campaign (one per scene,
// planner and seed). Jobs are numbers; a job writes its result into its own slot of the
// caller's table, so the results are in job order whatever the thread count and the order in
// which the jobs finish.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace swarmsim {

// Threads that run `run(job)` for each job pushed, in the order pushed, and keep the finished
// ones for the caller to take. Only the thread that owns the pool calls its members.
class WorkerPool {
 public:
  using Run = std::function<void(int job)>;
  struct Finished {
    int job = 0;
    std::exception_ptr error;  // What run(job) threw, if it threw.
  };

  WorkerPool(int threads, Run run);  // threads >= 1
  ~WorkerPool();                     // Runs the jobs still queued, then joins the threads.
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()); }
  void push(int job);
  // The jobs finished since the last call, in the order they finished.
  std::vector<Finished> take();
  // Returns when a finished job is waiting to be taken, or after `timeout`.
  void wait(std::chrono::milliseconds timeout);

 private:
  void loop();

  Run run_;
  std::mutex mutex_;
  std::condition_variable queued_, finished_;
  std::deque<int> queue_;
  std::vector<Finished> done_;
  bool closing_ = false;
  std::vector<std::thread> workers_;
};

// What run_each reports to its caller, always from the calling thread.
struct RunEachHooks {
  const std::atomic<bool>* stop = nullptr;  // When true, no further job is handed out.
  std::function<void(int job)> finished;    // After each job that finished (not threw).
  std::function<void(int job)> failed;      // After each job that threw; none is handed out later.
  std::function<void()> tick;               // Every `tick_seconds` (s) while jobs run.
  double tick_seconds = 0.25;
};

// Runs run(k) for k = 0 .. count-1 on min(threads, count) workers (at least 1), handing the
// jobs out in order of k, one to each free worker. After a job throws no further job is handed
// out; once the jobs under way have finished, the first exception is rethrown. Returns the
// number of jobs that finished.
int run_each(int count, int threads, const std::function<void(int job)>& run,
             const RunEachHooks& hooks = {});

}  // namespace swarmsim
