// The control stage of the flight's loop: every drone's command for the coming step, from what
// its sensors tell its tracker, written into mjData as a wrench on its free joint (or, for the
// per-rotor model, as the rotors' controls).
#pragma once

#include "fly/flight_state.h"

namespace swarmsim {

// Reads in, physics.d, contacts.frozen, the drones' references; writes the drones' pace and
// tracker states, the disturbance's wind, sensors, motors and drags, and d->qfrc_applied (or
// d->ctrl).
void control_drones(const FlightInput& in, FlightState& s);
// The same for drone i alone (nothing when it is frozen): what control_drones does for each.
void control_drone(const FlightInput& in, FlightState& s, int i);

// control_drones with an external controller (FlightOptions::external_control) between the
// tracker and the motors: it sees every drone's state, governed reference and the tracker's
// rotor thrusts, and the rotor thrusts it leaves are applied.
void control_drones_external(const FlightInput& in, FlightState& s);

// Writes drone a's rotor and drag wrench into its free joint's generalised applied force: the
// free joint's first three dofs are the body origin's world translation, the last three its
// rotation about body axes, so a force F (world) at the centre of mass (the body origin) and a
// torque T (world) give qfrc = [F, R^T T]. O(1) a drone, where MuJoCo's site actuators and
// mj_applyFT cost O(nv) each. u: the rotors' thrusts (N); drag null for none.
void apply_wrench(mjData* d, const Airframe& a, const BodyState& body, const Eigen::Vector4d& u,
                  const EllipsoidFluid* drag);

}  // namespace swarmsim
