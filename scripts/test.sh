#!/usr/bin/env bash
# Installs what is missing, builds everything and runs the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release | { grep "^-- swarmsim:" || true; }
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)"

# The installed tool and the CMake package: install into a temporary prefix, build the example
# consumer (examples/embed) against it and run it on the installed paper scene (exit 0: every
# path certified), then run the installed command from another directory.
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install build --prefix "$prefix" >/dev/null
test -s "$prefix/share/man/man1/swarmsim.1"
cmake -S examples/embed -B "$prefix/embed-build" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$prefix/embed-build" -j"$(nproc)" >/dev/null
"$prefix/embed-build/embed" "$prefix/share/swarmsim/scenes/paper.toml"
(cd /tmp && "$prefix/bin/swarmsim" plan "$prefix/share/swarmsim/scenes/paper.toml" \
   --out "$prefix/plan" >/dev/null)
test -s "$prefix/plan/paths.json"
"$prefix/bin/swarmsim" --version
echo "swarmsim: install, package and example consumer: ok"
