"""Python Sim.step() against the C++ flight loop: steps per second for 1, 10 and 100 drones and
the overhead of stepping from Python (docs/python.md has the figures).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_step.py [--seconds S] [--repeats R]

Scenes: ``Scene.generate("lanes", N, obstacles=0, seed=1)``, flown along straight start-goal
paths for S simulated seconds (default 10: 2000 control steps). C++: ``fly()``'s stepping loop
(its wall_seconds). Python: ``Sim.step(None)`` (the built-in tracker flies: the cost is the
hand-over and the observation), and ``Sim.step(pd(obs))`` with the numpy PD of
swarmsim.controllers (thrust and body rates). Best of R runs each.
"""
import argparse
import time

import numpy as np

import swarmsim
from swarmsim.controllers import PDController


def best(f, repeats):
    return min(f() for _ in range(repeats))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seconds", type=float, default=10.0)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--drones", default="1,10,100")
    a = ap.parse_args()
    print("%6s %12s %12s %9s %12s %9s" % ("drones", "C++ steps/s", "Py steps/s", "overhead",
                                          "PD steps/s", "overhead"))
    for n in map(int, a.drones.split(",")):
        scene = swarmsim.Scene.generate("lanes", n, obstacles=0, seed=1)
        plan = [np.array([s, g]) for s, g in zip(scene.starts, scene.goals)]

        def cpp():
            f = swarmsim.fly(scene, plan, max_time=a.seconds)
            return f.wall_seconds / f.steps

        def py(controller):
            def run():
                sim = swarmsim.Sim(scene, plan, max_time=a.seconds)
                obs, _ = sim.reset(seed=1)
                pd = PDController(sim.airframe["mass"], sim.airframe["gravity"])
                steps = 0
                t0 = time.perf_counter()
                done = False
                while not done:
                    obs, _, term, trunc, _ = sim.step(pd(obs) if controller else None)
                    steps += 1
                    done = term or trunc
                return (time.perf_counter() - t0) / steps
            return run

        c = best(cpp, a.repeats)
        p = best(py(False), a.repeats)
        q = best(py(True), a.repeats)
        print("%6d %12.0f %12.0f %8.1f%% %12.0f %8.1f%%" % (n, 1 / c, 1 / p, 100 * (p / c - 1),
                                                            1 / q, 100 * (q / c - 1)), flush=True)


if __name__ == "__main__":
    main()
