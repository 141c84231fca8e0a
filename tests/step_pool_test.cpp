// The flight's step pool (fly/step_pool.h): every drone's index handed out once per run, over
// many runs in a row, with more threads than cores, and a chunk's exception reaching the caller.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "fly/step_pool.h"

namespace swarmsim {
namespace {

TEST(StepPoolTest, EveryIndexOnceInEveryRun) {
  for (int threads : {2, 3, 5}) {
    StepPool pool(threads);
    EXPECT_EQ(pool.threads(), threads);
    for (int n : {0, 1, 15, 16, 17, 100, 1000, 4099}) {
      std::vector<int> visits(n, 0);
      for (int run = 0; run < 200; ++run)
        pool.run(n, [&](int begin, int end) {
          ASSERT_LE(0, begin);
          ASSERT_LE(begin, end);
          ASSERT_LE(end, n);
          for (int i = begin; i < end; ++i) ++visits[i];
        });
      for (int i = 0; i < n; ++i) ASSERT_EQ(visits[i], 200) << "n = " << n << ", index " << i;
    }
  }
}

// A flight alternates runs of different chunk counts (its drones in chunks of 16 or more, then
// its physics parts one by one): a worker late from one run must never take a chunk of the next.
// (A pool that read the chunk count apart from the claim word took part 3 twice within 50,000
// runs, three times out of three.)
TEST(StepPoolTest, RunsOfDifferentChunkCountsInTurn) {
  StepPool pool(3);
  std::vector<int> drones(40), parts(8);
  for (int run = 0; run < 300000; ++run) {
    std::fill(drones.begin(), drones.end(), 0);
    std::fill(parts.begin(), parts.end(), 0);
    pool.run(40, [&](int begin, int end) {  // 3 chunks
      for (int i = begin; i < end; ++i) ++drones[i];
    });
    pool.run(8, [&](int begin, int end) {  // 8 chunks
      for (int i = begin; i < end; ++i) ++parts[i];
    }, 1);
    for (int i = 0; i < 40; ++i) ASSERT_EQ(drones[i], 1) << "run " << run << ", drone " << i;
    for (int i = 0; i < 8; ++i) ASSERT_EQ(parts[i], 1) << "run " << run << ", part " << i;
  }
}

TEST(StepPoolTest, AChunksExceptionReachesTheCaller) {
  StepPool pool(2);
  EXPECT_THROW(pool.run(1000, [](int begin, int end) {
                 if (begin <= 700 && 700 < end) throw std::runtime_error("drone 700");
               }),
               std::runtime_error);
  // The pool still works after it.
  int total = 0;
  std::vector<int> seen(50, 0);
  pool.run(50, [&](int begin, int end) {
    for (int i = begin; i < end; ++i) seen[i] = 1;
  });
  for (int v : seen) total += v;
  EXPECT_EQ(total, 50);
}

TEST(StepPoolTest, DefaultThreadsBySwarmSize) {
  EXPECT_EQ(default_flight_threads(10), 1);
  EXPECT_EQ(default_flight_threads(299), 1);
  EXPECT_GE(default_flight_threads(300), 1);
}

}  // namespace
}  // namespace swarmsim
