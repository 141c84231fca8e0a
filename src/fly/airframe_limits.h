// What the quadrotor airframe (models/quadrotor.xml) can fly: the rules a scene's flight
// settings and heights must keep (docs/flight.md), checked before a flight or a plan, and the
// airframe's drag as the flight applies it.
#pragma once

#include <string>

#include "common/vec3.h"
#include "fly/fluid_drag.h"
#include "scene/scene.h"

namespace swarmsim {

// The airframe rule (docs/flight.md): at the cruise speed in still air, level drag / mass plus
// max_accel at most 80 % of g tan(the tracker's tilt limit). Throws InputError naming the
// setting (fly() checks it first; the CLI before it plans).
// With ISA air (disturbance.air_density), also that the rotors can lift the drone at the highest
// start or goal.
void check_airframe_can_fly(const Scene& scene);

// With ISA air, InputError naming disturbance.air_density when the rotors cannot give the weight
// and max_accel (with 20 % in hand) at height z of the scene frame; `where` names the point.
void check_thrust_at_height(const Scene& scene, double z, const char* where);

// The strongest steady headwind (m/s) a drone can meet while it holds flight.cruise_speed over the
// ground in level flight: the airspeed at which, pitched so that its thrust holds the weight and
// the drag (the drag geom tilted with it, as the flight applies it), it reaches the tracker's
// tilt limit or the rotors' full thrust, less the cruise speed. Infinite without drag. A gust
// beyond it holds the drone back, whatever the tracker does (docs/schedule.md).
double headwind_headroom(const Scene& scene);

// For a flight on a schedule in turbulence: the headroom against the turbulence's strongest
// sigma_u at a start or goal, in one line (no newline); empty without turbulence.
std::string headroom_note(const Scene& scene);

// The drag of the template's drag geom "drone_drag", as MuJoCo would apply it in air blowing at
// mean_wind (m/s, world), or none when fs.drag is off. Throws std::runtime_error when the geom is
// not at the body origin in the body frame.
EllipsoidFluid template_drag(const FlightSettings& fs, Vec3 mean_wind);

}  // namespace swarmsim
