// One campaign job: plan, fly or validate, and its rows (docs/campaigns.md, What a job does).
#include "experiment/campaign_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <stdexcept>

#include "common/number_format.h"
#include "experiment/campaign_results.h"
#include "experiment/validation.h"
#include "fly/flight.h"
#include "plan/feasibility.h"
#include "plan/swarm_planner.h"
#include "planners/registry.h"

namespace swarmsim {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// Thrown to stop a job: the caller cancelled it, or its time is up.
class JobStopped : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The job's stop condition: the caller's cancel or the job's deadline. `stop` is what the
// flights watch; `check()` raises it and says whether to stop.
struct JobBudget {
  JobBudget(double timeout, const std::atomic<bool>* cancel)
      : timeout(timeout), cancel(cancel),
        deadline(Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double>(timeout))) {}
  bool check() {
    if (stop.load()) return true;
    if (cancel && cancel->load()) reason = "cancelled", stop.store(true);
    else if (Clock::now() > deadline)
      reason = "timeout: over " + g6(timeout) + " s of wall time", stop.store(true);
    return stop.load();
  }
  double timeout;
  const std::atomic<bool>* cancel;
  Clock::time_point deadline;
  std::atomic<bool> stop{false};
  std::string reason;
};

// Per drone, what the flights of the job gave (one flight for fly, K for validate).
struct DroneFlown {
  int flights = 0, passed = 0, reached = 0;
  std::set<std::string> failures;
  double arrival_time = -1, min_clearance = INFINITY, min_separation = INFINITY;
  double max_cross_track = 0, max_tilt = 0;
};

// What a job produced before it ended (or failed).
struct JobWork {
  Scene scene;
  SwarmPlan plan;
  bool planned = false;
  int flights = 0, formation_pass = 0;
  std::vector<DroneFlown> flown;
  double plan_seconds = 0, fly_seconds = 0;
};

void add_flight(std::vector<DroneFlown>& out, const std::vector<DroneSummary>& drones) {
  out.resize(drones.size());
  for (std::size_t i = 0; i < drones.size(); ++i) {
    const DroneSummary& d = drones[i];
    DroneFlown& f = out[i];
    ++f.flights;
    if (d.failures.empty()) ++f.passed;
    if (d.reached_goal) ++f.reached;
    f.failures.insert(d.failures.begin(), d.failures.end());
    if (d.arrival_time >= 0) f.arrival_time = std::max(f.arrival_time, d.arrival_time);
    f.min_clearance = std::min(f.min_clearance, d.min_clearance);
    f.min_separation = std::min(f.min_separation, d.min_separation);
    f.max_cross_track = std::max(f.max_cross_track, d.max_cross_track);
    f.max_tilt = std::max(f.max_tilt, d.max_tilt_deg);
  }
}

// 1 - The plan, checked against the budget between drones and inside a formation planner's
//     search of one drone.
void plan_job(const CampaignSpec& spec, const CampaignJob& job, JobBudget& budget, JobWork& w) {
  const auto algorithm = make_algorithm(spec.planners[job.planner].algorithm, w.scene.planner);
  const auto t = Clock::now();
  try {
    w.plan = plan_swarm(w.scene, *algorithm, job.seed, {}, [&] { return budget.check(); });
  } catch (const PlanStopped&) {
    throw JobStopped(budget.reason);
  }
  w.plan_seconds = seconds_since(t);
  w.planned = true;
}

// 2a - One flight of the plan (action fly).
void fly_job(JobBudget& budget, JobWork& w) {
  FlightOptions fo;
  fo.keep_log = false, fo.keep_mjcf = false;
  fo.cancel = &budget.stop;
  fo.on_progress = [&](double, double) { budget.check(); };
  fo.departures = w.plan.departures();
  const FlightResult r = fly(w.scene, w.plan.paths(), fo);
  if (budget.stop.load()) throw JobStopped(budget.reason);
  if (!r.error.empty()) throw std::runtime_error("flight stopped: " + r.error);
  w.flights = 1;
  w.formation_pass = r.summary.pass ? 1 : 0;
  add_flight(w.flown, r.summary.drones);
}

// 2b - K flights of the plan, each with its trial's seed, on this thread (action validate).
void validate_job(const CampaignSpec& spec, JobBudget& budget, JobWork& w) {
  ValidationOptions vo;
  vo.trials = spec.trials;
  vo.seed = w.scene.disturbance.seed;
  vo.threads = 1;
  vo.cancel = &budget.stop;
  vo.on_progress = [&](int, int, int) { budget.check(); };
  vo.departures = w.plan.departures();
  const ValidationRun run = validate_plan(w.scene, w.plan.paths(), vo);
  if (budget.stop.load() || run.cancelled)
    throw JobStopped(budget.reason.empty() ? "cancelled" : budget.reason);
  for (const TrialRecord& t : run.trials) {
    if (!t.error.empty())
      throw std::runtime_error("trial " + std::to_string(t.trial + 1) + " flight stopped: " + t.error);
    ++w.flights;
    if (t.pass) ++w.formation_pass;
    add_flight(w.flown, t.drones);
  }
}

double polyline_length(const Path& p) {
  double L = 0;
  for (std::size_t j = 0; j + 1 < p.size(); ++j) L += distance(p[j + 1], p[j]);
  return L;
}

std::string joined(const std::set<std::string>& codes) {
  std::string o;
  for (const std::string& c : codes) o += (o.empty() ? "" : ";") + c;
  return o;
}

// 3 - The rows: one per drone (one without a drone when the plan did not finish).
std::string job_rows(const CampaignSpec& spec, const std::vector<CampaignScene>& scenes,
                     const CampaignJob& job, const JobOutcome& out, const JobWork& w) {
  const CampaignScene& cs = scenes[job.scene];
  const PlannerSpec& ps = spec.planners[job.planner];
  ResultRow r;
  r.job = job.index + 1, r.scene = cs.id, r.family = cs.family, r.scene_seed = cs.seed;
  r.drones = job.drones, r.obstacles = job.obstacles;
  r.planner = ps.label, r.algorithm = ps.algorithm, r.seed = job.seed;
  r.action = to_string(spec.action), r.failed = out.failed, r.reason = out.reason;
  r.plan_seconds = w.plan_seconds, r.fly_seconds = w.fly_seconds;
  if (!w.planned) return write_result_row(r) + "\n";
  std::string rows;
  for (std::size_t i = 0; i < w.plan.drones.size(); ++i) {
    const DronePlan& dp = w.plan.drones[i];
    const DroneFeasibility& fe = w.plan.feasibility[i];
    r.planned = true, r.drone = static_cast<int>(i) + 1;
    r.certified = fe.certified, r.uncertified_because = fe.why;
    r.fv = dp.cost.total, r.f_pl = dp.cost.pl, r.f_oc = dp.cost.oc, r.f_mc = dp.cost.mc;
    r.evaluations = dp.evaluations;
    r.straight_length = distance(w.scene.drones[i].goal, w.scene.drones[i].start);
    r.planned_length = polyline_length(dp.path);
    r.length_ratio = r.straight_length > 0 ? r.planned_length / r.straight_length : 1;
    r.plan_clearance = fe.min_clearance, r.plan_separation = fe.min_separation;
    r.scheduled = w.plan.scheduled;
    if (r.scheduled) {
      r.delay = w.plan.schedule.drones.at(i).delay;
      r.scheduled_arrival = w.plan.schedule.drones.at(i).arrival;
    }
    const bool has_flight = !out.failed && w.flights > 0 && i < w.flown.size();
    r.flights = has_flight ? w.flights : 0;
    if (has_flight) {
      const DroneFlown& f = w.flown[i];
      r.formation_pass = w.formation_pass, r.drone_pass = f.passed, r.failures = joined(f.failures);
      r.reached_goal = f.reached, r.arrival_time = f.arrival_time;
      r.min_clearance = f.min_clearance, r.min_separation = f.min_separation;
      r.max_cross_track = f.max_cross_track, r.max_tilt_deg = f.max_tilt;
    }
    rows += write_result_row(r) + "\n";
  }
  return rows;
}

}  // namespace

JobOutcome run_job(const CampaignSpec& spec, const std::vector<CampaignScene>& scenes,
                   const CampaignJob& job, const std::atomic<bool>* cancel) {
  const auto t0 = Clock::now();
  JobBudget budget(spec.timeout, cancel);
  JobOutcome out;
  out.index = job.index;
  JobWork w;
  try {
    w.scene = job_scene(spec, scenes, job);
    plan_job(spec, job, budget, w);
    const auto tf = Clock::now();
    if (spec.action == CampaignAction::kFly) fly_job(budget, w);
    else if (spec.action == CampaignAction::kValidate) validate_job(spec, budget, w);
    w.fly_seconds = seconds_since(tf);
  } catch (const JobStopped& e) {
    out.cancelled = std::string(e.what()) == "cancelled";
    out.failed = !out.cancelled;
    out.reason = e.what();
  } catch (const std::exception& e) {
    out.failed = true;
    out.reason = e.what();
  }
  out.seconds = seconds_since(t0);
  if (out.cancelled) return out;
  out.rows = job_rows(spec, scenes, job, out, w);
  return out;
}

}  // namespace swarmsim
