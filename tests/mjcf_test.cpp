// The generated MJCF: it compiles, and its bodies, geoms, actuators and collision bits are what
// the scene says; the quadrotor template's physics is what models/quadrotor.xml documents.
#include <gtest/gtest.h>

#include <cmath>

#include "model/mjcf.h"
#include "plan/feasibility.h"
#include "scene/scene.h"
#include "test_util.h"

namespace swarmsim {
namespace {

int id(const mjModel* m, mjtObj type, const std::string& name) {
  return mj_name2id(m, type, name.c_str());
}

// The paths of a scene as straight start-goal lines.
std::vector<Path> straight_paths(const Scene& s) {
  std::vector<Path> p;
  for (const Drone& d : s.drones) p.push_back({d.start, d.goal});
  return p;
}

void expect_counts_match(const Scene& s) {
  const ModelPtr model = compile_mjcf(scene_mjcf(s, straight_paths(s)));
  const mjModel* m = model.get();
  const int n = static_cast<int>(s.drones.size()), k = static_cast<int>(s.obstacles.size());
  EXPECT_EQ(m->nbody, 1 + n);          // world + one body per drone
  EXPECT_EQ(m->njnt, n);               // a free joint each
  EXPECT_EQ(m->nv, 6 * n);
  EXPECT_EQ(m->ngeom, 1 + k + 2 * n);  // ground, obstacles, hull + drag ellipsoid per drone
  EXPECT_EQ(m->nu, 4 * n);             // four rotors per drone
  // Markers: a goal, 2 waypoints and 1 leg per drone, 12 bound edges, 5 airframe sites each.
  EXPECT_EQ(m->nsite, n * (1 + 2 + 1) + 12 + 7 * n);
  // Names number drones and obstacles from 1, in the scene file's order (src/fly/flight.h).
  for (int i = 0; i < n; ++i) {
    const int b = id(m, mjOBJ_BODY, "drone" + std::to_string(i + 1));
    ASSERT_GE(b, 0);
    for (int a = 0; a < 3; ++a) EXPECT_DOUBLE_EQ(m->body_pos[3 * b + a], s.drones[i].start[a]);
    const int goal = id(m, mjOBJ_SITE, "goal" + std::to_string(i + 1));
    ASSERT_GE(goal, 0);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(m->site_pos[3 * goal + a], s.drones[i].goal[a], 1e-6);
    const int hull = id(m, mjOBJ_GEOM, "drone" + std::to_string(i + 1) + "_hull");
    EXPECT_EQ(m->geom_contype[hull], kDroneContype);
    EXPECT_EQ(m->geom_conaffinity[hull], kDroneConaffinity);
  }
  for (int j = 0; j < k; ++j) {
    const int g = id(m, mjOBJ_GEOM, "obstacle" + std::to_string(j + 1));
    ASSERT_GE(g, 0);
    EXPECT_EQ(m->geom_type[g], mjGEOM_SPHERE);
    EXPECT_EQ(m->geom_bodyid[g], 0);  // static: part of the world body
    EXPECT_NEAR(m->geom_size[3 * g], s.obstacles[j].radius, 1e-9);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(m->geom_pos[3 * g + a], s.obstacles[j].center[a], 1e-6);
    // Obstacles and ground never test against each other, drones test against both.
    EXPECT_EQ(m->geom_contype[g] & m->geom_conaffinity[id(m, mjOBJ_GEOM, "ground")], 0);
    EXPECT_NE(kDroneContype & m->geom_conaffinity[g], 0);
  }
  EXPECT_DOUBLE_EQ(m->opt.timestep, s.flight.timestep);
  // The certificate's drone radius is the hull's bounding radius.
  const int hull0 = id(m, mjOBJ_GEOM, "drone1_hull");
  EXPECT_NEAR(m->geom_rbound[hull0], kDroneHullRadius, 1e-12);

  // The model flown: the same bodies and hulls, no actuators, no rotor or drag parts, no
  // MuJoCo fluid (swarmsim applies rotor and drag wrench itself).
  const ModelPtr flown = compile_mjcf(scene_mjcf(s, straight_paths(s), MjcfKind::kFlown));
  EXPECT_EQ(flown->nbody, 1 + n);
  EXPECT_EQ(flown->nv, 6 * n);
  EXPECT_EQ(flown->nu, 0);
  EXPECT_EQ(flown->ngeom, 1 + k + n);  // ground, obstacles, one hull each
  EXPECT_EQ(flown->nsite, n);          // the goals
  EXPECT_EQ(flown->opt.density, 0);
  EXPECT_EQ(flown->opt.viscosity, 0);
  for (int i = 0; i < n; ++i)
    EXPECT_DOUBLE_EQ(flown->body_mass[id(flown.get(), mjOBJ_BODY, "drone" + std::to_string(i + 1))], 1.325);
  const ModelPtr actuated = compile_mjcf(scene_mjcf(s, straight_paths(s), MjcfKind::kFlownActuated));
  EXPECT_EQ(actuated->nu, 4 * n);
  EXPECT_EQ(actuated->ngeom, 1 + k + 2 * n);
}

TEST(MjcfTest, PaperSceneCompilesWithMatchingCounts) {
  expect_counts_match(load_scene(testing::source_path("scenes/paper.toml")));
}

TEST(MjcfTest, OneDroneSceneCompilesWithMatchingCounts) {
  const Scene s = parse_scene(testing::small_scene(), "small.toml");
  ASSERT_EQ(s.drones.size(), 1u);
  expect_counts_match(s);
}

TEST(MjcfTest, TemplateLoadsWithDocumentedAirframe) {
  char error[512] = "";
  mjModel* m = mj_loadXML(testing::source_path("models/quadrotor.xml").c_str(), nullptr, error,
                          sizeof error);
  ASSERT_NE(m, nullptr) << error;
  const int b = id(m, mjOBJ_BODY, "drone");
  EXPECT_DOUBLE_EQ(m->body_mass[b], 1.325);  // kg: 4 x 0.25 + 0.325
  double thrust = 0;
  for (int a = 0; a < m->nu; ++a) thrust += m->actuator_ctrlrange[2 * a + 1];
  EXPECT_EQ(m->nu, 4);
  // Thrust-to-weight 52 N / (1.325 kg 9.81 m/s^2) = 4.0.
  EXPECT_NEAR(thrust / (m->body_mass[b] * 9.81), 4.0, 0.01);
  mj_deleteModel(m);
}

// Drag at 15 m/s, level: MuJoCo's ellipsoid model gives
// |F| = rho v^2 (C_blunt A_proj + C_slender (A_max - A_proj)), with the drag ellipsoid's semi-axes
// 0.16, 0.16, 0.06 m: A_proj = pi 0.16 0.06 = 0.030159 m^2 (flow along x), A_max = pi 0.16^2 =
// 0.080425 m^2, so |F| = 1.204 * 225 * (0.5 * 0.030159 + 0.25 * 0.050266) = 7.489 N (the viscous
// term, 3 pi D mu v ~ 1e-4 N, is below the tolerance).
double drag_at_15(bool drag) {
  Scene s = parse_scene(testing::small_scene(), "small.toml");
  s.flight.drag = drag;
  const ModelPtr model = compile_mjcf(scene_mjcf(s, straight_paths(s)));
  const DataPtr data(mj_makeData(model.get()));
  data->qvel[0] = 15;  // m/s along x
  mj_forward(model.get(), data.get());
  return std::hypot(data->qfrc_passive[0], data->qfrc_passive[1], data->qfrc_passive[2]);
}

TEST(MjcfTest, DragAtCruiseMatchesEllipsoidModelAndSwitchesOff) {
  EXPECT_NEAR(drag_at_15(true), 7.489, 0.01);
  EXPECT_EQ(drag_at_15(false), 0.0);
}

}  // namespace
}  // namespace swarmsim
