// The flight's verdict: the totals of the summary at the end of the flight and, one rule at a
// time, the reasons it fails (a sentence each, drones and obstacles by their numbers, and a
// failure code in DroneSummary::failures). docs/flight.md gives the rules.
#pragma once

#include <string>
#include <vector>

#include "fly/flight_state.h"

namespace swarmsim {

// Reads in, physics.d, clock, monitor (tallies, positions), drones.radius, result.error; writes
// result (sim_time, steps, wall_seconds) and result.summary (totals, reasons, pass). After a stop
// the flight's time is that of the last good step.
void conclude_flight(const FlightInput& in, FlightState& s);

// The verdict's reasons for drone index i (appended to `why`) and its failure codes (into
// s.failures), for a flight of `sim_time` (s) with hulls of bounding radius `drone_radius` (m);
// `lim` says whether the flight is scheduled (deconfliction "time") and the schedule's limits.
void verdict_reasons(const FlightSettings& fs, const VerdictLimits& lim, double drone_radius,
                     double sim_time, int i, DroneSummary& s, std::vector<std::string>& why);

}  // namespace swarmsim
