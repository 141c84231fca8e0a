#include "fly/turbulence.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace swarmsim {
namespace {

constexpr double kFt = 0.3048;    // m
constexpr double kKt = 0.514444;  // m/s

constexpr double kLowTop = 1000;   // ft: top of the low-altitude formulas
constexpr double kHighBase = 2000;  // ft: base of the medium/high-altitude table
constexpr double kGround = 10;     // ft: lowest height the low-altitude formulas are used at
constexpr double kHighLength = 1750;  // ft

// MIL-F-8785C Figure 7: turbulence intensity (ft/s) against altitude (ft), the rows of
// probability of exceedance 1e-2 (light), 1e-3 (moderate) and 1e-5 (severe).
constexpr int kTablePoints = 12;
constexpr double kTableAltitude[kTablePoints] = {500,   1750,  3750,  7500,  15000, 25000,
                                                 35000, 45000, 55000, 65000, 75000, 80000};
constexpr double kTableSigma[3][kTablePoints] = {
    {6.6, 6.9, 7.4, 6.7, 4.6, 2.7, 0.4, 0.0, 0.0, 0.0, 0.0, 0.0},
    {8.6, 9.6, 10.6, 10.1, 8.0, 6.6, 5.0, 4.2, 2.7, 0.0, 0.0, 0.0},
    {15.6, 17.6, 23.0, 23.6, 22.1, 20.0, 16.0, 15.1, 12.1, 7.9, 6.2, 5.1}};
constexpr double kRowW20[3] = {15, 30, 45};  // kt: our reading of the rows (header)

// Row `row` of the table at altitude h_ft, linear between points, held beyond the ends.
double table_sigma(int row, double h_ft) {
  const double* s = kTableSigma[row];
  if (h_ft <= kTableAltitude[0]) return s[0];
  for (int i = 1; i < kTablePoints; ++i) {
    if (h_ft <= kTableAltitude[i]) {
      const double f = (h_ft - kTableAltitude[i - 1]) / (kTableAltitude[i] - kTableAltitude[i - 1]);
      return s[i - 1] + f * (s[i] - s[i - 1]);
    }
  }
  return s[kTablePoints - 1];
}

// Medium/high-altitude intensity (ft/s) at h_ft for W20 in kt (our reading, header).
double high_sigma(double h_ft, double w20_kt) {
  const double light = table_sigma(0, h_ft);
  if (w20_kt <= kRowW20[0]) return light * w20_kt / kRowW20[0];
  const double moderate = table_sigma(1, h_ft);
  if (w20_kt <= kRowW20[1])
    return light + (moderate - light) * (w20_kt - kRowW20[0]) / (kRowW20[1] - kRowW20[0]);
  const double severe = table_sigma(2, h_ft);  // also above 45 kt: linear extrapolation
  return moderate + (severe - moderate) * (w20_kt - kRowW20[1]) / (kRowW20[2] - kRowW20[1]);
}

DrydenParameters low_altitude(double h_ft, double w20) {
  const double h = std::max(h_ft, kGround);
  const double k = 0.177 + 0.000823 * h;
  DrydenParameters p;
  p.sigma_w = 0.1 * w20;  // in W20's unit, m/s
  p.sigma_u = p.sigma_v = p.sigma_w / std::pow(k, 0.4);
  p.length_w = h * kFt;
  p.length_u = p.length_v = h / std::pow(k, 1.2) * kFt;
  return p;
}

DrydenParameters high_altitude(double h_ft, double w20) {
  DrydenParameters p;
  p.sigma_u = p.sigma_v = p.sigma_w = high_sigma(h_ft, w20 / kKt) * kFt;
  p.length_u = p.length_v = p.length_w = kHighLength * kFt;
  return p;
}

double lerp(double a, double b, double f) { return a + f * (b - a); }

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

void check_floor(const char* who, double min_airspeed) {
  if (!(min_airspeed > 0 && std::isfinite(min_airspeed)))
    throw std::invalid_argument(std::string(who) + ": min_airspeed must be finite and > 0, got " +
                                std::to_string(min_airspeed));
}

void check_step(const char* who, const Vec3& air_velocity, double dt) {
  if (!(dt > 0 && std::isfinite(dt)))
    throw std::invalid_argument(std::string(who) + ": dt must be finite and > 0, got " +
                                std::to_string(dt));
  if (!finite(air_velocity))
    throw std::invalid_argument(std::string(who) + ": air velocity is not finite");
}

// The regularised lower incomplete gamma functions P(k, x) = 1 - e^-x sum_{j<k} x^j / j!,
// k = 1, 2, 3, given E = e^-x. For x < 0.1 they are summed as e^-x sum_{j>=k} x^j / j! (the
// closed form loses all digits of P(3, x) ~ x^3 / 6 there); the series is cut after x^12, whose
// neglected rest is below 1e-16 of x^3 / 6 for x < 0.1.
constexpr double kInverseFactorial[13] = {
    1.0,           1.0,            1.0 / 2,         1.0 / 6,          1.0 / 24,
    1.0 / 120,     1.0 / 720,      1.0 / 5040,      1.0 / 40320,      1.0 / 362880,
    1.0 / 3628800, 1.0 / 39916800, 1.0 / 479001600};

void incomplete_gamma_123(double x, double E, double g[3]) {
  if (E == 0) {  // x beyond ~745: e^-x underflows
    g[0] = g[1] = g[2] = 1;
  } else if (x < 0.1) {
    double tail = kInverseFactorial[12];
    for (int j = 11; j >= 3; --j) tail = tail * x + kInverseFactorial[j];
    const double s3 = tail * x * x * x;
    g[2] = E * s3;
    g[1] = E * (s3 + 0.5 * x * x);
    g[0] = E * (s3 + 0.5 * x * x + x);
  } else {
    g[0] = 1 - E;
    g[1] = 1 - E * (1 + x);
    g[2] = 1 - E * (1 + x + 0.5 * x * x);
  }
}

}  // namespace

double turbulence_w20(TurbulenceLevel level) {
  switch (level) {
    case TurbulenceLevel::kLight: return kRowW20[0] * kKt;
    case TurbulenceLevel::kModerate: return kRowW20[1] * kKt;
    case TurbulenceLevel::kSevere: return kRowW20[2] * kKt;
  }
  throw std::invalid_argument("turbulence_w20: unknown turbulence level");
}

DrydenParameters dryden_parameters(double height_above_ground, double w20) {
  if (!(height_above_ground >= 0 && std::isfinite(height_above_ground)))
    throw std::invalid_argument("dryden_parameters: height must be finite and >= 0, got " +
                                std::to_string(height_above_ground));
  if (!(w20 >= 0 && std::isfinite(w20)))
    throw std::invalid_argument("dryden_parameters: W20 must be finite and >= 0, got " +
                                std::to_string(w20));
  const double h_ft = height_above_ground / kFt;
  if (h_ft < kLowTop) return low_altitude(h_ft, w20);
  if (h_ft >= kHighBase) return high_altitude(h_ft, w20);
  const DrydenParameters a = low_altitude(kLowTop, w20), b = high_altitude(kHighBase, w20);
  const double f = (h_ft - kLowTop) / (kHighBase - kLowTop);
  DrydenParameters p;
  p.sigma_u = lerp(a.sigma_u, b.sigma_u, f);
  p.sigma_v = lerp(a.sigma_v, b.sigma_v, f);
  p.sigma_w = lerp(a.sigma_w, b.sigma_w, f);
  p.length_u = lerp(a.length_u, b.length_u, f);
  p.length_v = lerp(a.length_v, b.length_v, f);
  p.length_w = lerp(a.length_w, b.length_w, f);
  return p;
}

DrydenTurbulence::DrydenTurbulence(std::uint64_t seed, double min_airspeed)
    : rng_(seed), min_airspeed_(min_airspeed) {
  check_floor("DrydenTurbulence", min_airspeed);
}

// The coefficients are recomputed when the step in units of T (h = dt V / L) moves by more than
// kStepTolerance of itself: speed and height change a little every step, and each recomputation
// costs exponentials and a series. The step then taken is exact for the h the coefficients were
// computed at (so the variance stays exactly sigma^2); only the correlation time is off, by at
// most 0.1 %.
constexpr double kStepTolerance = 1e-3;

void DrydenTurbulence::advance(FirstOrder& c, double h, double n) {
  if (!(std::fabs(h - c.h) <= kStepTolerance * c.h)) {
    const double em = std::expm1(-h);  // e^-h - 1
    c.h = h;
    c.phi = 1 + em;
    c.noise = std::sqrt(-em * (2 + em));  // sqrt(1 - e^-2h), without cancellation
  }
  c.x = c.phi * c.x + c.noise * n;
}

void DrydenTurbulence::advance(SecondOrder& c, double h, double n1, double n2) {
  if (!(std::fabs(h - c.h) <= kStepTolerance * c.h)) {
    const double e = std::exp(-h);
    double g[3];
    incomplete_gamma_123(2 * h, e * e, g);
    c.h = h;
    c.phi = e;
    c.phi_h = h * e;
    // Qd = [[g1, g2/2], [g2/2, g3/2]]; g1 > 0 unless h underflows (then Qd = 0).
    c.l11 = std::sqrt(g[0]);
    c.l21 = c.l11 > 0 ? 0.5 * g[1] / c.l11 : 0;
    c.l22 = std::sqrt(std::max(0.0, 0.5 * g[2] - c.l21 * c.l21));
  }
  const double x1 = c.x1;
  c.x1 = c.phi * x1 + c.l11 * n1;
  c.x2 = c.phi_h * x1 + c.phi * c.x2 + c.l21 * n1 + c.l22 * n2;
}

double DrydenTurbulence::output(const SecondOrder& c) {
  constexpr double kSqrt3 = 1.7320508075688772;
  constexpr double kSqrtHalf = 0.70710678118654752;
  return kSqrtHalf * (kSqrt3 * c.x1 + (1 - kSqrt3) * c.x2);
}

Vec3 DrydenTurbulence::step(const DrydenParameters& p, const Vec3& air_velocity, double dt) {
  check_step("DrydenTurbulence::step", air_velocity, dt);
  const double sigma[3] = {p.sigma_u, p.sigma_v, p.sigma_w};
  const double length[3] = {p.length_u, p.length_v, p.length_w};
  for (int i = 0; i < 3; ++i) {
    if (!(sigma[i] >= 0 && std::isfinite(sigma[i])))
      throw std::invalid_argument("DrydenTurbulence::step: sigma must be finite and >= 0, got " +
                                  std::to_string(sigma[i]));
    if (!(length[i] > 0 && std::isfinite(length[i])))
      throw std::invalid_argument("DrydenTurbulence::step: scale length must be finite and > 0, "
                                  "got " + std::to_string(length[i]));
  }
  const double horizontal =
      std::sqrt(air_velocity.x * air_velocity.x + air_velocity.y * air_velocity.y);
  if (horizontal >= 0.1) {
    heading_x_ = air_velocity.x / horizontal;
    heading_y_ = air_velocity.y / horizontal;
  }
  const double speed = std::max(norm(air_velocity), min_airspeed_);

  if (!started_) {  // stationary draw: u ~ N(0, 1), (x1, x2) ~ N(0, P), chol(P) = [[1,0],[.5,.5]]
    u_.x = rng_.normal();
    const double a = rng_.normal(), b = rng_.normal();
    v_.x1 = a;
    v_.x2 = 0.5 * (a + b);
    const double c = rng_.normal(), d = rng_.normal();
    w_.x1 = c;
    w_.x2 = 0.5 * (c + d);
    started_ = true;
  }
  const double nu = rng_.normal();
  const double nv1 = rng_.normal(), nv2 = rng_.normal();
  const double nw1 = rng_.normal(), nw2 = rng_.normal();
  advance(u_, speed * dt / p.length_u, nu);
  advance(v_, speed * dt / p.length_v, nv1, nv2);
  advance(w_, speed * dt / p.length_w, nw1, nw2);

  uvw_ = {p.sigma_u * u_.x, p.sigma_v * output(v_), p.sigma_w * output(w_)};
  // u along (hx, hy, 0), v to its left (-hy, hx, 0), w up.
  return {uvw_.x * heading_x_ - uvw_.y * heading_y_, uvw_.x * heading_y_ + uvw_.y * heading_x_,
          uvw_.z};
}

GustField::GustField(std::vector<Gust> gusts, double min_airspeed)
    : gusts_(std::move(gusts)), min_airspeed_(min_airspeed) {
  check_floor("GustField", min_airspeed);
  for (Gust& g : gusts_) {
    if (!std::isfinite(g.start_time) || !std::isfinite(g.amplitude))
      throw std::invalid_argument("GustField: gust start time and amplitude must be finite");
    if (!(g.length > 0 && std::isfinite(g.length)))
      throw std::invalid_argument("GustField: gust length must be finite and > 0, got " +
                                  std::to_string(g.length));
    const double n = norm(g.direction);
    if (!(n > 0 && std::isfinite(n)))
      throw std::invalid_argument("GustField: gust direction must be finite and non-zero");
    g.direction = (1 / n) * g.direction;
  }
  std::stable_sort(gusts_.begin(), gusts_.end(),
                   [](const Gust& a, const Gust& b) { return a.start_time < b.start_time; });
  entry_.assign(gusts_.size(), 0.0);
}

Vec3 GustField::step(const Vec3& air_velocity, double dt) {
  check_step("GustField::step", air_velocity, dt);
  const double speed = std::max(norm(air_velocity), min_airspeed_);
  const double t0 = time_, t1 = time_ + dt;
  const double s0 = odometer_, s1 = odometer_ + speed * dt;
  // One gust at a time (the standard's discrete gust is a single event; overlapping ones would
  // add up far beyond the amplitude asked): a gust is entered at its start time, or, when the
  // drone is still inside an earlier one then, as soon as it has left that one. A gust starting
  // in (t0, t1] is entered at its start; one starting before the first step (start < 0) as if
  // flown into at this speed, so that x = V (t - start) still holds.
  time_ = t1;
  odometer_ = s1;
  auto passed = [&]() { return first_ < next_ && s1 - entry_[first_] > 2 * gusts_[first_].length; };
  if (passed()) ++first_;
  if (first_ == next_ && next_ < gusts_.size() && gusts_[next_].start_time <= t1) {
    const double start = gusts_[next_].start_time;
    entry_[next_] = start > t0 ? s0 + speed * (start - t0) : (start < 0 && t0 == 0 ? s0 + speed * start : s0);
    ++next_;
  }
  Vec3 sum;
  if (first_ < next_) {
    const Gust& g = gusts_[first_];
    const double x = s1 - entry_[first_];
    if (x >= 0 && x <= 2 * g.length)
      sum = (0.5 * g.amplitude * (1 - std::cos(M_PI * x / g.length))) * g.direction;
  }
  return sum;
}

std::vector<Gust> gust_schedule(double rate, double duration, double amplitude, double length,
                                Vec3 direction, std::uint64_t seed) {
  if (!(rate >= 0 && std::isfinite(rate)))
    throw std::invalid_argument("gust_schedule: rate must be finite and >= 0, got " +
                                std::to_string(rate));
  if (!(duration >= 0 && std::isfinite(duration)))
    throw std::invalid_argument("gust_schedule: duration must be finite and >= 0, got " +
                                std::to_string(duration));
  if (!std::isfinite(amplitude))
    throw std::invalid_argument("gust_schedule: amplitude must be finite");
  if (!(length > 0 && std::isfinite(length)))
    throw std::invalid_argument("gust_schedule: length must be finite and > 0, got " +
                                std::to_string(length));
  if (!finite(direction)) throw std::invalid_argument("gust_schedule: direction is not finite");
  const double n = norm(direction);
  const bool fixed = n > 0;
  std::vector<Gust> gusts;
  if (rate == 0) return gusts;
  Rng rng(seed);
  for (double t = 0;;) {
    t += -std::log(rng.uniform_open()) / rate;  // exponential inter-arrival, mean 1 / rate
    if (!(t < duration)) break;
    Gust g;
    g.start_time = t;
    g.amplitude = amplitude;
    g.length = length;
    if (fixed) {
      g.direction = (1 / n) * direction;
    } else {
      const double a = 2 * M_PI * rng.uniform();
      g.direction = {std::cos(a), std::sin(a), 0};
    }
    gusts.push_back(g);
  }
  return gusts;
}

}  // namespace swarmsim
