#include "experiment/summary.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "experiment/statistics.h"

namespace swarmsim {

namespace {

// 1 - Run r's final values, failures, crossings, certificates, length ratio and time.
void add_run(AlgorithmSummary& s, const RunRecord& rec, int r, double threshold) {
  const int runs = s.runs, drones = s.drones;
  if (!rec.done) throw std::logic_error("summarize: run not finished");
  s.formation_seconds.push_back(rec.plan.seconds);
  s.mean_evaluations += static_cast<double>(rec.plan.evaluations()) / runs;
  bool all_certified = true, all_succeeded = true;
  double length = 0, direct = 0;
  for (int d = 0; d < drones; ++d) {
    const Path& p = rec.plan.drones[d].path;
    for (std::size_t j = 0; j + 1 < p.size(); ++j) length += distance(p[j], p[j + 1]);
    if (!p.empty()) direct += distance(p.front(), p.back());
    const bool ok = static_cast<std::size_t>(d) < rec.certified.size() && rec.certified[d];
    s.certified_paths += ok;
    all_certified &= ok;
    all_succeeded &= ok && rec.plan.drones[d].cost.total < threshold;
  }
  s.certified_runs += all_certified;
  s.certified_success_runs += all_succeeded;
  const double ratio = direct > 0 ? length / direct : NAN;  // NAN: no paths recorded
  s.length_ratio.push_back(ratio);
  s.mean_length_ratio += ratio / runs;
  for (int d = 0; d < drones; ++d) {
    const DronePlan& dp = rec.plan.drones[d];
    const double f = dp.cost.total;
    const bool failed = f >= threshold;
    s.fv[d][r - 1] = f;
    s.formation_fv[r - 1] += f;
    s.failures[d] += failed;
    s.crossing_segments[d] += rec.crossings[d];
    if (rec.crossings[d] > 0) {
      ++s.paths_crossing;
      s.paths_crossing_passed += !failed;
    }
    // 2 - Curves as recorded: entry t is the FV of the path the algorithm would return after
    // iteration t (the best so far for the optimisers that keep their best point; the
    // cmaes-shortcut's can rise). A running minimum would credit a run with an FV its
    // answer never had; as recorded, AFV(T) is the mean final FV.
    if (r == 1) s.run1_curve[d] = dp.curve;
    auto& acc = s.afv_curve[d];
    if (acc.empty()) acc.assign(dp.curve.size(), 0.0);
    for (std::size_t t = 0; t < dp.curve.size() && t < acc.size(); ++t) acc[t] += dp.curve[t] / runs;
  }
}

// 3 - Means, AMI, rates, once every run is in.
void finish(AlgorithmSummary& s) {
  const int drones = s.drones;
  for (int d = 0; d < drones; ++d) {
    s.afv.push_back(mean(s.fv[d]));
    s.failure_total += s.failures[d];
    const int t = minimum_iteration(s.afv_curve[d]);
    s.ami.push_back(t);
    const int last = static_cast<int>(s.afv_curve[d].size()) - 1;
    s.last_iteration = std::max(s.last_iteration, last);
    s.formation_ami += static_cast<double>(t >= 0 ? t : last) / drones;
    s.formation_ami_censored |= t < 0;
  }
  s.formation_afv = mean(s.formation_fv);
  s.failure_rate = static_cast<double>(s.failure_total) / (static_cast<double>(s.runs) * drones);
  s.mean_seconds = mean(s.formation_seconds);
}

}  // namespace

std::vector<AlgorithmSummary> summarize(const Scene& scene, const ProtocolConfig& config,
                                        const ProtocolResult& result) {
  const int runs = config.runs;
  const int drones = static_cast<int>(scene.drones.size());
  std::vector<AlgorithmSummary> out;
  for (int a = 0; a < static_cast<int>(config.algorithms.size()); ++a) {
    AlgorithmSummary s;
    s.name = config.algorithms[a];
    s.runs = runs;
    s.drones = drones;
    s.fv.assign(drones, std::vector<double>(runs));
    s.formation_fv.assign(runs, 0.0);
    s.failures.assign(drones, 0);
    s.crossing_segments.assign(drones, 0);
    s.run1_curve.resize(drones);
    s.afv_curve.resize(drones);
    for (int r = 1; r <= runs; ++r)
      add_run(s, result.records[result.index(a, r, runs)], r, scene.planner.failure_threshold);
    finish(s);
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace swarmsim
