"""Bring your own controller: the flight of ``swarmsim.fly`` stepped from Python.

``Sim(scene, plan)`` follows the Gymnasium API's conventions (without importing gymnasium):
``reset(seed=None)`` returns ``(observation, info)``, ``step(action)`` returns ``(observation,
reward, terminated, truncated, info)``. The physics, disturbances, logs, summary and verdict are
those of ``swarmsim fly`` (src/fly/external_control.h): a step is the flight's control step
(``scene.flight.timestep``, 5 ms by default) times ``action_repeat``.
"""

import numpy as np

from . import _core

_KINDS = {"tracker": 0, "rotor_thrusts": 1, "thrust_rates": 2}

class Sim:
    """A flight of ``scene`` along ``plan`` (a Plan, a paths.json path or waypoint arrays),
    commanded from Python.

    Actions, for the n drones at once (drone i is row i, the scene file's drone i + 1):

    * ``{"thrust": (n,), "body_rates": (n, 3)}``: collective thrust (N, along the body z axis)
      and body rates p, q, r (rad/s, body frame); a rate loop (the tracker's rate gain
      ``airframe["rate_gain"]``, N m s/rad) and the tracker's mixer turn them into rotor
      thrusts.
    * ``{"rotor_thrusts": (n, 4)}``: the four rotors' thrusts (N), clipped to
      [``airframe["thrust_min"]``, ``airframe["thrust_max"]``]; rotor order and arms as
      ``airframe["mix"]`` ([f; tau_x; tau_y; tau_z] = mix @ thrusts).
    * ``None`` or ``"tracker"``: the built-in cascade tracker flies this step (the baseline;
      ``observation["tracker_rotor_thrusts"]`` is what it commands now, whatever flies).
    * an (n, 4) array: read as ``command`` says (``"thrust_rates"``: columns f, p, q, r;
      ``"rotor_thrusts"``).

    Observation (a dict of numpy arrays; world frame z up, metres, seconds):
    ``time`` (s); ``position``, ``velocity`` (n, 3; m, m/s, centre of mass); ``quaternion``
    (n, 4; w, x, y, z, body to world) and ``rotation`` (n, 3, 3; the same as matrices, body to
    world: column 2 is the thrust axis); ``angular_velocity`` (n, 3; rad/s, body frame);
    ``sensed_*`` the same as the drone's sensors give them (without sensor noise, the very
    arrays of the true state);
    ``reference_position``, ``reference_velocity``, ``reference_acceleration`` (n, 3; the
    reference along the plan as governed: it waits for a drone far behind it);
    ``reference_done`` (n,) the reference rests on the goal; ``tracker_rotor_thrusts`` (n, 4;
    N); ``frozen`` (n,) crashed and held (commands ignored). The arrays are views of one
    (n, 59) block, fresh every step; with ``inplace_observation=True`` the same dict and arrays
    are filled anew at every step instead (faster with many drones: copy what you keep). After the end the state is the final one and the reference
    fields are NaN.

    Reward: minus the mean distance (m) of the drones from their references, after the step.
    ``terminated``: the flight ended on its own (every drone settled at its goal, or crashed, or
    the physics diverged); ``truncated``: its time limit. At the end ``info["summary"]`` is
    summary.json as a dict with the verdict (``info["verdict"]``), and ``sim.flight`` the Flight
    (log, csv(), summary) as ``swarmsim.fly`` returns it.
    """

    metadata = {"render_modes": []}

    def __init__(self, scene, plan, command="thrust_rates", action_repeat=1, max_time=None,
                 no_drag=False, turbulence=None, inplace_observation=False):
        from . import _scene, _waypoints, _flight_args, _plan_source, _schedule
        scene = _scene(scene)
        p, waypoints = _waypoints(scene, plan, turbulence)
        if command not in _KINDS:
            raise ValueError("python: field 'command': must be thrust_rates, rotor_thrusts or "
                             "tracker, got '%s'" % (command,))
        if isinstance(action_repeat, bool) or not isinstance(action_repeat, (int, np.integer)) \
                or action_repeat < 1:
            raise ValueError("python: field 'action_repeat': must be an integer >= 1")
        _, max_time, no_drag, turbulence = _flight_args(scene, None, max_time, no_drag, turbulence)
        self.scene = scene
        self.command = command
        self.action_repeat = int(action_repeat)
        self.drones = scene.drone_count
        self._core = _core.SimCore(scene._data, waypoints, no_drag, turbulence, max_time,
                                   *_schedule(p))
        self._core.set_plan_source(*_plan_source(p))
        self._ideal = not self._core.sensor_noise()
        self.inplace_observation = bool(inplace_observation)
        self._block = None
        self.airframe = None
        self.flight = None
        self._obs = None

    def reset(self, seed=None, options=None):
        """Starts the flight anew with disturbance seed ``seed`` (default: the scene's
        disturbance.seed). Returns (observation, info)."""
        from . import _seed
        self.flight = None
        running = self._core.reset(_seed(seed, "--disturbance-seed"))
        self.airframe = self._core.airframe()
        block = self._core.observation()
        self._obs = self._core.observation_dict(block)
        self._block = block if self.inplace_observation else None
        self._steps = 0
        info = {"time": self._obs["time"], "steps": 0}
        if not running:
            info.update(self._end())
        return self._obs, info

    def _parse(self, action):
        n = self.drones
        if action is None or (isinstance(action, str) and action == "tracker"):
            return 0, None
        if isinstance(action, dict):
            if "rotor_thrusts" in action:
                return 1, np.asarray(action["rotor_thrusts"], float).reshape(n, 4)
            if "thrust" in action and "body_rates" in action:
                v = np.empty((n, 4))
                v[:, 0] = np.asarray(action["thrust"], float).reshape(n)
                v[:, 1:] = np.asarray(action["body_rates"], float).reshape(n, 3)
                return 2, v
            raise ValueError("python: field 'action': a dict needs 'rotor_thrusts', or 'thrust' "
                             "and 'body_rates'")
        return _KINDS[self.command], action

    def step(self, action):
        """Applies ``action`` for ``action_repeat`` control steps. Returns (observation, reward,
        terminated, truncated, info)."""
        if self._obs is None:
            raise ValueError("python: call reset() before step()")
        if self.flight is not None:
            raise ValueError("python: the flight has ended; call reset()")
        kind, values = self._parse(action)
        running, block, time, reward = self._core.step_observe(kind, values, self.action_repeat,
                                                               self._block)
        if self._block is None:
            obs = self._obs = block  # A new dict of views of a new block (module.cpp).
        else:  # The same arrays, filled anew.
            obs = self._obs
            obs["time"] = time
            np.greater(block[:, 39], 0.5, out=obs["reference_done"])
            np.greater(block[:, 40], 0.5, out=obs["frozen"])
        self._steps += self.action_repeat
        info = {"time": time, "steps": self._steps}
        terminated = truncated = False
        if not running:
            info["steps"] = self._steps = self._core.steps()
            info.update(self._end())
            ended = info["summary"]["ended"]
            truncated = ended == "time limit"
            terminated = not truncated
            reward = -float(np.mean([d["final_goal_distance"] for d in info["summary"]["drones"]]))
        return obs, reward, terminated, truncated, info

    def _end(self):
        from . import Flight
        self.flight = Flight(self._core.result())
        return {"summary": self.flight.summary, "verdict": self.flight.verdict}

    def run(self, controller=None, seed=None):
        """Flies to the end, calling ``controller(observation)`` for every action (None: the
        tracker). Returns the Flight."""
        obs, _ = self.reset(seed)
        while self.flight is None:
            obs, _, _, _, _ = self.step(None if controller is None else controller(obs))
        return self.flight

    def close(self):
        self._core = None
