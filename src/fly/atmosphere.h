// The ICAO standard atmosphere (ISA; the 1976 U.S. Standard Atmosphere is the same below 20 km)
// in its two lowest layers, as functions of geopotential altitude H above mean sea level:
//   troposphere, H <= 11 km:   T = T0 + L H,  L = -0.0065 K/m,  p = p0 (T / T0)^(-g0 / (L R))
//   tropopause, 11 <= H <= 20 km: T = T11 = 216.65 K,  p = p11 exp(-g0 (H - 11 km) / (R T11))
// with T0 = 288.15 K, p0 = 101325 Pa, g0 = 9.80665 m/s^2, R = 287.05287 J/(kg K) (dry air),
// density rho = p / (R T) (ideal gas) and dynamic viscosity from Sutherland's law,
// mu = 1.458e-6 T^1.5 / (T + 110.4) Pa s. p11 = 22632.04 Pa follows from the first layer.
// Published tables of the 1976 standard are by geometric altitude z; H = r0 z / (r0 + z),
// r0 = 6356.766 km, so at 16 km the table's 0.1665 kg/m^3 is H = 15.96 km here (0.16542 at
// H = 16 km): convert before comparing.
#pragma once

namespace swarmsim {

struct Atmosphere {
  double temperature;  // K
  double pressure;     // Pa
  double density;      // kg/m^3
  double viscosity;    // dynamic viscosity, Pa s (Sutherland's law)
};

// The ISA at geopotential altitude h (m above mean sea level), valid for -610 <= h <= 20000
// (troposphere lapse -0.0065 K/m to 11 km, isothermal 216.65 K above); throws
// std::invalid_argument outside (and for a non-finite h).
Atmosphere isa_atmosphere(double altitude_msl);

}  // namespace swarmsim
