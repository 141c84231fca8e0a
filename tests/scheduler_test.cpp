// The campaign scheduler (experiment/scheduler.h) against in-memory transports that deliver
// outcomes in adversarial orders: a job's outcome often arrives just after the scheduler has
// looked and found nothing (the moment its pool looks idle), slots are offered late and in any
// order. Every job must be handed out once, in order, come back once, and every slot must be
// closed exactly once, after its last job came back.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <deque>
#include <map>
#include <random>
#include <set>
#include <thread>
#include <vector>

#include "experiment/local_transport.h"
#include "experiment/rank_messages.h"
#include "experiment/scheduler.h"

namespace swarmsim {
namespace {

JobOutcome outcome_of(int job) {
  JobOutcome o;
  o.index = job;
  o.rows = "row of job " + std::to_string(job) + "\n";
  return o;
}

// Peers with a number of slots each. A job sent runs until a seeded engine picks it to finish;
// a finished job is only delivered on a later poll, after the scheduler has been told "nothing"
// at least once. Checks every send against the slots it may use.
class AdversarialTransport : public Transport {
 public:
  AdversarialTransport(std::vector<int> slots, std::uint64_t seed)
      : slots_(std::move(slots)), rng_(seed), free_(slots_.size()), closed_(slots_.size()) {
    for (int p = 0; p < peers(); ++p) unannounced_.push_back(p);
  }
  int peers() const override { return static_cast<int>(slots_.size()); }

  std::optional<TransportEvent> poll() override {
    ++polls_;
    if (polls_ > 2000000) {  // A scheduler that never ends.
      ADD_FAILURE() << "still polling";
      throw std::runtime_error("still polling");
    }
    if (!ready_.empty() && coin(0.5)) return deliver();
    if (!unannounced_.empty() && coin(0.3)) return announce();
    if (!running_.empty() && coin(0.7)) {  // Finishes now, just after this look.
      const std::size_t k = pick(running_.size());
      ready_.push_back(running_[k]);
      running_.erase(running_.begin() + static_cast<long>(k));
    }
    return std::nullopt;
  }

  void send(int peer, int job) override {
    ASSERT_GE(peer, 0);
    ASSERT_LT(peer, peers());
    EXPECT_GT(free_[peer], 0) << "peer " << peer << " sent more than its free slots";
    --free_[peer];
    if (job < 0) {
      ++closed_[peer];
      EXPECT_LE(closed_[peer], slots_[peer]) << "a slot of peer " << peer << " closed twice";
      return;
    }
    sent_.push_back(job);
    running_.push_back({peer, job});
  }
  void wait(std::chrono::milliseconds) override { ++waits_; }

  // Every slot closed once, nothing left running or undelivered.
  void expect_drained() const {
    for (int p = 0; p < peers(); ++p) {
      EXPECT_EQ(closed_[p], slots_[p]) << "peer " << p;
      EXPECT_EQ(free_[p], 0) << "peer " << p;
    }
    EXPECT_TRUE(running_.empty());
    EXPECT_TRUE(ready_.empty()) << "a finished job was never taken";
    EXPECT_TRUE(unannounced_.empty());
  }
  const std::vector<int>& sent() const { return sent_; }

 private:
  struct Running {
    int peer, job;
  };
  bool coin(double p) { return std::uniform_real_distribution<double>(0, 1)(rng_) < p; }
  std::size_t pick(std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }
  TransportEvent deliver() {
    const std::size_t k = pick(ready_.size());
    const Running r = ready_[k];
    ready_.erase(ready_.begin() + static_cast<long>(k));
    ++free_[r.peer];
    TransportEvent e;
    e.kind = TransportEvent::Kind::kOutcome;
    e.peer = r.peer;
    e.outcome = outcome_of(r.job);
    return e;
  }
  TransportEvent announce() {
    const std::size_t k = pick(unannounced_.size());
    const int p = unannounced_[k];
    unannounced_.erase(unannounced_.begin() + static_cast<long>(k));
    free_[p] += slots_[p];
    TransportEvent e;
    e.kind = TransportEvent::Kind::kSlots;
    e.peer = p;
    e.slots = slots_[p];
    return e;
  }

  std::vector<int> slots_;
  std::mt19937_64 rng_;
  std::vector<int> free_, closed_, unannounced_, sent_;
  std::vector<Running> running_, ready_;
  long polls_ = 0, waits_ = 0;
};

std::vector<int> jobs_in_order(int n) {
  std::vector<int> order(n);
  for (int k = 0; k < n; ++k) order[k] = k;
  std::shuffle(order.begin(), order.end(), std::mt19937(n));  // Some order other than 0..n-1.
  return order;
}

TEST(Scheduler, EveryJobComesBackOnceInAdversarialOrders) {
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const int n = 1 + static_cast<int>(seed % 40);
    const std::vector<int> order = jobs_in_order(n);
    AdversarialTransport a({1 + static_cast<int>(seed % 3)}, seed);
    AdversarialTransport b({2, 1, 3}, seed * 7919);
    std::map<int, int> recorded;
    ScheduleHooks hooks;
    hooks.record = [&](const JobOutcome& o) {
      ++recorded[o.index];
      EXPECT_EQ(o.rows, outcome_of(o.index).rows);
    };
    std::atomic<bool> stop{false};
    schedule_jobs(order, {&a, &b}, stop, hooks);
    ASSERT_EQ(static_cast<int>(recorded.size()), n) << "seed " << seed;
    for (const auto& [job, times] : recorded) EXPECT_EQ(times, 1) << "job " << job;
    std::vector<int> sent = a.sent();
    sent.insert(sent.end(), b.sent().begin(), b.sent().end());
    std::sort(sent.begin(), sent.end());
    std::vector<int> all = order;
    std::sort(all.begin(), all.end());
    EXPECT_EQ(sent, all) << "seed " << seed;
    a.expect_drained();
    b.expect_drained();
  }
}

TEST(Scheduler, JobsAreHandedOutInTheOrderGiven) {
  const std::vector<int> order = jobs_in_order(25);
  AdversarialTransport a({3}, 42);
  std::atomic<bool> stop{false};
  schedule_jobs(order, {&a}, stop, {});
  EXPECT_EQ(a.sent(), order);
  a.expect_drained();
}

TEST(Scheduler, AStopClosesEverySlotAfterTheJobsOutComeBack) {
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    AdversarialTransport a({2}, seed), b({1, 2}, seed + 1000);
    std::atomic<bool> stop{false};
    int recorded = 0;
    ScheduleHooks hooks;
    hooks.record = [&](const JobOutcome&) {
      if (++recorded == 4) stop.store(true);
    };
    schedule_jobs(jobs_in_order(100), {&a, &b}, stop, hooks);
    const int sent = static_cast<int>(a.sent().size() + b.sent().size());
    EXPECT_EQ(recorded, sent) << "seed " << seed << ": a job handed out did not come back";
    EXPECT_LE(sent, 4 + 5) << "jobs handed out after the stop";  // 5 slots in all.
    a.expect_drained();
    b.expect_drained();
  }
}

TEST(Scheduler, NoJobsClosesEverySlot) {
  AdversarialTransport a({2, 2}, 3);
  std::atomic<bool> stop{false};
  int recorded = 0;
  ScheduleHooks hooks;
  hooks.record = [&](const JobOutcome&) { ++recorded; };
  schedule_jobs({}, {&a}, stop, hooks);
  EXPECT_EQ(recorded, 0);
  a.expect_drained();
}

TEST(Scheduler, LocalThreadsAndARemotePeerShareTheJobs) {
  for (int threads : {1, 4}) {
    std::vector<std::atomic<int>> runs(60);
    for (auto& r : runs) r.store(0);
    LocalTransport local(threads, [&](int job) {
      ++runs[job];
      std::this_thread::sleep_for(std::chrono::microseconds(100 * (job % 5)));
      return outcome_of(job);
    });
    AdversarialTransport remote({2}, 99);
    std::set<int> recorded;
    ScheduleHooks hooks;
    hooks.record = [&](const JobOutcome& o) { EXPECT_TRUE(recorded.insert(o.index).second); };
    std::atomic<bool> stop{false};
    schedule_jobs(jobs_in_order(60), {&local, &remote}, stop, hooks);
    EXPECT_EQ(recorded.size(), 60u) << threads << " threads";
    int ran_locally = 0;
    for (auto& r : runs) ran_locally += r.load();
    EXPECT_EQ(ran_locally + static_cast<int>(remote.sent().size()), 60);
    remote.expect_drained();
  }
}

// A worker rank's coordinator: answers the offer and each outcome with the next job or a close,
// and delivers them late (a seeded engine holds them back over several polls).
class AdversarialLink : public WorkerLink {
 public:
  AdversarialLink(int jobs, std::uint64_t seed) : jobs_(jobs), rng_(seed) {}
  void offer(int slots) override {
    ++offers_;
    slots_ = slots;
    for (int s = 0; s < slots; ++s) answer();
  }
  std::optional<int> poll_job() override {
    if (queue_.empty() || std::uniform_int_distribution<int>(0, 3)(rng_) != 0) return std::nullopt;
    const int j = queue_.front();
    queue_.pop_front();
    return j;
  }
  void send_outcome(const JobOutcome& o) override {
    EXPECT_TRUE(outcomes_.insert(o.index).second) << "job " << o.index << " sent back twice";
    answer();
  }
  int offers_ = 0, slots_ = 0;
  std::set<int> outcomes_;

 private:
  void answer() { queue_.push_back(next_ < jobs_ ? next_++ : -1); }
  int jobs_, next_ = 0;
  std::mt19937_64 rng_;
  std::deque<int> queue_;
};

TEST(Scheduler, AWorkerRankSendsEveryJobBackBeforeItEnds) {
  for (int threads : {1, 3}) {
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      AdversarialLink link(30, seed);
      serve_jobs(link, threads, [](int job) { return outcome_of(job); });
      EXPECT_EQ(link.offers_, 1);
      EXPECT_EQ(link.slots_, threads);
      EXPECT_EQ(link.outcomes_.size(), 30u) << threads << " threads, seed " << seed;
    }
  }
}

TEST(RankMessages, AnOutcomeTravelsWhole) {
  JobOutcome o;
  o.index = 17, o.cancelled = false, o.failed = true;
  o.reason = "timeout: over 5 s of wall time, \"quoted\"\n";
  o.rows = "a,b,c\nd,e,f\n";
  o.seconds = 1.25;
  const JobOutcome back = outcome_from_message(outcome_message(o));
  EXPECT_EQ(back.index, 17);
  EXPECT_FALSE(back.cancelled);
  EXPECT_TRUE(back.failed);
  EXPECT_EQ(back.reason, o.reason);
  EXPECT_EQ(back.rows, o.rows);
  EXPECT_EQ(back.seconds, 1.25);
}

}  // namespace
}  // namespace swarmsim
