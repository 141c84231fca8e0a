#!/usr/bin/python3
"""Re-fly the certified drones of past headline campaigns that tilted beyond a threshold.

For every certified drone whose max_tilt_deg exceeded --threshold (default 55) in any of the
campaign runs read (default: campaigns/runs/headline-tracker-before and campaigns/runs/headline-mixer-trial),
this script, with the binary given by --swarmsim:

  1. regenerates the job's scene with `swarmsim scene generate`, using the command the run's
     manifest.json records as the scene's origin (family, drones, obstacles, seed, --space), and
     checks its bytes against the manifest's hash (FNV-1a 64, either basis, docs/formats.md);
  2. applies the campaign planner's keys (campaign.toml [[planner]], e.g. ompl_iterations, or
     cost = "segment" and population = 50 for pagmo-cmaes-segment) to the scene's [planner]
     table, as the campaign does over each scene's own, and plans it with
     `swarmsim plan SCENE --algo ALGORITHM --seed SEED --out ...`; the planned length of every
     listed drone is checked against the campaign's planned_length column;
  3. writes a scene holding that one drone (its [[drone]] block; obstacles, space and every
     other table kept) and a paths.json holding its path alone, and flies it
     (`swarmsim fly SCENE --paths P --out D`), in still air as the campaign did;
  4. reads summary.json: the drone's max tilt, verdict and reasons.

--mode formation flies the job's whole plan instead (all drones, once per job) and reads the
listed drones' figures from it; --mode both does both and reports both (the `new` columns are
the alone flight's). A drone flown alone is drone 1 of its scene: its reasons are given with
the campaign's number put back ("drone 1" -> "drone K").

Outputs in --out DIR: refly.csv (one row per drone), refly.md (a table), and per job a work
folder jobs/JOB-SCENE-PLANNER-SEED/ (scene.toml, plan/, alone-dK/, formation/). Resumable:
a flight whose summary.json (or, after a stopped flight, exit.txt) is already in DIR is not
flown again, and a plan whose paths.json exists is not planned again; delete a folder to redo it.

Run it at low priority, one flight at a time (it never runs two):
  nice -n 10 /usr/bin/python3 scripts/refly_tilted.py --swarmsim build/src/swarmsim --out /work/refly/before
"""
import argparse
import csv
import gzip
import json
import math
import os
import re
import subprocess
import sys
import tomllib

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_RUNS = [os.path.join(REPO, "campaigns", "runs", "headline-tracker-before"),
                os.path.join(REPO, "campaigns", "runs", "headline-mixer-trial")]


def fnv1a64(data, basis):
    h = basis
    for b in data:
        h = ((h ^ b) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return "%016x" % h


HASH_BASES = (14695981039346656037, 1469598103934665603)  # standard, and the old short one


def read_rows(run_dir):
    with gzip.open(os.path.join(run_dir, "results.csv.gz"), "rt", newline="") as f:
        return list(csv.DictReader(f))


def tilt(r):
    try:
        return float(r["max_tilt_deg"])
    except (KeyError, ValueError):
        return None


def select(runs, threshold):
    """The certified drones above threshold in any run; per drone its row in every run."""
    tables = {}
    for run in runs:
        tables[run] = {(int(r["job"]), r["drone"]): r for r in read_rows(run)}
    keys = set()
    for run, t in tables.items():
        for k, r in t.items():
            v = tilt(r)
            if r["certified"] == "1" and v is not None and v > threshold:
                keys.add(k)
    return sorted(keys, key=lambda k: (k[0], int(k[1]))), tables


def run(cmd, log_path):
    """Run one command (inheriting our niceness), its output to log_path; returns the exit code."""
    with open(log_path, "w") as log:
        log.write("$ " + " ".join(cmd) + "\n")
        log.flush()
        return subprocess.call(cmd, stdout=log, stderr=subprocess.STDOUT)


def toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    raise ValueError("cannot write %r as TOML" % (v,))


def sections(text):
    """The scene text cut at its table headers: [(header or None, [lines])]."""
    out = [(None, [])]
    for line in text.splitlines(keepends=True):
        m = re.match(r"\s*(\[\[?[A-Za-z_.]+\]\]?)", line)
        if m:
            out.append((m.group(1), [line]))
        else:
            out[-1][1].append(line)
    return out


def with_planner_keys(text, keys):
    """The scene text with `keys` set in its [planner] table (replacing any it has)."""
    if not keys:
        return text
    secs = sections(text)
    new = ["%s = %s  # campaign planner key\n" % (k, toml_value(v)) for k, v in keys.items()]
    for i, (h, lines) in enumerate(secs):
        if h == "[planner]":
            kept = [l for l in lines[1:]
                    if not any(re.match(r"\s*%s\s*=" % re.escape(k), l) for k in keys)]
            secs[i] = (h, [lines[0]] + new + kept)
            break
    else:
        secs.append(("[planner]", ["\n[planner]\n"] + new))
    return "".join("".join(lines) for _, lines in secs)


def one_drone(text, k):
    """The scene text with only its k-th [[drone]] block (1-based); everything else kept."""
    out, n = [], 0
    for h, lines in sections(text):
        if h == "[[drone]]":
            n += 1
            if n != k:
                continue
        out.append("".join(lines))
    if n < k:
        raise ValueError("scene has %d drones, asked for drone %d" % (n, k))
    return "".join(out)


def campaign_planners(run_dir):
    with open(os.path.join(run_dir, "campaign.toml"), "rb") as f:
        c = tomllib.load(f)
    out = {}
    for p in c.get("planner", []):
        label = p.get("label", p["name"])
        out[label] = (p["name"], {k: v for k, v in p.items() if k not in ("name", "label")})
    return out


def scene_origins(run_dir):
    with open(os.path.join(run_dir, "manifest.json")) as f:
        m = json.load(f)
    return {s["id"]: s for s in m["scenes"]}


def polyline_length(wps):
    return sum(math.dist(a, b) for a, b in zip(wps, wps[1:]))


def renumber(reason, k):
    return re.sub(r"\bdrone 1\b", "drone %d" % k, re.sub(r"drone\[1\]", "drone[%d]" % k, reason))


def fly(binary, scene, paths, out_dir):
    """Fly once unless out_dir already holds its result; returns (exit code, summary or None)."""
    summary_path = os.path.join(out_dir, "summary.json")
    exit_path = os.path.join(out_dir, "exit.txt")
    if os.path.exists(exit_path):
        code = int(open(exit_path).read().split()[0])
    else:
        os.makedirs(out_dir, exist_ok=True)
        code = run([binary, "fly", scene, "--paths", paths, "--out", out_dir],
                   os.path.join(out_dir, "fly.log"))
        with open(exit_path, "w") as f:
            f.write("%d\n" % code)
    summary = json.load(open(summary_path)) if os.path.exists(summary_path) else None
    return code, summary


def drone_figures(code, summary, k, renumber_from=None):
    """max tilt, verdict, reasons, ended of drone k of a flight (k as numbered in that scene)."""
    if summary is None:
        return {"tilt": None, "verdict": "exit %d" % code, "reasons": "no summary.json",
                "ended": "", "exit": code}
    d = summary["drones"][k - 1]
    reasons = [r for r in summary.get("reasons", [])
               if re.search(r"\bdrone %d\b" % k, r) or re.search(r"drone\[%d\]" % k, r)]
    if renumber_from is not None:
        reasons = [renumber(r, renumber_from) for r in reasons]
    # This drone's verdict: fail when a reason names it (alone, the flight's verdict).
    verdict = ("fail" if reasons else "pass") if code == 0 else "exit %d" % code
    if summary.get("error"):
        reasons.append("error: " + summary["error"])
    return {"tilt": d["max_tilt_deg"]["value"], "verdict": verdict,
            "reasons": "; ".join(reasons), "ended": summary.get("ended") or "", "exit": code}


def fmt(v, nd=1):
    return "" if v is None else ("%.*f" % (nd, v))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--swarmsim", required=True, help="the swarmsim binary to fly with")
    ap.add_argument("--out", required=True, help="output directory (resumable)")
    ap.add_argument("--threshold", type=float, default=55.0, help="degrees (default 55)")
    ap.add_argument("--limit", type=int, default=0, help="only the first N drones listed")
    ap.add_argument("--runs", nargs="+", default=DEFAULT_RUNS,
                    help="campaign run folders (results.csv.gz, campaign.toml, manifest.json); "
                         "the first is the reference for the plan checks and 'old' figures")
    ap.add_argument("--mode", choices=["alone", "formation", "both"], default="alone",
                    help="fly each drone alone (default), the job's whole formation, or both")
    ap.add_argument("--only", nargs="*", default=[], help="JOB:DRONE pairs to restrict to")
    a = ap.parse_args()

    binary = os.path.abspath(a.swarmsim)
    out = os.path.abspath(a.out)
    os.makedirs(out, exist_ok=True)
    runs = [os.path.abspath(r) for r in a.runs]
    names = [os.path.basename(r.rstrip("/")) for r in runs]
    keys, tables = select(runs, a.threshold)
    if a.only:
        want = {(int(s.split(":")[0]), s.split(":")[1]) for s in a.only}
        keys = [k for k in keys if k in want]
    if a.limit:
        keys = keys[:a.limit]
    ref = tables[runs[0]]
    planners = campaign_planners(runs[0])
    origins = scene_origins(runs[0])
    with open(os.path.join(out, "selection.txt"), "w") as f:
        for run_dir, name in zip(runs, names):
            n = sum(1 for k in keys if (tilt(tables[run_dir][k]) or 0) > a.threshold)
            f.write("%s: %d certified drones above %g deg\n" % (name, n, a.threshold))
        f.write("listed (either run): %d\n" % len(keys))
    print("refly_tilted: %d certified drones above %g deg in %s; binary %s; mode %s"
          % (len(keys), a.threshold, " or ".join(names), binary, a.mode), flush=True)

    by_job = {}
    for k in keys:
        by_job.setdefault(k[0], []).append(k)
    results = []
    for job, ks in by_job.items():
        r0 = ref[ks[0]]
        algo, pkeys = planners[r0["planner"]]
        wd = os.path.join(out, "jobs", "%d-%s-%s-%s" % (job, r0["scene"], r0["planner"], r0["seed"]))
        os.makedirs(wd, exist_ok=True)
        # 1 - The scene, as the campaign generated it.
        gen = os.path.join(wd, "generated.toml")
        origin = origins[r0["scene"]]
        if not os.path.exists(gen):
            cmd = origin["origin"].split()
            assert cmd[:3] == ["swarmsim", "scene", "generate"], origin["origin"]
            code = run([binary] + cmd[1:] + ["--out", gen], os.path.join(wd, "generate.log"))
            if code != 0:
                sys.exit("scene generate failed for job %d (see %s/generate.log)" % (job, wd))
        text = open(gen, "rb").read()
        scene_ok = origin["hash"] in [fnv1a64(text, b) for b in HASH_BASES]
        scene_path = os.path.join(wd, "scene.toml")
        with open(scene_path, "w") as f:
            f.write(with_planner_keys(text.decode(), pkeys))
        # 2 - The plan, with the job's planner, its keys and seed.
        plan_dir = os.path.join(wd, "plan")
        paths_path = os.path.join(plan_dir, "paths.json")
        if not os.path.exists(paths_path):
            os.makedirs(plan_dir, exist_ok=True)
            code = run([binary, "plan", scene_path, "--algo", algo, "--seed", r0["seed"],
                        "--out", plan_dir], os.path.join(wd, "plan.log"))
            if code != 0 or not os.path.exists(paths_path):
                sys.exit("plan failed for job %d (exit %d, see %s/plan.log)" % (job, code, wd))
        paths = json.load(open(paths_path))
        formation = None
        if a.mode in ("formation", "both"):
            formation = fly(binary, scene_path, paths_path, os.path.join(wd, "formation"))
        for k in ks:
            r = ref[k]
            d = int(k[1])
            entry = paths["drones"][d - 1]
            plan_len = polyline_length(entry["waypoints"])
            plan_ok = (abs(plan_len - float(r["planned_length"])) < 1e-2
                       and entry["certified"] == (r["certified"] == "1"))
            row = {"job": job, "scene": r["scene"], "planner": r["planner"], "seed": r["seed"],
                   "drone": d, "scene_identical": int(scene_ok), "plan_identical": int(plan_ok)}
            for run_dir, name in zip(runs, names):
                row["tilt_" + name] = tilt(tables[run_dir][k])
                row["failures_" + name] = tables[run_dir][k]["failures"]
            if a.mode in ("alone", "both"):
                ad = os.path.join(wd, "alone-d%d" % d)
                os.makedirs(ad, exist_ok=True)
                s1 = os.path.join(ad, "scene.toml")
                p1 = os.path.join(ad, "paths.json")
                with open(s1, "w") as f:
                    f.write(one_drone(open(scene_path).read(), d))
                p = dict(paths)
                e = dict(entry)
                e["drone"] = 1
                p["drones"] = [e]
                p["certified_drones"] = int(bool(e["certified"]))
                with open(p1, "w") as f:
                    json.dump(p, f, indent=1)
                code, summ = fly(binary, s1, p1, os.path.join(ad, "flight"))
                fa = drone_figures(code, summ, 1, renumber_from=d)
                row.update({"new_max_tilt": fa["tilt"], "verdict": fa["verdict"],
                            "reasons": fa["reasons"], "ended": fa["ended"], "exit": fa["exit"]})
            if formation is not None:
                ff = drone_figures(formation[0], formation[1], d)
                if a.mode == "formation":
                    row.update({"new_max_tilt": ff["tilt"], "verdict": ff["verdict"],
                                "reasons": ff["reasons"], "ended": ff["ended"], "exit": ff["exit"]})
                else:
                    row.update({"formation_max_tilt": ff["tilt"], "formation_verdict": ff["verdict"],
                                "formation_reasons": ff["reasons"]})
            results.append(row)
            print("  job %d %s %s seed %s drone %d: old %s, new %s deg, %s%s" % (
                job, r["scene"], r["planner"], r["seed"], d,
                " / ".join(fmt(row["tilt_" + n]) for n in names), fmt(row["new_max_tilt"]),
                row["verdict"], (" (" + row["reasons"] + ")") if row["reasons"] else ""), flush=True)

    # Outputs.
    cols = ["job", "scene", "planner", "seed", "drone"]
    cols += ["tilt_" + n for n in names]
    cols += ["new_max_tilt", "verdict", "reasons", "ended", "exit"]
    if a.mode == "both":
        cols += ["formation_max_tilt", "formation_verdict", "formation_reasons"]
    cols += ["failures_" + n for n in names] + ["scene_identical", "plan_identical"]
    with open(os.path.join(out, "refly.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols, extrasaction="ignore")
        w.writeheader()
        for row in results:
            w.writerow({c: (("%.4f" % row[c]) if isinstance(row.get(c), float) else row.get(c, ""))
                        for c in cols})
    new = [r["new_max_tilt"] for r in results if r["new_max_tilt"] is not None]
    above = sum(1 for v in new if v > a.threshold)
    above70 = sum(1 for v in new if v > 70)
    fails = sum(1 for r in results if r["verdict"] != "pass")
    line = ("refly_tilted: %d drones re-flown (%s) with %s: %d above %g deg, %d above 70 deg, "
            "%d not passing; max %s deg" % (len(results), a.mode, binary, above, a.threshold,
                                          above70, fails, fmt(max(new) if new else None)))
    with open(os.path.join(out, "refly.md"), "w") as f:
        f.write("# Re-flown certified drones that tilted beyond %g degrees\n\n" % a.threshold)
        f.write("Binary: `%s`; mode: %s (`scripts/refly_tilted.py`). Old tilts from %s.\n\n"
                % (binary, a.mode, ", ".join("`%s`" % n for n in names)))
        hdr = ["job", "scene", "planner", "seed", "drone"] + ["old (%s)" % n for n in names]
        hdr += ["new", "verdict", "reasons"]
        if a.mode == "both":
            hdr += ["formation"]
        f.write("| " + " | ".join(hdr) + " |\n|" + "---|" * len(hdr) + "\n")
        for r in results:
            cells = [str(r["job"]), r["scene"], r["planner"], r["seed"], str(r["drone"])]
            cells += [fmt(r["tilt_" + n]) for n in names]
            cells += [fmt(r["new_max_tilt"]), r["verdict"], r["reasons"] or "-"]
            if a.mode == "both":
                cells += [fmt(r.get("formation_max_tilt"))]
            f.write("| " + " | ".join(cells) + " |\n")
        f.write("\n" + line + "\n")
        bad = [r for r in results if not (r["scene_identical"] and r["plan_identical"])]
        if bad:
            f.write("\nNOT reproduced (scene or plan differs from the campaign's): %s\n"
                    % ", ".join("%d:%d" % (r["job"], r["drone"]) for r in bad))
    print(line)


if __name__ == "__main__":
    main()
