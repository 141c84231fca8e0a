// What the world does to each drone of a flight beyond still air and perfect hardware, from a
// scene's [disturbance] section (scene/scene.h; the models and their sources are in
// docs/disturbance.md):
//   wind at the drone = mean wind + Dryden turbulence (fly/turbulence.h, frozen field along the
//                       drone's airspeed, intensities and scales from its height above ground)
//                       + discrete 1-cosine gusts (shared schedule);
//   rotor thrust      = first-order lag of the command (time constant tau, exact step
//                       1 - exp(-dt/tau)) x the rotor's thrust factor (1 + thrust_scatter N(0,1),
//                       clipped at 3 sigma) x density / 1.204 kg/m^3 (ISA, when on);
//   mass              = nominal x (1 + mass_scatter N(0,1), clipped at 3 sigma): a payload at the
//                       centre of mass (the inertia is kept); the tracker knows the nominal mass;
//   drag              = the ellipsoid model at the ISA density and viscosity of the drone's
//                       altitude (ground_altitude + z - space.lower.z), when on;
//   what the tracker sees = the state estimate of fly/estimator.h from noisy sensors.
// Every random part draws from its own stream, derive_seed(derive_seed(seed, part), drone), so
// that turning one part on does not change another's realisation, and a flight depends on its
// seed alone (not on threads or on other flights).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "common/vec3.h"
#include "fly/tracker.h"
#include "scene/scene.h"

namespace swarmsim {

class DrydenTurbulence;
class GustField;
class StateEstimator;

class Disturbances {
 public:
  // For a flight of scene `s` with `drones` drones, step dt (s), up to `duration` (s, for a gust
  // rate), from `seed`; `initial` holds every drone's state at t = 0 (the estimators start there)
  // and `hover_thrust` the thrust per rotor (N) that holds the nominal drone (the motors start
  // there).
  Disturbances(const Scene& s, double dt, double duration, std::uint64_t seed,
               const std::vector<BodyState>& initial, double hover_thrust);
  ~Disturbances();
  Disturbances(const Disturbances&) = delete;
  Disturbances& operator=(const Disturbances&) = delete;

  // Whether the wind differs between drones or over time (turbulence or gusts on).
  bool varying_wind() const { return varying_wind_; }
  bool air_from_altitude() const { return settings_.isa_density; }
  bool motors_ideal() const { return !lag_ && !scatter_ && !settings_.isa_density; }
  bool sensors_ideal() const { return estimators_.empty(); }

  // Advances drone i's wind by dt and returns the wind at it (m/s, world): its position and
  // velocity decide its height and airspeed.
  Vec3 advance_wind(int i, const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                    double dt);
  // The wind at drone i after the last advance_wind (the mean wind when none varies).
  Vec3 wind(int i) const { return varying_wind_ ? wind_[i] : settings_.wind; }

  // The air at height z of the scene frame: the ISA's when on (one evaluation), else the constant
  // model values.
  struct Air {
    double density;    // (kg/m^3)
    double viscosity;  // (Pa s)
  };
  Air air(double z) const;

  // The thrusts drone i's rotors give (N) over the coming step for the commanded ones, in air of
  // this density (kg/m^3, from air()): lag, scatter and density applied. Advances the lag state
  // by the step given at construction.
  Eigen::Vector4d rotor_thrusts(int i, const Eigen::Vector4d& commanded, double density);

  // Drone i's mass factor (1 without mass scatter).
  double mass_factor(int i) const { return mass_factor_.empty() ? 1.0 : mass_factor_[i]; }

  // What drone i's tracker sees after the step, from the true state and the true specific force
  // (world frame, m/s^2: every force but gravity, over the true mass). The truth itself when the
  // sensors are ideal.
  const BodyState& sensed(int i, const BodyState& truth, const Eigen::Vector3d& specific_force,
                          double gravity);
  // Drone i's position estimate error (m), 0 with ideal sensors.
  double position_estimate_error(int i) const;

 private:
  DisturbanceSettings settings_;
  double lower_z_;
  bool varying_wind_ = false, lag_ = false, scatter_ = false;
  double lag_step_ = 0;  // 1 - exp(-dt / tau)
  std::vector<std::unique_ptr<DrydenTurbulence>> turbulence_;
  std::vector<std::unique_ptr<GustField>> gusts_;
  std::vector<Vec3> wind_;
  std::vector<Eigen::Vector4d> thrust_, thrust_factor_;
  std::vector<double> mass_factor_;
  std::vector<std::unique_ptr<StateEstimator>> estimators_;
};

// One line naming what of `d` is on ("none" when nothing): summary.json's disturbance.what and
// the commands' disturbance line.
std::string describe(const DisturbanceSettings& d);

}  // namespace swarmsim
