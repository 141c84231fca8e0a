#include "experiment/validation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <thread>

#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/number_format.h"
#include "common/numbering.h"
#include "common/rng.h"
#include "experiment/statistics.h"
#include "experiment/worker_pool.h"
#include "fly/flight.h"

namespace swarmsim {
namespace fs = std::filesystem;
namespace {

constexpr double kNone = std::numeric_limits<double>::infinity();

// Numbers for CSV: full precision (15 significant digits), empty for "none" (+inf: no obstacle
// or no other drone).
std::string num(double v) { return std::isfinite(v) ? significant(v, 15) : std::string(); }

bool any_contact(const DroneSummary& d) {
  return d.contacts.drone_obstacle + d.contacts.drone_ground + d.contacts.drone_drone > 0;
}

// What a trial tells of one drone (or, combined, of the formation).
struct Outcome {
  bool reached = false, contact = false, close = false, crowded = false, pass = false;
};

Outcome outcome(const DroneSummary& d, double drone_radius, double safety_distance) {
  Outcome o;
  o.reached = d.reached_goal;
  o.contact = any_contact(d);
  o.close = d.min_clearance < drone_radius;
  o.crowded = d.min_separation < safety_distance;
  o.pass = d.failures.empty();
  return o;
}

// What a trial tells of the formation: every drone reached and passed (and the flight ran to
// its end), some drone touched something, came close or crowded another.
Outcome formation_outcome(const TrialRecord& t, double drone_radius, double safety_distance) {
  Outcome o;
  o.reached = o.pass = true;
  for (const DroneSummary& d : t.drones) {
    const Outcome od = outcome(d, drone_radius, safety_distance);
    o.reached &= od.reached, o.contact |= od.contact, o.close |= od.close,
        o.crowded |= od.crowded, o.pass &= od.pass;
  }
  o.pass &= t.error.empty();
  return o;
}

// The closest call of a trial: the smallest clearance of any drone to an obstacle or the ground.
double trial_clearance(const TrialRecord& t) {
  double c = kNone;
  for (const DroneSummary& d : t.drones)
    c = std::min({c, d.min_clearance, d.min_ground_clearance});
  return c;
}

int drones_in_contact(const TrialRecord& t) {
  int k = 0;
  for (const DroneSummary& d : t.drones) k += any_contact(d);
  return k;
}

// Whether trial a is worse than b: failed before passed, then more drones in contact, then the
// closer call.
bool worse(const TrialRecord& a, const TrialRecord& b) {
  if (a.pass != b.pass) return !a.pass;
  const int ca = drones_in_contact(a), cb = drones_in_contact(b);
  if (ca != cb) return ca > cb;
  return trial_clearance(a) < trial_clearance(b);
}

}  // namespace

std::uint64_t trial_seed(std::uint64_t base, int trial) {
  return derive_seed(base, static_cast<std::uint64_t>(trial));
}

namespace {

// Flies jobs 0..count-1 on `threads` workers: job k flies paths_of(k) on departures_of(k) with
// seed_of(k) (with the shared `model` when given). Finished jobs in order; the rest (cancelled) are left unfinished.
std::vector<TrialRecord> run_flights(const Scene& scene, int count,
                                     const std::function<const std::vector<Path>&(int)>& paths_of,
                                     const std::function<std::uint64_t(int)>& seed_of,
                                     const std::function<const std::vector<double>&(int)>& departures_of,
                                     const mjModel* model, int threads, int profile_bins,
                                     const std::function<void(int, int, int)>& on_progress,
                                     const std::atomic<bool>* cancel) {
  std::vector<TrialRecord> records(count);
  // Each flight writes its own record; a flight stopped part-way by a cancel is not kept.
  auto run = [&](int k) {
    FlightOptions fo;
    fo.disturbance_seed = seed_of(k);
    fo.departures = departures_of(k);
    fo.keep_log = false;
    fo.keep_mjcf = false;
    fo.model = model;
    fo.profile_bins = profile_bins;
    fo.cancel = cancel;
    TrialRecord& t = records[k];
    t.trial = k;
    t.seed = *fo.disturbance_seed;
    FlightResult r = fly(scene, paths_of(k), fo);
    if (cancel && cancel->load()) return;
    t.finished = true;
    t.pass = r.summary.pass;
    t.error = r.error;
    t.sim_time = r.sim_time;
    t.wall_seconds = r.wall_seconds;
    t.drones = std::move(r.summary.drones);
    t.reasons = std::move(r.summary.reasons);
  };
  int done = 0, failed = 0;
  RunEachHooks hooks;
  hooks.stop = cancel;
  hooks.finished = [&](int k) {
    if (!records[k].finished) return;
    ++done;
    failed += records[k].pass ? 0 : 1;
    if (on_progress) on_progress(done, count, failed);
  };
  run_each(count, threads, run, hooks);
  return records;
}

int worker_count(int asked, int jobs) {
  const int threads =
      asked > 0 ? asked : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, std::min(threads, jobs));
}

}  // namespace

ValidationRun validate_plan(const Scene& scene, const std::vector<Path>& paths,
                            const ValidationOptions& options) {
  if (options.trials < 1) throw InputError("options", "--trials", "must be >= 1");
  ValidationRun run;
  run.asked = options.trials;
  // The model is compiled once and shared read-only; the input is checked before any thread
  // starts.
  const ModelPtr model = compile_flight_model(scene, paths, false);
  run.drone_radius =
      model->geom_rbound[mj_name2id(model.get(), mjOBJ_GEOM, (drone_name(0) + "_hull").c_str())];
  check_airframe_can_fly(scene);
  run.scheduled = scene.planner.deconfliction == Deconfliction::kTime;
  run.threads = worker_count(options.threads, options.trials);
  const auto wall_start = std::chrono::steady_clock::now();
  std::vector<TrialRecord> records = run_flights(
      scene, options.trials, [&](int) -> const std::vector<Path>& { return paths; },
      [&](int k) { return trial_seed(options.seed, k); },
      [&](int) -> const std::vector<double>& { return options.departures; }, model.get(),
      run.threads, options.profile_bins, options.on_progress, options.cancel);
  run.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  for (TrialRecord& t : records)
    if (t.finished) run.trials.push_back(std::move(t));
  run.cancelled = static_cast<int>(run.trials.size()) < options.trials;
  return run;
}

std::vector<TrialRecord> fly_plans(const Scene& scene, const std::vector<std::vector<Path>>& plans,
                                   const std::vector<std::vector<double>>& departures,
                                   const std::vector<std::uint64_t>& seeds, int threads,
                                   const std::function<void(int, int, int)>& on_progress,
                                   const std::atomic<bool>* cancel) {
  if (plans.size() != seeds.size() || plans.size() != departures.size())
    throw std::logic_error("fly_plans: one seed and one schedule per plan");
  check_airframe_can_fly(scene);
  const int count = static_cast<int>(plans.size());
  return run_flights(
      scene, count, [&](int k) -> const std::vector<Path>& { return plans[k]; },
      [&](int k) { return seeds[k]; },
      [&](int k) -> const std::vector<double>& { return departures[k]; }, nullptr,
      worker_count(threads, count), 0,
      on_progress, cancel);
}

std::string trials_csv(const ValidationRun& run) {
  std::string o =
      "trial,seed,drone,reached,arrival_time,min_clearance,min_ground_clearance,min_separation,"
      "max_cross_track,max_tilt_deg,contacts,verdict,reasons,max_schedule_slip\n";
  for (const TrialRecord& t : run.trials)
    for (std::size_t i = 0; i < t.drones.size(); ++i) {
      const DroneSummary& d = t.drones[i];
      std::string reasons;
      if (!t.error.empty()) reasons = "stopped";  // The simulation diverged (validation.json).
      for (const std::string& c : d.failures) reasons += (reasons.empty() ? "" : ";") + c;
      // Trials and drones by their numbers (from 1), the seed as "0x..." (src/common/numbering.h).
      o += std::to_string(number_of(t.trial)) + "," + seed_text(t.seed) + "," +
           std::to_string(number_of(i)) + "," +
           (d.reached_goal ? "1" : "0") + "," + (d.reached_goal ? num(d.arrival_time) : "") + "," +
           num(d.min_clearance) + "," + num(d.min_ground_clearance) + "," +
           num(d.min_separation) + "," + num(d.max_cross_track) + "," + num(d.max_tilt_deg) + "," +
           std::to_string(d.contacts.drone_obstacle + d.contacts.drone_ground +
                          d.contacts.drone_drone) +
           "," + (d.failures.empty() && t.error.empty() ? "pass" : "fail") + "," + reasons + "," +
           (run.scheduled ? num(d.max_schedule_slip) : "") + "\n";
    }
  return o;
}

namespace {

nlohmann::ordered_json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json proportion(long long k, long long n) {
  const Interval ci = wilson_interval(k, n);
  return {{"value", n > 0 ? static_cast<double>(k) / n : 0.0},
          {"count", k},
          {"of", n},
          {"ci95", {ci.lower, ci.upper}}};
}

nlohmann::ordered_json percentiles(std::vector<double> v) {
  std::vector<double> finite;
  for (double x : v)
    if (std::isfinite(x)) finite.push_back(x);
  if (finite.empty()) return nullptr;
  return {{"min", *std::min_element(finite.begin(), finite.end())},
          {"p1", quantile(finite, 0.01)},
          {"p5", quantile(finite, 0.05)},
          {"p50", quantile(finite, 0.50)},
          {"p95", quantile(finite, 0.95)}};
}

// The run's header fields: what was flown, how many trials, how fast, and the definitions.
void validation_header(nlohmann::ordered_json& j, const Scene& scene, const ValidationRun& run,
                       const ValidationOptions& options, const std::string& paths_file) {
  const int n = static_cast<int>(scene.drones.size());
  const long long trials = static_cast<long long>(run.trials.size());
  j["scene"] = scene.name;
  j["paths"] = paths_file;
  j["disturbance"] = describe(scene.disturbance);
  j["seed"] = seed_text(options.seed);
  j["trials_asked"] = run.asked;
  j["trials_finished"] = trials;
  j["complete"] = !run.cancelled;
  j["threads"] = run.threads;
  j["wall_seconds"] = run.wall_seconds;
  double drone_seconds = 0;
  for (const TrialRecord& t : run.trials) drone_seconds += t.sim_time * n;
  j["flights_per_second"] = run.wall_seconds > 0 ? trials / run.wall_seconds : 0.0;
  j["drone_seconds_per_second"] = run.wall_seconds > 0 ? drone_seconds / run.wall_seconds : 0.0;
  j["drone_radius"] = run.drone_radius;
  j["safety_distance"] = scene.planner.safety_distance;
  j["definitions"] = {
      {"reach_goal", "came within flight.goal_tolerance of the goal"},
      {"contact", "MuJoCo reported a contact with an obstacle, the ground or another drone"},
      {"clearance_below_radius", "minimum obstacle clearance (hull sphere to surface) < drone_radius"},
      {"separation_below_sd", "minimum distance to another drone < planner.safety_distance"},
      {"pass", "the flight verdict passed (docs/flight.md)"}};
}

// One block of proportions and clearance percentiles over the trials; take(t, o, c, gc) gives a
// trial's outcome and its obstacle and ground clearances (m).
template <typename Take>
nlohmann::ordered_json outcome_block(const ValidationRun& run, Take&& take) {
  const long long trials = static_cast<long long>(run.trials.size());
  long long reached = 0, contact = 0, close = 0, crowded = 0, pass = 0;
  std::vector<double> clearance, ground;
  for (const TrialRecord& t : run.trials) {
    Outcome o;
    double c = kNone, gc = kNone;
    take(t, o, c, gc);
    reached += o.reached, contact += o.contact, close += o.close, crowded += o.crowded,
        pass += o.pass;
    clearance.push_back(c);
    ground.push_back(gc);
  }
  return nlohmann::ordered_json{{"p_reach_goal", proportion(reached, trials)},
                                {"p_contact", proportion(contact, trials)},
                                {"p_clearance_below_radius", proportion(close, trials)},
                                {"p_separation_below_sd", proportion(crowded, trials)},
                                {"p_pass", proportion(pass, trials)},
                                {"min_clearance", percentiles(clearance)},
                                {"min_ground_clearance", percentiles(ground)}};
}

// The formation's block, then one block per drone.
void validation_outcomes(nlohmann::ordered_json& j, const Scene& scene, const ValidationRun& run) {
  const int n = static_cast<int>(scene.drones.size());
  const double sd = scene.planner.safety_distance;
  j["formation"] = outcome_block(run, [&](const TrialRecord& t, Outcome& o, double& c, double& gc) {
    o = formation_outcome(t, run.drone_radius, sd);
    for (const DroneSummary& d : t.drones)
      c = std::min(c, d.min_clearance), gc = std::min(gc, d.min_ground_clearance);
  });
  j["drones"] = nlohmann::ordered_json::array();
  for (int i = 0; i < n; ++i) {
    nlohmann::ordered_json b = outcome_block(run, [&](const TrialRecord& t, Outcome& o, double& c, double& gc) {
      o = outcome(t.drones[i], run.drone_radius, sd);
      c = t.drones[i].min_clearance, gc = t.drones[i].min_ground_clearance;
    });
    b["drone"] = number_of(i);
    j["drones"].push_back(b);
  }
}

// The worst trial: failed ones first, then the most drones in contact, then the closest call.
void validation_worst_trial(nlohmann::ordered_json& j, const Scene& scene, const ValidationRun& run,
                            const std::string& paths_file) {
  const int n = static_cast<int>(scene.drones.size());
  const TrialRecord* worst = nullptr;
  for (const TrialRecord& t : run.trials)
    if (!worst || worse(t, *worst)) worst = &t;
  if (!worst) return;
  int drone = 0;
  auto closest = [](const DroneSummary& d) { return std::min(d.min_clearance, d.min_ground_clearance); };
  for (int i = 0; i < n; ++i)
    if (closest(worst->drones[i]) < closest(worst->drones[drone])) drone = i;
  const double c = trial_clearance(*worst);
  j["worst_trial"] = {
      {"trial", number_of(worst->trial)},
      {"seed", seed_text(worst->seed)},
      {"ranked_by", "failed first, then drones in contact, then the smallest clearance to an "
                    "obstacle or the ground"},
      {"clearance", std::isfinite(c) ? nlohmann::ordered_json(c) : nlohmann::ordered_json(nullptr)},
      {"min_clearance", finite_or_null(worst->drones[drone].min_clearance)},
      {"min_ground_clearance", finite_or_null(worst->drones[drone].min_ground_clearance)},
      {"drone", number_of(drone)},
      {"drones_in_contact", drones_in_contact(*worst)},
      {"verdict", worst->pass ? "pass" : "fail"},
      {"reasons", worst->reasons},
      {"replay", "swarmsim fly " + scene.source + " --paths " + paths_file +
                     " --disturbance-seed " + seed_text(worst->seed)}};
}

}  // namespace

std::string validation_json(const Scene& scene, const ValidationRun& run,
                            const ValidationOptions& options, const std::string& paths_file) {
  // Header, outcome blocks and the worst trial, then the first 50 failed trials.
  nlohmann::ordered_json j;
  validation_header(j, scene, run, options, paths_file);
  validation_outcomes(j, scene, run);
  validation_worst_trial(j, scene, run, paths_file);
  nlohmann::ordered_json failed = nlohmann::ordered_json::array();
  for (const TrialRecord& t : run.trials)
    if (!t.pass && failed.size() < 50)
      failed.push_back({{"trial", number_of(t.trial)}, {"seed", seed_text(t.seed)}});
  j["failed_trials"] = failed;
  return j.dump(2) + "\n";
}

std::string validation_text(const Scene& scene, const ValidationRun& run) {
  const long long trials = static_cast<long long>(run.trials.size());
  long long pass = 0, reached = 0, contact = 0;
  for (const TrialRecord& t : run.trials) {
    const Outcome o = formation_outcome(t, run.drone_radius, scene.planner.safety_distance);
    pass += o.pass, reached += o.reached, contact += o.contact;
  }
  auto line = [&](const char* what, long long k) {
    const Interval ci = wilson_interval(k, trials);
    return std::string("  ") + what + ": " + std::to_string(k) + " of " + std::to_string(trials) +
           format_doubles(" (%.1f %%; 95 %% CI %.1f-%.1f %%)\n", trials > 0 ? 100.0 * k / trials : 0.0,
               100 * ci.lower, 100 * ci.upper);
  };
  std::string o = "  " + std::to_string(trials) + " trial(s) of " + scene.name + " (" +
                  describe(scene.disturbance) + ")\n";
  o += line("formation passes the verdict", pass);
  o += line("every drone reaches its goal", reached);
  o += line("any contact", contact);
  return o;
}

namespace {

// The figures' data, one block per drone, and the ranges the script needs.
struct ValidationFigureData {
  std::string cdf, env;
  double p95_top = 0;  // Largest 95th percentile of the cross-track (m), for the y range.
  double lowest = 0, closest_median = kNone;  // The CDF's x range (m).
};

// 1 - Data: one block per drone.
ValidationFigureData validation_figure_data(const ValidationRun& run,
                                            const ValidationOptions& options, int n) {
  ValidationFigureData f;
  std::string& cdf = f.cdf;
  std::string& env = f.env;
  // The CDF's x range: from the lowest clearance (or minus one radius) to three times the
  // smallest drone median, so the drones that come close are readable; farther ones run off
  // the right edge (they are safe by a wide margin).
  f.lowest = -run.drone_radius;
  for (int i = 0; i < n; ++i) {
    std::vector<double> c;
    for (const TrialRecord& t : run.trials)
      if (std::isfinite(t.drones[i].min_clearance)) c.push_back(t.drones[i].min_clearance);
    std::sort(c.begin(), c.end());
    if (!c.empty()) {
      f.lowest = std::min(f.lowest, c.front());
      f.closest_median = std::min(f.closest_median, quantile(c, 0.5));
    }
    cdf += "# drone " + std::to_string(number_of(i)) + ": min clearance (m), fraction of trials <= it\n";
    for (std::size_t k = 0; k < c.size(); ++k)
      cdf += format_doubles("%.6g %.6g\n", c[k], static_cast<double>(k + 1) / c.size());
    if (c.empty()) cdf += "0 0\n";
    cdf += "\n\n";
    env += "# drone " + std::to_string(number_of(i)) +
           ": fraction of path length, median, 95th percentile, largest cross-track (m)\n";
    for (int b = 0; b < options.profile_bins; ++b) {
      std::vector<double> v;
      for (const TrialRecord& t : run.trials)
        if (static_cast<int>(t.drones[i].cross_track_profile.size()) == options.profile_bins)
          v.push_back(t.drones[i].cross_track_profile[b]);
      if (v.empty()) continue;
      f.p95_top = std::max(f.p95_top, quantile(v, 0.95));
      env += format_doubles("%.6g %.6g ", (b + 0.5) / options.profile_bins, quantile(v, 0.5)) +
             format_doubles("%.6g %.6g\n", quantile(v, 0.95), *std::max_element(v.begin(), v.end()));
    }
    env += "\n\n";
  }
  return f;
}

// 2 - The script; drone colours as in the videos (src/common/palette.h).
std::string validation_figure_script(const ValidationRun& run, const Scene& scene, int n,
                                     const ValidationFigureData& f) {
  const double lowest = f.lowest, closest_median = f.closest_median;
  std::string o = "# Generated by swarmsim validate; run `gnuplot validation.gp` in this folder.\n";
  o += "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) { set terminal pngcairo size 1200,700 "
       "font 'Sans,11' } else { set terminal png size 1200,700 }\n";
  o += "set grid\nset key outside right\n";
  o += "array C[8] = ['#ff8c00', '#1acbff', '#ff40cc', '#d4c400', '#4fcf2a', '#b380ff', '#555555', "
       "'#4073ff']\n";
  o += "D = " + std::to_string(n) + "\n";
  // Past 8 drones the colours repeat: only the first 8 get a legend entry.
  o += "title_of(d) = d < 8 ? sprintf('drone %d', d + 1) : ''\n";  // Block d: drone d + 1.
  const std::string k = std::to_string(run.trials.size());
  const double radius = run.drone_radius, corridor = scene.flight.corridor;
  o += "set output 'clearance_cdf.png.part'\n"
       "set title 'Minimum obstacle clearance per drone over " + k +
       " trials (CDF); red: contact (0), orange: one drone radius'\n"
       "set xlabel 'minimum clearance, hull sphere to obstacle surface (m)'\n"
       "set ylabel 'fraction of trials'\nset yrange [0:1.02]\n" +
       (std::isfinite(closest_median)
            ? "set xrange [" + significant(lowest - 0.05 * std::fabs(lowest), 6) + ":" +
                  significant(std::max(3 * closest_median, 5 * radius), 6) + "]\n"
            : std::string()) +
       "set label 1 'drones farther off run past the right edge' at graph 0.98, graph 0.04 right\n"
       "set arrow 1 from 0, graph 0 to 0, graph 1 nohead lw 2 lc rgb 'red' front\n"
       "set arrow 2 from " + significant(radius, 6) + ", graph 0 to " + significant(radius, 6) +
       ", graph 1 nohead lw 1 dt 2 lc rgb '#ff8800' front\n"
       "plot for [d=0:D-1] 'clearance_cdf.dat' index d using 1:2 with steps lw 2 lc rgb C[d%8+1] "
       "title title_of(d)\n"
       "unset arrow\nunset label 1\nset xrange [*:*]\n";
  // The y range shows the corridor and the typical envelope; a crash's outliers are clipped
  // (their values are in cross_track_envelope.dat).
  const double top = std::max(1.5 * corridor, 1.3 * f.p95_top);
  o += "set output 'cross_track_envelope.png.part'\n"
       "set title 'Cross-track error along the path over " + k +
       " trials: median (thick), 95th percentile (thin), largest (dashed); black: the " +
       significant(corridor, 3) + " m corridor'\n"
       "set xlabel 'fraction of the planned path length'\nset ylabel 'cross-track error (m)'\n"
       "set yrange [0:" + significant(top, 6) + "]\n"
       "plot for [d=0:D-1] 'cross_track_envelope.dat' index d using 1:2 with lines lw 3 "
       "lc rgb C[d%8+1] title title_of(d), "
       "for [d=0:D-1] '' index d using 1:3 with lines lw 1 lc rgb C[d%8+1] notitle, "
       "for [d=0:D-1] '' index d using 1:4 with lines lw 1 dt 2 lc rgb C[d%8+1] notitle, " +
       significant(corridor, 6) + " with lines lw 2 dt 3 lc rgb 'black' title 'corridor'\n";
  o += "unset output\n";
  return o;
}

}  // namespace

FigureOutcome write_validation_figures(const ValidationRun& run, const ValidationOptions& options,
                                       const Scene& scene, const std::string& dir) {
  // The data files, then the script, then gnuplot.
  if (run.trials.empty()) return {false, {}, "no trial finished"};
  ensure_output_dir(dir);
  const fs::path d(dir);
  const int n = run.trials.empty() ? 0 : static_cast<int>(run.trials[0].drones.size());
  const ValidationFigureData f = validation_figure_data(run, options, n);
  write_file_atomic((d / "clearance_cdf.dat").string(), f.cdf);
  write_file_atomic((d / "cross_track_envelope.dat").string(), f.env);
  write_file_atomic((d / "validation.gp").string(), validation_figure_script(run, scene, n, f));
  return run_gnuplot(dir, "validation.gp", {"clearance_cdf", "cross_track_envelope"});
}

}  // namespace swarmsim
