// summary.md of a campaign (docs/formats.md, campaign): tables by planner, family and swarm
// size, the plan certificate against the flight, why drones failed, and the failed jobs.
#pragma once

#include <string>
#include <vector>

#include "experiment/campaign_spec.h"

namespace swarmsim {

// summary.md from the rows of results.csv (header excluded).
std::string campaign_summary(const CampaignSpec& spec, const std::vector<std::string>& rows);

}  // namespace swarmsim
