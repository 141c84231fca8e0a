#include "experiment/scheduler.h"

#include <chrono>

#include "common/stopwatch.h"
#include "experiment/local_transport.h"

namespace swarmsim {

namespace {

// Rank 0's count of the slots and jobs of every transport.
struct SlotCount {
  int peers_to_hear = 0;  // Peers that have not offered their slots yet.
  int open_slots = 0;     // Slots not yet told there is no more work.
  int jobs_out = 0;       // Jobs handed out and not yet back.
  bool finished() const { return peers_to_hear == 0 && open_slots == 0 && jobs_out == 0; }
};

}  // namespace

void schedule_jobs(const std::vector<int>& order, const std::vector<Transport*>& transports,
                   const std::atomic<bool>& stop, const ScheduleHooks& hooks) {
  using Clock = std::chrono::steady_clock;
  SlotCount count;
  for (const Transport* t : transports) count.peers_to_hear += t->peers();
  std::size_t next = 0;
  // One slot of `peer` gets the next job, or is closed when there is none (or a stop).
  auto feed = [&](Transport& t, int peer) {
    const int job = stop.load() || next >= order.size() ? -1 : order[next++];
    t.send(peer, job);
    if (job < 0) --count.open_slots;
    else ++count.jobs_out;
  };
  for (;;) {
    const auto t0 = Clock::now();
    bool any = false;
    for (Transport* t : transports) {
      while (std::optional<TransportEvent> e = t->poll()) {
        any = true;
        int slots = 1;
        if (e->kind == TransportEvent::Kind::kSlots) {
          --count.peers_to_hear;
          count.open_slots += e->slots;
          slots = e->slots;
        } else {
          --count.jobs_out;
          if (hooks.record) hooks.record(e->outcome);
        }
        for (int s = 0; s < slots; ++s) feed(*t, e->peer);
      }
    }
    if (hooks.round) hooks.round(seconds_since(t0));
    if (count.finished()) return;
    if (!any && !transports.empty()) transports.front()->wait(std::chrono::milliseconds(2));
  }
}

void serve_jobs(WorkerLink& link, int threads, const std::function<JobOutcome(int job)>& run) {
  LocalTransport local(threads, run);
  int slots = 0, closed = 0, out = 0;
  for (;;) {
    bool any = false;
    while (std::optional<TransportEvent> e = local.poll()) {
      any = true;
      if (e->kind == TransportEvent::Kind::kSlots) {
        slots = e->slots;
        link.offer(slots);
      } else {
        link.send_outcome(e->outcome);
        --out;
      }
    }
    if (std::optional<int> job = link.poll_job()) {
      any = true;
      if (*job < 0) ++closed;
      else local.send(0, *job), ++out;
    }
    if (slots > 0 && closed == slots && out == 0) return;
    if (!any) local.wait(std::chrono::milliseconds(2));
  }
}

}  // namespace swarmsim
