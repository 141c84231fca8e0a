// Atmospheric turbulence for the flight: the Dryden model of MIL-F-8785C (1980) and
// MIL-HDBK-1797 (1997), and the standard's discrete "1-cosine" gust
// (docs: ../shared/references/dryden.md, which summarises the standard after MathWorks'
// "Dryden Wind Turbulence Model (Continuous)" and NASA Langley's "Verifying Implementation of
// the Dryden Turbulence Model").
//
// Intensities and scale lengths (the standard's units: ft, kt; converted here once, at the
// boundary, with 1 ft = 0.3048 m and 1 kt = 0.514444 m/s):
// - low altitude, h < 1000 ft: L_w = h, L_u = L_v = h / (0.177 + 0.000823 h)^1.2,
//   sigma_w = 0.1 W20, sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4, W20 the wind
//   speed at 20 ft; h is clamped below at 10 ft (the formulas give L -> 0 at the ground);
// - medium/high altitude, h >= 2000 ft: L_u = L_v = L_w = 1750 ft, sigma_u = sigma_v = sigma_w
//   from the probability-of-exceedance table of MIL-F-8785C Figure 7, linear in altitude
//   between its points (500 ... 80000 ft) and held above 80000 ft;
// - 1000 <= h < 2000 ft: each sigma and each L linear in h between its low-altitude value at
//   1000 ft and its table value at 2000 ft.
// The table is given by probability of exceedance, not by W20. Our reading: light (W20 = 15 kt)
// is the 1e-2 row, moderate (30 kt) the 1e-3 row, severe (45 kt) the 1e-5 row; for another W20
// the sigma is linear in W20 between those rows, the light row scaled by W20 / 15 kt below
// 15 kt (so W20 = 0 gives 0), and extrapolated linearly from the moderate and severe rows above
// 45 kt.
//
// Spectra (one-sided, in temporal frequency omega, rad/s; V the airspeed, frozen field):
//   Phi_u(omega) = sigma_u^2 (2 L_u / (pi V)) / (1 + (L_u omega / V)^2)
//   Phi_v(omega) = sigma_v^2 (L_v / (pi V)) (1 + 3 (L_v omega / V)^2) / (1 + (L_v omega / V)^2)^2
// and Phi_w as Phi_v with L_w. Their integrals over [0, inf) are sigma^2 (with x = L omega / V:
// (2/pi) int dx / (1 + x^2) = 1 and (1/pi) int (1 + 3 x^2) / (1 + x^2)^2 dx = (1/pi)(pi/4 +
// 3 pi/4) = 1; tests/turbulence_test.cpp checks it by quadrature), so the variance of each
// channel is sigma^2. The autocorrelations are e^(-tau/T) and e^(-tau/T) (1 - tau / (2T)),
// T = L / V.
//
// Each channel is a unit-variance process with that spectrum's shape, multiplied by the current
// sigma. In dimensionless time s = t / T:
// - u: dx = -x ds + sqrt(2) dW, an Ornstein-Uhlenbeck process with stationary variance 1;
// - v, w: H(s) = (1 + sqrt(3) s) / (1 + s)^2 as the chain dx1 = -x1 ds + sqrt(2) dW,
//   dx2 = (x1 - x2) ds, output y = (sqrt(3) x1 + (1 - sqrt(3)) x2) / sqrt(2). The stationary
//   covariance (Lyapunov A P + P A^T + 2 B B^T = 0) is P = [[1, 1/2], [1/2, 1/2]], and
//   y's variance is (3 + sqrt(3)(1 - sqrt(3)) + (1 - sqrt(3))^2 / 2) / 2 = 1.
// P does not depend on T, so a change of speed or height (a new T) leaves the state's
// distribution valid. The steps are exact for any dt (h = dt / T = V dt / L):
//   u:    x' = e^-h x + sqrt(1 - e^-2h) n
//   v, w: x' = e^-h [[1, 0], [h, 1]] x + chol(Qd) n,  Qd = P - Phi P Phi^T
//         = [[g1, g2 / 2], [g2 / 2, g3 / 2]],  g_k = 1 - e^-2h sum_{j<k} (2h)^j / j!
// (g_k is the regularised incomplete gamma function P(k, 2h), summed as a series for small h
// where the closed form cancels), so the variance does not depend on dt.
#pragma once

#include <cstdint>
#include <vector>

#include "common/rng.h"
#include "common/vec3.h"

namespace swarmsim {

enum class TurbulenceLevel { kLight, kModerate, kSevere };

// W20 (wind speed at 20 ft) of a level, m/s: 15, 30, 45 kt.
double turbulence_w20(TurbulenceLevel level);

struct DrydenParameters {
  double sigma_u = 0, sigma_v = 0, sigma_w = 0;     // intensities (m/s) >= 0
  double length_u = 1, length_v = 1, length_w = 1;  // scale lengths (m) > 0
};

// The specification's intensities and scale lengths at height h above ground (m) for a
// low-altitude wind W20 (m/s), as in the header comment: low altitude (h < 1000 ft) from the
// formulas, h clamped below at 10 ft; medium/high altitude (h >= 2000 ft) L = 1750 ft and sigma
// from the table (its altitude read as h); linear in h between 1000 and 2000 ft. W20 = 0 gives
// zero intensities. Throws std::invalid_argument for a negative or non-finite h or W20.
DrydenParameters dryden_parameters(double height_above_ground, double w20);

// One drone's turbulence: three independent channels, u (along the horizontal airspeed),
// v (horizontal, to its left), w (up), each a unit-variance process with the Dryden spectrum
// shape, scaled by sigma at the current height (so a change of height changes the intensity at
// once). Allocation-free; about 0.15 us a step (-O2, most of it the five normal draws).
class DrydenTurbulence {
 public:
  // seed: of this drone's stream. min_airspeed (m/s, > 0): floor on V in the frozen-field time
  // constants L / V (hover breaks the model). Throws std::invalid_argument for a bad floor.
  DrydenTurbulence(std::uint64_t seed, double min_airspeed);

  // Advances by dt (s, > 0) for a drone with air-relative velocity `air_velocity` (world frame,
  // m/s: its velocity minus the mean wind) at parameters p; returns the turbulence velocity in
  // the world frame (m/s). V = max(|air_velocity|, min_airspeed). The u axis is the horizontal
  // projection of air_velocity; below 0.1 m/s horizontal the last one is kept (initially +x).
  // The first call draws the states from their stationary distribution, then steps (no warm-up
  // transient). Throws std::invalid_argument for a non-positive or non-finite dt, a non-finite
  // velocity, a negative or non-finite sigma or a non-positive or non-finite length.
  Vec3 step(const DrydenParameters& p, const Vec3& air_velocity, double dt);

  // The last (u, v, w) in the turbulence axes (m/s), for tests; zero before the first step.
  Vec3 last_uvw() const { return uvw_; }

 private:
  // The u channel and its step coefficients for the last h (recomputed when h changes).
  struct FirstOrder {
    double x = 0;         // unit-variance state
    double h = -1;        // dt / T of the coefficients below
    double phi = 0;       // e^-h
    double noise = 0;     // sqrt(1 - e^-2h)
  };
  // A v or w channel: the chain state and its step coefficients for the last h.
  struct SecondOrder {
    double x1 = 0, x2 = 0;         // state, stationary covariance [[1, 1/2], [1/2, 1/2]]
    double h = -1;                 // dt / T of the coefficients below
    double phi = 0, phi_h = 0;     // e^-h and h e^-h
    double l11 = 0, l21 = 0, l22 = 0;  // Cholesky factor of Qd
  };
  static void advance(FirstOrder& c, double h, double n);
  static void advance(SecondOrder& c, double h, double n1, double n2);
  static double output(const SecondOrder& c);

  Rng rng_;
  double min_airspeed_;
  bool started_ = false;
  double heading_x_ = 1, heading_y_ = 0;  // unit horizontal u axis (world)
  FirstOrder u_;
  SecondOrder v_, w_;
  Vec3 uvw_;
};

// A discrete gust (MIL-F-8785C "1-cosine"): speed amplitude/2 (1 - cos(pi x / length)) for
// 0 <= x <= 2 length (rises over `length`, falls back over the same), 0 elsewhere, x the
// distance flown into it, along `direction` (world).
struct Gust {
  double start_time = 0;    // when the drone enters it (s; flight time from the first step)
  double amplitude = 0;     // peak speed (m/s), finite (negative: against `direction`)
  double length = 1;        // distance from entry to the peak (m) > 0; the gust spans twice that
  Vec3 direction{1, 0, 0};  // world frame, finite and non-zero (normalised by GustField)
};

// One drone's passage through a gust schedule: x = integral of V dt since the gust's start, V
// the drone's airspeed floored by min_airspeed (so x = V (t - start) at constant speed).
class GustField {
 public:
  // gusts: any number, in any order (sorted here by start time), met one at a time: one due while
  // the drone is inside another is met as it leaves that one. min_airspeed (m/s,
  // > 0). Throws std::invalid_argument for a non-finite start or amplitude, a non-positive or
  // non-finite length, a zero or non-finite direction, or a bad floor.
  explicit GustField(std::vector<Gust> gusts, double min_airspeed);

  // Advances by dt (s, > 0) at air speed |air_velocity| (floored; world frame, m/s) and returns
  // the summed gust velocity at the end of the step (world, m/s). A gust whose start falls
  // inside the step is entered at its start time. Throws std::invalid_argument for a bad dt or
  // a non-finite velocity. Allocation-free.
  Vec3 step(const Vec3& air_velocity, double dt);

  double time() const { return time_; }  // flight time so far (s)

 private:
  std::vector<Gust> gusts_;
  std::vector<double> entry_;  // odometer when each gust was entered (m)
  double min_airspeed_;
  double time_ = 0;      // s
  double odometer_ = 0;  // distance flown through the air so far, floored speed (m)
  std::size_t first_ = 0;  // gusts before it are behind the drone
  std::size_t next_ = 0;   // gusts from it on have not started
};

// A gust schedule from a rate: Poisson arrivals of `rate` gusts per second (>= 0) on
// [0, duration) (s, >= 0), each of `amplitude` (m/s) and `length` (m, > 0), with a direction
// drawn uniformly in the horizontal plane, or `direction` (normalised) when it is non-zero; from
// `seed`, sorted by start time. Throws std::invalid_argument for bad arguments.
std::vector<Gust> gust_schedule(double rate, double duration, double amplitude, double length,
                                Vec3 direction, std::uint64_t seed);

}  // namespace swarmsim
