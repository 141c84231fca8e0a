// The flight's loop: control, step, check, measure, until every drone has settled (or crashed),
// an error, a cancel or the time limit; frames for the recorder.
#pragma once

#include "fly/flight_state.h"

namespace swarmsim {

// 7 - Reads in, everything the set-up wrote; writes physics.d, drones, disturbance, monitor,
// contacts, clock (steps, wall time, stopped), result (log, summary statistics, ended, error).
void run_flight_loop(const FlightInput& in, FlightState& s);

}  // namespace swarmsim
