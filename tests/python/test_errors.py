"""Bad input raises ValueError with the one line the command prints."""

import numpy as np
import pytest

import swarmsim
from conftest import PAPER, cli_error


def test_bad_scene_file(tmp_path):
    bad = tmp_path / "bad.toml"
    with open(PAPER, encoding="utf-8") as f:
        text = f.read()
    bad.write_text(text.replace("radius = 400", "radius = -400", 1), encoding="utf-8")
    expected = cli_error("plan", bad)
    with pytest.raises(ValueError) as e:
        swarmsim.Scene(str(bad))
    assert str(e.value) == expected
    assert "radius" in expected


def test_bad_scene_text_names_its_line():
    with pytest.raises(ValueError, match=r"^<string>:\d+: "):
        swarmsim.Scene(toml="name = 'x'\n[space]\nlower = [0, 0]\n")


def test_unknown_algorithm():
    expected = cli_error("plan", PAPER, "--algo", "nope")
    with pytest.raises(ValueError) as e:
        swarmsim.plan(swarmsim.Scene(PAPER), algo="nope")
    assert str(e.value) == expected


def test_unknown_family(tmp_path):
    expected = cli_error("scene", "generate", "--family", "nope", "--drones", "5", "--out",
                         tmp_path / "x.toml")
    with pytest.raises(ValueError) as e:
        swarmsim.Scene.generate("nope", 5)
    assert str(e.value) == expected


def test_bad_paths_file(tmp_path):
    bad = tmp_path / "paths.json"
    bad.write_text('{"drones": [{"waypoints": [[0, 0, 0], [1, 1, 1]]}]}', encoding="utf-8")
    expected = cli_error("fly", PAPER, "--paths", bad)
    with pytest.raises(ValueError) as e:
        swarmsim.Plan.from_json(str(bad), swarmsim.Scene(PAPER))
    assert str(e.value) == expected


def test_bad_turbulence(tmp_path):
    scene = swarmsim.Scene(PAPER)
    plan = [np.array([s, g]) for s, g in zip(scene.starts, scene.goals)]
    expected = cli_error("fly", PAPER, "--turbulence", "wild", "--out", tmp_path / "f")
    with pytest.raises(ValueError) as e:
        swarmsim.fly(scene, plan, turbulence="wild")
    assert str(e.value) == expected


def test_settings_changed_to_bad_values_are_refused():
    scene = swarmsim.Scene(PAPER)
    scene.planner.waypoints = 2  # D >= 3
    with pytest.raises(ValueError, match="waypoints"):
        swarmsim.plan(scene, algo="random", population=2, iterations=1)


def test_keyword_scene_is_checked():
    # A start inside an obstacle: the loader's rule.
    with pytest.raises(ValueError, match="obstacle"):
        swarmsim.Scene(lower=(0, 0, 0), upper=(100, 100, 100), starts=[(50, 50, 50)],
                       goals=[(90, 90, 50)], obstacles=[((50, 50, 50), 10)])
    s = swarmsim.Scene(lower=(0, 0, 0), upper=(100, 100, 100), starts=[(10, 10, 50)],
                       goals=[(90, 90, 50)], obstacles=[((50, 50, 50), 10)])
    np.testing.assert_array_equal(s.obstacle_centers, [[50, 50, 50]])
    np.testing.assert_array_equal(s.obstacle_radii, [10])
    np.testing.assert_array_equal(s.goals, [[90, 90, 50]])


def test_bad_sim_action_shape():
    scene = swarmsim.Scene(PAPER)
    plan = [np.array([s, g]) for s, g in zip(scene.starts, scene.goals)]
    sim = swarmsim.Sim(scene, plan, command="rotor_thrusts", max_time=1)
    sim.reset(seed=1)
    with pytest.raises(ValueError, match=r"shape \(5, 4\)"):
        sim.step(np.zeros((4, 4)))


def test_sim_with_paths_that_do_not_fit_the_scene(tmp_path):
    # The flight's own check, raised from its coroutine by reset(): fly() says the same.
    scene = swarmsim.Scene(PAPER)
    plan = [np.array([s, g]) for s, g in zip(scene.starts, scene.goals)][:4]
    with pytest.raises(ValueError) as fly_error:
        swarmsim.fly(scene, plan)
    sim = swarmsim.Sim(scene, plan)
    with pytest.raises(ValueError) as sim_error:
        sim.reset(seed=1)
    assert str(sim_error.value) == str(fly_error.value)
    assert "the paths give 4 drones, the scene has 5" in str(fly_error.value)
