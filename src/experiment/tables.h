// tables.md: the paper's Tables 5-12 rebuilt from a protocol run, the paper's surviving values
// beside ours, and the statistics the paper does not give (median, IQR, rank-sum tests,
// segment crossings).
#pragma once

#include <string>
#include <vector>

#include "experiment/protocol.h"
#include "experiment/summary.h"

namespace swarmsim {

struct BenchInfo {
  std::string command;   // The command line that produced the run.
  double seconds = 0;    // Wall time of the whole protocol (s).
  int threads = 1;       // Worker threads used.
};

// Whether `scene` is the paper's (its stated 16 km cube and the five drones of its Table 1, as
// scenes/paper.toml, translated or not): only there are the paper's values shown beside ours.
bool is_paper_scene(const Scene& scene);

// tables.md: the certificate's table first, then the paper's Tables 5-12 (with the paper's
// values on its scene), then the statistics the paper does not give.
std::string tables_markdown(const Scene& scene, const ProtocolConfig& config,
                            const std::vector<AlgorithmSummary>& summaries, const BenchInfo& info);

}  // namespace swarmsim
