#!/usr/bin/python3
"""Separation in space against separation in time, from a campaign's results.csv (or .csv.gz):
per family, swarm size and planner label, the formations certified and flown safe, and under
deconfliction "time" the makespan against the undelayed plan and the total delay (from each
drone's delay and scheduled arrival, docs/formats.md), with the planning time.

    scripts/schedule_summary.py renders/campaign-schedule/results.csv [--out schedule.md]

A formation counts when its job finished (failed jobs are listed apart, in no denominator). Its
makespan is its latest scheduled arrival, its undelayed makespan the latest (arrival - delay),
its total delay the sum of delays. Medians over the formations of a cell; no pooling across
sizes.
"""
import collections
import statistics
import sys

from campaign_rows import arguments_and_rows, emit


def median(values):
    return statistics.median(values) if values else float("nan")


def main():
    a, rows = arguments_and_rows(__doc__, "schedule_summary")
    if rows and "delay" not in rows[0]:
        print("schedule_summary: error: %s: field 'delay': missing (results.csv of a build before "
              "schedules)" % a.results, file=sys.stderr)
        return 2
    jobs = collections.OrderedDict()
    failed = []
    for r in rows:
        if r["status"] != "ok":
            failed.append("%s/%s: %s" % (r["scene"], r["planner"], r["reason"]))
            continue
        jobs.setdefault(r["job"], []).append(r)
    cells = collections.OrderedDict()
    for job_rows in jobs.values():
        r0 = job_rows[0]
        key = (r0["family"], int(r0["drones"]), r0["planner"])
        c = cells.setdefault(key, {"n": 0, "certified": 0, "safe": 0, "makespan": [], "ratio": [],
                                   "total_delay": [], "delayed": [], "plan_s": []})
        c["n"] += 1
        c["certified"] += all(r["certified"] == "1" for r in job_rows)
        flown = [r for r in job_rows if r["flights"] not in ("", "0")]
        c["safe"] += bool(flown) and all(r["formation_pass"] not in ("", "0") for r in flown)
        c["plan_s"].append(float(r0["plan_seconds"]))
        timed = [r for r in job_rows if r["delay"] != ""]
        if timed:
            arrivals = [float(r["scheduled_arrival"]) for r in timed]
            delays = [float(r["delay"]) for r in timed]
            makespan = max(arrivals)
            undelayed = max(x - d for x, d in zip(arrivals, delays))
            c["makespan"].append(makespan)
            c["ratio"].append(makespan / undelayed if undelayed > 0 else float("nan"))
            c["total_delay"].append(sum(delays))
            c["delayed"].append(sum(d > 0 for d in delays) / len(delays))
    out = ["| family | drones | planner | formations | certified | flown safe | makespan p50 (s) "
           "| makespan / undelayed p50 | total delay p50 (s) | drones delayed p50 | plan time p50 (s) |",
           "| --- | ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for (family, drones, planner), c in sorted(cells.items()):
        timed = bool(c["makespan"])
        out.append("| %s | %d | %s | %d | %d (%.0f %%) | %d (%.0f %%) | %s | %s | %s | %s | %.3f |" % (
            family, drones, planner, c["n"], c["certified"], 100.0 * c["certified"] / c["n"],
            c["safe"], 100.0 * c["safe"] / c["n"],
            "%.1f" % median(c["makespan"]) if timed else "-",
            "%.3f" % median(c["ratio"]) if timed else "-",
            "%.1f" % median(c["total_delay"]) if timed else "-",
            "%.0f %%" % (100 * median(c["delayed"])) if timed else "-",
            median(c["plan_s"])))
    if failed:
        out += ["", "Failed jobs (in no denominator):"] + ["- " + f for f in failed]
    emit(out, a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
