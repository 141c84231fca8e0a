"""flight.bin, the compact binary log of `fly --log-format binary` (docs/formats.md), read with
swarmsim.read_flight_log: the same instants, drones and fields as flight.csv of the same
flight, its values to float32 precision, and every damaged file refused with one line."""

import os
import subprocess
import sys

import numpy as np
import pytest

import swarmsim
from conftest import SOURCE_DIR, cli, cli_error

SCENE = """name = "three"
[space]
lower = [0, 0, 0]
upper = [2000, 2000, 300]
[[obstacle]]
center = [1000, 1000, 100]
radius = 40
[[drone]]
start = [100, 1000, 100]
goal = [1900, 1000, 100]
[[drone]]
start = [100, 1300, 100]
goal = [1900, 1300, 100]
[[drone]]
start = [100, 1600, 120]
goal = [1900, 1600, 120]
[planner]
waypoints = 3
"""


@pytest.fixture(scope="module")
def logs(tmp_path_factory):
    d = tmp_path_factory.mktemp("log")
    scene = d / "three.toml"
    scene.write_text(SCENE)
    cli("plan", scene, "--algo", "tangent", "--out", d / "plan")
    for fmt in ("csv", "binary"):
        cli("fly", scene, "--paths", d / "plan" / "paths.json", "--out", d / fmt,
            "--log-format", fmt, "--max-time", "40")
    return d


def test_binary_log_holds_what_the_csv_holds(logs):
    csv, fields_csv = swarmsim.read_flight_log(str(logs / "csv" / "flight.csv"))
    binary, fields = swarmsim.read_flight_log(str(logs / "binary" / "flight.bin"))
    assert not (logs / "binary" / "flight.csv").exists()
    assert fields == fields_csv == list(swarmsim.LOG_FIELDS)
    assert binary.shape == csv.shape == (401, 3, len(fields))  # 0 to 40 s every 0.1 s
    # Time is float64 in both (csv to the ms); the rest float32 against flight.csv's 4 decimals
    # (tilt_deg 3): half the last decimal plus float32's rounding.
    assert np.allclose(binary[:, :, 0], csv[:, :, 0], atol=5e-4, rtol=0)
    finite = np.isfinite(csv)
    assert np.array_equal(finite, np.isfinite(binary))
    decimals = np.full(len(fields), 5e-5)
    decimals[fields.index("tilt_deg")] = 5e-4
    tol = (decimals + 1e-6 * np.abs(csv))[finite]
    worst = np.abs(binary - csv)[finite] - tol
    assert np.all(worst <= 0), worst.max()
    # The middle drone's nearest is drone 1 or 3 (300 m either side): a number from 1.
    assert set(np.unique(binary[:, 1, fields.index("nearest_drone")])) <= {1.0, 3.0}
    size_csv = os.path.getsize(logs / "csv" / "flight.csv")
    size_bin = os.path.getsize(logs / "binary" / "flight.bin")
    assert size_bin < 0.55 * size_csv, (size_bin, size_csv)  # 88 bytes a drone-row against ~170


def test_the_standalone_script_reads_it_and_writes_csv(logs, tmp_path):
    out = tmp_path / "back.csv"
    r = subprocess.run([sys.executable, os.path.join(SOURCE_DIR, "scripts", "flight_log.py"),
                        str(logs / "binary" / "flight.bin"), "--csv", str(out)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "401 instants" in r.stdout and "3 drones" in r.stdout
    back, _ = swarmsim.read_flight_log(str(out))
    binary, _ = swarmsim.read_flight_log(str(logs / "binary" / "flight.bin"))
    assert np.allclose(np.nan_to_num(back, posinf=1e9), np.nan_to_num(binary, posinf=1e9),
                       atol=1e-3, rtol=0)


def test_damaged_files_are_refused_with_one_line(logs, tmp_path):
    data = (logs / "binary" / "flight.bin").read_bytes()
    cut = tmp_path / "cut.bin"
    cut.write_bytes(data[:-5])
    with pytest.raises(ValueError, match=r"cut\.bin: field 'rows': .* not whole instants"):
        swarmsim.read_flight_log(str(cut))
    other = tmp_path / "other.bin"
    other.write_bytes(b"SWSMLOG1" + (2).to_bytes(4, "little") + data[12:])
    with pytest.raises(ValueError, match=r"field 'version': is 2"):
        swarmsim.read_flight_log(str(other))
    assert "field '--log-format': must be csv or binary" in cli_error(
        "fly", logs / "three.toml", "--log-format", "parquet", "--out", tmp_path / "x")
    assert not (tmp_path / "x").exists()
