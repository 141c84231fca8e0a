// summary.md: the campaign's jobs added up per planner, family and swarm size.
#include "experiment/campaign_summary.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "common/number_format.h"
#include "experiment/campaign_tally.h"
#include "experiment/statistics.h"

namespace swarmsim {
namespace {

// The jobs added up every way the tables show them.
struct Tallies {
  std::vector<std::string> planners, families;  // In the campaign's order, as met.
  std::set<int> sizes;
  std::map<std::string, JobTally> by_planner;
  std::map<std::pair<std::string, std::string>, JobTally> by_family, by_size;
  std::map<std::tuple<std::string, std::string, int>, JobTally> by_cell;  // planner, family, drones
};

Tallies tally(const CampaignSpec& spec, const std::vector<JobRow>& jobs) {
  Tallies t;
  for (const PlannerSpec& p : spec.planners) t.planners.push_back(p.label);
  for (const JobRow& j : jobs) {
    t.by_family[{j.planner, j.family}].add(j);
    t.by_size[{j.planner, std::to_string(j.drones)}].add(j);
    t.by_cell[{j.planner, j.family, j.drones}].add(j);
    t.by_planner[j.planner].add(j);
    if (std::find(t.families.begin(), t.families.end(), j.family) == t.families.end())
      t.families.push_back(j.family);
    t.sizes.insert(j.drones);
  }
  return t;
}

std::string percent_ci(long long k, long long n) {
  if (n == 0) return "-";
  const Interval ci = wilson_interval(k, n);
  char b[96];
  std::snprintf(b, sizeof b, "%.1f %% [%.1f, %.1f] (%lld/%lld)", 100.0 * k / n, 100 * ci.lower,
                100 * ci.upper, k, n);
  return b;
}

// Planning time p50 / p90 of the jobs that did not fail, for each swarm size apart: jobs of
// different sizes take times of different scales, and a median pooled over them describes none.
std::string plan_times(const JobTally& g) {
  if (g.plan_seconds_by_size.empty()) return "-";
  std::string o;
  for (const auto& [n, seconds] : g.plan_seconds_by_size)
    o += (o.empty() ? "" : "; ") + std::string("n=") + std::to_string(n) + ": " + f3(median(seconds)) +
         " / " + f3(quantile(seconds, 0.9));
  return o;
}

// One row of the tables by planner, by family and by size.
std::string tally_row(const std::string& a, const std::string& b, const JobTally& g, bool flown) {
  std::string r = "| " + a + " | " + b + " | " + std::to_string(g.jobs) + " | " +
                  std::to_string(g.failed) + " | ";
  if (flown)
    r += percent_ci(g.formation_pass, g.flights) + " | " +
         (g.drones_flown() ? number_text("%.1f %%", 100.0 * g.drones_safe() / g.drones_flown()) : "-") + " | ";
  r += percent_ci(g.certified_formations, g.jobs_not_failed()) + " | " +
       (g.drone_rows ? number_text("%.1f %%", 100.0 * g.certified / g.drone_rows) : "-") + " | ";
  r += plan_times(g) + " | ";
  r += (g.drone_rows ? number_text("%.3f", g.ratio_sum / g.drone_rows) : "-") + " |\n";
  return r;
}

// 1 - The title, what the jobs did, and what every column means.
std::string preamble(const CampaignSpec& spec, std::size_t jobs) {
  std::ostringstream o;
  std::string what;
  if (spec.action == CampaignAction::kValidate)
    what = " (" + std::to_string(spec.trials) + " flights a job" +
           (spec.turbulence.empty() ? "" : ", turbulence " + spec.turbulence) + ")";
  else if (spec.action == CampaignAction::kFly && !spec.turbulence.empty())
    what = " (turbulence " + spec.turbulence + ")";
  o << "# Campaign " << spec.name << "\n\n"
    << jobs << " jobs, action " << to_string(spec.action) << what << ", planning seeds "
    << spec.seed_first << " to " << spec.seed_last << ".\n\n";
  o << "Formation flown safe: every drone of the formation passes the flight verdict "
       "(docs/flight.md); a job's flights are one (fly) or its trials (validate). Certified: "
       "every path meets the plan certificate. Drones flown safe: drones that pass in every "
       "flight of their job. Plan time is per job (the whole formation). "
       "Length ratio: planned length over the straight start-goal distance, mean over drones. "
       "Failed jobs (exception, divergence, timeout) are counted in jobs and failed jobs only: "
       "every other column is of the jobs that did not fail. Plan time p50 / p90 is given for "
       "each swarm size n apart.\n\n";
  return o.str();
}

// 2 - By planner, by planner and family, by planner and swarm size.
std::string group_tables(Tallies& t, bool flown) {
  const std::string head =
      std::string(flown ? "jobs | failed jobs | formation flown safe, 95 % CI | drones flown safe | "
                        : "jobs | failed jobs | ") +
      "formation certified, 95 % CI | drones certified | plan time p50 / p90 (s) | length ratio |\n";
  std::string rule = "|---|---|";  // planner, family (or drones), then the head's columns.
  for (char c : head)
    if (c == '|') rule += "---|";
  rule += "\n";
  std::ostringstream o;
  o << "## By planner\n\n| planner | families | " << head << rule;
  for (const std::string& p : t.planners)
    if (t.by_planner.count(p)) o << tally_row(p, "all", t.by_planner[p], flown);
  o << "\n## By planner and family\n\n| planner | family | " << head << rule;
  for (const std::string& f : t.families)
    for (const std::string& p : t.planners)
      if (t.by_family.count({p, f})) o << tally_row(p, f, t.by_family[{p, f}], flown);
  o << "\n## By planner and swarm size\n\n| planner | drones | " << head << rule;
  for (int n : t.sizes)
    for (const std::string& p : t.planners)
      if (t.by_size.count({p, std::to_string(n)}))
        o << tally_row(p, std::to_string(n), t.by_size[{p, std::to_string(n)}], flown);
  return o.str();
}

// 3 - Every (family, swarm size) at a glance: the success the figure shows, as numbers.
std::string cell_table(const Tallies& t, bool flown) {
  std::vector<std::pair<std::string, int>> cells;
  for (const std::string& f : t.families)
    for (int n : t.sizes)
      for (const std::string& p : t.planners)
        if (t.by_cell.count({p, f, n})) {
          cells.push_back({f, n});
          break;
        }
  std::ostringstream o;
  o << "\n## " << (flown ? "Formation flown safe" : "Formation certified")
    << " by family and swarm size\n\nSuccesses of jobs (and %), failed jobs left out.\n\n| planner |";
  for (const auto& [f, n] : cells) o << " " << f << " " << n << " |";
  o << "\n|---|";
  for (std::size_t i = 0; i < cells.size(); ++i) o << "---|";
  o << "\n";
  for (const std::string& p : t.planners) {
    o << "| " << p << " |";
    for (const auto& [f, n] : cells) {
      const auto it = t.by_cell.find({p, f, n});
      if (it == t.by_cell.end()) {
        o << " - |";
        continue;
      }
      const JobTally& g = it->second;
      const long long k = flown ? g.formation_pass : g.certified_formations;
      const long long m = flown ? g.flights : g.jobs - g.failed;
      o << " " << k << "/" << m << (m ? number_text(" (%.0f %%)", 100.0 * k / m) : "") << " |";
    }
    o << "\n";
  }
  return o.str();
}

// 4 - Per planner: how the plan certificate foretold the flight, drone by drone.
std::string certificate_table(Tallies& t) {
  std::ostringstream o;
  o << "\n## Plan certificate against flight (drones)\n\n"
       "A certified drone that fails in flight is the tracker's or the physics' doing (or a "
       "conflict in time the certificate does not see); an uncertified one that flies safe was "
       "lucky, or the certificate's margins are wider than the flight needed.\n\n"
       "| planner | drones flown | certified, flown safe | certified, failed in flight | "
       "not certified, flown safe | not certified, failed in flight |\n|---|---|---|---|---|---|\n";
  auto share = [](long long k, long long n) {
    return std::to_string(k) + (n ? number_text(" (%.1f %%)", 100.0 * k / n) : "");
  };
  for (const std::string& p : t.planners) {
    if (!t.by_planner.count(p)) continue;
    const JobTally& g = t.by_planner[p];
    const long long n = g.drones_flown();
    o << "| " << p << " | " << n << " | " << share(g.cert_flight[1][1], n) << " | "
      << share(g.cert_flight[1][0], n) << " | " << share(g.cert_flight[0][1], n) << " | "
      << share(g.cert_flight[0][0], n) << " |\n";
  }
  return o.str();
}

// 5 - Why drones failed in flight: a drone counts once under each verdict code it received.
std::string failure_code_table(Tallies& t) {
  std::set<std::string> codes;
  for (const std::string& p : t.planners)
    if (t.by_planner.count(p))
      for (const auto& [code, n] : t.by_planner[p].failure_codes) codes.insert(code);
  if (codes.empty()) return "";
  // The verdict's codes (docs/flight.md), contacts first; any other code after them.
  std::vector<std::string> order;
  for (const char* c : {"obstacle_contact", "ground_contact", "drone_contact", "clearance",
                        "ground_clearance", "separation", "corridor", "tilt", "space", "not_arrived"})
    if (codes.erase(c)) order.push_back(c);
  order.insert(order.end(), codes.begin(), codes.end());
  std::ostringstream o;
  o << "\n## Why drones failed in flight\n\nDrones that failed in a flight, by the verdict's "
       "codes (docs/flight.md); one drone usually has several (a contact, then a tilt and no "
       "arrival).\n\n| planner | drones failed |";
  for (const std::string& c : order) o << " " << c << " |";
  o << "\n|---|---|";
  for (std::size_t i = 0; i < order.size(); ++i) o << "---|";
  o << "\n";
  for (const std::string& p : t.planners) {
    if (!t.by_planner.count(p)) continue;
    const JobTally& g = t.by_planner[p];
    o << "| " << p << " | " << g.drones_failed() << " |";
    for (const std::string& c : order) {
      const auto it = g.failure_codes.find(c);
      o << " " << (it == g.failure_codes.end() ? 0 : it->second) << " |";
    }
    o << "\n";
  }
  return o.str();
}

// 6 - The failed jobs and why (the first 30).
std::string failed_jobs(const std::vector<JobRow>& jobs) {
  int failed = 0;
  for (const JobRow& j : jobs) failed += j.failed;
  if (failed == 0) return "";
  std::ostringstream o;
  o << "\n## Failed jobs\n\n";
  int shown = 0;
  for (const JobRow& j : jobs)
    if (j.failed && shown++ < 30) o << "- " << j.key << ": " << j.reason << "\n";
  if (failed > 30) o << "- ... and " << failed - 30 << " more (results.csv, status = failed)\n";
  return o.str();
}

}  // namespace

std::string campaign_summary(const CampaignSpec& spec, const std::vector<std::string>& rows) {
  const std::vector<JobRow> jobs = read_jobs(rows);
  const bool flown = spec.action != CampaignAction::kPlan;
  Tallies t = tally(spec, jobs);
  std::string md = preamble(spec, jobs.size()) + group_tables(t, flown) + cell_table(t, flown);
  if (flown) md += certificate_table(t) + failure_code_table(t);
  return md + failed_jobs(jobs);
}

}  // namespace swarmsim
