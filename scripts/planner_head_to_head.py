#!/usr/bin/env python3
"""Head-to-head counts and per-drone length ratios of a campaign's results.csv files.

  scripts/planner_head_to_head.py A B results.csv [results.csv ...]

For every (scene, planning seed) that both planners A and B ran: is A at least as good as B on
all three of formation flown safe, formation certified and mean length ratio (and the reverse)?
Then, per planner, the per-drone length ratio p50 / p90 / max and the count above 1.5, and the
median plan time per swarm size; then a markdown table per family and size of both planners'
formations certified and flown safe, length ratios and median plan times. Reads only the columns it names; failed jobs are left out.
"""
import csv
import statistics
import sys
from collections import defaultdict


def quantile(xs, q):
    xs = sorted(xs)
    if not xs:
        return float("nan")
    k = q * (len(xs) - 1)
    lo = int(k)
    hi = min(lo + 1, len(xs) - 1)
    return xs[lo] + (xs[hi] - xs[lo]) * (k - lo)


def main():
    a, b = sys.argv[1], sys.argv[2]
    formations = {}  # (planner, scene, seed) -> [pass, certified, [length ratios], drones, plan s]
    ratios = defaultdict(list)
    for path in sys.argv[3:]:
        with open(path, newline="") as f:
            for row in csv.DictReader(f):
                if row["status"] != "ok" or row["drone"] == "":
                    continue
                key = (row["planner"], row["scene"], row["seed"])
                rec = formations.setdefault(key, [True, True, [], int(row["drones"]), float(row["plan_seconds"] or 0),
                                                  row["family"]])
                rec[0] &= row["drone_pass"] == "1"
                rec[1] &= row["certified"] == "1"
                rec[2].append(float(row["length_ratio"]))
                ratios[row["planner"]].append(float(row["length_ratio"]))
    pairs = [(s, seed) for (p, s, seed) in formations if p == a and (b, s, seed) in formations]
    a_ge = b_ge = 0
    for s, seed in pairs:
        fa, fb = formations[(a, s, seed)], formations[(b, s, seed)]
        la, lb = statistics.mean(fa[2]), statistics.mean(fb[2])
        a_ge += fa[0] >= fb[0] and fa[1] >= fb[1] and la <= lb
        b_ge += fb[0] >= fa[0] and fb[1] >= fa[1] and lb <= la
    print(f"{len(pairs)} (scene, seed) pairs: {a} at least as good as {b} on flown safe, certified "
          f"and length together in {a_ge}; {b} at least as good as {a} in {b_ge}")
    for p in (a, b):
        r = ratios[p]
        print(f"{p}: per-drone length ratio p50 {quantile(r, 0.5):.4f}, p90 {quantile(r, 0.9):.4f}, "
              f"max {max(r):.4f}, {sum(x > 1.5 for x in r)} of {len(r)} above 1.5")
        by_size = defaultdict(list)
        for (planner, _s, _seed), rec in formations.items():
            if planner == p:
                by_size[rec[3]].append(rec[4])
        print("  plan time per formation, median: " +
              "; ".join(f"n={n}: {statistics.median(t):.3f} s" for n, t in sorted(by_size.items())))


    # Per family and size: formations certified and flown safe, per-drone length ratio p50 / p90,
    # median plan time, for each of the two planners (a markdown table).
    print()
    print(f"| family | drones | {a}: certified / flown safe | {b}: certified / flown safe | "
          f"{a}: length p50 / p90 | {b}: length p50 / p90 | {a}: plan s | {b}: plan s |")
    print("|---|---:|---|---|---|---|---:|---:|")
    cells = sorted({(rec[5], rec[3]) for rec in formations.values()})
    for family, n in cells:
        parts = []
        stats = {}
        for p in (a, b):
            recs = [rec for (planner, _s, _seed), rec in formations.items()
                    if planner == p and rec[5] == family and rec[3] == n]
            lr = [x for rec in recs for x in rec[2]]
            stats[p] = (f"{sum(r[1] for r in recs)} / {sum(r[0] for r in recs)} of {len(recs)}",
                        f"{quantile(lr, 0.5):.4f} / {quantile(lr, 0.9):.4f}" if lr else "-",
                        f"{statistics.median(r[4] for r in recs):.3f}" if recs else "-")
        print(f"| {family} | {n} | {stats[a][0]} | {stats[b][0]} | {stats[a][1]} | {stats[b][1]} | "
              f"{stats[a][2]} | {stats[b][2]} |")


if __name__ == "__main__":
    main()
