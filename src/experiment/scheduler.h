// The campaign scheduler: rank 0 hands the jobs out, one at a time, to whichever worker slot is
// free (its own threads and, under mpirun, each other rank's threads), and a worker rank runs
// the jobs it is handed. Both count jobs out and back per slot: rank 0 ends when no job is out
// and every slot has been told there is no more work, never by asking a pool whether it looks
// idle (a job finishing between two such questions would leave its slot without the next job).
#pragma once

#include <atomic>
#include <functional>
#include <vector>

#include "experiment/transport.h"

namespace swarmsim {

struct ScheduleHooks {
  // Every outcome that comes back (cancelled ones too), on the calling thread.
  std::function<void(const JobOutcome&)> record;
  // After each round of events, with the seconds (s) that round's bookkeeping took.
  std::function<void(double seconds)> round;
};

// Rank 0: hands out `order` (job numbers, first handed out first) to the slots of every
// transport until the jobs run out or `stop` is raised, and returns when every job handed out
// has come back. When no transport had an event, the first one's wait paces the loop.
void schedule_jobs(const std::vector<int>& order, const std::vector<Transport*>& transports,
                   const std::atomic<bool>& stop, const ScheduleHooks& hooks);

// A worker rank: offers `threads` slots over `link`, runs each job it is handed on its own
// threads with `run`, sends every outcome back, and returns when each slot has been told there
// is no more work and every job it was handed has been sent back.
void serve_jobs(WorkerLink& link, int threads, const std::function<JobOutcome(int job)>& run);

}  // namespace swarmsim
