// gnuplot, run on a script in an output directory: the figures of bench, validate and campaign.
#pragma once

#include <string>
#include <vector>

namespace swarmsim {

struct FigureOutcome {
  bool drawn = false;               // True when gnuplot ran and every PNG was written.
  std::vector<std::string> files;   // The PNGs written (paths).
  std::string message;              // Why not, when drawn is false.
};

// Runs gnuplot on DIR/script_name in DIR; the script writes NAME.png.part for each of `names`,
// renamed to NAME.png only when gnuplot succeeded (else none is left).
FigureOutcome run_gnuplot(const std::string& dir, const std::string& script_name,
                          const std::vector<std::string>& names);

}  // namespace swarmsim
