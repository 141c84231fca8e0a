#!/usr/bin/env bash
# The dependency guard: fails when a command the build, the tests or the scripts run, or a file
# CMake found, comes from a Debian package that scripts/deps.sh's list neither names nor pulls
# in, so a package installed by hand on one machine cannot hide a gap in scripts/deps.sh.
#
#   scripts/check_deps.sh [--packages FILE] [--build DIR]
#
# --packages  a package list to check against, one a line, '#' comments (default: the list of
#             scripts/deps.sh, `scripts/deps.sh --list`)
# --build     a configured build directory: every absolute path in its CMakeCache.txt (the
#             libraries, headers, package configs and programs CMake found, CMake's own toolchain
#             entries aside) must come from an allowed package
#
# Allowed: the listed packages, what they bring (Pre-Depends, Depends and Recommends, which
# Debian's apt installs by default, recursively, the first of each set of alternatives), and Debian's Essential
# and Priority: required packages (on every Debian system). A listed package that is not
# installed fails too (run scripts/deps.sh). Exit 0 when all is allowed, 1 with the missing
# packages named, 2 on bad usage.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
list=""
build=""
while [ $# -gt 0 ]; do
  case "$1" in
    --packages) list="$2"; shift 2 ;;
    --build) build="$2"; shift 2 ;;
    -h|--help) sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "check_deps: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
if [ -z "$list" ]; then
  label="scripts/deps.sh"
  list_text=$("$root/scripts/deps.sh" --list)
else
  [ -f "$list" ] || { echo "check_deps: $list: no such file" >&2; exit 2; }
  label=$(basename "$list")
  list_text=$(cat "$list")
fi
if [ -n "$build" ] && [ ! -f "$build/CMakeCache.txt" ]; then
  echo "check_deps: $build/CMakeCache.txt: no such file (configure the build first)" >&2; exit 2
fi

# 1 - The commands run by the build, the tests and the scripts. Declared here, plus every
#     `command -v NAME` in the scripts, tests and sources and every program a test runs first in
#     a shell line (run_shell("NAME ...")), so a new one is checked without being declared.
declared=(cmake ctest c++ g++ make pkg-config mpirun ffmpeg ffprobe gnuplot help2man
          mujoco-compile clang++ /usr/bin/python3)
mapfile -t found < <(
  { grep -rhoE 'command -v [a-z][A-Za-z0-9_.+-]*' "$root/scripts" "$root/tests" "$root/src" "$root/.ci" \
      2>/dev/null | awk '{print $3}'
    grep -rhoE 'run_shell\("[A-Za-z0-9_.+-]+ ' "$root/tests" 2>/dev/null | sed -E 's/run_shell\("//; s/ $//'
  } | grep -vxE 'cd|command|echo|test|true|false|ASAN_OPTIONS.*' | sort -u)
commands=($(printf '%s\n' "${declared[@]}" "${found[@]}" | sort -u))

# 2 - The paths to attribute to a package: each command's path, and the build's CMake finds.
problems=()
paths=()
origin=()
for c in "${commands[@]}"; do
  p=$(command -v "$c" 2>/dev/null || true)
  if [ -z "$p" ]; then
    problems+=("command '$c' is not installed (no package on the list provides it)")
    continue
  fi
  paths+=("$p"); origin+=("command '$c'")
done
if [ -n "$build" ]; then
  while IFS='=' read -r key value; do
    [ -e "$value" ] || continue
    paths+=("$value"); origin+=("CMake's ${key%%:*}")
  done < <(grep -E '^[A-Za-z_0-9]+:(PATH|FILEPATH)=/' "$build/CMakeCache.txt" | grep -v '^CMAKE_')
fi

# 3 - The allowed packages: the list, its dependency closure, and Debian's required set.
mapfile -t listed < <(sed -e 's/#.*//' -e 's/[[:space:]]//g' -e '/^$/d' <<<"$list_text")
allowed=$(dpkg-query -W -f='${Package}\t${db:Status-Status}\t${Essential}\t${Priority}\t${Provides}\t${Pre-Depends}, ${Depends}, ${Recommends}\n' |
  awk -F'\t' -v listed="${listed[*]}" '
    function bare(s) { sub(/\(.*/, "", s); sub(/:.*/, "", s); gsub(/[ \t]/, "", s); return s }
    $2 == "installed" {
      installed[$1] = 1; deps[$1] = $6
      if ($3 == "yes" || $4 == "required") seed[$1] = 1
      n = split($5, pv, ","); for (i = 1; i <= n; i++) { v = bare(pv[i]); if (v != "" && !(v in provider)) provider[v] = $1 }
    }
    END {
      n = split(listed, l, " ")
      for (i = 1; i <= n; i++) {
        if (!(l[i] in installed)) { print "!" l[i]; continue }
        seed[l[i]] = 1
      }
      # Breadth-first over Pre-Depends, Depends and Recommends, the first alternative of each.
      head = 0; tail = 0
      for (p in seed) { queue[tail++] = p; ok[p] = 1 }
      while (head < tail) {
        p = queue[head++]
        m = split(deps[p], d, ",")
        for (j = 1; j <= m; j++) {
          split(d[j], alt, "|"); q = bare(alt[1])
          if (q == "") continue
          if (!(q in installed) && (q in provider)) q = provider[q]
          if (!(q in ok) && (q in installed)) { ok[q] = 1; queue[tail++] = q }
        }
      }
      for (p in ok) print p
    }')
for p in $(grep '^!' <<<"$allowed" | cut -c2-); do
  problems+=("package '$p' is listed but not installed (run scripts/deps.sh)")
done
declare -A is_allowed=()
for p in $(grep -v '^!' <<<"$allowed"); do is_allowed[$p]=1; done

# 4 - Each path's package, from dpkg's file lists in one pass: the path itself, else each link
#     along its way to the file (alternatives such as /usr/bin/mpirun belong to no package).
chain_links() {
  local p="$1"
  echo "$p"
  while [ -L "$p" ]; do
    local next; next=$(readlink "$p")
    case "$next" in /*) p="$next" ;; *) p="$(dirname "$p")/$next" ;; esac
    echo "$p"
  done
  readlink -f "$1"
}
# Each link, and its other name under Debian's merged /usr (dpkg lists /bin/bash, PATH finds
# /usr/bin/bash).
chain() {
  local c
  for c in $(chain_links "$1"); do
    echo "$c"
    case "$c" in
      /usr/bin/*|/usr/sbin/*|/usr/lib/*|/usr/lib64/*) echo "${c#/usr}" ;;
      /bin/*|/sbin/*|/lib/*|/lib64/*) echo "/usr$c" ;;
    esac
  done
}
candidates=$(mktemp); trap 'rm -f "$candidates"' EXIT
for p in "${paths[@]}"; do chain "$p"; done | sort -u >"$candidates"
declare -A owners_of=()
while read -r line; do
  file=${line%%.list:*}; path=${line#*.list:}
  pkg=$(basename "$file"); pkg=${pkg%%:*}
  owners_of[$path]="${owners_of[$path]:-} $pkg"
done < <(grep -xHFf "$candidates" /var/lib/dpkg/info/*.list 2>/dev/null || true)
owner_of() {
  local c
  for c in $(chain "$1"); do
    if [ -n "${owners_of[$c]:-}" ]; then echo "${owners_of[$c]}"; return; fi
  done
}
missing=()
for i in "${!paths[@]}"; do
  owners=$(owner_of "${paths[$i]}")
  if [ -z "$owners" ]; then
    problems+=("${origin[$i]} is ${paths[$i]}, which no Debian package installed")
    continue
  fi
  good=""
  for o in $owners; do
    [ -n "${is_allowed[$o]:-}" ] && good=1
  done
  if [ -z "$good" ]; then
    first=$(echo $owners | cut -d' ' -f1)
    problems+=("${origin[$i]} is ${paths[$i]}, from package '$first', which $label neither lists nor pulls in")
    missing+=("$first")
  fi
done

if [ ${#problems[@]} -gt 0 ]; then
  printf 'check_deps: %s\n' "${problems[@]}" >&2
  if [ ${#missing[@]} -gt 0 ]; then
    echo "check_deps: missing from $label: $(printf '%s\n' "${missing[@]}" | sort -u | tr '\n' ' ')" >&2
  fi
  exit 1
fi
echo "check_deps: ${#commands[@]} commands and $(( ${#paths[@]} - ${#commands[@]} )) CMake finds, all from packages $label lists or pulls in"
