// The quadrotor template models/quadrotor.xml, embedded at build time, and the copy of its drone
// body and actuators for drone i.
#pragma once

#include <string>

#include "common/vec3.h"

namespace swarmsim {

// The text of models/quadrotor.xml as it was when the program was built.
const std::string& quadrotor_template();

// The template's drone body of drone index i renamed "drone<i + 1>" (drone_name: every "drone_x"
// name becomes "drone<i + 1>_x") and
// placed at `start` (m); without its "drone rotors and drag" block (drag geom, rotor, arm and
// fuselage sites) when rotors_and_drag is false.
std::string quadrotor_body(int drone, Vec3 start, bool rotors_and_drag = true);

// The template's four thrust actuators for drone i.
std::string quadrotor_actuators(int drone);

}  // namespace swarmsim
