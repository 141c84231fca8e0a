// The campaign's ranks in a build without MPI: this process alone.
#include <cstdlib>

#include "common/error.h"
#include "experiment/ranks.h"

namespace swarmsim {

namespace {

class SingleRank : public Ranks {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  std::string share_setup(const std::string& message) override { return message; }
  std::unique_ptr<Transport> workers() override { return nullptr; }
  std::unique_ptr<WorkerLink> coordinator() override { return nullptr; }
};

}  // namespace

std::unique_ptr<Ranks> join_ranks(int, char**) {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* n = std::getenv(v); n && std::atoi(n) > 1)
      throw InputError("command line", "mpirun", std::string("this swarmsim was built without "
                       "MPI (SWARMSIM_WITH_MPI off: install libopenmpi-dev and rebuild), but ") +
                       v + " = " + n + " says it runs as one of several ranks");
  return std::make_unique<SingleRank>();
}

}  // namespace swarmsim
