#!/usr/bin/env bash
# Rebuilds summary.md (and the figures) of a kept campaign run from its results.csv.gz, with the
# current build, without running a job: the run's jobs.log is written back from the rows (one
# block per job, as the campaign appends them), and the campaign, started on it, finds every job
# done and writes its outputs (docs/campaigns.md). results.csv must come out unchanged.
#   scripts/campaign_rebuild_summary.sh RUN_DIR CAMPAIGN.toml
# RUN_DIR holds campaign.toml, manifest.json and results.csv.gz (campaigns/runs/headline);
# CAMPAIGN.toml is the campaign file it was run from, as named in the manifest's campaign_file
# (run from the directory that name is relative to), for the summary's last line.
set -euo pipefail
run="$(cd "$1" && pwd)"
campaign="$2"
bin="$(cd "$(dirname "$0")/.." && pwd)/${SWARMSIM_BUILD_DIR:-build}/src/swarmsim"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
cp "$run/campaign.toml" "$run/manifest.json" "$out/"
zcat "$run/results.csv.gz" > "$out/rows.csv"
python3 - "$out" <<'PY'
import csv, sys
out = sys.argv[1]
lines = open(f"{out}/rows.csv", newline="").read().split("\n")[1:]
log, job = [], None
for line in filter(None, lines):
    f = next(csv.reader([line]))
    if f[0] != job:
        if job is not None:
            log.append(f"#done {job}")
        job = f[0]
        log.append(f"#job {job} {f[1]}/{f[6]}/{f[8]}")  # scene/planner/seed
    log.append(line)
log.append(f"#done {job}")
open(f"{out}/jobs.log", "w", newline="").write("\n".join(log) + "\n")
PY
"$bin" campaign "$campaign" --threads 1 --out "$out" > /dev/null
cmp "$out/results.csv" "$out/rows.csv" || { echo "results.csv changed: not copied" >&2; exit 1; }
cp "$out/summary.md" "$out/campaign.dat" "$out/campaign.gp" "$run/"
echo "rebuilt $run/summary.md"
