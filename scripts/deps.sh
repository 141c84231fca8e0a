#!/usr/bin/env bash
# Installs the Debian packages swarmsim needs, only those missing. Run as root on Debian 12; on a
# fresh machine run `apt-get update` once first.
#
#   scripts/deps.sh          install what is missing
#   scripts/deps.sh --list   print the list (scripts/check_deps.sh, run by .ci/run, fails when a
#                            command or library the build, the tests or the scripts use comes
#                            from a package not on it, or pulled in by one on it)
set -euo pipefail

# One package a line; what follows '#' says who needs it.
read -r -d '' list <<'EOF_LIST' || true
# The build (required)
build-essential            # g++, make
cmake                      # cmake, ctest
pkg-config
libtomlplusplus-dev        # scene and campaign files
nlohmann-json3-dev         # paths.json, summary.json
libeigen3-dev              # the tracker and the flight
libnanoflann-dev           # the flight's nearest-drone search (k-d tree)
libmujoco-dev              # the physics
libqhull-dev               # listed by Debian's MuJoCo CMake config (find_package(mujoco) fails without)
libglvnd-dev               # OpenGL, EGL, GLX headers and libraries: MuJoCo's CMake config finds OpenGL
libglu1-mesa-dev           # GLU, which CMake's FindOpenGL (from MuJoCo's config) also finds

# Optional features, each on when found (CMake says which are off, and the package to install)
libpagmo-dev               # the pagmo peers (pagmo-pso, -abc, -sade, -de, -cmaes, cmaes-shortcut)
libompl-dev                # the OMPL peer (ompl-rrtstar)
libopenmpi-dev             # campaigns on MPI ranks (SWARMSIM_WITH_MPI)
openmpi-bin                # mpirun: campaigns on several ranks, and their test
libosmesa6-dev             # off-screen rendering (fly --video, --poster)
ffmpeg                     # ffmpeg and ffprobe: video encoding and the video tests
gnuplot-nox                # campaign and bench figures
help2man                   # the man page
pybind11-dev               # the Python module (SWARMSIM_WITH_PYTHON)
python3-dev                # the Python module's headers, for /usr/bin/python3
python3-numpy              # the Python module's arrays
python3-pytest             # the Python module's tests
python3-matplotlib         # the Python examples' plots

# Tests, benchmarks, fuzzing and the scripts
libgtest-dev               # the test suite
libgmock-dev
libbenchmark-dev           # bench/
libmujoco-samples          # mujoco-compile: the test that the written scene.xml loads in MuJoCo's own tool
clang                      # clang++: the libFuzzer targets (scripts/fuzz.sh)
libclang-rt-14-dev         # libFuzzer and the sanitizer runtimes for clang
python3                    # /usr/bin/python3: the figure and report scripts
EOF_LIST

if [ "${1:-}" = "--list" ]; then
  printf '%s\n' "$list"
  exit 0
fi
mapfile -t packages < <(sed -e 's/#.*//' -e 's/[[:space:]]//g' -e '/^$/d' <<<"$list")
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "swarmsim: installing missing Debian packages: ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then
    echo "swarmsim: error: installing packages needs root (run as root or install them: apt-get install ${missing[*]})" >&2
    exit 2
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get install -y -q "${missing[@]}" >/dev/null || { apt-get update -q >/dev/null && apt-get install -y -q "${missing[@]}" >/dev/null; }
fi
