"""Fly the paper scene with a controller written in Python (a PD on position with the
reference's feed-forward, body-rate commands), the Gymnasium way: reset, then step until
terminated or truncated; the project's verdict comes with the last step's info.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/own_controller.py
"""
import os

import numpy as np

import swarmsim
from swarmsim.controllers import PDController

here = os.path.dirname(os.path.abspath(__file__))
scene = swarmsim.Scene(os.path.join(here, "..", "..", "scenes", "paper.toml"))
plan = swarmsim.plan(scene, algo="recommended", seed=1)

sim = swarmsim.Sim(scene, plan, command="thrust_rates", action_repeat=4)  # 50 Hz commands
obs, info = sim.reset(seed=1)
pd = PDController(mass=sim.airframe["mass"], gravity=sim.airframe["gravity"])
total = 0.0
terminated = truncated = False
while not (terminated or truncated):
    obs, reward, terminated, truncated, info = sim.step(pd(obs))
    total += reward
print("verdict:", info["verdict"], info["summary"]["reasons"])
print("simulated %.1f s, %d steps, return %.1f" % (obs["time"], info["steps"], total))
err = np.max(sim.flight["tracking_error"], axis=0)
print("largest tracking error per drone (m):", np.round(err, 2))
