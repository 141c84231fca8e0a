"""Python Sim.step() against the C++ flight loop: steps per second for 1, 10 and 100 drones and
the overhead of stepping from Python (docs/python.md has the figures).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_step.py [--seconds S] [--repeats R]

Scenes: ``Scene.generate("lanes", N, obstacles=0, seed=1)``, flown along straight start-goal
paths for S simulated seconds (default 20: 4000 control steps). Three ways, each timed whole
(set-up included, the same for all three) in CPU time of this process, so that other work on a
shared machine does not enter the figures:
  C++     swarmsim.fly(): the flight's own loop, the built-in tracker;
  Sim     Sim.step(None) at every control step: the same flight handed over to Python at each
          step (observation, reward, info), the built-in tracker flying;
  inplace the same with Sim(..., inplace_observation=True): one observation dict and block
          filled anew each step;
  Sim+PD  Sim.step(pd(obs)) with the numpy PD of swarmsim.controllers (thrust and body rates):
          adds the controller's own cost.
The three alternate, R rounds; the smallest time of each is kept.
"""
import argparse
import time

import numpy as np

import swarmsim
from swarmsim.controllers import PDController


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seconds", type=float, default=20.0)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--drones", default="1,10,100")
    a = ap.parse_args()
    clock = time.process_time
    print("%6s %6s %12s %12s %9s %12s %9s %12s %9s" % (
        "drones", "steps", "C++ steps/s", "Sim steps/s", "overhead", "inplace/s", "overhead",
        "PD steps/s", "overhead"))
    for n in map(int, a.drones.split(",")):
        scene = swarmsim.Scene.generate("lanes", n, obstacles=0, seed=1)
        plan = [np.array([s, g]) for s, g in zip(scene.starts, scene.goals)]

        def cpp():
            t = clock()
            f = swarmsim.fly(scene, plan, max_time=a.seconds)
            return clock() - t, f.steps

        def sim(controller, inplace=False):
            t = clock()
            s = swarmsim.Sim(scene, plan, max_time=a.seconds, inplace_observation=inplace)
            obs, _ = s.reset(seed=1)
            pd = PDController(s.airframe["mass"], s.airframe["gravity"]) if controller else None
            done = False
            while not done:
                obs, _, term, trunc, _ = s.step(pd(obs) if pd else None)
                done = term or trunc
            return clock() - t, s.flight.steps

        best = {"cpp": 1e30, "sim": 1e30, "inplace": 1e30, "pd": 1e30}
        steps = None
        for _ in range(a.repeats):
            for key, f in (("cpp", cpp), ("sim", lambda: sim(False)),
                           ("inplace", lambda: sim(False, True)), ("pd", lambda: sim(True))):
                t, k = f()
                assert steps in (None, k)
                steps = k
                best[key] = min(best[key], t)
        c, p, r, q = best["cpp"], best["sim"], best["inplace"], best["pd"]
        print("%6d %6d %12.0f %12.0f %8.1f%% %12.0f %8.1f%% %12.0f %8.1f%%" % (
            n, steps, steps / c, steps / p, 100 * (p / c - 1), steps / r, 100 * (r / c - 1),
            steps / q, 100 * (q / c - 1)), flush=True)


if __name__ == "__main__":
    main()
