// The flight's contact and crash tracker: the contacts MuJoCo reports, counted once per pair and
// episode of touching, and the crash rule that freezes a wrecked drone (docs/flight.md).
//
// A drone has crashed when it has touched the ground or an obstacle without a break for
// kCrashSeconds, and at least kCrashSteps steps (to tell a crash from a touch). It has failed the
// verdict already (a contact), and from then on it is frozen where it is: disarmed, its hull
// taken out of the collisions, its state held. A wreck wedged against an obstacle with its rotors
// pushing once made MuJoCo diverge, stopping every other drone's flight with it, and wrecks cost
// contact solving to the time limit. The frozen drone still counts for the other drones'
// separation rule, and its logs go on at the place it came to rest.
// A drone that has touched the ground or an obstacle and is then upside down (tilted beyond 90
// degrees) has crashed too, whether or not it is still touching: a wreck bouncing along an
// obstacle, upside down between touches, never touched for 1 s on end and once made MuJoCo
// diverge after 28 s of it.
#pragma once

#include "fly/flight_state.h"

namespace swarmsim {

constexpr double kCrashSeconds = 1;  // Unbroken contact that makes a crash (s).
constexpr int kCrashSteps = 20;      // ... lasting at least this many steps.

// Reads the physics parts' contacts and roles; writes contacts.touching and result.summary's
// contact counts, first contacts and events.
void record_contacts(FlightState& s);

// Reads physics.d, contacts.touching, result.summary's first contacts; writes contacts (episode
// lengths, frozen), and for a drone that crashes its crash_time, its hull's collision flags in
// physics.model and its state in physics.d.
void update_crashes(const FlightInput& in, FlightState& s);

// Puts frozen drone i back where it froze, at rest, with no force on it: physics.d.
void hold_frozen(FlightState& s, int i);

}  // namespace swarmsim
