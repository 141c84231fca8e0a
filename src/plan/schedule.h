// Separation in space and time (docs/schedule.md): each drone's scheduled position, the 4-D
// certificate that keeps every two of them apart at every instant, and the deconfliction that
// delays departures until it holds.
//
// A drone's scheduled position is its flight reference (plan/reference.h) run on the flight's
// clock: at its start until its departure, then along its path as the flight advances it (pace 1,
// the physics step reproduced, the partial step after the departure included), at its goal from
// its arrival on. The certificate samples it at knots every h = K steps (K = 0.25 s / step) and
// bounds what lies between: between two knots each position is within a_max h^2 / 8 of the line
// through them (|p''| <= a_max), so two drones' distance is at least the closest approach of the
// two linear motions less a_max h^2 / 4, found in closed form. Pairs are found by a grid over
// space whose cells hold, in time order, the knot intervals of the drones that pass them: the
// work is linear in the knots for separated flows, not quadratic in the drones.
#pragma once

#include <string>
#include <vector>

#include "common/vec3.h"
#include "plan/cost.h"
#include "plan/reference.h"
#include "scene/scene.h"

namespace swarmsim {

struct ScheduleRules {
  double allowance = 0;     // How far a drone may be from its scheduled position (m):
                            // planner.schedule_allowance, by default half the corridor (the
                            // verdict holds it to that).
  double drone_radius = 0;  // The certificate's drone radius (m).
  double separation = 0;    // Scheduled positions of two drones at least this apart at every
                            // instant (m): max(planner.safety_distance, 2 (allowance + radius)).
  int knot_steps = 0;       // Physics steps between knots, K.
  double knot = 0;          // h = K * flight.timestep (s).
  double slack = 0;         // What two drones' distance may dip between knots: a_max h^2 / 4 (m).
  double reach = 0;         // The farthest a scheduled position moves in a knot: cruise h (m).
  double step = 0;          // flight.timestep (s).
};

ScheduleRules schedule_rules(const Scene& scene);

// A drone's scheduled positions at the knots t_k = k h: q[k - first] for k in [first, last()],
// q.front() before (waiting at the start), q.back() after (at the goal).
struct ScheduledTrack {
  long first = 0;
  std::vector<Vec3> q;
  double arrival = 0;  // When the reference comes to rest on the goal (s).

  long last() const { return first + static_cast<long>(q.size()) - 1; }
  Vec3 at(long k) const {
    if (k <= first) return q.front();
    const long i = k - first;
    return i < static_cast<long>(q.size()) ? q[i] : q.back();
  }
  // The same track departing `knots` knots of h s later (exact: the same stepping, shifted).
  ScheduledTrack delayed(long knots, double knot) const;
};

ScheduledTrack scheduled_track(const Path& path, double departure, const ReferenceLimits& limits,
                               const ScheduleRules& rules);

struct DroneSchedule {
  double departure = 0;       // (s after the flight's start)
  double delay = 0;           // Its departure less the one asked (s).
  double arrival = 0;         // Its reference at rest on the goal (s).
  // The smallest scheduled distance to another drone, a lower bound (m), with that drone (-1:
  // none within twice the separation, and then min_separation is that range) and when (s).
  double min_separation = 0;
  int neighbour = -1;
  double time = 0;
  bool certified = false;     // min_separation >= rules.separation.
  std::string why;            // Empty when certified, else the rule, the neighbour and the time.
  const char* offset = "";    // "up", "down", "left" or "right" when deconflict() moved its path
                              // aside (ScheduleReport::paths), else "".
};

struct ScheduleReport {
  ScheduleRules rules;
  std::vector<DroneSchedule> drones;
  double makespan = 0;            // Latest arrival (s).
  double undelayed_makespan = 0;  // The same on the departures asked (s).
  double total_delay = 0;         // Sum of the delays (s).
  double max_delay = 0;           // Largest delay (s).
  int delayed = 0;                // Drones with a delay.
  int certified = 0;              // Drones 4-D certified.
  int unresolved = 0;             // Drones deconfliction found no delay for within max_delay.
  int offset = 0;                 // Drones whose path deconfliction moved aside.
  std::vector<Path> paths;        // deconflict(): the paths the schedule is for (those given, but
                                  // the ones moved aside).
};

// The 4-D certificate of `paths` flown on `departures` (s; empty: all 0).
ScheduleReport check_schedule(const Scene& scene, const std::vector<Path>& paths,
                              const std::vector<double>& departures);

// Deconfliction by departure delays, in an order of the drones (a priority): each drone takes
// the smallest delay, in knots, up to planner.max_delay, that keeps it apart from every drone
// scheduled before it, all its flight and waits included; a drone no delay separates keeps the
// departure asked and is reported unresolved. The order is the scene's, then repaired: while it
// lowers their number, the drones left unresolved go first in a next round (up to four rounds;
// a drone that must pass before another comes to rest in its way). Minimises each drone's delay
// in turn (not the makespan); both are reported. Then each drone still unresolved, in order,
// against every other drone as scheduled: its own path again, else that path moved aside
// (where timing cannot separate, as head-on on one line): its inner part raised, lowered or
// shifted left or right by an offset (below), the ends joined to it, kept only if its obstacle,
// ground and space rules hold and a delay then separates it; else, when its start or goal (where
// it waits and comes to rest, which no offset of its own path moves) lies in others' flights,
// those passers-by are moved aside in the same way and it is tried again (they are put back when
// it still fails). Then check_schedule() of the result (paths in ScheduleReport::paths).
ScheduleReport deconflict(const Scene& scene, const std::vector<Path>& paths,
                          const std::vector<double>& departures);

// Under deconfliction "time": the certificate's separation rule replaced by the schedule's, for
// each drone: certified when its obstacle, ground and space rules hold and its schedule is
// certified; `why` the first rule broken, in that order.
struct DroneFeasibility;
void use_schedule(std::vector<DroneFeasibility>& feasibility, const ScheduleReport& schedule);

}  // namespace swarmsim
