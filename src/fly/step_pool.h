// Threads that share the per-drone work of one flight step (the trackers, the references, the
// measurements). Each call cuts the drones into small contiguous chunks and returns when every
// chunk is done. A drone's work touches only that drone's state, so the numbers are the same for
// any thread count and however the chunks fall (FlightTest.ThreadCountChangesNoNumber).
//
// The chunks are dealt in contiguous home ranges, one a thread (the caller's first): each thread
// takes its own range's chunks, then whatever is left of the others'. So while every thread keeps
// up, a thread handles the same drones in every run of a step and in every step, and their state
// stays in its core's cache (dealing chunks to whoever came first made a 1000-drone flight about
// a tenth slower: docs/flight.md). On a busy machine a worker that is not running takes no chunk
// and the others do its range: the caller never waits for more than the chunks already under
// way.
//
// Waiting workers spin (yielding the core) for 2 ms, a few steps of a large swarm, then sleep,
// so a worker is awake when the next step's work comes and idle when the flight is over.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace swarmsim {

class StepPool {
 public:
  using Part = std::function<void(int begin, int end)>;

  explicit StepPool(int threads);  // threads >= 2: the caller's thread and threads - 1 workers
  ~StepPool();
  StepPool(const StepPool&) = delete;
  StepPool& operator=(const StepPool&) = delete;

  int threads() const { return threads_; }
  // part(begin, end) over contiguous chunks of at least min_chunk (and about four a thread)
  // covering [0, n) once; rethrows what a chunk threw.
  void run(int n, const Part& part, int min_chunk = 16);

 private:
  void work(int home);
  // Takes and does chunks of run `generation` while there are any, those of range `home` first.
  void take_chunks(std::uint64_t generation, int home);

  const int threads_;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  // Each home range's claim: the run, the range's chunk count and its next chunk, one word
  // (generation << 32 | chunks << 16 | chunk), so a worker late for one run can never take a
  // chunk of the next, whatever their chunk counts. One a thread, each on its own cache line.
  struct alignas(64) Claim {
    std::atomic<std::uint64_t> word{0};
  };
  std::unique_ptr<Claim[]> claims_;
  std::uint64_t generation_ = 0;  // The last run's (the caller's alone).
  std::atomic<const Part*> part_{nullptr};
  std::atomic<int> n_{0}, chunk_{1}, chunks_{0};
  std::atomic<int> done_{0};
  std::atomic<int> sleeping_{0};
  std::atomic<bool> stop_{false};
  std::mutex error_mutex_;
  std::exception_ptr error_;
};

// The step pool's thread count for a swarm of n drones when none is given: every hardware
// thread from 300 drones on (below, a step is too short for the hand-over to pay: measured in
// docs/flight.md, "Large swarms"), else 1.
int default_flight_threads(int drones);

}  // namespace swarmsim
