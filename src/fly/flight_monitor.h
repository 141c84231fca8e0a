// The flight's monitor: what it measures of every drone after each step (errors, clearances,
// separation, tilt, arrival), kept as the summary's statistics and as flight.csv rows, and the
// guard that says whether any hull could touch anything in the coming step.
#pragma once

#include "fly/flight_state.h"

namespace swarmsim {

// Reads in, physics.d, drones (airframes, references, radius), disturbance.model (wind, estimate
// error); writes monitor, and result.summary's drone statistics when `stats`, a result.log row
// per drone when `log` (and options.keep_log).
void measure(const FlightInput& in, FlightState& s, bool stats, bool log);

}  // namespace swarmsim
