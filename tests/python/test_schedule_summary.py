"""scripts/schedule_summary.py on a hand-made results.csv: the makespan, its ratio to the
undelayed one and the total delay follow from each drone's delay and scheduled arrival."""

import os
import subprocess
import sys

from conftest import SOURCE_DIR

HEADER = ("job,scene,family,scene_seed,drones,obstacles,planner,algorithm,seed,action,status,reason,"
          "drone,certified,uncertified_because,fv,f_pl,f_oc,f_mc,evaluations,planned_length,"
          "straight_length,length_ratio,plan_clearance,plan_separation,flights,formation_pass,"
          "drone_pass,failures,reached_goal,arrival_time,min_clearance,min_separation,"
          "max_cross_track,max_tilt_deg,delay,scheduled_arrival,plan_seconds,fly_seconds")


def row(job, planner, drone, certified, formation_pass, delay, arrival, status="ok", drones=2):
    f = {k: "" for k in HEADER.split(",")}
    f.update(job=str(job), scene="crossing-n%d-m0-s1-l1" % drones, family="crossing", drones=str(drones),
             obstacles="0", planner=planner, algorithm="tangent", seed="0x1", action="fly",
             status=status, drone=str(drone), certified=certified, flights="1",
             formation_pass=formation_pass, delay=delay, scheduled_arrival=arrival,
             plan_seconds="0.250", fly_seconds="1.000")
    return ",".join(f[k] for k in HEADER.split(","))


def test_makespan_ratio_and_total_delay_by_hand(tmp_path):
    results = tmp_path / "results.csv"
    results.write_text("\n".join([
        HEADER,
        # Time: drone 2 waits 2 s; arrivals 130 and 133.5 s: makespan 133.5, undelayed
        # max(130, 131.5) = 131.5, ratio 1.0152, total delay 2, half the drones delayed.
        row(1, "time", 1, "1", "1", "0", "130"),
        row(1, "time", 2, "1", "1", "2", "133.5"),
        # Space: not certified (the paths cross), flown unsafe; no schedule.
        row(2, "space", 1, "0", "0", "", ""),
        row(2, "space", 2, "0", "0", "", ""),
    ]) + "\n")
    r = subprocess.run([sys.executable, os.path.join(SOURCE_DIR, "scripts", "schedule_summary.py"),
                        str(results)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert "| crossing | 2 | space | 1 | 0 (0 %) | 0 (0 %) | - | - | - | - | 0.250 |" in lines
    assert "| crossing | 2 | time | 1 | 1 (100 %) | 1 (100 %) | 133.5 | 1.015 | 2.0 | 50 % | 0.250 |" in lines


def test_results_of_a_build_before_schedules_are_refused(tmp_path):
    results = tmp_path / "old.csv"
    results.write_text("job,scene,status\n1,x,ok\n")
    r = subprocess.run([sys.executable, os.path.join(SOURCE_DIR, "scripts", "schedule_summary.py"),
                        str(results)], capture_output=True, text=True)
    assert r.returncode == 2
    assert "field 'delay': missing" in r.stderr


def test_several_campaigns_are_one_table_and_a_figure(tmp_path):
    # Two campaigns whose jobs are both numbered 1, of 2 and 4 drones: two cells, not one job.
    small, large = tmp_path / "small.csv", tmp_path / "large.csv"
    small.write_text("\n".join([HEADER, row(1, "time", 1, "1", "1", "0", "130"),
                                 row(1, "time", 2, "1", "1", "2", "133.5")]) + "\n")
    large.write_text("\n".join([HEADER] + [row(1, "time", d, "1", "1", "0", "100", drones=4)
                                            for d in (1, 2, 3, 4)]) + "\n")
    figure = tmp_path / "schedule.png"
    r = subprocess.run([sys.executable, os.path.join(SOURCE_DIR, "scripts", "schedule_summary.py"),
                        str(small), str(large), "--figure", str(figure)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert "| crossing | 2 | time | 1 | 1 (100 %) | 1 (100 %) | 133.5 | 1.015 | 2.0 | 50 % | 0.250 |" in lines
    assert "| crossing | 4 | time | 1 | 1 (100 %) | 1 (100 %) | 100.0 | 1.000 | 0.0 | 0 % | 0.250 |" in lines
    assert figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
