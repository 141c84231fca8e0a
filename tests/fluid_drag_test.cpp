// Our ellipsoid fluid drag (fly/fluid_drag.h) against MuJoCo 2.2.2's own: the wrench MuJoCo puts
// into qfrc_passive for the quadrotor template's drag geom, over many random states, and the
// documented blunt/slender drag worked out by hand.
#include "fly/fluid_drag.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace swarmsim {
namespace {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using Model = std::unique_ptr<mjModel, ModelDeleter>;
using Data = std::unique_ptr<mjData, DataDeleter>;

Model load(const std::string& path) {
  char error[1000] = "";
  Model m(mj_loadXML(path.c_str(), nullptr, error, sizeof error));
  if (!m) ADD_FAILURE() << path << ": " << error;
  return m;
}

Model load_template() { return load(SWARMSIM_SOURCE_DIR "/models/quadrotor.xml"); }

// Agreement bound. Both sides evaluate the same formulas in double precision; they differ only in
// rounding (MuJoCo gets the geom velocity through the com-based cvel and its frame transforms,
// and maps the wrench through the Jacobian), a few ulps of the largest wrench term. 1e-9 relative
// to the size of the force (torque) vector leaves six orders of magnitude of headroom while any
// missing or mis-signed term (the smallest, Stokes drag, is ~1e-5 relative) still fails.
constexpr double kRelTol = 1e-9;

double norm3(const double* a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

struct Comparison {
  double force_err = 0, torque_err = 0;  // max over components, relative to the vector's norm
};

// Sets the state of the free body whose free joint starts at dof `dof` and qpos `adr`, runs
// mj_forward, and compares qfrc_passive of that joint with ellipsoid_fluid_wrench of geom `g`
// (at the body origin). Returns the relative errors and expects them within kRelTol.
Comparison compare(const mjModel* m, mjData* d, int g, const EllipsoidFluid& f, const double pos[3],
                   const double quat[4], const double v[3], const double w_body[3]) {
  const int body = m->geom_bodyid[g];
  const int jnt = m->body_jntadr[body];
  const int adr = m->jnt_qposadr[jnt], dof = m->jnt_dofadr[jnt];
  for (int i = 0; i < 3; ++i) d->qpos[adr + i] = pos[i];
  for (int i = 0; i < 4; ++i) d->qpos[adr + 3 + i] = quat[i];
  for (int i = 0; i < 3; ++i) {
    d->qvel[dof + i] = v[i];          // free joint: world-frame linear velocity of the body origin
    d->qvel[dof + 3 + i] = w_body[i];  // and body-frame angular velocity
  }
  mj_forward(m, d);

  // The geom sits at the body origin with the body's orientation (what the flight code relies on).
  const double* R = d->geom_xmat + 9 * g;
  for (int i = 0; i < 3; ++i) EXPECT_EQ(d->geom_xpos[3 * g + i], d->xpos[3 * body + i]);
  for (int i = 0; i < 9; ++i) EXPECT_EQ(R[i], d->xmat[9 * body + i]);

  // Inputs as the flight code has them: v from qvel, w = R_body * (body-frame qvel).
  double w[3];
  mju_rotVecMat(w, w_body, d->xmat + 9 * body);
  double force[3], torque[3];
  ellipsoid_fluid_wrench(f, R, v, w, force, torque);
  // Generalised force of a free joint: world force, then the torque in the body frame.
  double torque_body[3];
  mju_rotVecMatT(torque_body, torque, d->xmat + 9 * body);

  const double* q = d->qfrc_passive + dof;
  // A moving body feels a wrench: the comparison is not of zeros.
  if (norm3(v) + norm3(w_body) + norm3(m->opt.wind) > 0) {
    EXPECT_GT(norm3(q) + norm3(q + 3), 0);
  }
  Comparison c;
  const double fn = std::max(norm3(force), 1e-300), tn = std::max(norm3(torque), 1e-300);
  for (int i = 0; i < 3; ++i) {
    c.force_err = std::max(c.force_err, std::abs(q[i] - force[i]) / fn);
    c.torque_err = std::max(c.torque_err, std::abs(q[3 + i] - torque_body[i]) / tn);
  }
  EXPECT_LE(c.force_err, kRelTol) << "force " << force[0] << " " << force[1] << " " << force[2]
                                  << " vs " << q[0] << " " << q[1] << " " << q[2];
  EXPECT_LE(c.torque_err, kRelTol) << "torque " << torque_body[0] << " " << torque_body[1] << " "
                                   << torque_body[2] << " vs " << q[3] << " " << q[4] << " "
                                   << q[5];
  return c;
}

// Random state: orientation uniform on SO(3), speeds uniform in [0, vmax] and [0, wmax] along
// uniform directions, position anywhere within 20 m.
struct RandomState {
  double pos[3], quat[4], v[3], w[3];
};

void random_direction(std::mt19937_64& rng, double out[3]) {
  std::normal_distribution<double> n;
  double len = 0;
  do {
    for (int i = 0; i < 3; ++i) out[i] = n(rng);
    len = norm3(out);
  } while (len < 1e-6);
  for (int i = 0; i < 3; ++i) out[i] /= len;
}

RandomState random_state(std::mt19937_64& rng, double vmax, double wmax) {
  RandomState s;
  std::normal_distribution<double> n;
  std::uniform_real_distribution<double> u(0, 1), p(-20, 20);
  double qn = 0;
  do {
    for (double& x : s.quat) x = n(rng);
    qn = std::sqrt(s.quat[0] * s.quat[0] + s.quat[1] * s.quat[1] + s.quat[2] * s.quat[2] +
                   s.quat[3] * s.quat[3]);
  } while (qn < 1e-6);
  for (double& x : s.quat) x /= qn;
  for (double& x : s.pos) x = p(rng);
  random_direction(rng, s.v);
  random_direction(rng, s.w);
  const double vs = vmax * u(rng), ws = wmax * u(rng);
  for (int i = 0; i < 3; ++i) {
    s.v[i] *= vs;
    s.w[i] *= ws;
  }
  return s;
}

struct Fixture {
  Model m;
  Data d;
  int g = -1;
};

Fixture template_fixture() {
  Fixture fx;
  fx.m = load_template();
  if (!fx.m) return fx;
  fx.d.reset(mj_makeData(fx.m.get()));
  fx.g = mj_name2id(fx.m.get(), mjOBJ_GEOM, "drone_drag");
  return fx;
}

// Runs `n` random states on the template with its geom's coefficients as they are in the model
// (after the caller's edits) and returns the worst relative errors.
Comparison random_sweep(Fixture& fx, int n, unsigned seed, double vmax, double wmax) {
  const mjModel* m = fx.m.get();
  const EllipsoidFluid f =
      read_ellipsoid_fluid(m, fx.g, m->opt.density, m->opt.viscosity, m->opt.wind);
  std::mt19937_64 rng(seed);
  Comparison worst;
  for (int k = 0; k < n; ++k) {
    const RandomState s = random_state(rng, vmax, wmax);
    const Comparison c = compare(m, fx.d.get(), fx.g, f, s.pos, s.quat, s.v, s.w);
    worst.force_err = std::max(worst.force_err, c.force_err);
    worst.torque_err = std::max(worst.torque_err, c.torque_err);
    if (::testing::Test::HasFailure()) break;
  }
  std::printf("  %d states: max relative difference force %.3g, torque %.3g\n", n,
              worst.force_err, worst.torque_err);
  return worst;
}

TEST(FluidDragTest, TemplateHasTheDragGeomTheFlightCodeExpects) {
  Fixture fx = template_fixture();
  ASSERT_TRUE(fx.m);
  const mjModel* m = fx.m.get();
  ASSERT_GE(fx.g, 0);
  const int body = mj_name2id(m, mjOBJ_BODY, "drone");
  EXPECT_EQ(m->geom_bodyid[fx.g], body);
  EXPECT_EQ(m->body_jntadr[body], mj_name2id(m, mjOBJ_JOINT, "drone_joint"));
  EXPECT_EQ(m->jnt_type[m->body_jntadr[body]], mjJNT_FREE);
  // Geom centre = body origin = centre of mass, geom axes = body axes.
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(m->geom_pos[3 * fx.g + i], 0.0);
    EXPECT_EQ(m->body_ipos[3 * body + i], 0.0);
  }
  EXPECT_EQ(m->geom_quat[4 * fx.g], 1.0);
  // No joint springs or dampers: qfrc_passive is the fluid wrench alone.
  for (int i = 0; i < m->nv; ++i) EXPECT_EQ(m->dof_damping[i], 0.0);
  for (int j = 0; j < m->njnt; ++j) EXPECT_EQ(m->jnt_stiffness[j], 0.0);

  const double no_wind[3] = {0, 0, 0};
  const EllipsoidFluid f = read_ellipsoid_fluid(m, fx.g, 1.204, 1.81e-5, no_wind);
  EXPECT_EQ(f.semiaxes[0], 0.16);
  EXPECT_EQ(f.semiaxes[1], 0.16);
  EXPECT_EQ(f.semiaxes[2], 0.06);
  EXPECT_EQ(f.interaction, 1.0);
  EXPECT_EQ(f.blunt, 0.5);
  EXPECT_EQ(f.slender, 0.25);
  EXPECT_EQ(f.angular, 1.5);
  EXPECT_EQ(f.kutta, 0.0);
  EXPECT_EQ(f.magnus, 0.0);
  EXPECT_EQ(f.density, 1.204);
  EXPECT_EQ(f.viscosity, 1.81e-5);
  // Virtual mass and inertia as compiled: copied, symmetric in x and y like the geom, and no
  // entrained inertia about the symmetry axis z (spinning a spheroid about it moves no fluid).
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(f.virtual_mass[i], m->geom_fluid[mjNFLUID * fx.g + 6 + i]);
    EXPECT_EQ(f.virtual_inertia[i], m->geom_fluid[mjNFLUID * fx.g + 9 + i]);
    EXPECT_GT(f.virtual_mass[i], 0);
  }
  EXPECT_DOUBLE_EQ(f.virtual_mass[0], f.virtual_mass[1]);
  EXPECT_GT(f.virtual_inertia[0], 0);
  EXPECT_DOUBLE_EQ(f.virtual_inertia[0], f.virtual_inertia[1]);
  EXPECT_EQ(f.virtual_inertia[2], 0.0);
}

TEST(FluidDragTest, RejectsGeomWithoutEllipsoidFluidShape) {
  Fixture fx = template_fixture();
  ASSERT_TRUE(fx.m);
  const double wind[3] = {0, 0, 0};
  const int hull = mj_name2id(fx.m.get(), mjOBJ_GEOM, "drone_hull");
  ASSERT_GE(hull, 0);
  try {
    read_ellipsoid_fluid(fx.m.get(), hull, 1.204, 1.81e-5, wind);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("drone_hull"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_ellipsoid_fluid(fx.m.get(), fx.m->ngeom, 1.204, 1.81e-5, wind),
               std::runtime_error);
  EXPECT_THROW(read_ellipsoid_fluid(fx.m.get(), -1, 1.204, 1.81e-5, wind), std::runtime_error);
}

// The generalised-force convention the comparison relies on: mj_applyFT of a world force f and
// torque t at the origin of a free body gives (f, R^T t) on its free joint.
TEST(FluidDragTest, FreeJointTakesWorldForceAndBodyFrameTorque) {
  Fixture fx = template_fixture();
  ASSERT_TRUE(fx.m);
  const mjModel* m = fx.m.get();
  mjData* d = fx.d.get();
  std::mt19937_64 rng(7);
  const RandomState s = random_state(rng, 1, 1);
  for (int i = 0; i < 3; ++i) d->qpos[i] = s.pos[i];
  for (int i = 0; i < 4; ++i) d->qpos[3 + i] = s.quat[i];
  mj_forward(m, d);
  const int body = m->geom_bodyid[fx.g];
  double force[3] = {1.5, -2.0, 0.25}, torque[3] = {-0.3, 0.7, 1.1}, expected[3];
  std::vector<mjtNum> q(m->nv, 0.0);
  mj_applyFT(m, d, force, torque, d->xpos + 3 * body, body, q.data());
  mju_rotVecMatT(expected, torque, d->xmat + 9 * body);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(q[i], force[i], 1e-12);
    EXPECT_NEAR(q[3 + i], expected[i], 1e-12);
  }
}

TEST(FluidDragTest, MatchesMujocoOnRandomStates) {
  Fixture fx = template_fixture();
  ASSERT_TRUE(fx.m);
  ASSERT_EQ(fx.m->opt.density, 1.204);
  ASSERT_EQ(fx.m->opt.viscosity, 1.81e-5);
  random_sweep(fx, 2000, 1, 30, 10);
  // Fast spin, slow flight: rotation-dominated (added-mass torque, angular drag).
  random_sweep(fx, 500, 2, 1, 10);
  // Gravity plays no part in qfrc_passive.
  fx.m->opt.disableflags |= mjDSBL_GRAVITY;
  random_sweep(fx, 200, 3, 30, 10);
}

TEST(FluidDragTest, MatchesMujocoWithWind) {
  Fixture fx = template_fixture();
  ASSERT_TRUE(fx.m);
  const double winds[][3] = {{5, 0, 0}, {-3, 7, 1.5}, {0, 0, -12}};
  unsigned seed = 10;
  for (const auto& wind : winds) {
    for (int i = 0; i < 3; ++i) fx.m->opt.wind[i] = wind[i];
    random_sweep(fx, 500, seed++, 30, 10);
  }
  // Hovering in still air but with wind: drag along the wind, no torque from a pure translation.
  for (int i = 0; i < 3; ++i) fx.m->opt.wind[i] = winds[1][i];
  const EllipsoidFluid f =
      read_ellipsoid_fluid(fx.m.get(), fx.g, 1.204, 1.81e-5, fx.m->opt.wind);
  const double pos[3] = {0, 0, 1}, quat[4] = {1, 0, 0, 0}, zero[3] = {0, 0, 0};
  compare(fx.m.get(), fx.d.get(), fx.g, f, pos, quat, zero, zero);
}

// With the lift coefficients of the template zero, Kutta and Magnus terms would go untested: set
// them in the compiled model and compare again, with and without wind.
TEST(FluidDragTest, MatchesMujocoWithKuttaAndMagnusLift) {
  Fixture fx = template_fixture();
  ASSERT_TRUE(fx.m);
  mjtNum* fluid = fx.m->geom_fluid + mjNFLUID * fx.g;
  fluid[4] = 1.0;   // kutta
  fluid[5] = 0.75;  // magnus
  random_sweep(fx, 1000, 20, 30, 10);
  fx.m->opt.wind[0] = 4;
  fx.m->opt.wind[1] = -6;
  random_sweep(fx, 500, 21, 30, 10);
  // Lift only: no drag coefficients, no viscosity.
  fluid[1] = fluid[2] = fluid[3] = 0;
  fx.m->opt.viscosity = 0;
  random_sweep(fx, 300, 22, 30, 10);
}

// Other density and viscosity than the template's, and viscosity alone (density 0: MuJoCo still
// applies the Stokes terms).
TEST(FluidDragTest, MatchesMujocoForOtherMedia) {
  Fixture fx = template_fixture();
  ASSERT_TRUE(fx.m);
  fx.m->opt.density = 1000;
  fx.m->opt.viscosity = 1e-3;  // water
  random_sweep(fx, 300, 30, 5, 5);
  fx.m->opt.density = 0;
  fx.m->opt.viscosity = 0.5;
  random_sweep(fx, 300, 31, 30, 10);
}

// Other geom types with fluidshape="ellipsoid" (semi-axes from radius and half-length), each on
// its own free body, the geom at the body origin.
TEST(FluidDragTest, MatchesMujocoForOtherGeomTypes) {
  const std::string path = ::testing::TempDir() + "fluid_drag_shapes.xml";
  std::ofstream(path) << R"(<mujoco>
  <option density="1.2" viscosity="2e-5" wind="1 -2 0.5"/>
  <worldbody>
    <body name="b0"><freejoint/><geom name="sphere" type="sphere" size="0.1"
      fluidshape="ellipsoid" fluidcoef="0.4 0.3 1.2 0.8 0.6"/></body>
    <body name="b1"><freejoint/><geom name="capsule" type="capsule" size="0.05 0.2"
      fluidshape="ellipsoid" fluidcoef="0.5 0.25 1.5 1.0 1.0"/></body>
    <body name="b2"><freejoint/><geom name="cylinder" type="cylinder" size="0.15 0.03"
      fluidshape="ellipsoid"/></body>
    <body name="b3"><freejoint/><geom name="box" type="box" size="0.3 0.1 0.02"
      fluidshape="ellipsoid" fluidcoef="0.6 0.2 1.0 1.5 0.5"/></body>
    <body name="b4"><freejoint/><geom name="ellipsoid" type="ellipsoid" size="0.02 0.3 0.1"
      fluidshape="ellipsoid" fluidcoef="0.5 0.25 1.5 1.0 1.0"/></body>
  </worldbody>
</mujoco>)";
  Model m = load(path);
  std::remove(path.c_str());
  ASSERT_TRUE(m);
  Data d(mj_makeData(m.get()));
  std::mt19937_64 rng(40);
  for (int g = 0; g < m->ngeom; ++g) {
    const EllipsoidFluid f =
        read_ellipsoid_fluid(m.get(), g, m->opt.density, m->opt.viscosity, m->opt.wind);
    Comparison worst;
    for (int k = 0; k < 300 && !HasFailure(); ++k) {
      const RandomState s = random_state(rng, 30, 10);
      const Comparison c = compare(m.get(), d.get(), g, f, s.pos, s.quat, s.v, s.w);
      worst.force_err = std::max(worst.force_err, c.force_err);
      worst.torque_err = std::max(worst.torque_err, c.torque_err);
    }
    std::printf("  %s: max relative difference force %.3g, torque %.3g\n",
                mj_id2name(m.get(), mjOBJ_GEOM, g), worst.force_err, worst.torque_err);
  }
}

// Still air, no motion: no wrench (the projected-area and cosine guards must not produce NaN).
TEST(FluidDragTest, AtRestGivesZeroWrench) {
  Fixture fx = template_fixture();
  ASSERT_TRUE(fx.m);
  fx.m->geom_fluid[mjNFLUID * fx.g + 4] = 1.0;
  fx.m->geom_fluid[mjNFLUID * fx.g + 5] = 1.0;
  const double wind[3] = {0, 0, 0}, zero[3] = {0, 0, 0};
  const EllipsoidFluid f = read_ellipsoid_fluid(fx.m.get(), fx.g, 1.204, 1.81e-5, wind);
  const double R[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  double force[3], torque[3];
  ellipsoid_fluid_wrench(f, R, zero, zero, force, torque);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(force[i], 0.0);
    EXPECT_EQ(torque[i], 0.0);
  }
  // Spinning in place: finite, angular drag only.
  const double w[3] = {0, 0, 3};
  ellipsoid_fluid_wrench(f, R, zero, w, force, torque);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(force[i], 0.0);
  EXPECT_LT(torque[2], 0);
  EXPECT_EQ(torque[0], 0.0);
  EXPECT_EQ(torque[1], 0.0);
}

// Pure translation along a principal axis at 15 m/s, body level. With v along a principal axis
// the Kutta and added-mass terms vanish and the drag is
//   |F| = rho v^2 (C_blunt A_proj + C_slender (A_max - A_proj)) + 3 pi D mu v,
// D = 2/3 (0.16 + 0.16 + 0.06) = 0.25333 m, A_max = pi 0.16^2 = 0.080425 m^2 (largest section).
//   along x (and y): A_proj = pi 0.16 0.06 = 0.030159 m^2,
//            |F| = 1.204 * 225 * (0.5 * 0.030159 + 0.25 * 0.050266) = 7.4893 N, plus Stokes
//            3 pi D mu v = 6.5e-4 N: the 7.489 N of tests/mjcf_test.cpp;
//   along z: A_proj = A_max, |F| = 1.204 * 225 * 0.5 * 0.080425 = 10.8935 N (+ Stokes).
TEST(FluidDragTest, PrincipalAxisDragMatchesHandDerivation) {
  Fixture fx = template_fixture();
  ASSERT_TRUE(fx.m);
  const double rho = 1.204, mu = 1.81e-5, speed = 15, pi = 3.14159265358979323846;
  const double a_max = pi * 0.16 * 0.16, d = 2.0 / 3.0 * (0.16 + 0.16 + 0.06);
  const double stokes = 3 * pi * d * mu * speed;
  const double wind[3] = {0, 0, 0};
  const EllipsoidFluid f = read_ellipsoid_fluid(fx.m.get(), fx.g, rho, mu, wind);
  const double level[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, w[3] = {0, 0, 0};
  const double pos[3] = {0, 0, 1}, quat[4] = {1, 0, 0, 0};

  struct Case {
    int axis;
    double a_proj, quadratic;
  };
  const Case cases[] = {{0, pi * 0.16 * 0.06, 7.4893}, {1, pi * 0.16 * 0.06, 7.4893},
                        {2, a_max, 10.8935}};
  for (const Case& c : cases) {
    double v[3] = {0, 0, 0}, force[3], torque[3];
    v[c.axis] = speed;
    ellipsoid_fluid_wrench(f, level, v, w, force, torque);
    const double quadratic = rho * speed * speed * (0.5 * c.a_proj + 0.25 * (a_max - c.a_proj));
    EXPECT_NEAR(quadratic, c.quadratic, 1e-4);  // the numbers in the comment above
    EXPECT_NEAR(force[c.axis], -(quadratic + stokes), 1e-12 * quadratic) << "axis " << c.axis;
    for (int i = 0; i < 3; ++i) {
      if (i != c.axis) {
        EXPECT_EQ(force[i], 0.0);
      }
      EXPECT_EQ(torque[i], 0.0);
    }
    if (c.axis == 0) {
      EXPECT_NEAR(std::abs(force[0]), 7.489, 0.01);  // as tests/mjcf_test.cpp has it
    }
    // And MuJoCo agrees.
    compare(fx.m.get(), fx.d.get(), fx.g, f, pos, quat, v, w);
  }
}

}  // namespace
}  // namespace swarmsim
