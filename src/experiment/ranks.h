// The processes a campaign runs on: one, or the ranks mpirun/srun started. Rank 0 owns the
// campaign and schedules it (experiment/scheduler.h); every other rank runs the jobs it is
// handed. Built with SWARMSIM_WITH_MPI this is MPI (experiment/mpi_ranks.cpp, the one file that
// calls MPI); without it, one rank (experiment/single_rank.cpp).
#pragma once

#include <memory>
#include <string>

#include "experiment/transport.h"

namespace swarmsim {

class Ranks {
 public:
  virtual ~Ranks() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // Rank 0 sends `message` to every other rank and returns it; any other rank returns what
  // rank 0 sent (its own `message` is not used).
  virtual std::string share_setup(const std::string& message) = 0;
  // Rank 0: the other ranks as one transport, peer p being rank p + 1 (nullptr on one rank).
  virtual std::unique_ptr<Transport> workers() = 0;
  // Any other rank: its link to rank 0.
  virtual std::unique_ptr<WorkerLink> coordinator() = 0;
};

// Joins the ranks this process was started among: MPI when mpirun/srun started it (their
// environment says so) and this build has MPI, else one rank. Throws InputError when started
// as one of several ranks by a build without MPI (every copy would run the whole campaign).
std::unique_ptr<Ranks> join_ranks(int argc, char** argv);

}  // namespace swarmsim
