// Adding a job to a tally.
#include "experiment/campaign_tally.h"

namespace swarmsim {

void JobTally::add(const JobRow& j) {
  ++jobs;
  if (j.failed) {
    ++failed;
    return;
  }
  for (int c = 0; c < 2; ++c)
    for (int f = 0; f < 2; ++f) cert_flight[c][f] += j.cert_flight[c][f];
  for (const auto& [code, n] : j.failure_codes) failure_codes[code] += n;
  flights += j.flights;
  formation_pass += j.formation_pass;
  drone_rows += j.drone_rows;
  certified += j.certified;
  if (j.drone_rows > 0 && j.certified == j.drone_rows) ++certified_formations;
  plan_seconds.push_back(j.plan_seconds);
  plan_seconds_by_size[j.drones].push_back(j.plan_seconds);
  ratio_sum += j.length_ratio_sum;
}

}  // namespace swarmsim
