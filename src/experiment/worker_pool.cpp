#include "experiment/worker_pool.h"

#include <algorithm>

namespace swarmsim {

WorkerPool::WorkerPool(int threads, Run run) : run_(std::move(run)) {
  for (int t = 0; t < std::max(1, threads); ++t) workers_.emplace_back([this] { loop(); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  queued_.notify_all();
  for (std::thread& w : workers_) w.join();
}

void WorkerPool::push(int job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back(job);
  }
  queued_.notify_one();
}

std::vector<WorkerPool::Finished> WorkerPool::take() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<Finished> out;
  out.swap(done_);
  return out;
}

void WorkerPool::wait(std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  finished_.wait_for(lock, timeout, [this] { return !done_.empty(); });
}

void WorkerPool::loop() {
  for (;;) {
    Finished f;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      queued_.wait(lock, [this] { return closing_ || !queue_.empty(); });
      if (queue_.empty()) return;  // Closing, and nothing left to run.
      f.job = queue_.front();
      queue_.pop_front();
    }
    try {
      run_(f.job);
    } catch (...) {
      f.error = std::current_exception();
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_.push_back(std::move(f));
    }
    finished_.notify_all();
  }
}

int run_each(int count, int threads, const std::function<void(int job)>& run,
             const RunEachHooks& hooks) {
  if (count <= 0) return 0;
  using Clock = std::chrono::steady_clock;
  WorkerPool pool(std::max(1, std::min(threads, count)), run);
  const auto tick = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(hooks.tick_seconds > 0 ? hooks.tick_seconds : 3600.0));
  std::exception_ptr error;
  int next = 0, out = 0, finished = 0;
  // A job is handed out while none has thrown and no stop is asked; jobs are counted out and
  // back, so the loop ends exactly when the last job handed out has come back.
  auto hand_out = [&] {
    if (error || next >= count || (hooks.stop && hooks.stop->load())) return;
    pool.push(next++);
    ++out;
  };
  for (int t = 0; t < pool.threads(); ++t) hand_out();
  auto next_tick = Clock::now() + tick;
  while (out > 0) {
    pool.wait(std::chrono::duration_cast<std::chrono::milliseconds>(tick) +
              std::chrono::milliseconds(1));
    for (WorkerPool::Finished& f : pool.take()) {
      --out;
      if (f.error) {
        if (!error) error = f.error;
        if (hooks.failed) hooks.failed(f.job);
      } else {
        ++finished;
        if (hooks.finished) hooks.finished(f.job);
      }
      hand_out();
    }
    if (hooks.tick && hooks.tick_seconds > 0 && Clock::now() >= next_tick && out > 0) {
      next_tick = Clock::now() + tick;
      hooks.tick();
    }
  }
  if (error) std::rethrow_exception(error);
  return finished;
}

}  // namespace swarmsim
