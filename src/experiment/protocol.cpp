#include "experiment/protocol.h"

#include <chrono>
#include <memory>

#include "common/rng.h"
#include "experiment/segment_check.h"
#include "experiment/worker_pool.h"
#include "planners/registry.h"

namespace swarmsim {

std::uint64_t run_seed(std::uint64_t base, int run) {
  return derive_seed(base, static_cast<std::uint64_t>(run));
}

ProtocolResult run_protocol(const Scene& scene, const ProtocolConfig& config,
                            const std::atomic<bool>& stop, const ProtocolProgress& progress,
                            double interval) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  // 1 - Build every algorithm first: a bad name fails before any work.
  std::vector<std::unique_ptr<Algorithm>> algorithms;
  for (const auto& name : config.algorithms)
    algorithms.push_back(make_algorithm(name, scene.planner));
  const int runs = config.runs;
  const int total = static_cast<int>(algorithms.size()) * runs;

  ProtocolResult result;
  result.records.resize(static_cast<std::size_t>(total));

  // 2 - The worker pool runs each job into its own record; progress is reported from this
  //     thread after each finished job and every `interval` seconds.
  auto elapsed = [&]() { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  int done = 0;
  auto run = [&](int job) {
    RunRecord rec;
    rec.algorithm = job / runs;
    rec.run = job % runs + 1;
    rec.plan = plan_swarm(scene, *algorithms[rec.algorithm], run_seed(config.seed, rec.run));
    for (const auto& d : rec.plan.drones) rec.crossings.push_back(segment_crossings(scene, d.path));
    for (const auto& f : rec.plan.feasibility) rec.certified.push_back(f.certified);
    rec.done = true;
    result.records[static_cast<std::size_t>(job)] = std::move(rec);  // own slot: no race
  };
  RunEachHooks hooks;
  hooks.stop = &stop;
  hooks.tick_seconds = interval;
  hooks.finished = [&](int) {
    ++done;
    if (progress) progress(done, total, elapsed());
  };
  hooks.tick = [&] {
    if (progress) progress(done, total, elapsed());
  };
  run_each(total, config.threads, run, hooks);

  result.finished = done;
  result.stopped = done < total;
  result.seconds = elapsed();
  if (progress) progress(done, total, result.seconds);
  return result;
}

}  // namespace swarmsim
