#!/usr/bin/env bash
# The dependency guard (scripts/check_deps.sh) against lists with a package taken out, a package
# that does not exist, and a command installed by hand: each must fail, naming what is missing;
# the project's own list must pass. Usage: deps_guard_test.sh SOURCE_DIR BUILD_DIR
set -uo pipefail
src="$1"; build="$2"
guard="$src/scripts/check_deps.sh"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
list="$work/packages.txt"
"$src/scripts/deps.sh" --list >"$list"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# expect_failure NAME LIST EXPECTED [ENV...]: the guard exits 1 and its output holds EXPECTED.
expect_failure() {
  local name="$1" file="$2" expected="$3"; shift 3
  local out rc
  out=$(env "$@" "$guard" --packages "$file" --build "$build" 2>&1); rc=$?
  [ "$rc" -eq 1 ] || fail "$name: exit $rc, expected 1: $out"
  grep -qF -- "$expected" <<<"$out" || fail "$name: output lacks '$expected': $out"
  echo "$name: exit $rc"; echo "$out" | sed 's/^/  /'
}
# without PACKAGE...: a copy of the list with those packages taken out, named after the first.
without() {
  local out="$work/$1.txt" p; cp "$list" "$out"
  for p in "$@"; do grep -vE "^$p([[:space:]]|$)" "$out" >"$out.tmp"; mv "$out.tmp" "$out"; done
  echo "$out"
}

# 1 - The project's list passes, read from deps.sh itself and from its printed copy.
out=$("$guard" --build "$build" 2>&1) || fail "the project's list: $out"
echo "project list: $out"
out=$("$guard" --packages "$list" --build "$build" 2>&1) || fail "the project's list, printed: $out"
echo "project list: $out"

# 2 - Open MPI taken out, as the list once was: mpirun (an alternatives link to openmpi-bin's
#     orterun) and the MPI library CMake found. openmpi-bin alone is pulled in by libopenmpi-dev.
expect_failure "without Open MPI" "$(without libopenmpi-dev openmpi-bin)" "command 'mpirun' is /usr/bin/mpirun, from package 'openmpi-bin'"
expect_failure "without Open MPI (library)" "$work/libopenmpi-dev.txt" "from package 'libopenmpi-dev'"
# 3 - A library CMake found (OMPL's package config) and a command (ffmpeg, ffprobe).
expect_failure "without libompl-dev" "$(without libompl-dev)" "from package 'libompl-dev'"
expect_failure "without ffmpeg" "$(without ffmpeg)" "command 'ffprobe' is /usr/bin/ffprobe, from package 'ffmpeg'"
# 4 - A listed package that is not installed.
{ cat "$list"; echo "swarmsim-no-such-package"; } >"$work/extra.txt"
expect_failure "a package not installed" "$work/extra.txt" "package 'swarmsim-no-such-package' is listed but not installed"
# 5 - A command installed by hand, first on PATH (as /usr/local/bin or a home directory would be).
mkdir -p "$work/bin"; printf '#!/bin/sh\nexit 0\n' >"$work/bin/gnuplot"; chmod +x "$work/bin/gnuplot"
expect_failure "a hand-installed gnuplot" "$list" "command 'gnuplot' is $work/bin/gnuplot, which no Debian package installed" PATH="$work/bin:$PATH"
# 6 - Bad usage.
"$guard" --no-such-option >/dev/null 2>&1; rc=$?
[ "$rc" -eq 2 ] || fail "an unknown option: exit $rc, expected 2"

[ "$failures" -eq 0 ] && echo "deps guard: all cases as expected" || { echo "deps guard: $failures case(s) wrong"; exit 1; }
