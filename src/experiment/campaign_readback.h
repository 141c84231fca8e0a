// results.csv read back job by job: what the summary and the figures count.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace swarmsim {

// One job, from its rows.
struct JobRow {
  std::string family, planner;
  int drones = 0;
  bool failed = false;
  std::string reason, key;  // key: SCENE/PLANNER/SEED.
  int flights = 0, formation_pass = 0;
  int drone_rows = 0, certified = 0;
  // Drones by plan certificate and flight: [certified][flown safe in every flight].
  int cert_flight[2][2] = {{0, 0}, {0, 0}};
  std::map<std::string, int> failure_codes;  // Drones that failed in flight, by verdict code.
  double plan_seconds = 0;
  double length_ratio_sum = 0;
};

// The jobs of results.csv rows (header excluded), in the order their first rows come. Rows
// whose field count is not the header's are skipped.
std::vector<JobRow> read_jobs(const std::vector<std::string>& rows);

}  // namespace swarmsim
