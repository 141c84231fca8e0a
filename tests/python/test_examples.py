"""examples/python/plan_and_fly.py runs and draws its figure."""

import os
import re
import subprocess
import sys

from conftest import SOURCE_DIR


def test_plan_and_fly_example_writes_its_png(tmp_path):
    png = tmp_path / "tracking.png"
    r = subprocess.run([sys.executable, os.path.join(SOURCE_DIR, "examples", "python",
                                                     "plan_and_fly.py"), str(png)],
                       capture_output=True, text=True, env=dict(os.environ, MPLBACKEND="Agg"))
    assert r.returncode == 0, r.stderr
    # The paper scene's recommended plan passes in flight (README), and the figure is a PNG.
    assert re.search(r"Flight\(pass, [0-9.]+ s simulated, 5 drones\)", r.stdout), r.stdout
    data = png.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20000
