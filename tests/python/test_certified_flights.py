"""scripts/certified_flights.py on a hand-made results.csv: only certified drones of finished
jobs count; the failures among them are named; the tilt percentiles are the nearest-rank ones."""

import os
import subprocess
import sys

from conftest import SOURCE_DIR

HEADER = "job,scene,planner,seed,status,drone,certified,flights,drone_pass,failures,max_tilt_deg"
SCRIPT = os.path.join(SOURCE_DIR, "scripts", "certified_flights.py")


def test_counts_failures_and_percentiles_by_hand(tmp_path):
    rows = [HEADER]
    # Planner a: 100 certified drones with tilts 1..100 degrees, drone 100 failed (tilt).
    # Nearest rank: p50 = the 50th = 50, p99 = the 99th = 99, max 100; above 55: 45; above 70: 30.
    for k in range(1, 101):
        rows.append("1,s,a,0x1,ok,%d,1,1,%d,%s,%d" % (k, 0 if k == 100 else 1,
                                                     "tilt" if k == 100 else "", k))
    # Uncertified, a failed job and a drone not flown: left out.
    rows.append("1,s,a,0x1,ok,101,0,1,0,contact,170")
    rows.append("2,s,a,0x2,failed,1,1,1,0,,175")
    rows.append("3,s,b,0x1,ok,1,1,0,,,")
    rows.append("3,s,b,0x1,ok,2,1,1,1,,40")
    results = tmp_path / "results.csv"
    results.write_text("\n".join(rows) + "\n")
    r = subprocess.run([sys.executable, SCRIPT, str(results)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert "| a | 100 | 1 | 50.0 / 99.0 / 100.0 | 45 | 30 |" in lines
    assert "| b | 1 | 0 | 40.0 / 40.0 / 40.0 | 0 | 0 |" in lines
    assert "- s/a/0x1 drone 100: tilt" in lines


def test_a_file_that_is_not_a_campaigns_results_is_refused(tmp_path):
    bad = tmp_path / "other.csv"
    bad.write_text("job,scene,status\n1,x,ok\n")
    r = subprocess.run([sys.executable, SCRIPT, str(bad)], capture_output=True, text=True)
    assert r.returncode == 2
    assert "field 'planner': missing" in r.stderr
