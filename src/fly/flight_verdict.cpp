#include "fly/flight_verdict.h"

#include <algorithm>
#include <cmath>

#include "common/number_format.h"
#include "common/numbering.h"

namespace swarmsim {
namespace {

// Drone i's totals: RMS errors and goal distances; an arrival that did not last is none.
void drone_totals(const FlightInput& in, const FlightState& s, int i, DroneSummary& d) {
  const DroneTally& ty = s.monitor.tally[i];
  d.rms_tracking = std::sqrt(ty.sum_tracking2 / std::max(1LL, ty.samples));
  d.rms_cross_track = std::sqrt(ty.sum_cross2 / std::max(1LL, ty.samples));
  d.closest_goal_distance = ty.closest_goal;
  d.final_goal_distance = distance(s.monitor.positions[i], in.scene.drones[i].goal);
  // Arrived, then left (blown or fallen away): not at the goal at the end.
  if (d.reached_goal && d.final_goal_distance > in.settings.goal_tolerance) d.reached_goal = false;
}

std::string episodes(int count) { return " (" + std::to_string(count) + " contact episode(s))"; }

// The contact rules: obstacle, ground, drone.
void contact_reasons(const std::string& who, DroneSummary& s, std::vector<std::string>& why) {
  auto code = [&](const char* c) { s.failures.push_back(c); };
  if (s.contacts.drone_obstacle > 0)
    code("obstacle_contact"),
        why.push_back(who + " hit obstacle " + std::to_string(number_of(s.first_contact_obstacle)) +
                      format_doubles(" at t = %.2f s", s.first_obstacle_contact) +
                      episodes(s.contacts.drone_obstacle));
  if (s.contacts.drone_ground > 0)
    code("ground_contact"),
        why.push_back(who + format_doubles(" touched the ground at t = %.2f s", s.first_ground_contact) +
                      episodes(s.contacts.drone_ground));
  if (s.contacts.drone_drone > 0)
    code("drone_contact"),
        why.push_back(who + " touched drone " + std::to_string(number_of(s.first_contact_drone)) +
                      format_doubles(" at t = %.2f s", s.first_drone_contact) +
                      episodes(s.contacts.drone_drone));
}

// The measured rules: clearances, tilt, corridor, flying space.
void limit_reasons(const FlightSettings& fs, const std::string& who, DroneSummary& s,
                   std::vector<std::string>& why) {
  auto code = [&](const char* c) { s.failures.push_back(c); };
  if (s.min_clearance < 0)
    code("clearance"),
        why.push_back(who + format_doubles(" clearance %.2f m < 0 at t = %.2f s", s.min_clearance,
                                s.min_clearance_time) +
                      " (obstacle " + std::to_string(number_of(s.min_clearance_obstacle)) + ")");
  if (s.min_ground_clearance < 0)
    code("ground_clearance"), why.push_back(who + format_doubles(" ground clearance %.2f m < 0 at t = %.2f s",
                                                      s.min_ground_clearance,
                                                      s.min_ground_clearance_time));
  if (s.flip_time >= 0)
    code("tilt"), why.push_back(who + format_doubles(" tilted beyond %.0f degrees at t = %.2f s (at most "
                                          "%.1f degrees)",
                                          fs.tilt_limit_deg, s.flip_time, s.max_tilt_deg));
  if (s.corridor_exit_time >= 0)
    code("corridor"),
        why.push_back(who + format_doubles(" left its %.2f m corridor at t = %.2f s", fs.corridor,
                                s.corridor_exit_time) +
                      format_doubles(" (cross-track %.2f m, at most %.2f m)", s.corridor_exit_distance,
                          s.max_cross_track));
  if (s.space_exit_time >= 0)
    code("space"), why.push_back(who + format_doubles(" left the flying space at t = %.2f s", s.space_exit_time) +
                                 format_doubles(" at (%.1f, %.1f, ", s.space_exit_position.x,
                                     s.space_exit_position.y) +
                                 format_doubles("%.1f) m", s.space_exit_position.z));
}

}  // namespace

void verdict_reasons(const FlightSettings& fs, const VerdictLimits& lim, double drone_radius,
                     double sim_time, int i, DroneSummary& s, std::vector<std::string>& why) {
  const std::string who = "drone " + std::to_string(number_of(i));
  contact_reasons(who, s, why);
  limit_reasons(fs, who, s, why);
  // Separation: every drone of the pair has the code, the sentence is said once (by the first).
  if (s.min_separation < 2 * drone_radius) s.failures.push_back("separation");
  if (s.min_separation_drone > i && s.min_separation < 2 * drone_radius)
    why.push_back(who + " and drone " + std::to_string(number_of(s.min_separation_drone)) +
                  format_doubles(" came %.2f m apart (< %.2f m, two drone radii) at t = %.2f s",
                      s.min_separation, 2 * drone_radius, s.min_separation_time));
  // Under deconfliction "time": the schedule kept, and the separation it promises.
  if (lim.scheduled) {
    if (s.schedule_loss_time >= 0)
      s.failures.push_back("schedule"),
          why.push_back(who + format_doubles(" fell %.2f m off its schedule at t = %.2f s (", s.max_schedule_slip,
                                             s.schedule_loss_time) +
                        format_doubles("> %.2f m, the allowance; at most %.2f m)", lim.schedule_allowance,
                                       s.max_schedule_slip));
    const double apart = lim.schedule_separation;
    if (s.min_separation < apart && s.min_separation >= 2 * drone_radius) {
      s.failures.push_back("schedule_separation");
      if (s.min_separation_drone > i)
        why.push_back(who + " and drone " + std::to_string(number_of(s.min_separation_drone)) +
                      format_doubles(" came %.2f m apart (< %.2f m, the schedule's separation less two "
                                     "allowances) at t = %.2f s", s.min_separation, apart,
                                     s.min_separation_time));
    }
  }
  // Arrival.
  if (!s.reached_goal)
    s.failures.push_back("not_arrived"),
        why.push_back(who + format_doubles(" is not at its goal at the end, t = %.1f s (%.2f m from it, ",
                                sim_time, s.final_goal_distance) +
                      format_doubles("closest %.2f m, tolerance %.2f m)", s.closest_goal_distance,
                          fs.goal_tolerance));
}

// Reads physics, clock, monitor, drones.radius, result.error; writes result and its summary.
void conclude_flight(const FlightInput& in, FlightState& s) {
  FlightResult& r = s.result;
  FlightSummary& sum = r.summary;
  const FlightClock& clock = s.clock;
  // The time flown, the steps and the wall time.
  r.sim_time = sum.sim_time = clock.stopped ? (clock.steps - 1) * s.physics.dt : s.physics.time();
  r.steps = clock.steps;
  r.wall_seconds = sum.wall_seconds = clock.wall_seconds;
  sum.error = r.error;
  // Every drone's totals and reasons, then the error first.
  for (int i = 0; i < in.drones; ++i) {
    DroneSummary& d = sum.drones[i];
    drone_totals(in, s, i, d);
    verdict_reasons(in.settings, sum.limits, s.drones.radius, sum.sim_time, i, d, sum.reasons);
  }
  if (!r.error.empty()) sum.reasons.insert(sum.reasons.begin(), r.error);
  sum.pass = sum.reasons.empty();
}

}  // namespace swarmsim
