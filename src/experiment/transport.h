// How the campaign scheduler reaches its worker slots: rank 0's own threads (LocalTransport)
// and, under mpirun, the other ranks' threads (the MPI transport, experiment/mpi_ranks.cpp).
// The scheduler (experiment/scheduler.h) sees slots and outcomes only; what carries them is
// behind these two interfaces, so it is tested against an in-memory transport.
#pragma once

#include <chrono>
#include <optional>

#include "experiment/campaign.h"

namespace swarmsim {

// What a transport tells the scheduler: a peer offers its slots (once, when it is ready), or
// one of its jobs came back.
struct TransportEvent {
  enum class Kind { kSlots, kOutcome };
  Kind kind = Kind::kSlots;
  int peer = 0;        // Which peer of this transport (0 .. peers()-1).
  int slots = 0;       // kSlots: how many jobs the peer runs at once.
  JobOutcome outcome;  // kOutcome: the job that came back.
};

// Rank 0's side: the peers it hands jobs to.
class Transport {
 public:
  virtual ~Transport() = default;
  // Peers that will each send one kSlots event.
  virtual int peers() const = 0;
  // The next event, if one has arrived; never blocks.
  virtual std::optional<TransportEvent> poll() = 0;
  // Gives one slot of `peer` job `job`, or, with job < 0, tells that slot there is no more work.
  virtual void send(int peer, int job) = 0;
  // Waits up to `timeout` for an event (the scheduler calls it when nothing arrived).
  virtual void wait(std::chrono::milliseconds timeout) = 0;
};

// A worker rank's side: the coordinator it takes jobs from.
class WorkerLink {
 public:
  virtual ~WorkerLink() = default;
  // Tells the coordinator how many jobs this rank runs at once (sent once, first).
  virtual void offer(int slots) = 0;
  // The next job number, if one has arrived (-1: one slot gets no more work); never blocks.
  virtual std::optional<int> poll_job() = 0;
  virtual void send_outcome(const JobOutcome& outcome) = 0;
};

}  // namespace swarmsim
