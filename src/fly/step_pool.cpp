#include "fly/step_pool.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace swarmsim {
namespace {

// A claim word: generation << 32 | chunks << 16 | next chunk (chunks <= 4 threads <= 1024).
constexpr std::uint64_t generation_of(std::uint64_t claim) { return claim >> 32; }
constexpr int chunks_of(std::uint64_t claim) { return static_cast<int>((claim >> 16) & 0xffffu); }
constexpr int chunk_of(std::uint64_t claim) { return static_cast<int>(claim & 0xffffu); }

}  // namespace

StepPool::StepPool(int threads)
    : threads_(std::max(threads, 1)), claims_(std::make_unique<Claim[]>(threads_)) {
  for (int w = 1; w < threads_; ++w) workers_.emplace_back([this, w] { work(w); });
}

StepPool::~StepPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void StepPool::take_chunks(std::uint64_t generation, int home) {
  for (int k = 0; k < threads_; ++k) {
    const int range = (home + k) % threads_;
    std::atomic<std::uint64_t>& word = claims_[range].word;
    std::uint64_t claim = word.load(std::memory_order_acquire);
    for (;;) {
      // The run's own chunk count, from the word claimed: a worker still holding the last run's
      // spent word must not take a chunk of the next run while its parameters are being set.
      if (generation_of(claim) != generation || chunk_of(claim) >= chunks_of(claim)) break;
      if (!word.compare_exchange_weak(claim, claim + 1, std::memory_order_acq_rel)) continue;
      // Claimed: the run cannot end before this chunk is done, so its parameters hold.
      const int chunks = chunks_.load(), size = chunk_.load(), n = n_.load();
      const int c = static_cast<int>(static_cast<long long>(range) * chunks / threads_) + chunk_of(claim);
      try {
        (*part_.load())(c * size, std::min(n, (c + 1) * size));
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex_);
        if (!error_) error_ = std::current_exception();
      }
      done_.fetch_add(1, std::memory_order_acq_rel);
      claim = word.load(std::memory_order_acquire);
    }
  }
}

void StepPool::run(int n, const Part& part, int min_chunk) {
  if (n <= 0) return;
  const int size = std::max(min_chunk, (n + 4 * threads_ - 1) / (4 * threads_));
  const int chunks = (n + size - 1) / size;
  if (chunks > 0xffff) throw std::logic_error("StepPool::run: more than 65535 chunks");
  error_ = nullptr;
  part_.store(&part), n_.store(n), chunk_.store(size), chunks_.store(chunks), done_.store(0);
  const std::uint64_t generation = ++generation_;
  // Publishes the run, range by range (seq_cst: ordered before the sleepers are counted).
  for (int r = 0; r < threads_; ++r) {
    const long long lo = static_cast<long long>(r) * chunks / threads_;
    const long long hi = static_cast<long long>(r + 1) * chunks / threads_;
    claims_[r].word.store(generation << 32 | static_cast<std::uint64_t>(hi - lo) << 16);
  }
  if (sleeping_.load() > 0) {
    std::lock_guard<std::mutex> lock(mutex_);
    wake_.notify_all();
  }
  take_chunks(generation, 0);
  while (done_.load(std::memory_order_acquire) < chunks) std::this_thread::yield();
  if (error_) std::rethrow_exception(error_);
}

void StepPool::work(int home) {
  std::atomic<std::uint64_t>& word = claims_[home].word;
  std::uint64_t seen = 0;
  for (;;) {
    const auto spin_until = std::chrono::steady_clock::now() + std::chrono::milliseconds(2);
    std::uint64_t g = generation_of(word.load(std::memory_order_acquire));
    while (g == seen && !stop_.load() && std::chrono::steady_clock::now() < spin_until) {
      std::this_thread::yield();
      g = generation_of(word.load(std::memory_order_acquire));
    }
    if (g == seen) {
      std::unique_lock<std::mutex> lock(mutex_);
      ++sleeping_;
      wake_.wait(lock, [&] { return stop_.load() || generation_of(word.load()) != seen; });
      --sleeping_;
      g = generation_of(word.load(std::memory_order_acquire));
    }
    if (stop_.load()) return;
    seen = g;
    take_chunks(g, home);
  }
}

int default_flight_threads(int drones) {
  const int hardware = static_cast<int>(std::thread::hardware_concurrency());
  return drones >= 300 && hardware > 1 ? hardware : 1;
}

}  // namespace swarmsim
