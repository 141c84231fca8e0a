// A large swarm flown in parts: several MuJoCo models, each with some of the drones and the
// whole scene's ground and obstacles, stepped side by side (on the step pool's threads when there
// are any). MuJoCo 2.2.2 steps one model on one thread; a drone's dynamics involves only its own
// body unless it touches something, so parts let the step itself use every core.
//
// Drones of two parts cannot touch each other. While they are apart this changes nothing: the
// monitor's guard (fly/flight_monitor.cpp) says, before every step, which hulls may touch
// anything in it, and as soon as a drone may touch a drone of another part, every drone's state
// is copied into the whole swarm's model and the flight goes on in that one model to its end
// (merge_parts). The parts are cut from the drone count alone, never from the thread count, so a
// flight's numbers are the same on any number of threads (FlightTest).
#pragma once

#include <utility>

#include "fly/flight_state.h"

namespace swarmsim {

// Drones in a part when FlightOptions::drones_per_part is 0: swarms of fewer than twice this
// many fly in one model.
constexpr int kDronesPerPart = 125;

// The number of parts a flight of `drones` drones flies in: drones / per_part (per_part =
// options.drones_per_part, or kDronesPerPart when that is 0), at least 1; always 1 for the
// per-rotor (actuated) model.
int flight_part_count(int drones, const FlightOptions& options);

// Reads in; writes physics (parts, part_of, whole_model when options.model is given).
// Part p holds the drones [p n / P, (p + 1) n / P).
void load_parts(const FlightInput& in, FlightState& s);

// Drone i's hull geom id in m.
int hull_geom(const mjModel* m, int drone);

// Writes part.roles: every geom's role in part.model, its drones' hulls, the obstacles and the
// ground (any other geom collides with nothing).
void assign_roles(const Scene& scene, PhysicsPart& part);

// mj_step(m, d), the same numbers, without its checks' cost: MuJoCo 2.2.2's step checks every
// qpos, qvel and qacc through a call a value (mj_checkPos, mj_checkVel, mj_checkAcc: 4 % of a
// 1000-drone flight). Here one inline scan a vector looks for a bad value and, only where it
// finds one, calls MuJoCo's own check, which warns and resets as mj_step would. Then mj_forward
// and mj_Euler, as mj_step calls them; a model with another integrator, the forward-inverse
// comparison or a timer callback is stepped by mj_step itself.
void step_model(const mjModel* m, mjData* d);

// One step of a part (step_model), keeping the text of a MuJoCo warning it raised
// (warning_text) and whether every qpos is finite after it (qpos_finite).
void step_part(PhysicsPart& part);

// Reads and writes physics: one step (step_part) of every part.
// Each part keeps the text of a MuJoCo warning its step raised (warning_text), whichever thread
// stepped it.
void step_parts(FlightState& s);

// MuJoCo's last warning text in the calling thread, moved out (empty if none since the last
// take; fly/flight_loop.cpp installs the handler that writes it).
std::string take_warning_text();

// Reads monitor (touch, nearest, positions), physics; writes physics, drones.airframes,
// contacts: when the swarm flies in parts and a drone may touch a drone of another part in the
// coming step, every drone's state goes into the whole swarm's model, which is flown from then on.
// True when it merged.
bool merge_parts_if_near(const FlightInput& in, FlightState& s);

// The whole swarm's model and its state now, for a frame: the one part's own, or (in parts) the
// whole model's state with every drone's copied in and its positions computed.
std::pair<const mjModel*, const mjData*> whole_state(const FlightInput& in, FlightState& s);

}  // namespace swarmsim
