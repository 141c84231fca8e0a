#include "fly/atmosphere.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace swarmsim {
namespace {

constexpr double kT0 = 288.15;         // sea-level temperature (K)
constexpr double kP0 = 101325;         // sea-level pressure (Pa)
constexpr double kG0 = 9.80665;        // standard gravity (m/s^2)
constexpr double kR = 287.05287;       // specific gas constant of dry air (J/(kg K))
constexpr double kLapse = -0.0065;     // troposphere lapse rate (K/m)
constexpr double kTropopause = 11000;  // geopotential altitude of the tropopause (m)
constexpr double kMin = -610, kMax = 20000;  // validity of the two layers (m)

}  // namespace

Atmosphere isa_atmosphere(double altitude_msl) {
  const double h = altitude_msl;
  if (!(h >= kMin && h <= kMax))
    throw std::invalid_argument("isa_atmosphere: altitude " + std::to_string(h) +
                                " m outside [-610, 20000] m");
  const double t11 = kT0 + kLapse * kTropopause;                               // 216.65 K
  const double p11 = kP0 * std::pow(t11 / kT0, -kG0 / (kLapse * kR));  // 22632.04 Pa
  Atmosphere a;
  if (h <= kTropopause) {
    a.temperature = kT0 + kLapse * h;
    a.pressure = kP0 * std::pow(a.temperature / kT0, -kG0 / (kLapse * kR));
  } else {
    a.temperature = t11;
    a.pressure = p11 * std::exp(-kG0 * (h - kTropopause) / (kR * t11));
  }
  a.density = a.pressure / (kR * a.temperature);
  a.viscosity = 1.458e-6 * std::pow(a.temperature, 1.5) / (a.temperature + 110.4);
  return a;
}

}  // namespace swarmsim
