// One control step of a flight flown by an external controller (FlightOptions::external_control,
// fly/external_control.h): what the controller sees, and the rotor thrusts it leaves.
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "plan/reference.h"
#include "fly/tracker.h"

namespace swarmsim {

// One control step as the external controller sees it. Indices are drone indices (0-based).
struct ExternalControlStep {
  double time = 0;                        // Simulated time (s).
  std::vector<BodyState> truth;           // Each drone's true state.
  std::vector<BodyState> sensed;          // What its sensors tell (the truth with ideal sensors).
  std::vector<ReferenceState> reference;  // Its reference as governed (fly/flight_control.cpp).
  std::vector<Eigen::Vector4d> rotors;    // In: the tracker's rotor thrusts; out: those to apply
                                          // (N; clipped to the rotor's range by the flight).
  std::vector<char> frozen;               // Crashed and held: its command is ignored.
};

}  // namespace swarmsim
