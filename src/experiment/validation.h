// Closed-loop validation (swarmsim validate): K independent flights of one plan, each with its own
// disturbance seed, and the odds they give: per drone and for the formation, the probability of
// reaching the goal, of any contact, of an obstacle clearance below the drone radius, of a
// separation below the planner's safety distance, and of passing the verdict, each with a 95 %
// Wilson interval; clearance percentiles; the worst trial and its seed (docs/disturbance.md).
//
// Trial n (numbered from 1 in trials.csv and validation.json) flies with seed trial_seed(S, n - 1):
// `swarmsim fly SCENE --paths P --disturbance-seed <that seed>` replays it exactly. Trials run on worker threads, one mjData each (experiment/worker_pool.h), sharing one
// compiled model; a trial's result depends on its seed alone, so the outputs are the same for any
// thread count.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "experiment/figures.h"
#include "fly/flight_log.h"
#include "plan/cost.h"
#include "scene/scene.h"

namespace swarmsim {

// The disturbance seed of trial k (0-based) of a validation with base seed `base`.
std::uint64_t trial_seed(std::uint64_t base, int trial);

struct ValidationOptions {
  int trials = 100;            // K >= 1.
  std::uint64_t seed = 1;      // Base seed S.
  int threads = 0;             // Worker threads, 0 = every core.
  int profile_bins = 100;      // Bins of path length for the cross-track envelope.
  std::vector<double> departures;  // The plan's schedule (s a drone; empty: all at 0).
  // Called after each finished trial, from the thread that called validate_plan.
  std::function<void(int done, int total, int failed)> on_progress;
  // When set and true: no new trial starts, running ones stop; the finished ones are kept.
  const std::atomic<bool>* cancel = nullptr;
};

struct TrialRecord {
  int trial = 0;               // Index (0-based; the outputs write its number, index + 1).
  std::uint64_t seed = 0;
  bool finished = false;       // False when cancelled before the end.
  bool pass = false;           // The flight verdict.
  std::string error;           // The flight stopped early (divergence): why.
  double sim_time = 0, wall_seconds = 0;  // (s)
  std::vector<DroneSummary> drones;
  std::vector<std::string> reasons;  // The verdict's reasons.
};

struct ValidationRun {
  std::vector<TrialRecord> trials;  // Finished ones, in trial order.
  int asked = 0;                    // K.
  int threads = 1;                  // Used.
  double wall_seconds = 0;
  bool cancelled = false;
  double drone_radius = 0;          // Of the model flown (m).
  bool scheduled = false;           // Under deconfliction "time": trials.csv gives each drone's
                                    // largest schedule slip.
};

// Flies the trials. Throws InputError for paths that do not fit the scene, as fly() does.
ValidationRun validate_plan(const Scene& scene, const std::vector<Path>& paths,
                            const ValidationOptions& options);

// Flies each of `plans` once, plan k on its schedule departures[k] (empty: every drone at 0) with
// disturbance seed seeds[k], on `threads` workers (0 = every core): bench --fly. Records in plan
// order; `finished` false for those a cancel skipped.
std::vector<TrialRecord> fly_plans(const Scene& scene, const std::vector<std::vector<Path>>& plans,
                                   const std::vector<std::vector<double>>& departures,
                                   const std::vector<std::uint64_t>& seeds, int threads,
                                   const std::function<void(int done, int total, int failed)>& on_progress = {},
                                   const std::atomic<bool>* cancel = nullptr);

// trials.csv: one row per finished trial and drone.
std::string trials_csv(const ValidationRun& run);

// validation.json: the odds, intervals, percentiles and the worst trial.
std::string validation_json(const Scene& scene, const ValidationRun& run,
                            const ValidationOptions& options, const std::string& paths_file);

// A few lines for the terminal.
std::string validation_text(const Scene& scene, const ValidationRun& run);

// clearance_cdf.png (CDF of each drone's minimum obstacle clearance over the trials) and
// cross_track_envelope.png (median, 95th percentile and largest cross-track error along each
// drone's path), drawn by gnuplot in `dir`.
FigureOutcome write_validation_figures(const ValidationRun& run, const ValidationOptions& options,
                                       const Scene& scene, const std::string& dir);

}  // namespace swarmsim
