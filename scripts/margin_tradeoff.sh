#!/usr/bin/env bash
# Clearance margin against flown safety and path length (docs/disturbance.md reports it): plans
# the paper scene with cmaes-shortcut, the recommended planner before tangent (the scene's own planner seed) for
# planner.clearance_margin = 0, 25, 50 and 100 m, records the certified count and the mean path
# length ratio (polyline length / straight start-goal distance, averaged over the drones), then
# flies each plan TRIALS times (default 40, disturbance seed 1, 2 threads) under light, moderate
# and severe Dryden turbulence. Prints a Markdown table (margin, length ratio, certified, pass
# rate with 95 % Wilson CI per level) on stdout, the contact rate, the formation clearance
# (p5, min) and the failure reason counts per level on stderr, and plots docs/figures/margin-tradeoff.png (gnuplot).
# Uses build/ (scripts/test.sh builds it); about 1.2 s a flight per thread.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${SWARMSIM_BUILD_DIR:-build}"
bin="$build/src/swarmsim"
trials="${TRIALS:-40}"
margins=(0 25 50 100)
levels=(light moderate severe)
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

for m in "${margins[@]}"; do
  scene="$out/paper-m$m.toml"
  sed "/^\[planner\]/a clearance_margin = $m" scenes/paper.toml > "$scene"
  grep -q "^clearance_margin = $m\$" "$scene"
  "$bin" plan "$scene" --algo cmaes-shortcut --out "$out/plan$m" > "$out/plan$m.log"
  certified="$(sed -n 's/.*certified (.*): \([0-9]* of [0-9]*\)$/\1/p' "$out/plan$m.log")"
  echo "margin $m m: certified $certified" >&2
  echo "$certified" > "$out/plan$m.certified"
  for level in "${levels[@]}"; do
    if ! "$bin" validate "$scene" --paths "$out/plan$m/paths.json" --trials "$trials" --seed 1 \
        --turbulence "$level" --threads 2 --out "$out/v$m-$level" > "$out/v$m-$level.log" 2>&1; then
      cat "$out/v$m-$level.log" >&2
      exit 1
    fi
    grep "formation passes" "$out/v$m-$level.log" | sed "s/^ */  $level: /" >&2
  done
done

# One row per margin: margin ratio certified, then per level p lo hi contact clearance_p5 clearance_min.
/usr/bin/python3 - "$out" "$trials" "${margins[*]}" "${levels[*]}" <<'PY'
import json, math, sys
out, trials, margins, levels = sys.argv[1], sys.argv[2], sys.argv[3].split(), sys.argv[4].split()
rows = []
for m in margins:
    drones = json.load(open(f"{out}/plan{m}/paths.json"))["drones"]
    ratios = []
    for d in drones:
        w = d["waypoints"]
        ratios.append(sum(math.dist(a, b) for a, b in zip(w, w[1:])) / math.dist(w[0], w[-1]))
    ratio = sum(ratios) / len(ratios)
    cert = open(f"{out}/plan{m}.certified").read().strip()
    per = []
    for lv in levels:
        f = json.load(open(f"{out}/v{m}-{lv}/validation.json"))["formation"]
        p = f["p_pass"]
        per.append(dict(p=p["value"], lo=p["ci95"][0], hi=p["ci95"][1], n=p["count"], of=p["of"],
                        contact=f["p_contact"]["value"], nc=f["p_contact"]["count"],
                        p5=f["min_clearance"]["p5"], mn=f["min_clearance"]["min"]))
    rows.append((m, ratio, cert, per))

with open(f"{out}/table.dat", "w") as fh:
    for m, ratio, cert, per in rows:
        fh.write(f"{m} {ratio:.6f} {cert.split()[0]}")
        for q in per:
            fh.write(f" {q['p']:.6f} {q['lo']:.6f} {q['hi']:.6f} {q['contact']:.6f} {q['p5']:.4f} {q['mn']:.4f}")
        fh.write("\n")

pct = lambda x: f"{100 * x:.1f}"
print(f"Recommended planner, paper scene, {trials} trials per level (disturbance seed 1); "
      "pass rate = formation passes the flight verdict, 95 % Wilson CI.\n")
print("| clearance margin (m) | length ratio | certified | " +
      " | ".join(f"pass, {lv}" for lv in levels) + " |")
print("|---:|---:|---:|" + "---:|" * len(levels))
for m, ratio, cert, per in rows:
    cells = [f"{q['n']}/{q['of']} = {pct(q['p'])} % ({pct(q['lo'])}-{pct(q['hi'])} %)" for q in per]
    print(f"| {m} | {ratio:.4f} | {cert} | " + " | ".join(cells) + " |")

err = sys.stderr
print("\n| clearance margin (m) | " + " | ".join(
    f"contact, {lv} | clearance p5 / min (m), {lv}" for lv in levels) + " |", file=err)
print("|---:|" + "---:|---:|" * len(levels), file=err)
for m, ratio, cert, per in rows:
    cells = [f"{q['nc']}/{q['of']} | {q['p5']:.2f} / {q['mn']:.2f}" for q in per]
    print(f"| {m} | " + " | ".join(cells) + " |", file=err)

# Failure reasons (trials.csv, one row per drone and trial): drone-flights with each code.
import collections, csv
print("\nfailure reasons (drone-flights of 5 x trials):", file=err)
for m in margins:
    for lv in levels:
        c = collections.Counter()
        for r in csv.DictReader(open(f"{out}/v{m}-{lv}/trials.csv")):
            c.update(x for x in r["reasons"].split(";") if x)
        print(f"  margin {m} m, {lv}: " + (", ".join(f"{k} {v}" for k, v in c.most_common()) or "none"), file=err)
PY

if gnuplot -e "set terminal pngcairo" < /dev/null 2> /dev/null; then
  term='pngcairo size 1200,700 font "Sans,11"'
else
  term='png size 1200,700'
fi
gnuplot <<PLOT
set terminal $term
set output "docs/figures/margin-tradeoff.png"
set multiplot title "Clearance margin against flown safety and path length: cmaes-shortcut, paper scene, $trials trials each (disturbance seed 1)" font ",13"
set lmargin at screen 0.08; set rmargin at screen 0.83
set xrange [-6:106]
set xtics (0, 25, 50, 100)
set grid xtics ytics lc rgb "#dddddd"
set tmargin at screen 0.87; set bmargin at screen 0.40
set format x ""
set ylabel "probability of a passing flight"
set yrange [-0.04:1.06]
set ytics 0, 0.2, 1
set key outside right top vertical box width 2 title "Dryden turbulence"
set title "Formation passes the flight verdict (points: rate; bars: 95 % Wilson CI)"
plot "$out/table.dat" u (\$1-1.8):4:5:6 w yerrorlines lw 2 pt 7 ps 1.2 lc rgb "#2a9d3f" title "light", \
     "$out/table.dat" u (\$1):10:11:12 w yerrorlines lw 2 pt 5 ps 1.2 lc rgb "#e08000" title "moderate", \
     "$out/table.dat" u (\$1+1.8):16:17:18 w yerrorlines lw 2 pt 9 ps 1.4 lc rgb "#c00000" title "severe"
set tmargin at screen 0.30; set bmargin at screen 0.09
set format x "%g"
set xlabel "clearance margin (m), asked beyond the 5 m corridor and the drone radius"
set ylabel "path length ratio"
set autoscale y
stats "$out/table.dat" u 2 nooutput
step = (STATS_max - STATS_min) / 3.0
if (step <= 0) { step = 0.001 } else { e = 10**floor(log10(step)); f = step / e; step = e * (f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10) }
set ytics step
set format y "%.3f"
set offsets 0, 0, graph 0.35, graph 0.2
unset key
set title "Mean over the 5 drones of path length / straight start-goal distance"
plot "$out/table.dat" u 1:2 w lp lw 2 pt 7 ps 1.2 lc rgb "#1f4e9c" notitle, \
     "" u 1:2:(sprintf("%.4f", \$2)) w labels offset 0,1.1 notitle
unset multiplot
PLOT
echo "wrote docs/figures/margin-tradeoff.png ($SECONDS s)" >&2
