"""Separation in time from Python: two flows crossing at one level, planned with deconfliction
"time" (docs/schedule.md), get departures that the flight keeps."""

import numpy as np

import swarmsim

CROSSING = """name = "crossing"
[space]
lower = [0, 0, 0]
upper = [1000, 1000, 300]
[[drone]]
start = [0, 500, 100]
goal = [1000, 500, 100]
[[drone]]
start = [500, 0, 100]
goal = [500, 1000, 100]
[planner]
waypoints = 3
safety_distance = 20
deconfliction = "time"
"""


def test_time_deconfliction_delays_the_second_drone_and_the_flight_keeps_it():
    scene = swarmsim.Scene(toml=CROSSING, source="crossing.toml")
    assert scene.planner.deconfliction == "time"
    plan = swarmsim.plan(scene, "tangent")
    # Straight paths crossing at (500, 500): drone 2 waits 2.0 s, the hand-derived delay of
    # tests/schedule_test.cpp (sqrt(2) 20.0625 / 15 = 1.89 s, the next 0.25 s knot).
    assert list(plan.departures) == [0.0, 2.0]
    flight = swarmsim.fly(scene, plan)
    assert flight.passed
    for d in flight.summary["drones"]:
        assert d["certified"]
        assert d["schedule_slip"]["lost"] is None and d["schedule_slip"]["value"] < 2.5
        assert d["min_separation"]["value"] >= 15
    # The log: drone 2 waits until 2.0 s and drone 1 never; every row's slip is finite and at
    # most the summary's largest (taken at every step, the rows every 0.1 s).
    t, waiting, slip = flight.time, flight["waiting"], flight["schedule_slip"]
    assert list(waiting[:, 1]) == [1.0 if x < 2.0 else 0.0 for x in t]  # The clock as the flight reads it.
    assert not waiting[:, 0].any()
    assert np.isfinite(slip).all()
    for k, d in enumerate(flight.summary["drones"]):
        assert slip[:, k].max() <= d["schedule_slip"]["value"] + 1e-9


def test_a_bad_deconfliction_is_a_value_error():
    scene = swarmsim.Scene(toml=CROSSING, source="crossing.toml")
    try:
        scene.planner.deconfliction = "sometimes"
    except ValueError as e:
        assert "planner.deconfliction" in str(e)
    else:
        raise AssertionError("accepted")


def test_the_headwind_headroom_is_the_airframes_airspeed_less_the_cruise():
    # The airspeed at the tilt limit is the airframe's, whatever the cruise: 3 m/s slower over the
    # ground leaves exactly 3 m/s more headwind in hand. Without drag nothing holds a drone back.
    scene = swarmsim.Scene(toml=CROSSING, source="crossing.toml")
    scene.flight.cruise_speed = 15.0
    fast = scene.headwind_headroom()
    scene.flight.cruise_speed = 12.0
    slow = scene.headwind_headroom()
    assert 0 < fast < 15
    assert abs((slow - fast) - 3.0) < 1e-6
    scene.flight.drag = False
    assert scene.headwind_headroom() == float("inf")


def test_a_schedule_in_turbulence_is_slower_and_flies_only_at_its_speed(tmp_path):
    # Declared light turbulence: the plan's schedule runs at the airframe's level airspeed less
    # 6 sigma_u (planner.schedule_headroom), which leaves exactly that headwind in hand; the scene
    # as given keeps its 15 m/s. Flown in still air (a slower schedule at another speed) the plan
    # is refused, naming the field, before any flight.
    gusty = swarmsim.Scene(toml=CROSSING + "[disturbance]\nturbulence = \"light\"\n",
                           source="gusty.toml")
    plan = swarmsim.plan(gusty, "tangent")
    assert gusty.flight.cruise_speed == 15
    assert 10 < plan.schedule_speed < 15
    # Every start and goal at 100 m: sigma_u = 0.1 W20 / (0.177 + 0.000823 h_ft)^0.4, W20 15 kt.
    sigma_u = 0.1 * 15 * 0.514444 / (0.177 + 0.000823 * 100 / 0.3048) ** 0.4
    lowered = gusty.copy()
    lowered.flight.cruise_speed = plan.schedule_speed
    assert abs(lowered.headwind_headroom() - 6 * sigma_u) < 1e-9
    try:
        swarmsim.fly(gusty, plan, turbulence="none")
    except ValueError as e:
        assert "schedule.cruise_speed" in str(e) and "%.6g m/s" % plan.schedule_speed in str(e)
    else:
        raise AssertionError("a schedule was flown at another speed")
    # The same plan read back from its file keeps its speed.
    again = swarmsim.Plan.from_json(plan.to_json(), gusty)
    assert again.schedule_speed == plan.schedule_speed
    # Its file flown with a scene of still air given the same turbulence to fly in: the speeds
    # agree, and the flight keeps the schedule.
    path = tmp_path / "paths.json"
    plan.save(path)
    still = swarmsim.Scene(toml=CROSSING, source="crossing.toml")
    flight = swarmsim.fly(still, path, turbulence="light")
    assert flight.passed, flight.summary_text()
