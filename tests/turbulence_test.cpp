// The standard atmosphere and the Dryden turbulence (fly/atmosphere.h, fly/turbulence.h):
// ISA values worked out by hand from the layer formulas; the Dryden intensities and scale
// lengths from the specification's formulas and table with literal numbers; the spectra's
// normalisation by quadrature; the realised intensities and correlation times of long runs at
// two time steps; ensemble checks that the process stays stationary whatever dt, speed or height
// does; the 1-cosine gust and the Poisson gust schedule.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "fly/atmosphere.h"
#include "fly/turbulence.h"

namespace swarmsim {
namespace {

constexpr double kFt = 0.3048;    // m
constexpr double kKt = 0.514444;  // m/s
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------------------------------------
// ISA

TEST(AtmosphereTest, SeaLevel) {
  const Atmosphere a = isa_atmosphere(0);
  EXPECT_DOUBLE_EQ(a.temperature, 288.15);
  EXPECT_DOUBLE_EQ(a.pressure, 101325);
  EXPECT_NEAR(a.density, 1.225, 1e-3);
  // Sutherland: 1.458e-6 * 288.15^1.5 / 398.55 = 1.458e-6 * 4891.36 / 398.55 = 1.7894e-5.
  EXPECT_NEAR(a.viscosity, 1.789e-5, 0.005 * 1.789e-5);
}

TEST(AtmosphereTest, Tropopause) {
  const Atmosphere a = isa_atmosphere(11000);
  EXPECT_NEAR(a.temperature, 216.65, 1e-9);  // 288.15 - 0.0065 * 11000
  EXPECT_NEAR(a.pressure, 22632, 0.001 * 22632);
  EXPECT_NEAR(a.density, 0.3639, 0.001 * 0.3639);
  // Continuous across the layer boundary (dp/dh = -rho g0 = -3.57 Pa/m: 3.6e-6 Pa over 1 um).
  const Atmosphere b = isa_atmosphere(11000 + 1e-6);
  EXPECT_NEAR(b.pressure, a.pressure - 3.57e-6, 1e-7);
  EXPECT_DOUBLE_EQ(b.temperature, 216.65);
}

TEST(AtmosphereTest, Stratosphere) {
  // 16 km geopotential: p = 22632.06 exp(-9.80665 * 5000 / (287.05287 * 216.65))
  //   = 22632.04 * exp(-0.788440) = 10287.4 Pa, rho = 10287.4 / 62190.0 = 0.16542 kg/m^3.
  EXPECT_NEAR(isa_atmosphere(16000).density, 0.16542, 0.005 * 0.16542);
  // The 1976 tables' 0.1665 kg/m^3 is at 16 km geometric: H = 6356766 * 16000 / 6372766
  // = 15959.8 m.
  EXPECT_NEAR(isa_atmosphere(15959.8).density, 0.1665, 0.005 * 0.1665);
  const Atmosphere a = isa_atmosphere(20000);
  EXPECT_NEAR(a.pressure, 5474.9, 0.002 * 5474.9);
  EXPECT_DOUBLE_EQ(a.temperature, 216.65);
}

TEST(AtmosphereTest, OutOfRangeThrows) {
  EXPECT_NO_THROW(isa_atmosphere(-610));
  EXPECT_NO_THROW(isa_atmosphere(20000));
  EXPECT_GT(isa_atmosphere(-610).density, 1.225);
  EXPECT_THROW(isa_atmosphere(-611), std::invalid_argument);
  EXPECT_THROW(isa_atmosphere(20001), std::invalid_argument);
  EXPECT_THROW(isa_atmosphere(kNaN), std::invalid_argument);
  EXPECT_THROW(isa_atmosphere(kInf), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Dryden intensities and scale lengths

TEST(DrydenParametersTest, Levels) {
  EXPECT_DOUBLE_EQ(turbulence_w20(TurbulenceLevel::kLight), 15 * kKt);
  EXPECT_DOUBLE_EQ(turbulence_w20(TurbulenceLevel::kModerate), 30 * kKt);
  EXPECT_DOUBLE_EQ(turbulence_w20(TurbulenceLevel::kSevere), 45 * kKt);
}

TEST(DrydenParametersTest, LowAltitudeFormulas) {
  // h = 100 ft, W20 = 30 kt: 0.177 + 0.000823 * 100 = 0.2593.
  const DrydenParameters p = dryden_parameters(100 * kFt, 30 * kKt);
  const double sigma_w = 0.1 * 30 * 0.514444;  // 3 kt
  EXPECT_NEAR(p.sigma_w, sigma_w, 1e-12);
  EXPECT_NEAR(p.sigma_u, sigma_w / std::pow(0.2593, 0.4), 1e-12);
  EXPECT_NEAR(p.sigma_v, sigma_w / std::pow(0.2593, 0.4), 1e-12);
  EXPECT_NEAR(p.length_w, 100 * 0.3048, 1e-9);
  EXPECT_NEAR(p.length_u, 100 / std::pow(0.2593, 1.2) * 0.3048, 1e-9);
  EXPECT_NEAR(p.length_v, 100 / std::pow(0.2593, 1.2) * 0.3048, 1e-9);
  // sigma_u = 1.5433 / 0.58278 = 2.648 m/s; L_u = 100 / 0.19795 ft = 505.2 ft = 153.98 m.
  EXPECT_NEAR(p.sigma_u, 2.648, 1e-3);
  EXPECT_NEAR(p.length_u, 153.98, 0.02);
}

TEST(DrydenParametersTest, ClampedAtTenFeet) {
  const DrydenParameters a = dryden_parameters(0, 30 * kKt);
  const DrydenParameters b = dryden_parameters(10 * kFt, 30 * kKt);
  EXPECT_DOUBLE_EQ(a.length_w, b.length_w);
  EXPECT_DOUBLE_EQ(a.length_u, b.length_u);
  EXPECT_DOUBLE_EQ(a.sigma_u, b.sigma_u);
  EXPECT_NEAR(a.length_w, 10 * 0.3048, 1e-12);
  // 0.177 + 0.00823 = 0.18523.
  EXPECT_NEAR(a.length_u, 10 / std::pow(0.18523, 1.2) * 0.3048, 1e-12);
}

TEST(DrydenParametersTest, HighAltitudeTable) {
  // 5000 ft, moderate: between 10.6 ft/s at 3750 ft and 10.1 ft/s at 7500 ft, 1/3 of the way.
  const DrydenParameters p = dryden_parameters(5000 * kFt, 30 * kKt);
  const double sigma = (10.6 + (10.1 - 10.6) * (5000 - 3750) / (7500 - 3750.0)) * 0.3048;
  EXPECT_NEAR(p.sigma_u, sigma, 1e-9);
  EXPECT_NEAR(p.sigma_v, sigma, 1e-9);
  EXPECT_NEAR(p.sigma_w, sigma, 1e-9);
  EXPECT_NEAR(p.length_u, 1750 * 0.3048, 1e-9);
  EXPECT_NEAR(p.length_v, 1750 * 0.3048, 1e-9);
  EXPECT_NEAR(p.length_w, 1750 * 0.3048, 1e-9);
  // Light and severe at 5000 ft.
  EXPECT_NEAR(dryden_parameters(5000 * kFt, 15 * kKt).sigma_w,
              (7.4 + (6.7 - 7.4) / 3) * 0.3048, 1e-9);
  EXPECT_NEAR(dryden_parameters(5000 * kFt, 45 * kKt).sigma_w,
              (23.0 + (23.6 - 23.0) / 3) * 0.3048, 1e-9);
  // Above 80000 ft the last value is held: severe 5.1 ft/s, light and moderate 0.
  EXPECT_NEAR(dryden_parameters(90000 * kFt, 45 * kKt).sigma_u, 5.1 * 0.3048, 1e-9);
  EXPECT_EQ(dryden_parameters(90000 * kFt, 30 * kKt).sigma_u, 0);
  // 60000 ft severe: halfway between 12.1 and 7.9.
  EXPECT_NEAR(dryden_parameters(60000 * kFt, 45 * kKt).sigma_w, 10.0 * 0.3048, 1e-9);
}

TEST(DrydenParametersTest, HighAltitudeW20Reading) {
  // 5000 ft: light 7.16667, moderate 10.43333, severe 23.2 ft/s.
  const double light = 7.4 + (6.7 - 7.4) / 3, moderate = 10.6 + (10.1 - 10.6) / 3,
               severe = 23.0 + (23.6 - 23.0) / 3;
  const double h = 5000 * kFt;
  EXPECT_NEAR(dryden_parameters(h, 7.5 * kKt).sigma_w, 0.5 * light * kFt, 1e-9);
  EXPECT_NEAR(dryden_parameters(h, 22.5 * kKt).sigma_w, 0.5 * (light + moderate) * kFt, 1e-9);
  EXPECT_NEAR(dryden_parameters(h, 37.5 * kKt).sigma_w, 0.5 * (moderate + severe) * kFt, 1e-9);
  EXPECT_NEAR(dryden_parameters(h, 60 * kKt).sigma_w, (severe + (severe - moderate)) * kFt,
              1e-9);
}

TEST(DrydenParametersTest, TransitionBand) {
  // 1500 ft, moderate: halfway between 1000 ft (low altitude: sigma = 0.1 W20 = 3 kt in all
  // three channels, since 0.177 + 0.823 = 1; L = 1000 ft) and 2000 ft (table: 9.6 + (10.6 - 9.6)
  // * 250 / 2000 = 9.725 ft/s; L = 1750 ft).
  const DrydenParameters p = dryden_parameters(1500 * kFt, 30 * kKt);
  const double sigma = 0.5 * (3 * 0.514444 + 9.725 * 0.3048);
  EXPECT_NEAR(p.sigma_u, sigma, 1e-9);
  EXPECT_NEAR(p.sigma_v, sigma, 1e-9);
  EXPECT_NEAR(p.sigma_w, sigma, 1e-9);
  EXPECT_NEAR(p.length_u, 1375 * 0.3048, 1e-9);
  EXPECT_NEAR(p.length_w, 1375 * 0.3048, 1e-9);
}

TEST(DrydenParametersTest, ContinuousAndMonotoneAcrossBoundaries) {
  for (double kt : {15.0, 30.0, 45.0}) {
    const double w20 = kt * kKt;
    for (double h_ft : {1000.0, 2000.0}) {
      const DrydenParameters below = dryden_parameters(h_ft * kFt * (1 - 1e-9), w20);
      const DrydenParameters at = dryden_parameters(h_ft * kFt, w20);
      EXPECT_NEAR(below.sigma_u, at.sigma_u, 1e-6) << h_ft << " ft, " << kt << " kt";
      EXPECT_NEAR(below.sigma_v, at.sigma_v, 1e-6);
      EXPECT_NEAR(below.sigma_w, at.sigma_w, 1e-6);
      EXPECT_NEAR(below.length_u, at.length_u, 1e-5);
      EXPECT_NEAR(below.length_v, at.length_v, 1e-5);
      EXPECT_NEAR(below.length_w, at.length_w, 1e-5);
    }
    // Scale lengths and the vertical intensity grow with height from the ground to 2000 ft.
    DrydenParameters last = dryden_parameters(0, w20);
    for (double h_ft = 5; h_ft <= 2100; h_ft += 5) {
      const DrydenParameters p = dryden_parameters(h_ft * kFt, w20);
      EXPECT_GE(p.length_u, last.length_u) << h_ft;
      EXPECT_GE(p.length_v, last.length_v) << h_ft;
      EXPECT_GE(p.length_w, last.length_w) << h_ft;
      EXPECT_GE(p.sigma_w, last.sigma_w) << h_ft;
      EXPECT_GE(p.sigma_u, p.sigma_w - 1e-12) << h_ft;  // sigma_u >= sigma_w below 2000 ft
      last = p;
    }
  }
}

TEST(DrydenParametersTest, CalmAndBadArguments) {
  for (double h : {0.0, 30.0, 400.0, 1500.0, 20000.0}) {
    const DrydenParameters p = dryden_parameters(h, 0);
    EXPECT_EQ(p.sigma_u, 0) << h;
    EXPECT_EQ(p.sigma_v, 0) << h;
    EXPECT_EQ(p.sigma_w, 0) << h;
    EXPECT_GT(p.length_u, 0) << h;
  }
  EXPECT_THROW(dryden_parameters(-1, 10), std::invalid_argument);
  EXPECT_THROW(dryden_parameters(kNaN, 10), std::invalid_argument);
  EXPECT_THROW(dryden_parameters(kInf, 10), std::invalid_argument);
  EXPECT_THROW(dryden_parameters(100, -1), std::invalid_argument);
  EXPECT_THROW(dryden_parameters(100, kNaN), std::invalid_argument);
  EXPECT_THROW(dryden_parameters(100, kInf), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// The spectra's normalisation

double psd_u(double omega, double sigma, double L, double V) {
  const double x = L * omega / V;
  return sigma * sigma * (2 * L / (M_PI * V)) / (1 + x * x);
}
double psd_v(double omega, double sigma, double L, double V) {
  const double x = L * omega / V;
  return sigma * sigma * (L / (M_PI * V)) * (1 + 3 * x * x) / ((1 + x * x) * (1 + x * x));
}

// int_0^inf psd(omega) d omega by the midpoint rule on omega = (V / L) tan(theta).
template <class Psd>
double integrate(Psd psd, double sigma, double L, double V) {
  const int n = 20000;
  const double d = 0.5 * M_PI / n;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double theta = (i + 0.5) * d;
    const double c = std::cos(theta);
    sum += psd(V / L * std::tan(theta), sigma, L, V) * (V / L) / (c * c) * d;
  }
  return sum;
}

TEST(DrydenSpectrumTest, VarianceIsSigmaSquared) {
  for (double L : {30.0, 262.8, 533.4}) {
    for (double V : {1.0, 15.0}) {
      EXPECT_NEAR(integrate(psd_u, 1.7, L, V), 1.7 * 1.7, 1e-6) << L << " " << V;
      EXPECT_NEAR(integrate(psd_v, 1.7, L, V), 1.7 * 1.7, 1e-6) << L << " " << V;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Realised statistics

struct RunStats {
  double sigma[3];        // sample standard deviations of u, v, w (m/s)
  double corr_u, corr_w;  // autocorrelation of u at lag T_u and of w at lag T_w
};

// Steps one DrydenTurbulence for `correlation_times` T_u at speed V along +x and parameters p;
// statistics of the returned world vector (= (u, v, w) for flight along +x).
RunStats long_run(const DrydenParameters& p, double V, double dt, double correlation_times,
                  std::uint64_t seed) {
  DrydenTurbulence turbulence(seed, 0.5);
  const long lag_u = std::lround(p.length_u / V / dt), lag_w = std::lround(p.length_w / V / dt);
  const long n = std::lround(correlation_times * p.length_u / V / dt);
  std::vector<double> ring_u(lag_u, 0), ring_w(lag_w, 0);
  double sum[3] = {0, 0, 0}, sum2[3] = {0, 0, 0}, lagged_u = 0, lagged_w = 0;
  for (long k = 0; k < n; ++k) {
    const Vec3 t = turbulence.step(p, {V, 0, 0}, dt);
    for (int i = 0; i < 3; ++i) {
      sum[i] += t[i];
      sum2[i] += t[i] * t[i];
    }
    double& ru = ring_u[k % lag_u];
    if (k >= lag_u) lagged_u += ru * t.x;
    ru = t.x;
    double& rw = ring_w[k % lag_w];
    if (k >= lag_w) lagged_w += rw * t.z;
    rw = t.z;
  }
  RunStats s;
  double var[3];
  for (int i = 0; i < 3; ++i) {
    const double mean = sum[i] / n;
    var[i] = sum2[i] / n - mean * mean;
    s.sigma[i] = std::sqrt(var[i]);
  }
  s.corr_u = lagged_u / (n - lag_u) / var[0];
  s.corr_w = lagged_w / (n - lag_w) / var[2];
  return s;
}

// The key test: over 2000 correlation times of the slowest channel (u, T_u = L_u / V = 17.5 s
// here), the realised intensities are the asked ones, at either time step; u's autocorrelation
// at lag T_u is e^-1, w's at lag T_w e^-1 (1 - 1/2) (the Dryden autocorrelations).
TEST(DrydenTurbulenceTest, RealisedIntensitiesAtTwoTimeSteps) {
  const DrydenParameters p = dryden_parameters(100, turbulence_w20(TurbulenceLevel::kModerate));
  const double V = 15;
  const double asked[3] = {p.sigma_u, p.sigma_v, p.sigma_w};
  for (double dt : {0.005, 0.05}) {
    const RunStats s = long_run(p, V, dt, 2000, 42);
    const char* names[3] = {"u", "v", "w"};
    for (int i = 0; i < 3; ++i) {
      const double ratio = s.sigma[i] / asked[i];
      EXPECT_NEAR(ratio, 1, 0.10) << names[i] << " at dt " << dt;
      std::cout << "realised/asked sigma_" << names[i] << " at dt " << dt << ": " << ratio
                << " (asked " << asked[i] << " m/s)\n";
      RecordProperty("ratio_sigma_" + std::string(names[i]) + "_dt_" +
                         (dt < 0.01 ? std::string("0.005") : std::string("0.05")),
                     std::to_string(ratio));
    }
    // The lag-T sample autocorrelation of 2000 correlation times scatters by about 0.03
    // (Bartlett's formula for an exponential autocorrelation): 0.1 is three of those, and a
    // time constant off by a factor of two (e^-0.5 = 0.61, e^-2 = 0.14) is far outside.
    EXPECT_NEAR(s.corr_u, std::exp(-1.0), 0.1) << "dt " << dt;
    EXPECT_NEAR(s.corr_w, 0.5 * std::exp(-1.0), 0.1) << "dt " << dt;
    std::cout << "lag-T autocorrelation at dt " << dt << ": u " << s.corr_u << " (e^-1 = "
              << std::exp(-1.0) << "), w " << s.corr_w << " (e^-1 / 2 = " << 0.5 * std::exp(-1.0)
              << ")\n";
  }
}

// An ensemble of independent drones: the sample variance of each channel after each step.
struct Ensemble {
  std::vector<DrydenTurbulence> members;
  std::vector<Vec3> last, previous;
  explicit Ensemble(int n, double min_airspeed) {
    for (int i = 0; i < n; ++i) members.emplace_back(1000 + i, min_airspeed);
  }
  void step(const DrydenParameters& p, const Vec3& air, double dt) {
    previous = last;
    last.clear();
    for (DrydenTurbulence& m : members) {
      m.step(p, air, dt);
      last.push_back(m.last_uvw());
    }
  }
  double variance(int axis) const {
    double s = 0;
    for (const Vec3& v : last) s += v[axis] * v[axis];  // mean zero
    return s / last.size();
  }
  // Correlation of the channel between the last two steps (the variances being sigma^2).
  double correlation(int axis, double sigma) const {
    double s = 0;
    for (std::size_t i = 0; i < last.size(); ++i) s += last[i][axis] * previous[i][axis];
    return s / last.size() / (sigma * sigma);
  }
};

void expect_variances(const Ensemble& e, const DrydenParameters& p, const std::string& what) {
  const double sigma[3] = {p.sigma_u, p.sigma_v, p.sigma_w};
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(e.variance(i) / (sigma[i] * sigma[i]), 1, 0.05) << what << ", axis " << i;
}

// 20000 drones (relative standard error of a variance: 1 %): the first step is already
// stationary, and the variance stays sigma^2 through changes of dt (from 1e-4 s to many
// correlation times), of speed (hover on the floor) and of height (new L and sigma).
TEST(DrydenTurbulenceTest, StationaryWhateverDtSpeedAndHeight) {
  const double w20 = turbulence_w20(TurbulenceLevel::kModerate);
  const DrydenParameters low = dryden_parameters(100, w20), high = dryden_parameters(800, w20);
  Ensemble e(20000, 1.0);
  e.step(low, {15, 0, 0}, 0.005);
  expect_variances(e, low, "first step");
  e.step(low, {15, 0, 0}, 1e-4);
  expect_variances(e, low, "dt 1e-4");
  e.step(low, {0, 0, 0}, 0.05);
  expect_variances(e, low, "hover");
  e.step(high, {3, 4, 0}, 0.02);
  expect_variances(e, high, "800 m");
  e.step(high, {3, 4, 0}, 500);
  expect_variances(e, high, "dt 500 s");
  e.step(low, {0, 20, 1}, 0.5);
  expect_variances(e, low, "back at 100 m");
}

// One step of dt = T: correlations e^-1 (u) and e^-1 (1 - 1/2) (v, w) exactly, whatever dt; at
// hover T = L / min_airspeed.
TEST(DrydenTurbulenceTest, OneStepCorrelationAndHoverFloor) {
  const DrydenParameters p = dryden_parameters(100, turbulence_w20(TurbulenceLevel::kSevere));
  const double floor = 2;
  {
    Ensemble e(20000, floor);
    e.step(p, {12, 0, 0}, 0.01);
    e.step(p, {12, 0, 0}, p.length_u / 12);
    EXPECT_NEAR(e.correlation(0, p.sigma_u), std::exp(-1.0), 0.03);
  }
  {
    Ensemble e(20000, floor);
    e.step(p, {0, 0, 0}, 0.01);
    e.step(p, {0, 0, 0}, p.length_u / floor);  // T_u = L_u / min_airspeed
    EXPECT_NEAR(e.correlation(0, p.sigma_u), std::exp(-1.0), 0.03);
    e.step(p, {0, 0, 0}, p.length_w / floor);
    EXPECT_NEAR(e.correlation(2, p.sigma_w), 0.5 * std::exp(-1.0), 0.03);
    e.step(p, {0, 0, 0}, p.length_v / floor);
    EXPECT_NEAR(e.correlation(1, p.sigma_v), 0.5 * std::exp(-1.0), 0.03);
  }
  // Exactly: hovering on a floor of 2 m/s is flying at 2 m/s (+x, the initial axis).
  DrydenTurbulence hover(7, floor), slow(7, floor), flying(7, 0.1), faster(7, floor);
  bool differs = false;
  for (int k = 0; k < 200; ++k) {
    const Vec3 a = hover.step(p, {0, 0, 0}, 0.01);
    const Vec3 b = slow.step(p, {0.5, 0, 0.5}, 0.01);  // below the floor
    const Vec3 c = flying.step(p, {2, 0, 0}, 0.01);
    const Vec3 d = faster.step(p, {4, 0, 0}, 0.01);
    ASSERT_EQ(a, b);
    ASSERT_EQ(a, c);
    differs = differs || !(a == d);
  }
  EXPECT_TRUE(differs);
}

TEST(DrydenTurbulenceTest, Axes) {
  const DrydenParameters p = dryden_parameters(50, 10);
  DrydenTurbulence t(3, 1);
  EXPECT_EQ(t.last_uvw(), (Vec3{0, 0, 0}));
  // Along +y: u = +y, v (left) = -x.
  Vec3 out = t.step(p, {0, 5, 1}, 0.01);
  Vec3 uvw = t.last_uvw();
  EXPECT_DOUBLE_EQ(out.x, -uvw.y);
  EXPECT_DOUBLE_EQ(out.y, uvw.x);
  EXPECT_DOUBLE_EQ(out.z, uvw.z);
  // Horizontal speed below 0.1 m/s keeps the last axis.
  out = t.step(p, {0.05, -0.05, -3}, 0.01);
  uvw = t.last_uvw();
  EXPECT_DOUBLE_EQ(out.x, -uvw.y);
  EXPECT_DOUBLE_EQ(out.y, uvw.x);
  // Along (1, 1, 0) / sqrt(2).
  out = t.step(p, {3, 3, 0}, 0.01);
  uvw = t.last_uvw();
  const double c = std::sqrt(0.5);
  EXPECT_NEAR(out.x, c * (uvw.x - uvw.y), 1e-12);
  EXPECT_NEAR(out.y, c * (uvw.x + uvw.y), 1e-12);
  EXPECT_NEAR(out.z, uvw.z, 1e-12);
  // A calm day.
  DrydenTurbulence calm(3, 1);
  EXPECT_EQ(calm.step(dryden_parameters(50, 0), {5, 0, 0}, 0.01), (Vec3{0, 0, 0}));
}

TEST(DrydenTurbulenceTest, Deterministic) {
  const DrydenParameters p = dryden_parameters(100, 12);
  DrydenTurbulence a(11, 1), b(11, 1), c(12, 1);
  int same_as_c = 0;
  for (int k = 0; k < 1000; ++k) {
    const Vec3 air{10 + std::sin(0.01 * k), 2, 0};
    const Vec3 x = a.step(p, air, 0.01), y = b.step(p, air, 0.01), z = c.step(p, air, 0.01);
    ASSERT_EQ(x, y) << k;
    same_as_c += x == z;
  }
  EXPECT_EQ(same_as_c, 0);
}

TEST(DrydenTurbulenceTest, BadArgumentsThrow) {
  EXPECT_THROW(DrydenTurbulence(1, 0), std::invalid_argument);
  EXPECT_THROW(DrydenTurbulence(1, -1), std::invalid_argument);
  EXPECT_THROW(DrydenTurbulence(1, kNaN), std::invalid_argument);
  EXPECT_THROW(DrydenTurbulence(1, kInf), std::invalid_argument);
  DrydenTurbulence t(1, 1);
  const DrydenParameters p = dryden_parameters(100, 10);
  EXPECT_THROW(t.step(p, {1, 0, 0}, 0), std::invalid_argument);
  EXPECT_THROW(t.step(p, {1, 0, 0}, -0.01), std::invalid_argument);
  EXPECT_THROW(t.step(p, {1, 0, 0}, kNaN), std::invalid_argument);
  EXPECT_THROW(t.step(p, {1, 0, 0}, kInf), std::invalid_argument);
  EXPECT_THROW(t.step(p, {kNaN, 0, 0}, 0.01), std::invalid_argument);
  EXPECT_THROW(t.step(p, {0, 0, kInf}, 0.01), std::invalid_argument);
  DrydenParameters bad = p;
  bad.sigma_v = -1;
  EXPECT_THROW(t.step(bad, {1, 0, 0}, 0.01), std::invalid_argument);
  bad = p;
  bad.sigma_w = kNaN;
  EXPECT_THROW(t.step(bad, {1, 0, 0}, 0.01), std::invalid_argument);
  bad = p;
  bad.length_u = 0;
  EXPECT_THROW(t.step(bad, {1, 0, 0}, 0.01), std::invalid_argument);
  bad = p;
  bad.length_w = kInf;
  EXPECT_THROW(t.step(bad, {1, 0, 0}, 0.01), std::invalid_argument);
  EXPECT_NO_THROW(t.step(p, {1, 0, 0}, 0.01));
}

// ---------------------------------------------------------------------------------------------
// Gusts

// Steps a field at 10 m/s along +x by dt = 0.01 s and returns the gust velocity after each
// step (step k ends at t = 0.01 (k + 1)).
std::vector<Vec3> fly_through(GustField& field, int steps, Vec3 air = {10, 0, 0}) {
  std::vector<Vec3> out;
  for (int k = 0; k < steps; ++k) out.push_back(field.step(air, 0.01));
  return out;
}

TEST(GustTest, SingleOneCosineGust) {
  // Starts at 2 s; at 10 m/s the peak (x = 50 m) is at 7 s and the end (x = 100 m) at 12 s.
  GustField field({Gust{2, 8, 50, {0, 2, 0}}}, 0.5);
  const std::vector<Vec3> v = fly_through(field, 1400);
  auto at = [&](double t) { return v[std::lround(t / 0.01) - 1]; };
  EXPECT_NEAR(field.time(), 14, 1e-9);
  for (double t : {0.01, 1.0, 1.99}) EXPECT_EQ(at(t), (Vec3{0, 0, 0})) << t;
  EXPECT_NEAR(norm(at(2.0)), 0, 1e-9);  // x = 0 up to the rounding of the accumulated time
  EXPECT_NEAR(at(7).y, 8, 1e-9);            // peak
  EXPECT_NEAR(at(4.5).y, 4, 1e-9);          // x = 25 m: half the amplitude
  EXPECT_NEAR(at(9.5).y, 4, 1e-9);          // x = 75 m
  EXPECT_NEAR(at(3).y, 4 * (1 - std::cos(M_PI * 10 / 50)), 1e-9);  // x = 10 m
  EXPECT_EQ(at(7).x, 0);
  EXPECT_EQ(at(7).z, 0);
  for (double t : {12.01, 12.5, 14.0}) EXPECT_EQ(at(t), (Vec3{0, 0, 0})) << t;
  double peak = 0;
  for (const Vec3& g : v) {
    EXPECT_GE(g.y, 0);
    peak = std::max(peak, g.y);
  }
  EXPECT_NEAR(peak, 8, 1e-9);
}

TEST(GustTest, EnteredWithinAStepAndFloored) {
  // Starts at 2.005 s, inside the step (2.00, 2.01]: at its end x = 10 * 0.005 = 0.05 m.
  GustField field({Gust{2.005, 8, 50, {1, 0, 0}}}, 10);
  const std::vector<Vec3> v = fly_through(field, 300, {0, 0, 0});  // hover: floor of 10 m/s
  EXPECT_EQ(v[199], (Vec3{0, 0, 0}));
  EXPECT_NEAR(v[200].x, 4 * (1 - std::cos(M_PI * 0.05 / 50)), 1e-12);
  EXPECT_NEAR(v[299].x, 4 * (1 - std::cos(M_PI * 9.95 / 50)), 1e-9);  // t = 3 s, x = 9.95 m
}

// Gusts are met one at a time, in order of their start: a (entered at 1 s, 2 x 20 m at 8 m/s:
// until 6 s), then c, due at 1 s too (6 to 11 s), then b, due at 1.5 s (from 11 s). The wind
// never exceeds the largest amplitude (overlapping gusts added up once reached 15 times it).
TEST(GustTest, GustsComeOneAtATime) {
  const Gust a{1, 3, 20, {1, 0, 0}}, b{1.5, -2, 40, {0, 0, 1}}, c{1, 3, 20, {1, 0, 0}};
  GustField together({b, a, c}, 1);
  GustField alone_a({a}, 1);
  double peak_b_time = -1, peak_b = 0, largest = 0;
  for (int k = 0; k < 3000; ++k) {
    const Vec3 air{8, 0, 0};
    const double t = (k + 1) * 0.01;
    const Vec3 s = together.step(air, 0.01), ga = alone_a.step(air, 0.01);
    largest = std::max(largest, norm(s));
    if (t < 5.99) {
      EXPECT_EQ(s.x, ga.x) << t;  // Only a.
      EXPECT_EQ(s.z, 0) << t;
    }
    if (-s.z > peak_b) peak_b = -s.z, peak_b_time = t;
  }
  EXPECT_LE(largest, 3 + 1e-12);
  // b entered at 11 s, peaks 40 m = 5 s later, at its full amplitude.
  EXPECT_NEAR(peak_b_time, 16, 0.02);
  EXPECT_NEAR(peak_b, 2, 1e-3);
}

TEST(GustTest, Schedule) {
  const std::vector<Gust> s = gust_schedule(0.01, 1e6, 6, 30, {0, 0, 0}, 5);
  EXPECT_NEAR(static_cast<double>(s.size()), 10000, 300);  // Poisson: sd 100
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_GE(s[i].start_time, 0);
    EXPECT_LT(s[i].start_time, 1e6);
    if (i > 0) {
      EXPECT_GE(s[i].start_time, s[i - 1].start_time);
    }
    EXPECT_EQ(s[i].amplitude, 6);
    EXPECT_EQ(s[i].length, 30);
    EXPECT_NEAR(norm(s[i].direction), 1, 1e-12);
    EXPECT_EQ(s[i].direction.z, 0);
  }
  // Horizontal directions spread over the circle: their mean is near zero.
  Vec3 mean;
  for (const Gust& g : s) mean = mean + (1.0 / s.size()) * g.direction;
  EXPECT_LT(norm(mean), 0.05);
  // Deterministic from the seed.
  const std::vector<Gust> again = gust_schedule(0.01, 1e6, 6, 30, {0, 0, 0}, 5);
  ASSERT_EQ(again.size(), s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_EQ(again[i].start_time, s[i].start_time);
    EXPECT_EQ(again[i].direction, s[i].direction);
  }
  const std::vector<Gust> other = gust_schedule(0.01, 1e6, 6, 30, {0, 0, 0}, 6);
  EXPECT_NE(other.front().start_time, s.front().start_time);
  // A given direction is used, normalised; no gusts at rate 0 or over no time.
  for (const Gust& g : gust_schedule(0.1, 100, 6, 30, {0, 0, -3}, 5))
    EXPECT_EQ(g.direction, (Vec3{0, 0, -1}));
  EXPECT_TRUE(gust_schedule(0, 100, 6, 30, {}, 5).empty());
  EXPECT_TRUE(gust_schedule(1, 0, 6, 30, {}, 5).empty());
}

TEST(GustTest, BadArgumentsThrow) {
  EXPECT_THROW(GustField({}, 0), std::invalid_argument);
  EXPECT_THROW(GustField({}, kNaN), std::invalid_argument);
  EXPECT_THROW(GustField({Gust{0, 1, 0, {1, 0, 0}}}, 1), std::invalid_argument);
  EXPECT_THROW(GustField({Gust{0, 1, -5, {1, 0, 0}}}, 1), std::invalid_argument);
  EXPECT_THROW(GustField({Gust{0, 1, 5, {0, 0, 0}}}, 1), std::invalid_argument);
  EXPECT_THROW(GustField({Gust{0, 1, 5, {kNaN, 0, 0}}}, 1), std::invalid_argument);
  EXPECT_THROW(GustField({Gust{kNaN, 1, 5, {1, 0, 0}}}, 1), std::invalid_argument);
  EXPECT_THROW(GustField({Gust{0, kInf, 5, {1, 0, 0}}}, 1), std::invalid_argument);
  GustField field({}, 1);
  EXPECT_THROW(field.step({1, 0, 0}, 0), std::invalid_argument);
  EXPECT_THROW(field.step({1, 0, 0}, kNaN), std::invalid_argument);
  EXPECT_THROW(field.step({kInf, 0, 0}, 0.01), std::invalid_argument);
  EXPECT_EQ(field.step({1, 0, 0}, 0.01), (Vec3{0, 0, 0}));
  EXPECT_THROW(gust_schedule(-1, 10, 1, 5, {}, 1), std::invalid_argument);
  EXPECT_THROW(gust_schedule(kInf, 10, 1, 5, {}, 1), std::invalid_argument);
  EXPECT_THROW(gust_schedule(1, -10, 1, 5, {}, 1), std::invalid_argument);
  EXPECT_THROW(gust_schedule(1, 10, kNaN, 5, {}, 1), std::invalid_argument);
  EXPECT_THROW(gust_schedule(1, 10, 1, 0, {}, 1), std::invalid_argument);
  EXPECT_THROW(gust_schedule(1, 10, 1, 5, {kNaN, 0, 0}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace swarmsim
