#!/usr/bin/python3
"""Separation in space against separation in time, from a campaign's results.csv (or .csv.gz):
per family, swarm size and planner label, the formations certified and flown safe, and under
deconfliction "time" the makespan against the undelayed plan and the total delay (from each
drone's delay and scheduled arrival, docs/formats.md), with the planning time.

    scripts/schedule_summary.py renders/campaign-schedule/results.csv [--out schedule.md]
    scripts/schedule_summary.py A/results.csv B/results.csv.gz ... [--figure schedule.png]

Several results files (campaigns of different sizes) are read as one table. A formation counts
when its job finished (failed jobs are listed apart, in no denominator). Its makespan is its
latest scheduled arrival, its undelayed makespan the latest (arrival - delay), its total delay
the sum of delays. Medians over the formations of a cell; no pooling across sizes. --figure
draws, per family against the swarm size, the formations certified and flown safe (each planner
label; a size whose jobs all failed is marked) and the makespan over the undelayed one.
"""
import collections
import statistics
import sys

from campaign_rows import arguments_and_rows, emit


def median(values):
    return statistics.median(values) if values else float("nan")


def main():
    a, rows = arguments_and_rows(__doc__, "schedule_summary", many=True,
                                 extra=lambda p: p.add_argument("--figure", help="draw this PNG"))
    for r in rows:
        if "delay" not in r:
            print("schedule_summary: error: %s: field 'delay': missing (results.csv of a build "
                  "before schedules)" % a.results[r["run"]], file=sys.stderr)
            return 2
    jobs = collections.OrderedDict()
    failed = []
    for r in rows:
        if r["status"] != "ok":
            failed.append("%s/%s: %s" % (r["scene"], r["planner"], r["reason"]))
            continue
        jobs.setdefault((r["run"], r["job"]), []).append(r)
    cells = collections.OrderedDict()
    for job_rows in jobs.values():
        r0 = job_rows[0]
        key = (r0["family"], int(r0["drones"]), r0["planner"])
        c = cells.setdefault(key, {"n": 0, "certified": 0, "safe": 0, "both": 0, "makespan": [], "ratio": [],
                                   "total_delay": [], "delayed": [], "plan_s": []})
        c["n"] += 1
        certified = all(r["certified"] == "1" for r in job_rows)
        flown = [r for r in job_rows if r["flights"] not in ("", "0")]
        safe = bool(flown) and all(r["formation_pass"] not in ("", "0") for r in flown)
        c["certified"] += certified
        c["safe"] += safe
        c["both"] += certified and safe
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
    if a.figure:
        draw(cells, failed_cells(rows), a.figure)
    return 0


def failed_cells(rows):
    """(family, drones, planner) of every failed job."""
    return {(r["family"], int(r["drones"]), r["planner"]) for r in rows if r["status"] != "ok"}


def draw(cells, failed, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    families = sorted({k[0] for k in cells} | {k[0] for k in failed})
    planners = sorted({k[2] for k in cells} | {k[2] for k in failed})
    sizes = sorted({k[1] for k in cells} | {k[1] for k in failed})
    fig, axes = plt.subplots(2, len(families), figsize=(4.2 * len(families), 7), squeeze=False)
    for col, family in enumerate(families):
        top, bottom = axes[0][col], axes[1][col]
        for k, planner in enumerate(planners):
            xs, ys, lost = [], [], []
            for n in sizes:
                c = cells.get((family, n, planner))
                if c:
                    xs.append(n), ys.append(100.0 * c["both"] / c["n"])
                elif (family, n, planner) in failed:
                    lost.append(n)
            marker = "os^vD"[k % 5]  # Planners at the same rate stay told apart.
            line, = top.plot(xs, ys, marker + "-", label=planner, markersize=8 - 2 * (k % 3),
                             linewidth=2.5 - k % 2)
            if lost:
                top.plot(lost, [-5] * len(lost), "x", color=line.get_color(), markersize=9,
                         label="%s: every job failed (timeout)" % planner)
            ratio = [(n, median(cells[(family, n, planner)]["ratio"])) for n in sizes
                     if (family, n, planner) in cells and cells[(family, n, planner)]["ratio"]]
            if ratio:
                bottom.plot([n for n, _ in ratio], [r for _, r in ratio], marker + "-",
                            color=line.get_color(), label=planner)
        for ax in (top, bottom):
            ax.set_xscale("log")
            ax.set_xticks(sizes)
            ax.set_xticklabels([str(n) for n in sizes])
            ax.set_xlabel("drones")
            ax.grid(True, alpha=0.3)
        top.set_ylim(-10, 105)
        top.set_title(family)
        top.set_ylabel("formations certified and flown safe (%)")
        bottom.set_ylabel("makespan / undelayed (median)")
        bottom.axhline(1.0, color="grey", linewidth=0.8)
    handles = {}
    for ax in axes[0]:
        for h, label in zip(*ax.get_legend_handles_labels()):
            handles.setdefault(label, h)
    fig.legend(list(handles.values()), list(handles.keys()), loc="lower center",
               ncol=len(handles), fontsize=9)
    fig.suptitle("Separation in space against separation in time (still air)")
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    fig.savefig(path, dpi=110)
    print("wrote %s" % path)


if __name__ == "__main__":
    sys.exit(main())
