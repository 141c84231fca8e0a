// Aerodynamic drag of a drone computed outside MuJoCo: MuJoCo 2.2.2's ellipsoid fluid model
// (geom fluidshape="ellipsoid", documented under "Ellipsoid-based fluid model"), reproduced term
// by term so that writing the result into d->qfrc_applied of the drone's free joint gives the same
// trajectory as letting MuJoCo apply it (which costs O(nv) per body through mj_applyFT).
//
// The model, in the geom frame (semi-axes r = (r_x, r_y, r_z), local linear velocity
// v = R^T (v_geom - wind), local angular velocity w = R^T w_geom, rho density, mu viscosity):
//   added mass (zero acceleration)  f += (rho m_a v) x w        t += (rho m_a v) x v + (rho I_a w) x w
//   Magnus                          f += C_M rho V (w x v),                 V = 4/3 pi r_x r_y r_z
//   Kutta lift                      f += C_K rho cos(a) A_proj ((n x v) x v), n the unit normal of
//                                        (r_y^2 r_z^2 v_x, r_z^2 r_x^2 v_y, r_x^2 r_y^2 v_z), the
//                                        projected cross-section, cos(a) = n.v / |v|
//   linear drag                     f -= (3 pi D mu + rho |v| (C_blunt A_proj + C_slender
//                                        (A_max - A_proj))) v,              D = 2/3 (r_x + r_y + r_z)
//   angular drag                    t -= (pi D^3 mu + rho |W|) w,  W_i = w_i (C_ang I_i + C_slender
//                                        (I_max - I_i)),  I_i = 8/15 pi r_i max(r_j, r_k)^4
// with A_proj the area of the ellipsoid's projection along v and A_max = pi r_max r_mid,
// I_max = 8/15 pi r_mid r_max^4. Force and torque act at the geom centre and are rotated to the
// world frame with R; everything is scaled by the geom's fluid interaction coefficient (1).
#pragma once

#include <mujoco/mujoco.h>

namespace swarmsim {

// Parameters of one ellipsoid fluid geom, read from a compiled model (geom_size, geom_fluid), plus
// the medium. The first block is the input; `prepare_ellipsoid_fluid` derives the second from it
// (read_ellipsoid_fluid does so): call it again after changing any input field.
struct EllipsoidFluid {
  double semiaxes[3] = {0, 0, 0};         // m, in the geom frame (mju_geomSemiAxes of MuJoCo)
  double interaction = 1;                 // geom_fluid[0]: scales everything (1 when enabled)
  double blunt = 0, slender = 0, angular = 0, kutta = 0, magnus = 0;  // fluidcoef
  double virtual_mass[3] = {0, 0, 0};     // m^3, as compiled (times density: added mass, kg)
  double virtual_inertia[3] = {0, 0, 0};  // m^5, as compiled (times density: kg m^2)
  double density = 0;                     // kg/m^3
  double viscosity = 0;                   // Pa s
  double wind[3] = {0, 0, 0};             // world frame, m/s
  // The added-mass ("Munk") moment (rho m_a v) x v of the torque: MuJoCo always applies it;
  // swarmsim's flights leave it out by default ([flight] added_mass_moment, docs/disturbance.md).
  bool added_mass_moment = true;

  // Derived: products formed exactly as MuJoCo forms them per call (same rounding).
  struct Derived {
    double rho_vmass[3];     // density * virtual_mass
    double rho_vinertia[3];  // density * virtual_inertia
    double yz2[3];           // (r_y r_z)^2, (r_z r_x)^2, (r_x r_y)^2: unnormalised projection normal
    double yz4[3];           // their squares
    double yz[3];            // r_y r_z, r_z r_x, r_x r_y
    double magnus_gain;      // magnus * density * volume
    double kutta_gain;       // kutta * density
    double a_max;            // pi r_max r_mid
    double visc_force;       // viscosity * 3 pi D
    double visc_torque;      // viscosity * pi D^3
    double ang_moment[3];    // angular * I_i + slender * (I_max - I_i)
  } derived{};
};

// Recomputes f.derived from the input fields of f.
void prepare_ellipsoid_fluid(EllipsoidFluid& f);

// Reads geom `geom` of model m (must have fluidshape ellipsoid, else throws std::runtime_error
// naming the geom); density, viscosity and wind are given explicitly (the flown model has
// density 0, which switches MuJoCo's own fluid forces off).
EllipsoidFluid read_ellipsoid_fluid(const mjModel* m, int geom, double density, double viscosity,
                                    const double wind[3]);

// Force and torque (world frame, torque about the geom centre) that MuJoCo 2.2.2's ellipsoid
// model applies to a geom with world orientation R (row-major 3x3, geom frame -> world, as
// d->geom_xmat), linear velocity v of the geom centre (world) and angular velocity w (world).
// Allocation-free; force and torque may not alias the inputs.
void ellipsoid_fluid_wrench(const EllipsoidFluid& f, const double R[9], const double v[3],
                            const double w[3], double force[3], double torque[3]);

}  // namespace swarmsim
