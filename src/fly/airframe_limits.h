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

// The largest airspeed (m/s) the airframe holds in level flight: the one at which, pitched so
// that its thrust holds the weight and the drag (the drag geom tilted with it, as the flight
// applies it), it reaches the tracker's tilt limit or the rotors' full thrust. Infinite without
// drag.
double max_level_airspeed(const FlightSettings& fs);

// The strongest steady headwind (m/s) a drone can meet while it holds flight.cruise_speed over the
// ground in level flight: max_level_airspeed less the cruise speed. A gust beyond it holds the
// drone back, whatever the tracker does (docs/schedule.md).
double headwind_headroom(const Scene& scene);

// The largest level airspeed (m/s) at which the airframe rule of check_airframe_can_fly holds:
// level drag / mass + max_accel at most 80 % of g tan(the tracker's tilt limit). Infinite
// without drag; 0 when max_accel alone breaks it.
double max_rule_airspeed(const FlightSettings& fs);

// Under deconfliction "time" in wind or turbulence (with drag, planner.schedule_headroom > 0):
// lowers flight.cruise_speed to the least of
//   max_rule_airspeed - |mean wind|                                   (the airframe rule at the
//                                                                      airspeed of a headwind),
//   max_level_airspeed - |mean wind| - planner.schedule_headroom * sigma_u   (with turbulence),
// sigma_u the turbulence's strongest at any start or goal, when that is less than the scene's,
// and keeps the scene's own in flight.asked_cruise_speed; else the cruise speed is the scene's
// (and a scene whose own breaks the rule is left to check_airframe_can_fly). Idempotent: it
// starts from the scene's own each time, so it can follow a change of the turbulence.
// InputError naming disturbance.wind or planner.schedule_headroom when less than 0.5 m/s would
// remain. Called wherever a scene is readied to plan or fly (the CLI, the campaign, the Python
// module), before a paths file is read against it: the schedule and its flight run at the one
// speed.
void apply_schedule_speed(Scene& scene);

// For a flight on a schedule: the cruise speed it flies when apply_schedule_speed lowered it and
// the rule that did, or else in turbulence the headroom against the turbulence's strongest
// sigma_u at a start or goal; one line (no newline), empty when neither applies.
std::string headroom_note(const Scene& scene);

// The drag of the template's drag geom "drone_drag", as MuJoCo would apply it in air blowing at
// mean_wind (m/s, world), or none when fs.drag is off. Throws std::runtime_error when the geom is
// not at the body origin in the body frame.
EllipsoidFluid template_drag(const FlightSettings& fs, Vec3 mean_wind);

}  // namespace swarmsim
