// runs.csv and curves.csv of a protocol run. Rows are in job order (algorithm, run, drone),
// never in completion order, so the text does not depend on the thread count; the one timing
// column (seconds) is the last, for comparisons that drop it.
#pragma once

#include <string>
#include <vector>

#include "experiment/protocol.h"
#include "experiment/summary.h"

namespace swarmsim {

// Header: algorithm,run,seed,drone,certified,fv,pl,oc,mc,evaluations,paper_fv_below_threshold,
// segment_crossings,seconds. One row per finished run x drone (runs and drones numbered from 1,
// the seed as "0x...", src/common/numbering.h); unfinished jobs are left out. certified: the
// path's certificate (plan/feasibility.h); paper_fv_below_threshold: the paper's criterion,
// FV < planner.failure_threshold.
std::string runs_csv(const Scene& scene, const ProtocolConfig& config, const ProtocolResult& result);

// Header: algorithm,drone,iteration,fv_run1,afv (iteration 0 = the initial population).
std::string curves_csv(const std::vector<AlgorithmSummary>& summaries);

}  // namespace swarmsim
