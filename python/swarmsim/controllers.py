"""A simple controller written in Python for ``Sim``: a position PD with the reference's
feed-forward, a geometric attitude law (Lee et al. 2010, as the built-in tracker) and collective
thrust and body-rate commands. No integral term: the drag at cruise (docs/flight.md) shows as a
steady lag of about a_drag / kp. Vectorised over the drones (numpy)."""

import numpy as np


def rotation_matrices(q):
    """(n, 3, 3) body-to-world rotations of (n, 4) unit quaternions (w, x, y, z)."""
    w, x, y, z = q[:, 0], q[:, 1], q[:, 2], q[:, 3]
    R = np.empty((len(q), 3, 3))
    R[:, 0, 0] = 1 - 2 * (y * y + z * z)
    R[:, 0, 1] = 2 * (x * y - w * z)
    R[:, 0, 2] = 2 * (x * z + w * y)
    R[:, 1, 0] = 2 * (x * y + w * z)
    R[:, 1, 1] = 1 - 2 * (x * x + z * z)
    R[:, 1, 2] = 2 * (y * z - w * x)
    R[:, 2, 0] = 2 * (x * z - w * y)
    R[:, 2, 1] = 2 * (y * z + w * x)
    R[:, 2, 2] = 1 - 2 * (x * x + y * y)
    return R


def _cross(a, b):
    """Row-wise cross product of two (n, 3) arrays (np.cross's overhead is large for small n)."""
    c = np.empty_like(a)
    c[:, 0] = a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1]
    c[:, 1] = a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2]
    c[:, 2] = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    return c


class PDController:
    """``controller(observation)`` -> ``{"thrust": (n,), "body_rates": (n, 3)}``.

    kp (1/s^2), kd (1/s): position loop; k_att (1/s): body rates per radian of attitude error;
    max_tilt (rad): largest tilt asked of the thrust axis. mass (kg) and gravity (m/s^2) from
    ``Sim.airframe``."""

    def __init__(self, mass, gravity, kp=8.0, kd=5.0, k_att=12.0, max_tilt=0.8):
        self.mass, self.gravity = mass, gravity
        self.kp, self.kd, self.k_att = kp, kd, k_att
        self.tan_tilt = np.tan(max_tilt)

    def __call__(self, obs):
        p, v = obs["sensed_position"], obs["sensed_velocity"]
        R = obs["sensed_rotation"]
        a = (obs["reference_acceleration"] - self.kp * (p - obs["reference_position"])
             - self.kd * (v - obs["reference_velocity"]))
        a[:, 2] = np.maximum(a[:, 2] + self.gravity, 0.3 * self.gravity)
        # Tilt bound: the horizontal part at most tan(max_tilt) of the vertical.
        h = np.hypot(a[:, 0], a[:, 1])
        scale = np.minimum(1.0, self.tan_tilt * a[:, 2] / np.maximum(h, 1e-9))
        a[:, :2] *= scale[:, None]
        b3 = a / np.sqrt(np.einsum("ni,ni->n", a, a))[:, None]
        # Desired attitude: thrust axis along a, yaw held at 0: b2 = b3 x e_x, b1 = b2 x b3.
        Rd = np.empty((len(a), 3, 3))
        Rd[:, :, 2] = b3
        b2 = Rd[:, :, 1]
        b2[:, 0] = 0.0
        b2[:, 1] = b3[:, 2]
        b2[:, 2] = -b3[:, 1]
        b2 /= np.sqrt(b3[:, 1] ** 2 + b3[:, 2] ** 2)[:, None]
        Rd[:, :, 0] = _cross(b2, b3)
        M = np.einsum("nji,njk->nik", Rd, R)  # Rd^T R; e_R = vee(M - M^T) / 2
        e_R = np.empty((len(a), 3))
        e_R[:, 0] = M[:, 2, 1] - M[:, 1, 2]
        e_R[:, 1] = M[:, 0, 2] - M[:, 2, 0]
        e_R[:, 2] = M[:, 1, 0] - M[:, 0, 1]
        e_R *= 0.5
        thrust = self.mass * np.einsum("ni,ni->n", a, R[:, :, 2])
        return {"thrust": thrust, "body_rates": -self.k_att * e_R}
