// results.csv of a campaign: one row per job and drone, its columns declared once, in one table
// (name, unit, writer, reader) that the header, the writer and the reader all use. The columns'
// meanings are in docs/formats.md (campaign).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace swarmsim {

// One row: the job, then the drone's plan (absent when the plan did not finish), then what the
// job's flights gave that drone (absent without flights), then the job's wall times.
struct ResultRow {
  // The job.
  int job = 0;                 // Job number, from 1.
  std::string scene, family;   // Scene id; generated family or "file".
  std::uint64_t scene_seed = 0;  // Generated scenes only (written empty for a file).
  int drones = 0, obstacles = 0;
  std::string planner, algorithm;  // Label and registry name.
  std::uint64_t seed = 0;      // Planning seed.
  std::string action;          // plan | fly | validate
  bool failed = false;
  std::string reason;
  // The drone's plan.
  bool planned = false;        // False: every plan and flight column is empty.
  int drone = 0;               // From 1.
  bool certified = false;
  std::string uncertified_because;
  double fv = 0, f_pl = 0, f_oc = 0, f_mc = 0;  // FV and its parts (eqs 6-11).
  long long evaluations = 0;
  double planned_length = 0, straight_length = 0, length_ratio = 1;  // (m), (m), ratio.
  double plan_clearance = 0, plan_separation = 0;                    // (m)
  // The drone in the job's flights.
  int flights = 0;             // 0: the flight columns after `flights` are empty.
  int formation_pass = 0, drone_pass = 0, reached_goal = 0;  // Flights with each.
  std::string failures;        // Verdict codes, ';'-separated.
  double arrival_time = -1;    // (s), -1 if never.
  double min_clearance = 0, min_separation = 0, max_cross_track = 0;  // (m)
  double max_tilt_deg = 0;     // (degrees)
  // Wall times of the job (s).
  double plan_seconds = 0, fly_seconds = 0;
  // Under deconfliction "time" (docs/schedule.md): the drone's delay and its scheduled arrival
  // (s). The job's makespan is the largest arrival, its undelayed makespan the largest
  // arrival - delay (a delayed track is the undelayed one shifted), its total delay their sum.
  bool scheduled = false;      // False: both columns empty.
  double delay = 0, scheduled_arrival = 0;
};

// results.csv rows of files written before the schedule's two columns (which come before the
// two wall times, still last) hold this many fields.
constexpr std::size_t kResultColumnsBeforeSchedule = 37;

// One column of results.csv.
struct ResultColumn {
  const char* name;
  const char* unit;  // "" for counts, names and flags.
  std::string (*write)(const ResultRow&);
  void (*read)(ResultRow&, const std::string&);
};

// The columns, in file order.
const std::vector<ResultColumn>& result_columns();

// The header of results.csv (the column names, comma-separated).
const std::string& results_header();

// One line of results.csv (no line break); fields quoted as RFC 4180 asks.
std::string write_result_row(const ResultRow& row);

// A line of results.csv read back; nullopt when its field count is not the header's.
std::optional<ResultRow> read_result_row(const std::string& line);

// Splits one CSV line of results.csv (RFC 4180 quoting).
std::vector<std::string> split_csv_line(const std::string& line);

}  // namespace swarmsim
