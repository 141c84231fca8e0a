// A scene: the flying space, its obstacles, the drones' starts and goals, and the settings of the
// planner and of the flight. Read from a TOML file (see scenes/paper.toml and README.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/vec3.h"
#include "scene/planner_settings.h"

namespace swarmsim {

struct Obstacle {
  Vec3 center;    // Centre of the sphere (m).
  double radius;  // Radius R (m), > 0.
};

struct Drone {
  Vec3 start;  // First waypoint (m).
  Vec3 goal;   // Last waypoint (m).
};

// Settings of the physics-in-the-loop flight (src/fly/); defaults are physical and documented
// in docs/flight.md.
struct FlightSettings {
  double cruise_speed = 15.0;    // Reference speed along the planned polyline (m/s).
  // The scene's own cruise_speed when a schedule in wind or turbulence flies slower to keep
  // planner.schedule_headroom in hand (apply_schedule_speed, fly/airframe_limits.h); 0 = not
  // lowered.
  double asked_cruise_speed = 0;
  double goal_tolerance = 5.0;   // A drone has arrived when within this of its goal (m).
  bool drag = true;              // MuJoCo air density/viscosity on.
  // Apply the ellipsoid model's added-mass ("Munk") moment (rho m_a v) x v, as MuJoCo does. Off
  // by default: for a bluff quadrotor frame in separated flow it is a potential-flow artefact
  // that overpowers the rotors at low collective (docs/disturbance.md measures it).
  bool added_mass_moment = false;
  double timestep = 0.005;       // Physics step and tracker update interval (s), in [1, 10] ms.
  double max_accel = 4.0;        // Reference acceleration bound, along and across (m/s^2).
  // Moving-average window of the reference (s), in [0, 5]: its acceleration continuous and its
  // jerk at most 2 max_accel / this; 0 = the C1 law alone (docs/flight.md, "Reference").
  double reference_smoothing = 0.5;
  double position_bandwidth = 2.0;   // Position loop: its three poles at -this (rad/s).
  double attitude_bandwidth = 25.0;  // Natural frequency of the attitude loop (rad/s), damping 1.
  // Cap of the tracker's roll and pitch rate set-point (degrees/s; PX4's default), in
  // [30, 1000]. The attitude loop turns the body no faster (docs/flight.md, "Attitude").
  double max_tilt_rate_deg = 220.0;
  bool check_gains = true;       // Reject gains outside the stable ranges (false only for
                                 // fault-injection tests of a diverging flight).
  double max_time = 0;           // Simulated time limit (s); 0 = from the paths (docs/flight.md).
  // The corridor: a drone must stay within this distance of its planned polyline (m). The
  // reference keeps within half of it (corners are taken slowly, not cut); the other half is the
  // tracking allowance. The certificate (plan/feasibility.h) keeps obstacles, the ground and the
  // other paths outside it.
  double corridor = 5.0;
  double max_climb_rate = 10.0;   // Reference's largest upward speed (m/s).
  double max_descent_rate = 6.0;  // Reference's largest downward speed (m/s): drag and the
                                  // tracker's 0.5 g thrust floor allow about 11 (docs/flight.md).
  double tilt_limit_deg = 70.0;   // The verdict fails a drone tilted beyond this (degrees).
};

// Discrete 1-cosine gusts (MIL-F-8785C), shared by the formation: at each start time every drone
// meets a gust of this amplitude and gradient length along `direction`.
struct GustSettings {
  double amplitude = 0;        // Peak gust speed (m/s); 0 = no gusts.
  double length = 50;          // Gradient distance (m): it rises over this, falls over the same.
  std::vector<double> times;   // Start times (s), or
  double rate = 0;             // gusts per second, Poisson arrivals from the disturbance seed.
  Vec3 direction{};            // World direction; zero = a random horizontal one per gust.
};

// Noise of what the tracker's sensors see (src/fly/estimator.h has the models). All zero =
// perfect sensors.
struct SensorNoiseSettings {
  double position = 0;            // GNSS position white noise per sample, each axis (m).
  double velocity = 0;            // GNSS velocity white noise per sample, each axis (m/s).
  double position_bias_walk = 0;  // Random walk of the GNSS position bias (m/sqrt(s)).
  double gnss_rate = 10;          // GNSS samples per second (Hz).
  double accel = 0;               // Accelerometer white noise density (m/s^2/sqrt(Hz)).
  double rate = 0;                // Gyro white noise density (rad/s/sqrt(Hz)).
  double rate_bias_walk = 0;      // Gyro bias random walk (rad/s/sqrt(s)).
  double rate_bias_turn_on = 0;   // Gyro bias at switch-on, std each axis (rad/s), drawn once.
  double attitude = 0;            // Attitude aid white noise per sample, each axis (rad).
  bool any() const {
    return position > 0 || velocity > 0 || position_bias_walk > 0 || accel > 0 || rate > 0 ||
           rate_bias_walk > 0 || rate_bias_turn_on > 0 || attitude > 0;
  }
};

// What the world does to a flight beyond still air and perfect hardware (docs/disturbance.md).
// All off by default: a scene without [disturbance] flies nominally.
struct DisturbanceSettings {
  Vec3 wind{};                   // Mean wind (m/s, world frame): drag acts on the airspeed.
  // Dryden turbulence: the level's name ("none", "light", "moderate", "severe", or "w20" when
  // turbulence_w20 was given) and its wind speed at 20 ft (m/s), 0 = none.
  std::string turbulence = "none";
  double turbulence_w20 = 0;
  double turbulence_min_airspeed = 2;  // Floor on the frozen-field airspeed (m/s), > 0.
  GustSettings gust;
  double motor_time_constant = 0;  // First-order rotor thrust lag (s), 0 = none.
  double thrust_scatter = 0;       // Standard deviation of each rotor's thrust factor (fraction).
  double mass_scatter = 0;         // Standard deviation of each drone's mass factor (fraction).
  SensorNoiseSettings sensor_noise;
  bool isa_density = false;        // Air density (drag and rotor thrust) from the ISA at altitude.
  double ground_altitude = 0;      // Altitude above sea level of z = space.lower.z (m).
  std::uint64_t seed = 1;          // Default disturbance seed (--disturbance-seed overrides it).
  // Whether anything random or altitude-dependent is on (the mean wind alone is not random).
  bool random() const {
    return turbulence_w20 > 0 || gust.amplitude > 0 || thrust_scatter > 0 || mass_scatter > 0 ||
           sensor_noise.any();
  }
  bool any() const {
    return random() || wind.x != 0 || wind.y != 0 || wind.z != 0 || motor_time_constant > 0 ||
           isa_density;
  }
};

struct Scene {
  std::string name;         // Scene name (used in outputs).
  std::string source;       // File it was read from (for error messages).
  Vec3 lower, upper;        // Flying space bounds (m).
  std::vector<Obstacle> obstacles;
  std::vector<Drone> drones;
  PlannerSettings planner;
  FlightSettings flight;
  DisturbanceSettings disturbance;
};

// The scene moved by `shift` (bounds, obstacles, starts, goals): the paper's cost is invariant.
Scene translated(const Scene& scene, Vec3 shift);

// Sets d's turbulence to a named level of the specification ("none", "light", "moderate",
// "severe": W20 0, 15, 30, 45 kt, MIL-HDBK-1797). Returns false (d unchanged) for another name.
bool set_turbulence_level(const std::string& level, DisturbanceSettings& d);
// set_turbulence_level for a level named on the command line (--turbulence): another name is an
// InputError saying which names there are (the CLI's and the Python module's message).
void apply_turbulence_level(const std::string& level, DisturbanceSettings& d);

const char* to_string(BoundaryHandling b);
const char* to_string(CostModel c);
const char* to_string(Deconfliction d);  // "space" or "time"
const char* to_string(PaperCost c);      // "report" or "skip"

}  // namespace swarmsim

// The functions that read, check and name scenes, for the callers that include this header:
#include "common/file_safe.h"          // file_safe
#include "scene/scene_reader.h"        // load_scene, parse_scene
#include "scene/scene_validation.h"    // validate_scene
#include "scene/toml_lexer.h"          // ascii_toml
