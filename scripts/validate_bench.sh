#!/usr/bin/env bash
# Throughput of `swarmsim validate` (docs/disturbance.md, "Measured"): cmaes-shortcut's
# plan of the paper scene (5 drones, about 1100 s a flight) flown TRIALS times (default 100) under
# moderate Dryden turbulence on 2 threads, and 20 times on 1 thread for the thread scaling. Prints
# wall time, flights per second and drone-seconds per second. Uses build/ (scripts/test.sh
# builds it).
set -euo pipefail
cd "$(dirname "$0")/.."
build="${SWARMSIM_BUILD_DIR:-build}"
bin="$build/src/swarmsim"
trials="${1:-100}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
"$bin" plan scenes/paper.toml --algo cmaes-shortcut --out "$out/plan" > /dev/null
report() {  # report DIR
  /usr/bin/python3 - "$1/validation.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
f = j["formation"]
print(f"  {j['trials_finished']} trials on {j['threads']} thread(s): {j['wall_seconds']:.1f} s, "
      f"{j['flights_per_second']:.3f} flights/s, {j['drone_seconds_per_second']:.0f} drone-s/s; "
      f"pass {f['p_pass']['count']}/{f['p_pass']['of']}")
PY
}
for spec in "$trials 2" "20 1"; do
  set -- $spec
  "$bin" validate scenes/paper.toml --paths "$out/plan/paths.json" --turbulence moderate \
    --trials "$1" --threads "$2" --seed 1 --out "$out/v$2" > /dev/null 2>&1
  report "$out/v$2"
done
