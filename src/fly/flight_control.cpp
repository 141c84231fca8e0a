#include "fly/flight_control.h"

#include <algorithm>

namespace swarmsim {
namespace {

Eigen::Vector3d eig(Vec3 v) { return {v.x, v.y, v.z}; }

// The reference governor: a drone far behind (or off) its reference slows the reference, and
// farther stops it, so a drone held back by wind or drag is waited for instead of cutting
// corners to catch up. Below governor_slow (every nominal flight measured) it changes nothing.
// It acts on what the drone knows of itself (the estimate). Returns the governed reference and
// in *pace the reference's pace in [0, 1].
ReferenceState governed_reference(const ReferenceState& ref, const BodyState& sensed,
                                  double corridor, double* pace) {
  const double lag = (sensed.position - eig(ref.position)).norm();  // (m)
  const double slow = std::max(0.25 * corridor, 1.0), stop = 2 * slow;
  const double k = std::clamp((stop - lag) / (stop - slow), 0.0, 1.0);
  *pace = k;
  ReferenceState governed = ref;
  governed.velocity = k * ref.velocity;
  governed.acceleration = (k * k) * ref.acceleration;
  return governed;
}

// The drag on drone i in the coming step: its own in varying wind or air from altitude (updated
// to the wind at it and the air at height z, m), the shared one otherwise, none without drag.
const EllipsoidFluid* drag_of(const FlightInput& in, FlightDisturbance& fd, int i, Vec3 wind,
                              const Disturbances::Air& air) {
  if (fd.per_drone_drag) {
    EllipsoidFluid& f = fd.drags[i];
    f.wind[0] = wind.x, f.wind[1] = wind.y, f.wind[2] = wind.z;
    if (fd.model->air_from_altitude()) {
      f.density = air.density;
      f.viscosity = air.viscosity;
      prepare_ellipsoid_fluid(f);
    }
    return &f;
  }
  return in.settings.drag ? &fd.shared_drag : nullptr;
}

}  // namespace

void apply_wrench(mjData* d, const Airframe& a, const BodyState& body, const Eigen::Vector4d& u,
                  const EllipsoidFluid* drag) {
  const Eigen::Matrix3d& R = body.R;
  const Eigen::Vector4d w = rotor_wrench(a, u);  // [thrust along body z; body torque]
  Eigen::Vector3d force = R.col(2) * w[0];
  Eigen::Vector3d torque_body = w.tail<3>();
  if (drag) {
    // The drag geom's frame is the body frame and its centre the body origin (checked on load).
    const Eigen::Vector3d& v = body.velocity;
    const Eigen::Vector3d omega = R * body.omega;
    Eigen::Matrix<double, 3, 3, Eigen::RowMajor> Rrow = R;
    double f[3], t[3];
    ellipsoid_fluid_wrench(*drag, Rrow.data(), v.data(), omega.data(), f, t);
    force += Eigen::Vector3d(f[0], f[1], f[2]);
    torque_body += R.transpose() * Eigen::Vector3d(t[0], t[1], t[2]);
  }
  double* q = d->qfrc_applied + a.qvel;
  for (int k = 0; k < 3; ++k) q[k] = force[k], q[3 + k] = torque_body[k];
}

// Reads physics.d, contacts.frozen, drones.references; writes drones (pace, tracker states),
// disturbance, d->qfrc_applied (or d->ctrl).
void control_drones(const FlightInput& in, FlightState& s) {
  mjData* d = s.physics.d;
  const double dt = s.physics.dt, gravity = s.physics.gravity;
  FlightDrones& dr = s.drones;
  FlightDisturbance& fd = s.disturbance;
  Disturbances& dist = *fd.model;
  for (int i = 0; i < in.drones; ++i) {
    if (s.contacts.frozen[i]) continue;  // hold_frozen() keeps it at rest with no force.
    const Airframe& a = dr.airframes[i];
    // The wind at the drone, and what its sensors tell the tracker.
    const BodyState truth = body_state(d, a);
    const Vec3 wind = dist.advance_wind(i, truth.position, truth.velocity, dt);
    const BodyState& body = dist.sensed(i, truth, fd.specific_force[i], gravity);
    // The governed reference, and the tracker's rotor thrusts for it (N).
    const ReferenceState governed =
        governed_reference(dr.references[i].state(), body, in.settings.corridor, &dr.pace[i]);
    const Eigen::Vector4d u = track(body, gravity, a, dr.gains[i], governed, dt, dr.tracker_states[i]);
    if (in.options.actuated) {
      for (int r = 0; r < 4; ++r) d->ctrl[a.actuator[r]] = u[r];
      continue;
    }
    // The motors (lag, scatter, air density) and the wrench with the drag.
    const Disturbances::Air air = dist.air(truth.position.z());
    const EllipsoidFluid* drag = drag_of(in, fd, i, wind, air);
    const Eigen::Vector4d thrust = dist.motors_ideal() ? u : dist.rotor_thrusts(i, u, air.density);
    apply_wrench(d, a, truth, thrust, drag);
  }
}

}  // namespace swarmsim
