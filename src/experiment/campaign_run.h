// Running one campaign job: plan, then fly once or validate with K flights, within the job's
// wall-time budget; the outcome is the job's rows of results.csv.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "experiment/campaign_jobs.h"
#include "experiment/campaign_spec.h"

namespace swarmsim {

struct JobOutcome {
  int index = 0;
  bool cancelled = false;  // Stopped by the caller's cancel: not a result, run it again.
  bool failed = false;     // Exception, divergence or timeout: recorded with `reason`.
  std::string reason;
  std::string rows;        // results.csv lines of this job (no header), '\n'-terminated.
  double seconds = 0;      // Wall time of the job (s).
};

// Runs one job: plan, then fly or validate. Never throws; a failure is in the outcome.
JobOutcome run_job(const CampaignSpec& spec, const std::vector<CampaignScene>& scenes,
                   const CampaignJob& job, const std::atomic<bool>* cancel);

}  // namespace swarmsim
