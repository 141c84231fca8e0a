#!/usr/bin/python3
"""What became of the certified drones in flight, per planner, from a campaign's results.csv (or
.csv.gz): how many were certified, how many of them failed the flight verdict (and why), and
their largest tilt: p50, p99 and maximum, and how many passed 55 and 70 degrees.

    scripts/certified_flights.py campaigns/runs/headline/results.csv.gz [--out certified.md]

Rows of failed jobs and drones not flown are left out. p99 is the nearest-rank percentile: the
smallest tilt at least 99 % of the certified drones' tilts do not exceed.
"""
import collections
import math
import sys

from campaign_rows import arguments_and_rows, emit


def nearest_rank(sorted_values, q):
    if not sorted_values:
        return float("nan")
    k = max(1, math.ceil(q * len(sorted_values)))
    return sorted_values[k - 1]


def main():
    a, rows = arguments_and_rows(__doc__, "certified_flights")
    for field in ("planner", "status", "certified", "flights", "drone_pass", "max_tilt_deg"):
        if rows and field not in rows[0]:
            print("certified_flights: error: %s: field '%s': missing (not a campaign's results.csv)"
                  % (a.results, field), file=sys.stderr)
            return 2
    cells = collections.OrderedDict()
    for r in rows:
        if r["status"] != "ok" or r["flights"] in ("", "0") or r["certified"] != "1":
            continue
        c = cells.setdefault(r["planner"], {"tilts": [], "failed": []})
        c["tilts"].append(float(r["max_tilt_deg"]))
        if r["drone_pass"] != "1":
            c["failed"].append("%s/%s/%s drone %s: %s" % (r["scene"], r["planner"], r["seed"],
                                                          r["drone"], r.get("failures", "")))
    out = ["| planner | certified drones flown | failed in flight | tilt p50 / p99 / max (deg) "
           "| above 55 deg | above 70 deg |",
           "| --- | ---: | ---: | --- | ---: | ---: |"]
    for planner, c in cells.items():
        t = sorted(c["tilts"])
        out.append("| %s | %d | %d | %.1f / %.1f / %.1f | %d | %d |" % (
            planner, len(t), len(c["failed"]), nearest_rank(t, 0.5), nearest_rank(t, 0.99), t[-1],
            sum(x > 55 for x in t), sum(x > 70 for x in t)))
    failed = [f for c in cells.values() for f in c["failed"]]
    if failed:
        out += ["", "Certified drones that failed in flight:"] + ["- " + f for f in failed]
    emit(out, a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
