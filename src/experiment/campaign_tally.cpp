// Adding a job to a tally.
#include "experiment/campaign_tally.h"

namespace swarmsim {

void JobTally::add(const JobRow& j) {
  ++jobs;
  for (int c = 0; c < 2; ++c)
    for (int f = 0; f < 2; ++f) cert_flight[c][f] += j.cert_flight[c][f];
  for (const auto& [code, n] : j.failure_codes) failure_codes[code] += n;
  if (j.failed) ++failed;
  flights += j.flights;
  formation_pass += j.formation_pass;
  drone_rows += j.drone_rows;
  certified += j.certified;
  if (!j.failed && j.drone_rows > 0 && j.certified == j.drone_rows) ++certified_formations;
  if (!j.failed) plan_seconds.push_back(j.plan_seconds);
  ratio_sum += j.length_ratio_sum;
}

}  // namespace swarmsim
