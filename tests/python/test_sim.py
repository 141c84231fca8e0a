"""Bring your own controller: Sim against fly() and against physics, and a PD written in Python
flying the paper scene to a passing verdict."""

import json
import os
import signal
import threading
import time

import numpy as np
import pytest

import swarmsim
from swarmsim.controllers import PDController
from conftest import PAPER


@pytest.fixture(scope="module")
def paper():
    scene = swarmsim.Scene(PAPER)
    return scene, swarmsim.plan(scene, algo="recommended", seed=1)


@pytest.mark.parametrize("turbulence", [None, "moderate"])
def test_sim_with_the_tracker_is_fly(paper, turbulence):
    # The seam (fly/external_control.h) changes nothing when the tracker flies: the same
    # flight.csv and the same summary as fly(), digit for digit.
    scene, plan = paper
    flight = swarmsim.fly(scene, plan, max_time=60, turbulence=turbulence, disturbance_seed=9)
    sim = swarmsim.Sim(scene, plan, max_time=60, turbulence=turbulence)
    obs, info = sim.reset(seed=9)
    assert obs["position"].shape == (5, 3) and info["time"] == 0
    np.testing.assert_allclose(obs["position"], scene.starts, atol=1e-9)
    steps = 0
    truncated = terminated = False
    while not (terminated or truncated):
        obs, reward, terminated, truncated, info = sim.step(None)
        steps += 1
        assert reward <= 0
    assert truncated and not terminated  # The 60 s limit, long before the goals.
    assert steps == flight.steps == 12000
    assert sim.flight.csv() == flight.csv()
    a, b = dict(sim.flight.summary), dict(flight.summary)
    for d in (a, b):
        d.pop("wall_seconds"), d.pop("real_time_factor")
    assert a == b
    assert info["summary"]["ended"] == "time limit"


def test_rotor_thrusts_hover_and_climb():
    # One drone in still air without drag: four rotors at m g / 4 hold it; at 1.2 m g / 4 it
    # climbs at a = 0.2 g: after k steps of dt MuJoCo's semi-implicit Euler gives
    # z = a dt^2 k (k + 1) / 2 (0.1 g t^2 as dt -> 0).
    scene = swarmsim.Scene(lower=(0, 0, 0), upper=(200, 200, 200), starts=[(20, 20, 50)],
                           goals=[(180, 180, 50)], flight={"drag": False})
    plan = [np.array([[20, 20, 50], [180, 180, 50]], float)]
    for factor, expected in ((1.0, 0.0), (1.2, 0.1)):
        sim = swarmsim.Sim(scene, plan, command="rotor_thrusts", max_time=10)
        obs, _ = sim.reset(seed=1)
        af = sim.airframe
        hover = af["mass"] * af["gravity"] / 4
        u = np.full((1, 4), factor * hover)
        for _ in range(200):  # 1 s
            obs, *_ = sim.step(u)
        t = obs["time"]
        assert abs(t - 1.0) < 1e-9
        dz = obs["position"][0, 2] - 50
        dt, k = af["timestep"], 200
        assert abs(dz - 2 * expected * af["gravity"] * dt * dt * k * (k + 1) / 2) < 1e-9, dz
        np.testing.assert_allclose(obs["position"][0, :2], [20, 20], atol=1e-6)
        np.testing.assert_allclose(obs["quaternion"][0], [1, 0, 0, 0], atol=1e-9)


def test_body_rate_command_turns_the_drone():
    # Collective m g and a roll rate of 0.2 rad/s for 0.5 s: the rate loop brings the body rate
    # to the command (within a few percent, after its 20 ms settling) and the roll angle
    # follows its integral.
    scene = swarmsim.Scene(lower=(0, 0, 0), upper=(200, 200, 200), starts=[(20, 20, 50)],
                           goals=[(180, 180, 50)], flight={"drag": False})
    sim = swarmsim.Sim(scene, [np.array([[20, 20, 50], [180, 180, 50]], float)], max_time=10)
    obs, _ = sim.reset(seed=1)
    f = sim.airframe["mass"] * sim.airframe["gravity"]
    for _ in range(100):
        obs, *_ = sim.step({"thrust": [f], "body_rates": [[0.2, 0, 0]]})
    np.testing.assert_allclose(obs["angular_velocity"][0], [0.2, 0, 0], atol=0.01)
    w, x = obs["quaternion"][0, 0], obs["quaternion"][0, 1]
    roll = 2 * np.arctan2(x, w)
    assert abs(roll - 0.2 * 0.5) < 0.01, roll


def test_python_pd_flies_the_paper_scene_and_passes(paper):
    scene, plan = paper
    sim = swarmsim.Sim(scene, plan, command="thrust_rates", action_repeat=4)
    obs, _ = sim.reset(seed=1)
    pd = PDController(sim.airframe["mass"], sim.airframe["gravity"])
    terminated = truncated = False
    while not (terminated or truncated):
        obs, reward, terminated, truncated, info = sim.step(pd(obs))
    s = info["summary"]
    assert terminated and not truncated
    assert info["verdict"] == "pass", s["reasons"]
    assert s["ended"] == "settled"
    for d in s["drones"]:
        assert d["reached_goal"]
        assert d["cross_track_error"]["max"] < s["verdict_limits"]["corridor"]
        assert d["contacts"]["drone_obstacle"] == d["contacts"]["drone_ground"] == 0
    # The log is the flight's: it ends at the goals.
    np.testing.assert_allclose(sim.flight.position[-1], scene.goals, atol=5.0)


def test_ctrl_c_stops_a_flight():
    # SIGINT while fly() runs with the GIL released: KeyboardInterrupt, well before the
    # flight's 1100 s of simulated time would have taken.
    scene = swarmsim.Scene(PAPER)
    plan = [np.array([s, g]) for s, g in zip(scene.starts, scene.goals)]
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        swarmsim.fly(scene, plan)
    timer.join()
    # The flight checks for it every 2000 steps (about 30 ms of wall time with five drones);
    # the whole flight takes several seconds.
    assert time.monotonic() - start < 1.5


def test_inplace_observation_is_the_same_flight(paper):
    # inplace_observation fills one dict's arrays anew each step: the same observations, so the
    # same commands and the same flight, digit for digit.
    scene, plan = paper
    csvs, last = [], []
    for inplace in (False, True):
        sim = swarmsim.Sim(scene, plan, max_time=5, inplace_observation=inplace)
        obs, _ = sim.reset(seed=1)
        first = obs["position"]
        pd = PDController(sim.airframe["mass"], sim.airframe["gravity"])
        done = False
        while not done:
            obs, _, term, trunc, _ = sim.step(pd(obs))
            done = term or trunc
        assert (obs["position"] is first) == inplace
        csvs.append(sim.flight.csv())
        last.append(obs["position"].copy())
    assert csvs[0] == csvs[1]
    np.testing.assert_array_equal(last[0], last[1])


def test_ctrl_c_stops_a_validation():
    # The trials run on threads of their own; the caller's thread sees the signal within 50 ms
    # and the running flights stop at their next step (a trial of this plan takes seconds).
    scene = swarmsim.Scene(PAPER)
    plan = [np.array([s, g]) for s, g in zip(scene.starts, scene.goals)]
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        swarmsim.validate(scene, plan, trials=20, threads=1)
    timer.join()
    assert time.monotonic() - start < 1.5


def test_array_action_is_read_as_the_command_says(paper):
    # An (n, 4) array is f, p, q, r for command="thrust_rates" and rotor thrusts for
    # "rotor_thrusts": the same flights as the named dicts.
    scene, plan = paper
    def fly_with(command, make_action):
        sim = swarmsim.Sim(scene, plan, command=command, max_time=3)
        obs, _ = sim.reset(seed=1)
        pd = PDController(sim.airframe["mass"], sim.airframe["gravity"])
        done = False
        while not done:
            obs, _, term, trunc, _ = sim.step(make_action(pd(obs), obs))
            done = term or trunc
        return sim.flight.csv()
    named = fly_with("thrust_rates", lambda a, obs: a)
    array = fly_with("thrust_rates",
                     lambda a, obs: np.column_stack([a["thrust"], a["body_rates"]]))
    assert named == array
    rotors_named = fly_with("thrust_rates",
                            lambda a, obs: {"rotor_thrusts": obs["tracker_rotor_thrusts"]})
    rotors_array = fly_with("rotor_thrusts", lambda a, obs: obs["tracker_rotor_thrusts"])
    assert rotors_named == rotors_array
    # The tracker's own rotor thrusts, given back as a command, are the tracker's flight.
    assert rotors_named == swarmsim.fly(scene, plan, max_time=3, disturbance_seed=1).csv()


def test_a_large_swarm_flies_in_parts_that_merge_before_two_touch():
    # 250 drones in lanes 15 m apart fly in 2 MuJoCo models of 125 (docs/flight.md); drones 125
    # and 126, the last of the first part and the first of the second, are sent through one
    # point 20 s out. The parts merge into one model before they touch, and MuJoCo's contact
    # between the two is in the summary.
    n = 250
    starts = [(100.0, 100.0 + 15 * i, 100.0) for i in range(n)]
    goals = [(700.0, 100.0 + 15 * i, 100.0) for i in range(n)]
    scene = swarmsim.Scene(lower=(0, 0, 0), upper=(800, 3900, 300), starts=starts, goals=goals,
                           obstacles=[((400.0, 3800.0, 100.0), 10.0)], planner={"safety_distance": 12})
    waypoints = [np.array([s, g]) for s, g in zip(starts, goals)]
    meet = (400.0, 100.0 + 15 * 124.5, 100.0)
    for k in (124, 125):
        waypoints[k] = np.array([starts[k], meet, goals[k]])
    plan = swarmsim.Plan.from_json(json.dumps({"drones": [
        {"waypoints": w.tolist()} for w in waypoints]}), scene)
    flight = swarmsim.fly(scene, plan, max_time=25)
    assert flight.parts == 2
    events = [e for e in flight.summary["contact_events"] if e["with"].startswith("drone")]
    assert {(e["drone"], e["with"]) for e in events} == {(125, "drone126")}
    touched = min(e["time"] for e in events)
    assert 15 < touched < 25
    assert touched - 3 < flight.merged_time < touched
    assert flight.summary["contacts"]["drone_drone"] >= 1
