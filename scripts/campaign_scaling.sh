#!/usr/bin/env bash
# Jobs per second of a campaign on 1 rank and on 2 MPI ranks, each of --threads 1, on this
# machine (docs/campaigns.md). Run it on an idle machine: the ratio is what it measures.
#   scripts/campaign_scaling.sh [CAMPAIGN.toml] [RANKS]
set -euo pipefail
cd "$(dirname "$0")/.."
campaign="${1:-campaigns/scaling.toml}"
ranks="${2:-2}"
bin="${SWARMSIM_BUILD_DIR:-build}/src/swarmsim"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
run() {  # run NAME COMMAND...: prints the campaign's summary line
  local name="$1"; shift
  local t0 t1
  t0=$(date +%s.%N)
  "$@" campaign "$campaign" --threads 1 --out "$out/$name" 2>/dev/null | grep "jobs done" | tee "$out/$name.line"
  t1=$(date +%s.%N)
  echo "  $name: $(/usr/bin/python3 -c "print(round($t1 - $t0, 1))") s of wall time for the whole command"
}
run one "$bin"
run mpi mpirun -n "$ranks" --oversubscribe "$bin"
/usr/bin/python3 - "$out" "$ranks" <<'PY'
import csv, sys, re, glob
out = sys.argv[1]
def rows(name):
    with open(f"{out}/{name}/results.csv") as f:
        return [r[:-2] for r in csv.reader(f)]
rate = {n: float(re.search(r"([0-9.]+) jobs/s", open(f"{out}/{n}.line").read()).group(1)) for n in ("one", "mpi")}
book = {n: re.search(r"\(([0-9.]+) % of job time\)", open(f"{out}/{n}.line").read()).group(1) for n in ("one", "mpi")}
print(f"1 rank: {rate['one']:.3f} jobs/s; {sys.argv[2]} ranks: {rate['mpi']:.3f} jobs/s; ratio {rate['mpi'] / rate['one']:.2f}")
print(f"bookkeeping: {book['one']} % (1 rank), {book['mpi']} % ({sys.argv[2]} ranks) of job time")
same = rows("one") == rows("mpi")
print("results identical (every column but timings):", same)
sys.exit(0 if same else 1)
PY
