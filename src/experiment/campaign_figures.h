// The campaign's figures: success_vs_drones.png and plan_time_vs_drones.png, a panel per family
// (and one of all families together), a line per planner, one shared legend; drawn by gnuplot
// from campaign.dat with campaign.gp, both kept in DIR.
#pragma once

#include <string>
#include <vector>

#include "experiment/campaign_spec.h"
#include "experiment/gnuplot.h"

namespace swarmsim {

// The figures in `dir` from the rows of results.csv (header excluded), from the jobs that did
// not fail.
FigureOutcome write_campaign_figures(const CampaignSpec& spec, const std::vector<std::string>& rows,
                                     const std::string& dir);

}  // namespace swarmsim
