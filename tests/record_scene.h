// A tiny flight model for the recorder's tests, named as the flight's MJCF names things (bodies
// "drone<n>", geoms "obstacle<k>", numbered from 1): a 1 km flying space, one red obstacle, two
// drones.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

#include "model/mjcf.h"
#include "record/renderer.h"
#include "test_util.h"

namespace swarmsim::testing {

// Obstacle 1: centre (m), radius (m), colour (pure red).
inline const Vec3 kObstacleCentre = {500, 600, 150};
constexpr double kObstacleRadius = 120;
inline const Vec3 kDrone0Start = {100, 200, 150}, kDrone1Start = {100, 800, 150};

inline const char* record_mjcf() {
  return R"(<mujoco model="record_test">
  <compiler autolimits="true"/>
  <option timestep="0.01" gravity="0 0 0"/>
  <worldbody>
    <geom name="obstacle1" type="sphere" pos="500 600 150" size="120" rgba="1 0 0 1"
          contype="0" conaffinity="0"/>
    <body name="drone1" pos="100 200 150">
      <freejoint/>
      <geom type="box" size="0.3 0.3 0.05" mass="1" rgba="0.2 0.2 0.2 1"/>
    </body>
    <body name="drone2" pos="100 800 150">
      <freejoint/>
      <geom type="box" size="0.3 0.3 0.05" mass="1" rgba="0.2 0.2 0.2 1"/>
    </body>
  </worldbody>
</mujoco>)";
}

using ::swarmsim::DataPtr;
using ::swarmsim::ModelPtr;

// Compiles record_mjcf() with the flight's own in-memory loader (src/model/mjcf.h).
inline ModelPtr load_record_model() { return compile_mjcf(record_mjcf(), "record_test.xml"); }

// The flying space and straight planned paths of the two drones.
inline FlyingSpace record_space() {
  FlyingSpace s;
  s.lower = {0, 0, 0};
  s.upper = {1000, 1000, 400};
  s.plans = {{kDrone0Start, {500, 250, 150}, {900, 300, 150}},
             {kDrone1Start, {500, 850, 150}, {900, 800, 150}}};
  return s;
}

// Moves drone index i's free joint to `p` (m) and recomputes the kinematics.
inline void place_drone(const mjModel* m, mjData* d, int i, Vec3 p) {
  const int body = mj_name2id(m, mjOBJ_BODY, drone_name(i).c_str());
  const int adr = m->jnt_qposadr[m->body_jntadr[body]];
  d->qpos[adr] = p.x;
  d->qpos[adr + 1] = p.y;
  d->qpos[adr + 2] = p.z;
  mj_forward(m, d);
}

}  // namespace swarmsim::testing
