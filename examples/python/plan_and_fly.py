"""Plan the paper scene, fly it, and plot each drone's tracking error and obstacle clearance.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/plan_and_fly.py [OUT.png]
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import swarmsim  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
out = sys.argv[1] if len(sys.argv) > 1 else "renders/python/paper_tracking.png"
scene = swarmsim.Scene(os.path.join(here, "..", "..", "scenes", "paper.toml"))
plan = swarmsim.plan(scene, algo="recommended", seed=1)
print(plan)
flight = swarmsim.fly(scene, plan, disturbance_seed=1)
print(flight, "-", flight.summary["verdict"], flight.summary["reasons"])

t = flight.time
fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
for i in range(scene.drone_count):
    ax1.plot(t, flight["tracking_error"][:, i], lw=0.8, label="drone %d" % (i + 1))
    ax2.plot(t, flight["clearance"][:, i], lw=0.8)
ax1.set_ylabel("tracking error (m)")
ax1.legend(ncol=5, fontsize=8)
ax2.set_ylabel("obstacle clearance (m)")
ax2.set_yscale("log")
ax2.set_xlabel("time (s)")
fig.suptitle("paper scene, recommended planner (seed 1): verdict %s" % flight.verdict)
fig.tight_layout()
os.makedirs(os.path.dirname(out) or ".", exist_ok=True)
fig.savefig(out, dpi=110)
print("wrote", out)
