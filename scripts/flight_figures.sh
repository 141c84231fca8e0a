#!/usr/bin/env bash
# The corner law and the corridor in pictures: flies one drone through turns of 45, 90 and 88
# degrees and an exact reversal, past an obstacle at the certificate's margin inside the
# 90-degree corner, in still air and in 10 m/s of crosswind, and plots (gnuplot) the top view
# with the 5 m corridor, a close-up of the corner, and the speed over time into
# docs/figures/flight-corners.png. Uses build/ (scripts/test.sh builds it).
set -euo pipefail
cd "$(dirname "$0")/.."
build="${SWARMSIM_BUILD_DIR:-build}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

write_scene() {  # write_scene FILE WIND
  cat > "$1" <<SCENE
name = "corners"
[space]
lower = [0, 0, 0]
upper = [600, 400, 120]
[[obstacle]]                 # inside the 90-degree corner at (300, 150): 10 m + 5.55 m from both legs
center = [300, 128.01, 50]
radius = 10
[[drone]]
start = [20, 50, 50]
goal = [500, 300, 50]
[planner]
waypoints = 6
alpha = 1.0
safety_distance = 20.0
population = 20
iterations = 10
beta = 2.0
gamma = 1.0
mu = 4.0
failure_threshold = 1.13
[disturbance]
wind = $2
SCENE
}
cat > "$out/paths.json" <<'PATHS'
{"drones": [{"waypoints": [[20, 50, 50], [200, 50, 50], [300, 150, 50], [400, 50, 50],
                           [330, 120, 50], [500, 300, 50]]}]}
PATHS
write_scene "$out/calm.toml" "[0, 0, 0]"
write_scene "$out/wind.toml" "[0, 10, 0]"
for case in calm wind; do
  "$build/src/swarmsim" fly "$out/$case.toml" --paths "$out/paths.json" --out "$out/$case" |
    grep -E "verdict|simulated" | sed "s/^/  $case: /"
done

# The planned polyline, and points every 0.25 m along it for the corridor band (5 m circles).
/usr/bin/python3 - "$out" <<'PY'
import json, math, sys
out = sys.argv[1]
w = json.load(open(out + "/paths.json"))["drones"][0]["waypoints"]
with open(out + "/planned.csv", "w") as f:
    for p in w:
        f.write("%g,%g\n" % (p[0], p[1]))
with open(out + "/band.csv", "w") as f:
    for a, b in zip(w, w[1:]):
        n = max(1, int(math.dist(a[:2], b[:2]) / 0.25))
        for k in range(n + 1):
            t = k / n
            f.write("%g,%g\n" % (a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])))
PY

gnuplot <<PLOT
set terminal pngcairo size 1500,560 font "Sans,10"
set output "docs/figures/flight-corners.png"
set datafile separator ","
set multiplot layout 1,3 title "One drone: turns of 45, 90 and 88 degrees, an exact reversal, an obstacle at the certificate's margin inside the 90-degree corner (default settings, corridor 5 m)"
set style fill solid 1.0 noborder
set key top left box opaque
set size ratio -1
set object 1 circle at 300,128.01 size 10 fc rgb "#909090" fs solid 0.8 noborder front
do for [panel = 1:2] {
  if (panel == 1) { set title "Top view (m)"; set xrange [0:540]; set yrange [0:330] }
  if (panel == 2) { set title "The 90-degree corner and the obstacle (m)"; set xrange [265:335]; set yrange [100:165] }
  plot "$out/band.csv" u 1:2:(5) w circles lc rgb "#cfe0ff" title "corridor, 5 m each side", \
       "$out/planned.csv" u 1:2 w lp lw 1.5 pt 7 ps 0.6 lc rgb "#1f4e9c" dt 2 title "planned", \
       "$out/calm/flight.csv" u 9:10 every ::1 w l lw 1 lc rgb "#e08000" title "reference (within 2.5 m)", \
       "$out/calm/flight.csv" u 3:4 every ::1 w l lw 2.5 lc rgb "#202020" title "flown, still air", \
       "$out/wind/flight.csv" u 3:4 every ::1 w l lw 1.5 lc rgb "#c00000" title "flown, 10 m/s wind along +y"
}
unset object 1
set title "Speed (m/s) over time (s): slowed for corners, stopped at the reversal"
set size noratio
set autoscale
set xlabel "t (s)"; set ylabel "speed (m/s)"
set key bottom right box opaque
plot "$out/calm/flight.csv" u 1:(sqrt(\$6**2+\$7**2+\$8**2)) every ::1 w l lw 2 lc rgb "#202020" title "flown, still air", \
     "$out/wind/flight.csv" u 1:(sqrt(\$6**2+\$7**2+\$8**2)) every ::1 w l lw 1.5 lc rgb "#c00000" title "flown, 10 m/s wind"
unset multiplot
PLOT
echo "wrote docs/figures/flight-corners.png"
