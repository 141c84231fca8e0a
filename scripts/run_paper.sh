#!/usr/bin/env bash
# The main job: installs what is missing, builds, plans the paper scene with the paper's iSCA and
# with the recommended planner, flies both in MuJoCo and records them side by side (left iSCA,
# right recommended, each pane labelled with its planner and verdict): renders/paper/isca/ and
# renders/paper/recommended/ (paths.json, scene.xml, flight.csv, summary.json each),
# renders/paper.mp4 (H.264, 1280x720, 30 fps, the longer flight in about 40 s) and
# renders/paper_poster.png. Extra arguments go to `swarmsim compare` (e.g. --timelapse 60).
# SWARMSIM_BUILD_DIR chooses the build directory (default build).
set -euo pipefail
cd "$(dirname "$0")/.."
build="${SWARMSIM_BUILD_DIR:-build}"
scripts/deps.sh
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j2
mkdir -p renders
start_ms=$(( $(date +%s%N) / 1000000 ))
status=0
"$build/src/swarmsim" compare scenes/paper.toml --algos isca,recommended --out renders/paper \
  --video renders/paper.mp4 --poster renders/paper_poster.png "$@" || status=$?
elapsed_ms=$(( $(date +%s%N) / 1000000 - start_ms ))
echo "run_paper: swarmsim compare took $(( elapsed_ms / 1000 )).$(( elapsed_ms % 1000 / 100 )) s of wall time (exit $status)"
exit $status
