#include "fly/flight_monitor.h"

#include <algorithm>
#include <cmath>

namespace swarmsim {
namespace {

// What the monitor measures of one drone at one instant.
struct Measurement {
  Vec3 position;            // (m)
  double tracking = 0;      // Distance from the reference (m).
  double cross = 0;         // Distance to the planned polyline (m).
  double along = 0;         // Arc length to its nearest point (m), with a profile only.
  double clearance = 0;     // From the bounding sphere to the nearest obstacle surface (m).
  int obstacle = -1;        // That obstacle's index.
  double ground = 0;        // Height above the ground less the drone radius (m).
  double cos_tilt = 1;      // Cosine of the tilt.
  double separation = 0;    // To the nearest other drone (m).
  int other = -1;           // That drone's index.
  double slip = NAN;        // From its scheduled position (m); NaN without a schedule.
};

double degrees(double cos_angle) { return std::acos(std::clamp(cos_angle, -1.0, 1.0)) * 180 / M_PI; }

// The guard (m): it covers the fastest drone's travel in a step three times over, and 0.5 m more.
double contact_guard(const FlightInput& in, const FlightState& s) {
  double fastest = 0;  // (m/s)
  for (int i = 0; i < in.drones; ++i)
    fastest = std::max(fastest, norm(drone_velocity(s.physics.data_of(i), s.drones.airframes[i])));
  return 0.5 + 3 * fastest * s.physics.dt;
}

Measurement measure_drone(const FlightInput& in, const FlightState& s, int i) {
  const MonitorState& mon = s.monitor;
  const double radius = s.drones.radius;
  Measurement x;
  x.position = mon.positions[i];
  x.tracking = distance(x.position, s.drones.references[i].state().position);
  x.cross = in.options.profile_bins > 0 ? polyline_distance(x.position, in.paths[i], &x.along)
                                        : polyline_distance(x.position, in.paths[i]);
  x.clearance = obstacle_clearance(x.position, radius, in.scene.obstacles, &x.obstacle);
  x.ground = x.position.z - in.scene.lower.z - radius;
  x.cos_tilt = cos_tilt(s.physics.data_of(i), s.drones.airframes[i]);
  x.separation = mon.nearest.distance()[i];
  x.other = mon.nearest.drone()[i];
  if (!s.drones.schedules.empty()) x.slip = distance(x.position, s.drones.schedule_state(i).position);
  return x;
}

// Flown length and the tracking and cross-track errors (with the profile's bin).
void tally_errors(const FlightInput& in, const Measurement& x, DroneSummary& s, DroneTally& ty) {
  s.flown_length += distance(x.position, ty.last);
  ty.last = x.position;
  s.max_tracking = std::max(s.max_tracking, x.tracking);
  s.max_cross_track = std::max(s.max_cross_track, x.cross);
  ty.sum_tracking2 += x.tracking * x.tracking;
  ty.sum_cross2 += x.cross * x.cross;
  ++ty.samples;
  if (in.options.profile_bins > 0) {
    const int bins = in.options.profile_bins;
    const double part = x.along / std::max(s.planned_length, 1e-9);
    const int bin = std::clamp(static_cast<int>(part * bins), 0, bins - 1);
    s.cross_track_profile[bin] = std::max(s.cross_track_profile[bin], x.cross);
  }
}

// Smallest clearances and separation, largest tilt, and the first time each limit is broken
// (tilt, corridor, flying space), at simulated time t (s).
void tally_limits(const FlightInput& in, const VerdictLimits& lim, double cos_tilt_limit,
                  const Measurement& x, double t, DroneSummary& s, DroneTally& ty) {
  const Vec3 p = x.position;
  if (x.clearance < s.min_clearance) {
    s.min_clearance = x.clearance;
    s.min_clearance_time = t;
    s.min_clearance_position = p;
    s.min_clearance_obstacle = x.obstacle;
  }
  if (x.ground < s.min_ground_clearance) s.min_ground_clearance = x.ground, s.min_ground_clearance_time = t;
  if (x.cos_tilt < ty.min_cos_tilt)
    ty.min_cos_tilt = x.cos_tilt, s.max_tilt_deg = degrees(x.cos_tilt), s.max_tilt_time = t;
  if (s.flip_time < 0 && x.cos_tilt < cos_tilt_limit) s.flip_time = t;
  if (s.corridor_exit_time < 0 && x.cross > in.settings.corridor)
    s.corridor_exit_time = t, s.corridor_exit_distance = x.cross;
  bool inside = true;
  for (int a = 0; a < 3; ++a) inside &= p[a] >= lim.space_lower[a] && p[a] <= lim.space_upper[a];
  if (s.space_exit_time < 0 && !inside) s.space_exit_time = t, s.space_exit_position = p;
  if (x.separation < s.min_separation) {
    s.min_separation = x.separation;
    s.min_separation_time = t;
    s.min_separation_drone = x.other;
  }
}

// Closest approach to the goal, and arrival at time t (s). Arrival counts once the reference has
// come to the goal (a path that loops back near its start is not "arrived" at t = 0); the verdict
// also asks the drone to be there at the end (conclude_flight()).
void tally_arrival(const FlightInput& in, const ReferenceState& ref, const Measurement& x, int i,
                   double t, DroneSummary& s, DroneTally& ty) {
  const double to_goal = distance(x.position, in.scene.drones[i].goal);
  ty.closest_goal = std::min(ty.closest_goal, to_goal);
  if (!s.reached_goal && to_goal <= in.settings.goal_tolerance && ref.done) {
    s.reached_goal = true;
    s.arrival_time = t;
  }
}

// Drone i's flight.csv row at time t (s).
LogRow log_row(const FlightInput& in, const FlightState& s, const ReferenceState& ref,
               const Measurement& x, int i, double t) {
  LogRow row;
  row.time = t;
  row.drone = i;
  row.position = x.position;
  row.velocity = drone_velocity(s.physics.data_of(i), s.drones.airframes[i]);
  row.reference = ref.position;
  row.tracking_error = x.tracking;
  row.cross_track = x.cross;
  row.clearance = x.clearance;
  row.separation = x.separation;
  row.nearest_drone = x.other;
  row.ground_clearance = x.ground;
  row.tilt_deg = degrees(x.cos_tilt);
  row.wind = s.disturbance.model->wind(i);
  row.estimate_error = s.disturbance.model->position_estimate_error(i);
  row.waiting = t < in.options.departure(i);
  row.schedule_slip = x.slip;
  return row;
}

}  // namespace

// Reads physics, drones, disturbance.model; writes monitor, result.summary.drones, result.log.
void measure(const FlightInput& in, FlightState& s, bool stats, bool log) {
  const double t = s.physics.time();
  MonitorState& mon = s.monitor;
  FlightSummary& sum = s.result.summary;
  // Every drone's position and nearest other drone.
  for (int i = 0; i < in.drones; ++i) mon.positions[i] = drone_position(s.physics.data_of(i), s.drones.airframes[i]);
  mon.nearest.update(mon.positions, [&](int n, const std::function<void(int, int)>& part) {
    for_drone_parts(s, n, part);
  });
  // Whether any hull could touch anything in the coming step: its bounding sphere within the
  // guard of an obstacle, the ground, or another drone's sphere.
  const double guard = contact_guard(in, s);
  const bool rows = log && in.options.keep_log;
  mon.guard = guard;
  mon.touch.assign(in.drones, 0);
  mon.near_drone.assign(in.drones, 0);
  if (rows) mon.rows.resize(in.drones);
  for_drone_parts(s, in.drones, [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      const Measurement x = measure_drone(in, s, i);
      const ReferenceState& ref = s.drones.references[i].state();
      mon.near_drone[i] = x.separation - 2 * s.drones.radius < 2 * guard;
      mon.touch[i] = x.clearance < guard || x.ground < guard || mon.near_drone[i];
      // The statistics of the summary.
      if (stats) {
        DroneSummary& ds = sum.drones[i];
        DroneTally& ty = mon.tally[i];
        tally_errors(in, x, ds, ty);
        tally_limits(in, sum.limits, mon.cos_tilt_limit, x, t, ds, ty);
        tally_arrival(in, ref, x, i, t, ds, ty);
        if (!std::isnan(x.slip)) {
          if (x.slip > ds.max_schedule_slip) ds.max_schedule_slip = x.slip, ds.max_schedule_slip_time = t;
          if (ds.schedule_loss_time < 0 && x.slip > sum.limits.schedule_allowance) ds.schedule_loss_time = t;
        }
      }
      if (rows) mon.rows[i] = log_row(in, s, ref, x, i, t);
    }
  });
  mon.contact_possible = false;
  for (int i = 0; i < in.drones; ++i) mon.contact_possible |= mon.touch[i] != 0;
  // The rows of flight.csv, in drone order.
  if (rows) s.result.log.insert(s.result.log.end(), mon.rows.begin(), mon.rows.end());
}

}  // namespace swarmsim
