// results.csv's columns: one table that the header, the writer and the reader share.
#include "experiment/campaign_results.h"

#include <cstdlib>

#include "common/numbering.h"
#include "common/number_format.h"

namespace swarmsim {
namespace {

// A CSV field, quoted when it holds a comma, a quote or a line break (RFC 4180; a line break
// is written as a space).
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string o = "\"";
  for (char c : s) {
    if (c == '"') o += '"';
    o += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return o + "\"";
}

int to_int(const std::string& s) { return std::atoi(s.c_str()); }
double to_double(const std::string& s) { return std::strtod(s.c_str(), nullptr); }
std::uint64_t to_seed(const std::string& s) { return parse_seed_text(s).value_or(0); }

// Plan columns are empty when the plan did not finish; flight columns also without flights.
std::string planned(const ResultRow& r, const std::string& text) { return r.planned ? text : ""; }
std::string flown(const ResultRow& r, const std::string& text) {
  return r.planned && r.flights > 0 ? text : "";
}

using R = ResultRow;
using S = const std::string&;

const std::vector<ResultColumn> kColumns = {
    // The job.
    {"job", "", [](const R& r) { return std::to_string(r.job); }, [](R& r, S s) { r.job = to_int(s); }},
    {"scene", "", [](const R& r) { return csv_field(r.scene); }, [](R& r, S s) { r.scene = s; }},
    {"family", "", [](const R& r) { return r.family; }, [](R& r, S s) { r.family = s; }},
    {"scene_seed", "", [](const R& r) { return r.family == "file" ? std::string() : seed_text(r.scene_seed); },
     [](R& r, S s) { r.scene_seed = to_seed(s); }},
    {"drones", "", [](const R& r) { return std::to_string(r.drones); }, [](R& r, S s) { r.drones = to_int(s); }},
    {"obstacles", "", [](const R& r) { return std::to_string(r.obstacles); },
     [](R& r, S s) { r.obstacles = to_int(s); }},
    {"planner", "", [](const R& r) { return csv_field(r.planner); }, [](R& r, S s) { r.planner = s; }},
    {"algorithm", "", [](const R& r) { return r.algorithm; }, [](R& r, S s) { r.algorithm = s; }},
    {"seed", "", [](const R& r) { return seed_text(r.seed); }, [](R& r, S s) { r.seed = to_seed(s); }},
    {"action", "", [](const R& r) { return r.action; }, [](R& r, S s) { r.action = s; }},
    {"status", "", [](const R& r) { return std::string(r.failed ? "failed" : "ok"); },
     [](R& r, S s) { r.failed = s == "failed"; }},
    {"reason", "", [](const R& r) { return csv_field(r.reason); }, [](R& r, S s) { r.reason = s; }},
    // The drone's plan.
    {"drone", "", [](const R& r) { return planned(r, std::to_string(r.drone)); },
     [](R& r, S s) { r.planned = !s.empty(), r.drone = to_int(s); }},
    {"certified", "", [](const R& r) { return planned(r, r.certified ? "1" : "0"); },
     [](R& r, S s) { r.certified = s == "1"; }},
    {"uncertified_because", "", [](const R& r) { return planned(r, csv_field(r.uncertified_because)); },
     [](R& r, S s) { r.uncertified_because = s; }},
    {"fv", "", [](const R& r) { return planned(r, g6(r.fv)); }, [](R& r, S s) { r.fv = to_double(s); }},
    {"f_pl", "", [](const R& r) { return planned(r, g6(r.f_pl)); }, [](R& r, S s) { r.f_pl = to_double(s); }},
    {"f_oc", "", [](const R& r) { return planned(r, g6(r.f_oc)); }, [](R& r, S s) { r.f_oc = to_double(s); }},
    {"f_mc", "", [](const R& r) { return planned(r, g6(r.f_mc)); }, [](R& r, S s) { r.f_mc = to_double(s); }},
    {"evaluations", "", [](const R& r) { return planned(r, std::to_string(r.evaluations)); },
     [](R& r, S s) { r.evaluations = std::atoll(s.c_str()); }},
    {"planned_length", "m", [](const R& r) { return planned(r, f3(r.planned_length)); },
     [](R& r, S s) { r.planned_length = to_double(s); }},
    {"straight_length", "m", [](const R& r) { return planned(r, f3(r.straight_length)); },
     [](R& r, S s) { r.straight_length = to_double(s); }},
    {"length_ratio", "", [](const R& r) { return planned(r, g6(r.length_ratio)); },
     [](R& r, S s) { r.length_ratio = to_double(s); }},
    {"plan_clearance", "m", [](const R& r) { return planned(r, g6(r.plan_clearance)); },
     [](R& r, S s) { r.plan_clearance = to_double(s); }},
    {"plan_separation", "m", [](const R& r) { return planned(r, g6(r.plan_separation)); },
     [](R& r, S s) { r.plan_separation = to_double(s); }},
    // The drone in the job's flights.
    {"flights", "", [](const R& r) { return planned(r, std::to_string(r.flights)); },
     [](R& r, S s) { r.flights = to_int(s); }},
    {"formation_pass", "", [](const R& r) { return flown(r, std::to_string(r.formation_pass)); },
     [](R& r, S s) { r.formation_pass = to_int(s); }},
    {"drone_pass", "", [](const R& r) { return flown(r, std::to_string(r.drone_pass)); },
     [](R& r, S s) { r.drone_pass = to_int(s); }},
    {"failures", "", [](const R& r) { return flown(r, csv_field(r.failures)); }, [](R& r, S s) { r.failures = s; }},
    {"reached_goal", "", [](const R& r) { return flown(r, std::to_string(r.reached_goal)); },
     [](R& r, S s) { r.reached_goal = to_int(s); }},
    {"arrival_time", "s", [](const R& r) { return flown(r, g6(r.arrival_time)); },
     [](R& r, S s) { r.arrival_time = to_double(s); }},
    {"min_clearance", "m", [](const R& r) { return flown(r, g6(r.min_clearance)); },
     [](R& r, S s) { r.min_clearance = to_double(s); }},
    {"min_separation", "m", [](const R& r) { return flown(r, g6(r.min_separation)); },
     [](R& r, S s) { r.min_separation = to_double(s); }},
    {"max_cross_track", "m", [](const R& r) { return flown(r, g6(r.max_cross_track)); },
     [](R& r, S s) { r.max_cross_track = to_double(s); }},
    {"max_tilt_deg", "degrees", [](const R& r) { return flown(r, g6(r.max_tilt_deg)); },
     [](R& r, S s) { r.max_tilt_deg = to_double(s); }},
    // The drone's schedule (deconfliction "time" only).
    {"delay", "s", [](const R& r) { return r.scheduled ? g6(r.delay) : std::string(); },
     [](R& r, S s) { r.scheduled = !s.empty(), r.delay = to_double(s); }},
    {"scheduled_arrival", "s", [](const R& r) { return r.scheduled ? g6(r.scheduled_arrival) : std::string(); },
     [](R& r, S s) { r.scheduled_arrival = to_double(s); }},
    // Wall times of the job.
    {"plan_seconds", "s", [](const R& r) { return f3(r.plan_seconds); },
     [](R& r, S s) { r.plan_seconds = to_double(s); }},
    {"fly_seconds", "s", [](const R& r) { return f3(r.fly_seconds); },
     [](R& r, S s) { r.fly_seconds = to_double(s); }},
};

}  // namespace

const std::vector<ResultColumn>& result_columns() { return kColumns; }

const std::string& results_header() {
  static const std::string h = [] {
    std::string o;
    for (const ResultColumn& c : kColumns) o += (o.empty() ? "" : ",") + std::string(c.name);
    return o;
  }();
  return h;
}

std::string write_result_row(const ResultRow& row) {
  std::string o;
  for (std::size_t i = 0; i < kColumns.size(); ++i) o += (i ? "," : "") + kColumns[i].write(row);
  return o;
}

std::optional<ResultRow> read_result_row(const std::string& line) {
  std::vector<std::string> f = split_csv_line(line);
  // Rows of earlier files lack the schedule's two columns, before the two wall times: they read
  // as unscheduled.
  if (f.size() == kResultColumnsBeforeSchedule) f.insert(f.end() - 2, 2, std::string());
  if (f.size() != kColumns.size()) return std::nullopt;
  ResultRow row;
  for (std::size_t i = 0; i < f.size(); ++i) kColumns[i].read(row, f[i]);
  return row;
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') cur += '"', ++i;
      else if (c == '"') quoted = false;
      else cur += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(cur), cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

}  // namespace swarmsim
