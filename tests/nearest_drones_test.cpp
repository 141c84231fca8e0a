// The flight's nearest-drone search (fly/metrics.h) against all pairs, on swarms that move
// between calls, including the layouts a sweep along one axis handles worst and ties.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "fly/metrics.h"
#include "fly/step_pool.h"

namespace swarmsim {
namespace {

// All pairs: the nearest distance and, among equals, the lowest index.
void brute_force(const std::vector<Vec3>& p, std::vector<double>& dist, std::vector<int>& who) {
  const int n = static_cast<int>(p.size());
  dist.assign(n, kInfinity);
  who.assign(n, -1);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (j != i && distance(p[i], p[j]) < dist[i]) dist[i] = distance(p[i], p[j]), who[i] = j;
}

// nd.update(p) (over for_range when one is given) against all pairs.
void expect_exact(NearestDrones& nd, const std::vector<Vec3>& p,
                  const NearestDrones::ForRange* for_range = nullptr) {
  if (for_range) nd.update(p, *for_range);
  else nd.update(p);
  std::vector<double> dist;
  std::vector<int> who;
  brute_force(p, dist, who);
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_EQ(nd.distance()[i], dist[i]) << "drone " << i;
    ASSERT_EQ(nd.drone()[i], who[i]) << "drone " << i;
  }
}

// A random swarm of 2 + rng() % spread drones in a box `extent` across and a tenth as high,
// moved by up to 0.52 m at each of `calls` calls (a drone leaves the 1 m skin after two calls at
// the soonest), checked against all pairs at every call; the lists' rebuilds.
long long random_walk_checked(std::mt19937_64& rng, int spread, double extent, int calls,
                              const NearestDrones::ForRange* for_range = nullptr) {
  const int n = 2 + static_cast<int>(rng() % spread);
  std::uniform_real_distribution<double> where(0, extent), step(-0.3, 0.3);
  std::vector<Vec3> p(n);
  for (Vec3& q : p) q = {where(rng), where(rng), where(rng) / 10};
  NearestDrones nd(1.0);
  for (int call = 0; call < calls; ++call) {
    SCOPED_TRACE("call " + std::to_string(call));
    expect_exact(nd, p, for_range);
    for (Vec3& q : p) q = q + Vec3{step(rng), step(rng), step(rng)};
  }
  return nd.rebuilds();
}

TEST(NearestDronesTest, MatchesAllPairsOnMovingRandomSwarms) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const long long rebuilds = random_walk_checked(rng, 150, 200, 60);
    EXPECT_GT(rebuilds, 1) << "the lists were never made again";
    EXPECT_LE(rebuilds, 31) << "the lists were made more often than the moves ask";
  }
}

// The flight makes the lists on the step pool's threads (flight_monitor.cpp): over three
// threads, the same moving swarms give all pairs' answer at every call.
TEST(NearestDronesTest, ListsMadeOnThreadsMatchAllPairs) {
  StepPool pool(3);
  const NearestDrones::ForRange on_pool = [&](int n, const std::function<void(int, int)>& part) {
    pool.run(n, part);
  };
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 10; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    EXPECT_GT(random_walk_checked(rng, 400, 300, 40, &on_pool), 1);
  }
}

TEST(NearestDronesTest, TwoFlowsCrossingAtOneLevelAndCoincidentDrones) {
  // A line along y at x = 0 (a flow's front) and a line along x at y = 0: the layout that made
  // a sweep along one axis scan the whole front for each of its drones.
  std::vector<Vec3> p;
  for (int i = 0; i < 300; ++i) p.push_back({0, 24.0 * (i + 1), 90});
  for (int i = 0; i < 300; ++i) p.push_back({24.0 * (i + 1), 0, 90});
  p.push_back({0, 24.0, 90});  // On drone 0: distance 0.
  p.push_back({5000, 5000, 90});  // Alone, far from all.
  NearestDrones nd;
  nd.update(p);
  EXPECT_EQ(nd.distance()[600], 0.0);
  EXPECT_EQ(nd.drone()[600], 0);
  EXPECT_EQ(nd.drone()[0], 600);
  // Drone 1 has drone 0, drone 2 and drone 600 at 24 m: the lowest index wins the tie.
  EXPECT_EQ(nd.distance()[1], 24.0);
  EXPECT_EQ(nd.drone()[1], 0);
  for (int call = 0; call < 40; ++call) {
    for (int i = 0; i < 300; ++i) p[i].x += 0.075, p[300 + i].y += 0.075;
    expect_exact(nd, p);
  }
  // 3 m moved: drone 600 (not moving) is 3 m from drone 0, every other drone farther.
  EXPECT_NEAR(nd.distance()[600], 3.0, 1e-9);
  EXPECT_EQ(nd.drone()[600], 0);
}

TEST(NearestDronesTest, LoneAndPairedSwarms) {
  NearestDrones nd;
  nd.update({{1, 2, 3}});
  EXPECT_EQ(nd.distance()[0], kInfinity);
  EXPECT_EQ(nd.drone()[0], -1);
  nd.update({{0, 0, 0}, {3, 4, 0}});
  EXPECT_DOUBLE_EQ(nd.distance()[0], 5.0);
  EXPECT_EQ(nd.drone()[0], 1);
  EXPECT_EQ(nd.drone()[1], 0);
}

}  // namespace
}  // namespace swarmsim
