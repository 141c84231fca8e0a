// The paper's figures as PNG, drawn by gnuplot from data files and a script written here:
//   fv_run1.png     FV over iterations of run 1, per algorithm and drone (Figs 5, 11)
//   afv.png         AFV over iterations, mean of the runs (Figs 8, 12)
//   paths_2d.png    top view of run 1's paths, obstacles to scale (Figs 6, 9)
//   paths_3d.png    3D view of the same, equal axes (Figs 7, 10)
//   ami.png, failures.png, running_time.png   bar charts (Figs 13, 14, 15)
// Each PNG is drawn to a .part name and renamed when gnuplot succeeds.
#pragma once

#include <string>
#include <vector>

#include "experiment/gnuplot.h"
#include "experiment/protocol.h"
#include "experiment/summary.h"

namespace swarmsim {

// Writes DIR/*.dat and DIR/figures.gp, then runs gnuplot in DIR (created if needed).
FigureOutcome write_figures(const Scene& scene, const ProtocolConfig& config,
                            const std::vector<AlgorithmSummary>& summaries,
                            const ProtocolResult& result, const std::string& dir);

}  // namespace swarmsim
