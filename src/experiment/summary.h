// Per-algorithm aggregates of a finished protocol: the numbers behind the paper's Tables 5-12
// and the figures, computed once and shared by tables.md, curves.csv and the plots.
#pragma once

#include <string>
#include <vector>

#include "experiment/protocol.h"

namespace swarmsim {

struct AlgorithmSummary {
  std::string name;
  int runs = 0;
  int drones = 0;
  // Final FV of each drone of each run, [drone][run - 1].
  std::vector<std::vector<double>> fv;
  // Formation FV of each run: the sum of its drones' FV, [run - 1].
  std::vector<double> formation_fv;
  std::vector<double> afv;     // AFV per drone: mean over runs of the final FV.
  double formation_afv = 0;    // Mean formation FV (= sum of the drones' AFV).
  // Curves per drone, [drone][t], t = 0 (initial population) .. T.
  std::vector<std::vector<double>> run1_curve;  // Best FV so far in run 1.
  std::vector<std::vector<double>> afv_curve;   // Mean over runs of the curves as recorded.
  int last_iteration = 0;      // T: the curves' last index.
  // AMI per drone: first t >= 20 with |AFV(t-20) - AFV(t)| < 0.001, -1 when never reached.
  std::vector<int> ami;
  double formation_ami = 0;    // Mean of the drones' AMI, a never-reached drone counted as T.
  bool formation_ami_censored = false;  // True when some drone never reached the criterion.
  std::vector<int> failures;   // Failure number per drone: runs with FV >= threshold.
  int failure_total = 0;       // Over all drones and runs.
  double failure_rate = 0;     // failure_total / (runs x drones).
  std::vector<double> formation_seconds;  // Wall time of each run's formation (s).
  double mean_seconds = 0;     // Mean formation running time (s).
  double mean_evaluations = 0; // Mean cost evaluations per formation.
  // Segment check (not in the cost): per drone, total crossing segments over the runs.
  std::vector<int> crossing_segments;
  int paths_crossing = 0;          // Paths (run x drone) with at least one crossing segment.
  int paths_crossing_passed = 0;   // Of those, paths that still pass the FV failure test.
  // Certified (check_feasibility, docs/peers.md): paths, runs whose every path is certified, and
  // runs whose every path is certified and below the failure threshold ("certified success").
  int certified_paths = 0, certified_runs = 0, certified_success_runs = 0;
  // Formation length ratio of each run: sum of path lengths / sum of start-goal distances.
  std::vector<double> length_ratio;
  double mean_length_ratio = 0;
};

// Summaries in the order of config.algorithms. Every record must be done.
std::vector<AlgorithmSummary> summarize(const Scene& scene, const ProtocolConfig& config,
                                        const ProtocolResult& result);

}  // namespace swarmsim
