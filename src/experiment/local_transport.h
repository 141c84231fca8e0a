// The scheduler's slots on this process: one peer whose slots are the threads of a WorkerPool.
#pragma once

#include <functional>
#include <map>
#include <mutex>

#include "experiment/transport.h"
#include "experiment/worker_pool.h"

namespace swarmsim {

class LocalTransport : public Transport {
 public:
  using Run = std::function<JobOutcome(int job)>;
  LocalTransport(int threads, Run run);

  int peers() const override { return 1; }
  // First the pool's slots, then each finished job. A job that threw is rethrown here.
  std::optional<TransportEvent> poll() override;
  void send(int peer, int job) override;
  void wait(std::chrono::milliseconds timeout) override { pool_.wait(timeout); }

 private:
  Run run_;
  std::mutex mutex_;
  std::map<int, JobOutcome> outcomes_;  // Finished, not yet taken, by job.
  std::vector<WorkerPool::Finished> ready_;
  bool offered_ = false;
  WorkerPool pool_;  // Last: its threads stop before the members they use go.
};

}  // namespace swarmsim
