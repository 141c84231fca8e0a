// The campaign's ranks over MPI: the only file that calls MPI, compiled when SWARMSIM_WITH_MPI.
// Only the main thread of a rank calls MPI (MPI_THREAD_FUNNELED); the scheduler polls with
// short sleeps, so that it does not take a core from the jobs.
//
// Messages: rank 0 sends each rank the setup text (kSetup); a worker rank sends its slot count
// (kRequest), then one outcome text per job (kResult); rank 0 sends job numbers, -1 closing one
// slot (kJob).
#include <chrono>
#include <cstdlib>
#include <thread>

#define OMPI_SKIP_MPICXX 1
#include <mpi.h>

#include "experiment/rank_messages.h"
#include "experiment/ranks.h"

namespace swarmsim {

namespace {

enum Tag : int { kSetup = 1, kRequest = 2, kJob = 3, kResult = 4 };

void send_string(const std::string& s, int to, int tag) {
  MPI_Send(s.data(), static_cast<int>(s.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD);
}

std::string recv_string(int from, int tag) {
  MPI_Status st;
  MPI_Probe(from, tag, MPI_COMM_WORLD, &st);
  int n = 0;
  MPI_Get_count(&st, MPI_BYTE, &n);
  std::string s(static_cast<std::size_t>(n), '\0');
  MPI_Recv(s.data(), n, MPI_BYTE, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, &st);
  return s;
}

// Rank 0's transport to ranks 1 .. size-1 (peer p is rank p + 1).
class MpiWorkers : public Transport {
 public:
  explicit MpiWorkers(int size) : size_(size) {}
  int peers() const override { return size_ - 1; }
  std::optional<TransportEvent> poll() override {
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    if (!flag) return std::nullopt;
    TransportEvent e;
    e.peer = st.MPI_SOURCE - 1;
    if (st.MPI_TAG == kRequest) {
      e.kind = TransportEvent::Kind::kSlots;
      MPI_Recv(&e.slots, 1, MPI_INT, st.MPI_SOURCE, kRequest, MPI_COMM_WORLD, &st);
    } else {
      e.kind = TransportEvent::Kind::kOutcome;
      e.outcome = outcome_from_message(recv_string(st.MPI_SOURCE, kResult));
    }
    return e;
  }
  void send(int peer, int job) override {
    MPI_Send(&job, 1, MPI_INT, peer + 1, kJob, MPI_COMM_WORLD);
  }
  void wait(std::chrono::milliseconds timeout) override { std::this_thread::sleep_for(timeout); }

 private:
  int size_;
};

// A worker rank's link to rank 0.
class MpiCoordinator : public WorkerLink {
 public:
  void offer(int slots) override { MPI_Send(&slots, 1, MPI_INT, 0, kRequest, MPI_COMM_WORLD); }
  std::optional<int> poll_job() override {
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(0, kJob, MPI_COMM_WORLD, &flag, &st);
    if (!flag) return std::nullopt;
    int job = -1;
    MPI_Recv(&job, 1, MPI_INT, 0, kJob, MPI_COMM_WORLD, &st);
    return job;
  }
  void send_outcome(const JobOutcome& o) override { send_string(outcome_message(o), 0, kResult); }
};

class MpiRanks : public Ranks {
 public:
  MpiRanks(int argc, char** argv) {
    if (!std::getenv("OMPI_COMM_WORLD_SIZE") && !std::getenv("PMI_SIZE") && !std::getenv("PMIX_RANK"))
      return;  // Not started by mpirun/srun: one rank, MPI untouched.
    int provided = 0;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    active_ = true;
  }
  ~MpiRanks() override {
    if (active_) MPI_Finalize();
  }
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  std::string share_setup(const std::string& message) override {
    if (!active_) return message;
    if (rank_ != 0) return recv_string(0, kSetup);
    for (int r = 1; r < size_; ++r) send_string(message, r, kSetup);
    return message;
  }
  std::unique_ptr<Transport> workers() override {
    if (!active_ || rank_ != 0 || size_ < 2) return nullptr;
    return std::make_unique<MpiWorkers>(size_);
  }
  std::unique_ptr<WorkerLink> coordinator() override {
    if (!active_ || rank_ == 0) return nullptr;
    return std::make_unique<MpiCoordinator>();
  }

 private:
  int rank_ = 0, size_ = 1;
  bool active_ = false;
};

}  // namespace

std::unique_ptr<Ranks> join_ranks(int argc, char** argv) {
  return std::make_unique<MpiRanks>(argc, argv);
}

}  // namespace swarmsim
