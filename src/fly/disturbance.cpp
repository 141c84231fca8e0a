#include "fly/disturbance.h"

#include <algorithm>
#include <cmath>

#include "common/number_format.h"
#include "common/rng.h"
#include "fly/atmosphere.h"
#include "fly/estimator.h"
#include "fly/turbulence.h"
#include "model/mjcf.h"

namespace swarmsim {
namespace {

// The random parts' stream indices (derive_seed(seed, part)).
enum Part : std::uint64_t { kTurbulence = 1, kGusts = 2, kThrust = 3, kMass = 4, kSensors = 5 };

double clipped_normal(Rng& rng) { return std::clamp(rng.normal(), -3.0, 3.0); }

}  // namespace

Disturbances::Disturbances(const Scene& s, double dt, double duration, std::uint64_t seed,
                           const std::vector<BodyState>& initial, double hover_thrust)
    : settings_(s.disturbance), lower_z_(s.lower.z) {
  const DisturbanceSettings& d = settings_;
  const int n = static_cast<int>(initial.size());
  const bool turbulence = d.turbulence_w20 > 0, gusts = d.gust.amplitude > 0;
  varying_wind_ = turbulence || gusts;
  if (varying_wind_) wind_.assign(n, d.wind);
  if (turbulence)
    for (int i = 0; i < n; ++i)
      turbulence_.push_back(std::make_unique<DrydenTurbulence>(
          derive_seed(derive_seed(seed, kTurbulence), i), d.turbulence_min_airspeed));
  if (gusts) {
    // One schedule for the formation: a gust front meets every drone at the same time.
    const std::uint64_t gust_seed = derive_seed(seed, kGusts);
    std::vector<Gust> schedule;
    if (d.gust.rate > 0) {
      schedule = gust_schedule(d.gust.rate, duration, d.gust.amplitude, d.gust.length,
                               d.gust.direction, gust_seed);
    } else {
      Rng rng(gust_seed);
      for (double t : d.gust.times) {
        Vec3 dir = d.gust.direction;
        if (norm(dir) > 0) {
          dir = (1 / norm(dir)) * dir;
        } else {
          const double a = 2 * M_PI * rng.uniform();
          dir = {std::cos(a), std::sin(a), 0};
        }
        schedule.push_back({t, d.gust.amplitude, d.gust.length, dir});
      }
    }
    for (int i = 0; i < n; ++i)
      gusts_.push_back(std::make_unique<GustField>(schedule, d.turbulence_min_airspeed));
  }
  if (d.motor_time_constant > 0) {
    lag_ = true;
    lag_step_ = -std::expm1(-dt / d.motor_time_constant);
  }
  thrust_.assign(n, Eigen::Vector4d::Constant(hover_thrust));
  if (d.thrust_scatter > 0) {
    scatter_ = true;
    for (int i = 0; i < n; ++i) {
      Rng rng(derive_seed(derive_seed(seed, kThrust), i));
      Eigen::Vector4d k;
      for (int r = 0; r < 4; ++r) k[r] = 1 + d.thrust_scatter * clipped_normal(rng);
      thrust_factor_.push_back(k);
    }
  }
  if (d.mass_scatter > 0)
    for (int i = 0; i < n; ++i) {
      Rng rng(derive_seed(derive_seed(seed, kMass), i));
      mass_factor_.push_back(1 + d.mass_scatter * clipped_normal(rng));
    }
  if (d.sensor_noise.any()) {
    const SensorNoise noise(d.sensor_noise);
    for (int i = 0; i < n; ++i)
      estimators_.push_back(std::make_unique<StateEstimator>(
          noise, dt, derive_seed(derive_seed(seed, kSensors), i), initial[i]));
  }
}

Disturbances::~Disturbances() = default;

Vec3 Disturbances::advance_wind(int i, const Eigen::Vector3d& position,
                                const Eigen::Vector3d& velocity, double dt) {
  if (!varying_wind_) return settings_.wind;
  const Vec3 air{velocity[0] - settings_.wind.x, velocity[1] - settings_.wind.y,
                 velocity[2] - settings_.wind.z};
  Vec3 w = settings_.wind;
  if (!turbulence_.empty()) {
    const double height = std::max(0.0, position[2] - lower_z_);
    w = w + turbulence_[i]->step(dryden_parameters(height, settings_.turbulence_w20), air, dt);
  }
  if (!gusts_.empty()) w = w + gusts_[i]->step(air, dt);
  wind_[i] = w;
  return w;
}

Disturbances::Air Disturbances::air(double z) const {
  if (!settings_.isa_density) return {kAirDensity, kAirViscosity};
  const Atmosphere a = isa_atmosphere(settings_.ground_altitude + std::max(0.0, z - lower_z_));
  return {a.density, a.viscosity};
}

Eigen::Vector4d Disturbances::rotor_thrusts(int i, const Eigen::Vector4d& commanded,
                                            double density) {
  Eigen::Vector4d& u = thrust_[i];
  if (lag_) u += lag_step_ * (commanded - u);
  else u = commanded;
  Eigen::Vector4d out = u;
  if (scatter_) out = out.cwiseProduct(thrust_factor_[i]);
  // Rotor thrust at a given rotor speed scales with the air density; the model's rotors are
  // rated at kAirDensity.
  if (settings_.isa_density) out *= density / kAirDensity;
  return out;
}

const BodyState& Disturbances::sensed(int i, const BodyState& truth,
                                      const Eigen::Vector3d& specific_force, double gravity) {
  if (estimators_.empty()) return truth;
  return estimators_[i]->update(truth, specific_force, gravity);
}

double Disturbances::position_estimate_error(int i) const {
  return estimators_.empty() ? 0.0 : estimators_[i]->position_error().norm();
}

std::string describe(const DisturbanceSettings& d) {
  std::string out;
  auto add = [&](const std::string& part) { out += (out.empty() ? "" : ", ") + part; };
  if (norm(d.wind) > 0)
    add(format_doubles("mean wind (%.3g, %.3g, ", d.wind.x, d.wind.y) + format_doubles("%.3g) m/s", d.wind.z));
  if (d.turbulence_w20 > 0)
    add((d.turbulence == "w20" ? std::string("Dryden turbulence") : d.turbulence + " Dryden turbulence") +
        format_doubles(" (W20 %.3g m/s)", d.turbulence_w20));
  if (d.gust.amplitude > 0)
    add(format_doubles("1-cosine gusts of %.3g m/s over %.3g m", d.gust.amplitude, d.gust.length) +
        (d.gust.rate > 0 ? format_doubles(" at %.3g per s", d.gust.rate)
                         : " at " + std::to_string(d.gust.times.size()) + " time(s)"));
  if (d.motor_time_constant > 0) add(format_doubles("motor lag %.3g s", d.motor_time_constant));
  if (d.thrust_scatter > 0) add(format_doubles("thrust scatter %.3g", d.thrust_scatter));
  if (d.mass_scatter > 0) add(format_doubles("mass scatter %.3g", d.mass_scatter));
  if (d.sensor_noise.any()) add("sensor noise");
  if (d.isa_density) add(format_doubles("ISA air from %.0f m", d.ground_altitude));
  return out.empty() ? "none" : out;
}

}  // namespace swarmsim
