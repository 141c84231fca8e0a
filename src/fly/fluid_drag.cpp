#include "fly/fluid_drag.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace swarmsim {
namespace {

// Products are grouped as MuJoCo 2.2.2 groups them, so that results agree to the last bit or
// nearly: ((a * b) * c) where MuJoCo writes a * b * c.

inline double sq(double x) { return x * x; }

inline void cross(const double a[3], const double b[3], double out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

inline double norm(const double a[3]) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

// out = R^T a (R row-major).
inline void mul_transpose(const double R[9], const double a[3], double out[3]) {
  out[0] = R[0] * a[0] + R[3] * a[1] + R[6] * a[2];
  out[1] = R[1] * a[0] + R[4] * a[1] + R[7] * a[2];
  out[2] = R[2] * a[0] + R[5] * a[1] + R[8] * a[2];
}

// out = R a.
inline void mul(const double R[9], const double a[3], double out[3]) {
  out[0] = R[0] * a[0] + R[1] * a[1] + R[2] * a[2];
  out[1] = R[3] * a[0] + R[4] * a[1] + R[5] * a[2];
  out[2] = R[6] * a[0] + R[7] * a[1] + R[8] * a[2];
}

std::string geom_label(const mjModel* m, int geom) {
  const char* name = (geom >= 0 && geom < m->ngeom) ? mj_id2name(m, mjOBJ_GEOM, geom) : nullptr;
  return name && *name ? "geom \"" + std::string(name) + "\" (id " + std::to_string(geom) + ")"
                       : "geom id " + std::to_string(geom);
}

}  // namespace

void prepare_ellipsoid_fluid(EllipsoidFluid& f) {
  const double* s = f.semiaxes;
  EllipsoidFluid::Derived& k = f.derived;
  for (int i = 0; i < 3; ++i) {
    k.rho_vmass[i] = f.density * f.virtual_mass[i];
    k.rho_vinertia[i] = f.density * f.virtual_inertia[i];
    k.yz[i] = s[(i + 1) % 3] * s[(i + 2) % 3];
    k.yz2[i] = sq(k.yz[i]);
    k.yz4[i] = sq(k.yz[i]) * sq(k.yz[i]);
  }
  const double volume = 4.0 / 3.0 * mjPI * s[0] * s[1] * s[2];
  const double r_max = std::max(std::max(s[0], s[1]), s[2]);
  const double r_min = std::min(std::min(s[0], s[1]), s[2]);
  const double r_mid = s[0] + s[1] + s[2] - r_max - r_min;
  k.a_max = mjPI * r_max * r_mid;
  k.magnus_gain = f.magnus * f.density * volume;
  k.kutta_gain = f.kutta * f.density;
  // Stokes drag of the sphere of diameter D = 2/3 (r_x + r_y + r_z): force 3 pi D mu v, torque
  // pi D^3 mu w.
  const double diameter = 2.0 / 3.0 * (s[0] + s[1] + s[2]);
  k.visc_force = f.viscosity * (3.0 * mjPI * diameter);
  k.visc_torque = f.viscosity * (mjPI * diameter * diameter * diameter);
  // Quadratic angular drag: per axis the moment 8/15 pi r_i max(r_j, r_k)^4 (a disc of radius
  // max(r_j, r_k) and thickness r_i spinning about i) weighs with C_angular, the rest up to the
  // largest such moment with C_slender.
  const double i_max = 8.0 / 15.0 * mjPI * r_mid * (sq(r_max) * sq(r_max));
  for (int i = 0; i < 3; ++i) {
    const double r_far = std::max(s[(i + 1) % 3], s[(i + 2) % 3]);
    const double moment = 8.0 / 15.0 * mjPI * s[i] * (sq(r_far) * sq(r_far));
    k.ang_moment[i] = f.angular * moment + f.slender * (i_max - moment);
  }
}

EllipsoidFluid read_ellipsoid_fluid(const mjModel* m, int geom, double density, double viscosity,
                                    const double wind[3]) {
  if (geom < 0 || geom >= m->ngeom)
    throw std::runtime_error("ellipsoid fluid: no " + geom_label(m, geom) + " in the model");
  const mjtNum* fluid = m->geom_fluid + mjNFLUID * geom;
  // geom_fluid[0] is the interaction coefficient: 1 for fluidshape="ellipsoid", 0 for "none".
  if (!(fluid[0] > 0))
    throw std::runtime_error("ellipsoid fluid: " + geom_label(m, geom) +
                             " does not have fluidshape=\"ellipsoid\"");
  EllipsoidFluid f;
  const mjtNum* size = m->geom_size + 3 * geom;
  // Semi-axes as MuJoCo's mju_geomSemiAxes: spheres, capsules and cylinders by radius and
  // (half-)length, all else (ellipsoid, box, ...) straight from geom_size.
  switch (m->geom_type[geom]) {
    case mjGEOM_SPHERE:
      f.semiaxes[0] = f.semiaxes[1] = f.semiaxes[2] = size[0];
      break;
    case mjGEOM_CAPSULE:
      f.semiaxes[0] = f.semiaxes[1] = size[0];
      f.semiaxes[2] = size[1] + size[0];
      break;
    case mjGEOM_CYLINDER:
      f.semiaxes[0] = f.semiaxes[1] = size[0];
      f.semiaxes[2] = size[1];
      break;
    default:
      for (int i = 0; i < 3; ++i) f.semiaxes[i] = size[i];
  }
  f.interaction = fluid[0];
  f.blunt = fluid[1];
  f.slender = fluid[2];
  f.angular = fluid[3];
  f.kutta = fluid[4];
  f.magnus = fluid[5];
  for (int i = 0; i < 3; ++i) {
    f.virtual_mass[i] = fluid[6 + i];
    f.virtual_inertia[i] = fluid[9 + i];
    f.wind[i] = wind[i];
  }
  f.density = density;
  f.viscosity = viscosity;
  prepare_ellipsoid_fluid(f);
  return f;
}

void ellipsoid_fluid_wrench(const EllipsoidFluid& f, const double R[9], const double v[3],
                            const double w[3], double force[3], double torque[3]) {
  const EllipsoidFluid::Derived& k = f.derived;
  const double rho = f.density;

  // Geom-frame velocities; the wind moves the air, so it only changes the linear one.
  double vl[3], wl[3], wind_l[3];
  mul_transpose(R, v, vl);
  mul_transpose(R, f.wind, wind_l);
  for (int i = 0; i < 3; ++i) vl[i] -= wind_l[i];
  mul_transpose(R, w, wl);

  double fl[3], tl[3];  // geom-frame force and torque

  // Added mass with zero acceleration: the momentum of the entrained fluid, p = rho m_a v and
  // L = rho I_a w, gives f = p x w and t = p x v + L x w.
  double p[3], L[3], pxw[3], pxv[3], Lxw[3];
  for (int i = 0; i < 3; ++i) {
    p[i] = k.rho_vmass[i] * vl[i];
    L[i] = k.rho_vinertia[i] * wl[i];
  }
  cross(p, wl, pxw);
  cross(p, vl, pxv);
  cross(L, wl, Lxw);
  for (int i = 0; i < 3; ++i) {
    tl[i] = (f.added_mass_moment ? pxv[i] : 0.0) + Lxw[i];
    fl[i] = pxw[i];
  }

  // Projection of the ellipsoid along v: area A_proj = pi sqrt(den / num), where num = n.v and
  // den = |n|^2 for the unnormalised normal n_i = yz2_i v_i of the projected cross-section.
  const double den = k.yz4[0] * sq(vl[0]) + k.yz4[1] * sq(vl[1]) + k.yz4[2] * sq(vl[2]);
  const double num = sq(k.yz[0] * vl[0]) + sq(k.yz[1] * vl[1]) + sq(k.yz[2] * vl[2]);
  const double a_proj = mjPI * std::sqrt(den / std::max(mjMINVAL, num));
  const double speed = norm(vl);

  // Magnus and Kutta lift (zero for coefficients zero: skipped).
  double lift[3] = {0, 0, 0};
  if (f.magnus != 0) {
    cross(wl, vl, lift);
    for (double& x : lift) x *= k.magnus_gain;
  }
  if (f.kutta != 0) {
    // cos(alpha) n / |n| = (num / (|v| den)) n: one division instead of two square roots.
    const double cos_alpha = num / std::max(mjMINVAL, speed * den);
    const double n[3] = {k.yz2[0] * vl[0], k.yz2[1] * vl[1], k.yz2[2] * vl[2]};
    double circ[3], kf[3];
    cross(n, vl, circ);
    const double gain = k.kutta_gain * cos_alpha * a_proj;
    for (double& x : circ) x *= gain;
    cross(circ, vl, kf);
    for (int i = 0; i < 3; ++i) lift[i] += kf[i];
  }

  // Linear drag: Stokes plus quadratic (blunt on the projected area, slender on the rest of the
  // largest cross-section), and angular drag likewise.
  const double drag_lin =
      k.visc_force + rho * speed * (a_proj * f.blunt + f.slender * (k.a_max - a_proj));
  const double mom[3] = {wl[0] * k.ang_moment[0], wl[1] * k.ang_moment[1],
                         wl[2] * k.ang_moment[2]};
  const double drag_ang = k.visc_torque + rho * norm(mom);
  for (int i = 0; i < 3; ++i) {
    tl[i] -= drag_ang * wl[i];
    fl[i] += lift[i] - drag_lin * vl[i];
  }

  if (f.interaction != 1) {
    for (int i = 0; i < 3; ++i) {
      fl[i] *= f.interaction;
      tl[i] *= f.interaction;
    }
  }
  mul(R, fl, force);
  mul(R, tl, torque);
}

}  // namespace swarmsim
