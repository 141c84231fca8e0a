// The flight's set-up stages, run in this order before the loop (src/fly/flight_loop.h), each on
// (const FlightInput&, FlightState&) and each opened by the line saying what it reads and writes.
#pragma once

#include "fly/flight_state.h"

namespace swarmsim {

// 1 - The paths must fit the scene, the settings the airframe (InputError otherwise).
void check_flight_input(const FlightInput& in);

// 2 - The model flown and its data: physics, result.mjcf.
void load_flight_model(const FlightInput& in, FlightState& s);

// 3 - Each drone's airframe, gains, reference, and every geom's collision role: drones, contacts.
void set_up_drones(const FlightInput& in, FlightState& s);

// 4 - The time limit and the log interval: clock.
void set_time_limit(const FlightInput& in, FlightState& s);

// 5 - Disturbances from the scene and the flight's seed, each drone's drag: disturbance (and the
// scattered masses into physics.model).
void set_up_disturbances(const FlightInput& in, FlightState& s);

// 6 - The summary's settings and certificate, the monitor's tallies: result.summary, monitor.
void set_up_summary(const FlightInput& in, FlightState& s);

}  // namespace swarmsim
