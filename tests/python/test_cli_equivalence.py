"""The Python module against the command line: the same scene, algorithm and seeds give the same
bytes (paths.json, convergence.csv, flight.csv, trials.csv, generated scenes) and the same
summary numbers."""

import csv
import io
import json
import math
import os

import numpy as np
import pytest

import swarmsim
from conftest import PAPER, cli

# A short planning budget keeps the tests quick; the equality does not depend on it.
PLAN_ARGS = dict(algo="pso", seed=7, population=30, iterations=20)


@pytest.fixture(scope="module")
def cli_plan(tmp_path_factory):
    out = tmp_path_factory.mktemp("plan")
    cli("plan", PAPER, "--algo", "pso", "--seed", "7", "--population", "30", "--iterations", "20",
        "--out", out)
    return out


def test_plan_equals_cli_paths_json_byte_for_byte(cli_plan):
    scene = swarmsim.Scene(PAPER)
    p = swarmsim.plan(scene, **PLAN_ARGS)
    with open(cli_plan / "paths.json", encoding="utf-8") as f:
        expected = f.read()
    assert p.to_json() == expected
    with open(cli_plan / "convergence.csv", encoding="utf-8") as f:
        assert p.convergence_csv() == f.read()
    # The arrays are the file's numbers.
    d = json.loads(expected)
    assert len(p.waypoints) == 5
    for k, drone in enumerate(d["drones"]):
        np.testing.assert_array_equal(p.waypoints[k], np.array(drone["waypoints"]))
        assert p.costs[k, 3] == drone["cost"]["total"]
        assert p.evaluations[k] == drone["evaluations"] == 30 * 21
        assert bool(p.certified[k]) == drone["certified"]
        assert p.reasons[k] == (drone["feasibility"]["why"] or "")
    np.testing.assert_array_equal(p.waypoints[0][0], scene.starts[0])
    np.testing.assert_array_equal(p.waypoints[4][-1], scene.goals[4])
    assert p.seed == 7 and p.algorithm == "pso"


def test_skipped_paper_cost_is_nan_here_and_null_in_the_file():
    # Two straight lanes 100 m apart, sd = 20 m: the paths and F_pl = 1 either way; reported,
    # the later drone's F_mc is 2 exp(-5) + 2 exp(-sqrt(1600^2 + 100^2) / 20) by hand.
    text = """name = "two"
[space]
lower = [0, 0, 0]
upper = [2000, 2000, 2000]
[[drone]]
start = [200, 1000, 800]
goal = [1800, 1000, 800]
[[drone]]
start = [200, 1100, 800]
goal = [1800, 1100, 800]
[planner]
safety_distance = 20.0
"""
    scene = swarmsim.Scene(toml=text)
    reported = swarmsim.plan(scene, algo="tangent")
    assert reported.costs[:, 2].sum() == pytest.approx(
        2 * math.exp(-5) + 2 * math.exp(-math.hypot(1600, 100) / 20), rel=1e-12)
    scene.planner.paper_cost = "skip"
    skipped = swarmsim.plan(scene, algo="tangent")
    for a, b in zip(reported.waypoints, skipped.waypoints):
        np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(skipped.costs[:, 0], [1.0, 1.0])
    assert np.isnan(skipped.costs[:, 1:]).all()
    assert skipped.certified.all()
    d = json.loads(skipped.to_json())
    assert d["drones"][0]["cost"] == {"pl": 1.0, "oc": None, "mc": None, "total": None}
    assert d["drones"][1]["paper_fv_below_threshold"] is None
    with pytest.raises(Exception, match="planner.paper_cost"):
        scene.planner.paper_cost = "never"


def test_plan_from_json_round_trip(cli_plan):
    scene = swarmsim.Scene(PAPER)
    p = swarmsim.Plan.from_json(str(cli_plan / "paths.json"), scene)
    with open(cli_plan / "paths.json", encoding="utf-8") as f:
        text = f.read()
    assert p.to_json() == text
    q = swarmsim.Plan.from_json(text, scene)
    for a, b in zip(p.waypoints, q.waypoints):
        np.testing.assert_array_equal(a, b)
    assert q.total_evaluations == json.loads(text)["evaluations"]


def _read_csv(path):
    with open(path, encoding="utf-8") as f:
        return list(csv.DictReader(f))


def _summary_without_wall_time(d):
    d = dict(d)
    d.pop("wall_seconds")
    d.pop("real_time_factor")
    return d


@pytest.mark.parametrize("extra", [[], ["--turbulence", "light", "--disturbance-seed", "0x2a"]])
def test_flight_equals_cli_flight_csv_byte_for_byte(cli_plan, tmp_path, extra):
    paths = str(cli_plan / "paths.json")
    out = tmp_path / "fly"
    cli("fly", PAPER, "--paths", paths, "--max-time", "120", "--out", out, *extra)
    scene = swarmsim.Scene(PAPER)
    plan = swarmsim.Plan.from_json(paths, scene)
    kwargs = {"max_time": 120}
    if extra:
        kwargs.update(turbulence="light", disturbance_seed="0x2a")
    flight = swarmsim.fly(scene, plan, **kwargs)
    with open(out / "flight.csv", encoding="utf-8") as f:
        expected = f.read()
    assert flight.csv() == expected
    # The arrays hold the numbers the file prints (to its 4 decimals, time to 3).
    rows = _read_csv(out / "flight.csv")
    T, n, F = flight.log.shape
    assert (T * n, n, F) == (len(rows), 5, len(swarmsim.LOG_FIELDS))
    for k in (0, len(rows) // 2, len(rows) - 1):
        r = rows[k]
        t, i = divmod(k, n)
        assert int(r["drone"]) == i + 1
        for field in swarmsim.LOG_FIELDS:
            text = r[field]
            value = flight.log[t, i, swarmsim.LOG_FIELDS.index(field)]
            if text == "":
                assert math.isnan(value)
            else:
                decimals = len(text.split(".")[1]) if "." in text else 0
                assert abs(float(text) - value) <= 0.5 * 10 ** -decimals + 1e-9, field
    # summary.json: the same keys and numbers but the wall time.
    with open(out / "summary.json", encoding="utf-8") as f:
        cli_summary = json.load(f)
    assert _summary_without_wall_time(flight.summary) == _summary_without_wall_time(cli_summary)
    assert flight.summary["verdict"] in ("pass", "fail")
    assert flight.summary["plan"]["seed"] == "0x7"


def test_a_schedule_is_flown_as_the_cli_flies_it(cli_plan, tmp_path):
    # paths.json with drone 2 departing at 5 s: the module reads the schedule and flies it as
    # `swarmsim fly --paths` does, to the byte.
    with open(cli_plan / "paths.json", encoding="utf-8") as f:
        d = json.load(f)
    d["drones"][1]["departure"] = 5.0
    paths = tmp_path / "timed.json"
    paths.write_text(json.dumps(d), encoding="utf-8")
    out = tmp_path / "fly"
    cli("fly", PAPER, "--paths", paths, "--max-time", "30", "--out", out)
    scene = swarmsim.Scene(PAPER)
    plan = swarmsim.Plan.from_json(paths, scene)
    assert list(plan.departures) == [0, 5, 0, 0, 0]
    flight = swarmsim.fly(scene, plan, max_time=30)
    with open(out / "flight.csv", encoding="utf-8") as f:
        assert flight.csv() == f.read()
    assert [dr["departure"] for dr in flight.summary["drones"]] == [0, 5, 0, 0, 0]
    # Until 5 s drone 2's reference holds its start.
    rows = _read_csv(out / "flight.csv")
    start = scene.starts[1]
    for r in rows:
        if r["drone"] == "2" and float(r["time"]) < 5 - 1e-6:
            assert max(abs(float(r["ref_" + a]) - start[k]) for k, a in enumerate("xyz")) < 1e-3


def test_generated_scene_equals_cli(tmp_path):
    out = tmp_path / "crossing.toml"
    cli("scene", "generate", "--family", "crossing", "--drones", "12", "--obstacles", "5",
        "--seed", "3", "--out", out)
    scene = swarmsim.Scene.generate("crossing", 12, obstacles=5, seed=3)
    with open(out, encoding="utf-8") as f:
        assert scene.toml == f.read()
    from_file = swarmsim.Scene(str(out))
    np.testing.assert_array_equal(scene.starts, from_file.starts)
    np.testing.assert_array_equal(scene.obstacle_radii, from_file.obstacle_radii)
    assert scene.starts.shape == (12, 3) and scene.obstacle_centers.shape == (5, 3)
    assert "--family crossing" in scene.generate_command


def test_validate_equals_cli_trials_csv(tmp_path):
    scene_file = tmp_path / "lanes.toml"
    cli("scene", "generate", "--family", "lanes", "--drones", "2", "--obstacles", "0",
        "--space", "400,400,150", "--seed", "1", "--out", scene_file)
    out = tmp_path / "val"
    cli("validate", scene_file, "--algo", "recommended", "--trials", "3", "--seed", "5",
        "--threads", "2", "--turbulence", "light", "--out", out)
    scene = swarmsim.Scene(str(scene_file))
    plan = swarmsim.Plan.from_json(str(out / "paths.json"), scene)
    v = swarmsim.validate(scene, plan, trials=3, seed=5, threads=2, turbulence="light")
    with open(out / "trials.csv", encoding="utf-8") as f:
        assert v.trials_csv() == f.read()
    rows = _read_csv(out / "trials.csv")
    assert v.min_clearance.shape == (3, 2) and v.seed.shape == (3,)
    for r in rows:
        t, i = int(r["trial"]) - 1, int(r["drone"]) - 1
        assert int(r["seed"], 16) == int(v.seed[t]) == swarmsim.trial_seed(5, t)
        assert int(r["reached"]) == v.reached[t, i]
        assert r["verdict"] == ("pass" if v.drone_pass[t, i] else "fail")
    with open(out / "validation.json", encoding="utf-8") as f:
        cli_odds = json.load(f)
    assert v.odds["formation"]["p_pass"] == cli_odds["formation"]["p_pass"]
    assert 0 <= v.p_pass <= 1


def test_record_poster_equals_cli(tmp_path):
    # The same flight drawn by the same renderer: the CLI's poster byte for byte.
    r = cli("fly", PAPER, "--algo", "recommended", "--max-time", "30", "--poster",
            tmp_path / "cli.png", "--width", "320", "--height", "240", "--out", tmp_path / "fly",
            check=False)
    if r.returncode == 5:  # No OSMesa or ffmpeg on this machine: the CLI says which.
        pytest.skip(r.stderr.strip().splitlines()[-1])
    assert r.returncode == 0, r.stderr
    scene = swarmsim.Scene(PAPER)
    plan = swarmsim.Plan.from_json(str(tmp_path / "fly" / "paths.json"), scene)
    flight = swarmsim.record(scene, plan, poster=str(tmp_path / "py.png"), width=320, height=240,
                             max_time=30)
    cli_png = (tmp_path / "cli.png").read_bytes()
    assert cli_png[:8] == b"\x89PNG\r\n\x1a\n"
    assert (tmp_path / "py.png").read_bytes() == cli_png
    with open(tmp_path / "fly" / "flight.csv", encoding="utf-8") as f:
        assert flight.csv() == f.read()
