// Jobs added up: a planner's (or a planner x family's, ...) jobs, flights, certificates and
// planning times, as the summary's tables and the figures show them.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "experiment/campaign_readback.h"

namespace swarmsim {

// Failed jobs (an exception, a divergence, a timeout) are counted in `jobs` and `failed` and
// nowhere else: every other count, time and ratio is of the jobs that did not fail.
struct JobTally {
  long long jobs = 0, failed = 0, flights = 0, formation_pass = 0;
  long long drone_rows = 0, certified = 0, certified_formations = 0;  // Drones, of jobs not failed.
  long long cert_flight[2][2] = {{0, 0}, {0, 0}};  // Drones: [certified][flown safe].
  std::map<std::string, long long> failure_codes;  // Drones failed in flight, by verdict code.
  std::vector<double> plan_seconds;                // Of the jobs that did not fail (s).
  std::map<int, std::vector<double>> plan_seconds_by_size;  // The same, by swarm size.
  double ratio_sum = 0;                            // Sum of the drones' length ratios.

  void add(const JobRow& j);
  long long drones_safe() const { return cert_flight[0][1] + cert_flight[1][1]; }
  long long drones_failed() const { return cert_flight[0][0] + cert_flight[1][0]; }
  long long drones_flown() const { return drones_safe() + drones_failed(); }
  long long jobs_not_failed() const { return jobs - failed; }
};

}  // namespace swarmsim
