// What the ranks of a campaign send each other, as text: rank 0 sends every worker rank the
// campaign once (the campaign file and the scene texts: no shared file system is assumed), and
// each worker rank sends back the outcome of every job it ran.
#pragma once

#include <string>
#include <vector>

#include "experiment/campaign.h"

namespace swarmsim {

// A campaign as every rank holds it.
struct CampaignWork {
  CampaignSpec spec;
  std::vector<CampaignScene> scenes;
  std::vector<CampaignJob> jobs;
};

// The setup message, and the campaign a worker rank rebuilds from it (its jobs made again by
// make_jobs, so they match rank 0's).
std::string setup_message(const CampaignWork& work);
CampaignWork work_from_setup(const std::string& message);

std::string outcome_message(const JobOutcome& outcome);
JobOutcome outcome_from_message(const std::string& message);

}  // namespace swarmsim
