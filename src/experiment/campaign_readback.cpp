// results.csv rows back into jobs.
#include "experiment/campaign_readback.h"

#include <sstream>

#include "common/numbering.h"
#include "experiment/campaign_results.h"

namespace swarmsim {
namespace {

// A job's fields, from its first row.
JobRow job_of(const ResultRow& r) {
  JobRow j;
  j.family = r.family, j.planner = r.planner;
  j.drones = r.drones;
  j.failed = r.failed;
  j.reason = r.reason;
  j.key = r.scene + "/" + r.planner + "/" + seed_text(r.seed);
  j.flights = r.flights;
  j.formation_pass = r.formation_pass;
  j.plan_seconds = r.plan_seconds;
  return j;
}

// One drone's row added to its job.
void add_drone(JobRow& j, const ResultRow& r) {
  ++j.drone_rows;
  j.certified += r.certified;
  if (r.flights > 0) {
    ++j.cert_flight[r.certified][r.drone_pass == r.flights];
    std::stringstream codes(r.failures);
    for (std::string code; std::getline(codes, code, ';');)
      if (!code.empty()) ++j.failure_codes[code];
  }
  j.length_ratio_sum += r.length_ratio;
}

}  // namespace

std::vector<JobRow> read_jobs(const std::vector<std::string>& rows) {
  std::map<int, JobRow> jobs;
  std::vector<int> order;
  for (const std::string& line : rows) {
    const auto r = read_result_row(line);
    if (!r) continue;
    auto it = jobs.find(r->job);
    if (it == jobs.end()) {
      it = jobs.emplace(r->job, job_of(*r)).first;
      order.push_back(r->job);
    }
    if (r->planned) add_drone(it->second, *r);
  }
  std::vector<JobRow> out;
  for (int id : order) out.push_back(jobs[id]);
  return out;
}

}  // namespace swarmsim
