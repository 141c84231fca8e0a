// A scene: the flying space, its obstacles, the drones' starts and goals, and the settings of the
// planner and of the flight. Read from a TOML file (see scenes/paper.toml and README.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/vec3.h"

namespace swarmsim {

struct Obstacle {
  Vec3 center;    // Centre of the sphere (m).
  double radius;  // Radius R (m), > 0.
};

struct Drone {
  Vec3 start;  // First waypoint (m).
  Vec3 goal;   // Last waypoint (m).
};

// What happens to a coordinate an update moves outside the bounds.
enum class BoundaryHandling {
  kClamp,    // Set it to the violated bound (Mirjalili's SCA code does this).
  kReflect,  // Mirror it back into the box.
};

// Which cost the planner minimises.
enum class CostModel {
  kPaper,    // Eqs 6-11 as printed: obstacle and member terms on waypoints only.
  kSegment,  // Segment-aware variant (docs/feasibility.md).
};

struct PlannerSettings {
  int waypoints = 10;             // D: waypoints per path, start and goal included (>= 3).
  double alpha = 1.0;             // alpha of eqs 8 and 10, in (0, 1].
  double safety_distance = 200;   // sd of eq. 10 (m), > 0.
  int population = 300;           // N (>= 2).
  int iterations = 150;           // T = Max_iteration (>= 1).
  double beta = 2.0;              // beta of eqs 24, 25 (and a of SCA's eq. 19).
  double gamma = 1.0;             // gamma of eq. 24.
  double mu = 4.0;                // Logistic map coefficient of eq. 20, in [3.57, 4].
  double failure_threshold = 1.13;  // FV >= this counts as a failure.
  BoundaryHandling boundary = BoundaryHandling::kClamp;
  CostModel cost = CostModel::kPaper;
  std::uint64_t seed = 1;         // Default seed of a run (the CLI's --seed overrides it).
  double drone_radius = 0.5;      // Drone radius used as margin by the segment cost and the
                                  // feasibility check (m), >= 0.
  double clearance_margin = 0;    // Obstacle clearance asked beyond the corridor and the drone
                                  // radius (m), >= 0: the certificate's obstacle margin grows by
                                  // it, and the segment cost sees each obstacle this much larger.

  // PSO (Table 3): inertia from w_start to w_end linearly, acceleration c1, c2.
  double pso_w_start = 0.8, pso_w_end = 0.4, pso_c1 = 1.47, pso_c2 = 1.47;
  double pso_vmax = 1.0;          // Velocity limit as a fraction of each variable's range.
  // IPSO (Shao et al. 2020): inertia 0.9 -> 0.4, mutation 0.9 -> 0.05, Vmax 0.3 of the range.
  double ipso_w_start = 0.9, ipso_w_end = 0.4, ipso_c1 = 1.47, ipso_c2 = 1.47;
  double ipso_mutation_start = 0.9, ipso_mutation_end = 0.05, ipso_vmax = 0.3;
  // ABC (Karaboga): a source is abandoned once its trial counter exceeds limit; 0 = SN * dim.
  int abc_limit = 0;
  // OMPL RRT* peer (docs/peers.md): time budget per drone (s), by default iSCA's measured
  // planning time per drone on the paper scene.
  double ompl_seconds = 0.022;
  // When > 0, RRT* stops after this many iterations instead of the time budget: the same path on
  // any machine and under any load (campaigns require it).
  int ompl_iterations = 0;
  // The recommended planner (docs/peers.md): its optimiser's population and iterations.
  int recommended_population = 20;
  int recommended_iterations = 150;
};

// Settings of the physics-in-the-loop flight (src/fly/); defaults are physical and documented
// in docs/flight.md.
struct FlightSettings {
  double cruise_speed = 15.0;    // Reference speed along the planned polyline (m/s).
  double goal_tolerance = 5.0;   // A drone has arrived when within this of its goal (m).
  bool drag = true;              // MuJoCo air density/viscosity on.
  // Apply the ellipsoid model's added-mass ("Munk") moment (rho m_a v) x v, as MuJoCo does. Off
  // by default: for a bluff quadrotor frame in separated flow it is a potential-flow artefact
  // that overpowers the rotors at low collective (docs/disturbance.md measures it).
  bool added_mass_moment = false;
  double timestep = 0.005;       // Physics step and tracker update interval (s), in [1, 10] ms.
  double max_accel = 4.0;        // Reference acceleration bound, along and across (m/s^2).
  double position_bandwidth = 2.0;   // Position loop: its three poles at -this (rad/s).
  double attitude_bandwidth = 25.0;  // Natural frequency of the attitude loop (rad/s), damping 1.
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

// Reads and validates a scene file. Throws InputError naming file, field, line and rule.
Scene load_scene(const std::string& path);

// Parses and validates scene text; `source` names it in errors.
Scene parse_scene(const std::string& text, const std::string& source);

// TOML text rewritten as pure ASCII of the same meaning on the same lines, for toml++ (which
// mishandles some non-ASCII code points): UTF-8 in comments is replaced, in strings escaped;
// elsewhere, and invalid UTF-8 anywhere, throws InputError naming line and column.
std::string ascii_toml(const std::string& text, const std::string& source);

// Checks the scene's rules (bounds, radii, starts and goals inside the space and outside every
// obstacle, D >= 3, N >= 2, T >= 1, finite numbers). Throws InputError.
void validate_scene(const Scene& scene);

// The scene moved by `shift` (bounds, obstacles, starts, goals): the paper's cost is invariant.
Scene translated(const Scene& scene, Vec3 shift);

// Sets d's turbulence to a named level of the specification ("none", "light", "moderate",
// "severe": W20 0, 15, 30, 45 kt, MIL-HDBK-1797). Returns false (d unchanged) for another name.
bool set_turbulence_level(const std::string& level, DisturbanceSettings& d);

// The scene name made safe as part of a file or folder name: every ASCII character but letters,
// digits, '.', '_' and '-' becomes '_', a leading '.' too ("sub/dir" -> "sub_dir"); printable
// UTF-8 characters stay ("Zürich"), a C1 control or no-break space becomes one '_', and a byte
// that is not UTF-8 one '_' each. Never empty.
std::string file_safe(const std::string& name);

const char* to_string(BoundaryHandling b);
const char* to_string(CostModel c);

}  // namespace swarmsim
