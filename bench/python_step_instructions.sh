#!/usr/bin/env bash
# The Python stepping overhead in instructions, which a shared machine does not change
# (valgrind's callgrind counts them; the same binary and input give the same count): for N
# drones, the C++ flight loop (swarmsim.fly) and Sim.step(None) (the same flight handed to Python
# at every control step, the built-in tracker flying), each flown for two durations; the
# difference of the two counts over the difference of the steps is the cost of one step, set-up
# and imports cancelled.
#
#   bench/python_step_instructions.sh [N] [BUILD_DIR]      (default 100 drones, build/)
set -euo pipefail
n="${1:-100}"
build="${2:-build}"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cat >"$work/run.py" <<'PY'
import sys
import numpy as np
import swarmsim
mode, n, seconds = sys.argv[1], int(sys.argv[2]), float(sys.argv[3])
scene = swarmsim.Scene.generate("lanes", n, obstacles=0, seed=1)
plan = [np.array([s, g]) for s, g in zip(scene.starts, scene.goals)]
if mode == "cpp":
    steps = swarmsim.fly(scene, plan, max_time=seconds).steps
else:
    s = swarmsim.Sim(scene, plan, max_time=seconds, inplace_observation=(mode == "inplace"))
    s.reset(seed=1)
    done = False
    while not done:
        _, _, term, trunc, _ = s.step(None)
        done = term or trunc
    steps = s.flight.steps
print(steps)
PY
count() {  # mode seconds -> "instructions steps"
  local out="$work/cg.$1.$2"
  local steps
  steps=$(PYTHONPATH="$build/python" valgrind --tool=callgrind --callgrind-out-file="$out" \
            /usr/bin/python3 "$work/run.py" "$1" "$n" "$2" 2>/dev/null | tail -1)
  echo "$(callgrind_annotate "$out" 2>/dev/null | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}') $steps"
}
declare -A per_step
for mode in cpp sim inplace; do
  read -r i1 s1 < <(count "$mode" 1)
  read -r i2 s2 < <(count "$mode" 3)
  per_step[$mode]=$(( (i2 - i1) / (s2 - s1) ))
  echo "$mode: ${per_step[$mode]} instructions a control step ($s1 and $s2 steps)"
done
for mode in sim inplace; do
  awk -v a="${per_step[$mode]}" -v c="${per_step[cpp]}" -v m="$mode" -v n="$n" \
    'BEGIN { printf "%s at %d drones: %.1f %% over the C++ loop\n", m, n, 100 * (a / c - 1) }'
done
