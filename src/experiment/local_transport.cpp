#include "experiment/local_transport.h"

#include <algorithm>

namespace swarmsim {

LocalTransport::LocalTransport(int threads, Run run)
    : run_(std::move(run)), pool_(threads, [this](int job) {
        JobOutcome o = run_(job);
        std::lock_guard<std::mutex> lock(mutex_);
        outcomes_[job] = std::move(o);
      }) {}

std::optional<TransportEvent> LocalTransport::poll() {
  TransportEvent e;
  if (!offered_) {
    offered_ = true;
    e.kind = TransportEvent::Kind::kSlots;
    e.slots = pool_.threads();
    return e;
  }
  if (ready_.empty()) {
    ready_ = pool_.take();
    std::reverse(ready_.begin(), ready_.end());  // Taken from the back, in finishing order.
  }
  if (ready_.empty()) return std::nullopt;
  const WorkerPool::Finished f = ready_.back();
  ready_.pop_back();
  if (f.error) std::rethrow_exception(f.error);
  e.kind = TransportEvent::Kind::kOutcome;
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = outcomes_.find(f.job);
  e.outcome = std::move(it->second);
  outcomes_.erase(it);
  return e;
}

void LocalTransport::send(int /*peer*/, int job) {
  if (job >= 0) pool_.push(job);
}

}  // namespace swarmsim
