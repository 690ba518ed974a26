#!/usr/bin/env bash
# Sets bgrid up on Debian 12 and then does one job:
#
#   tests/setup.sh run     install what is missing, build, and run the main job
#   tests/setup.sh test    install what is missing, build, and run every test (ctest)
#   tests/setup.sh build   install what is missing and build
#
# Missing Debian packages are installed with apt-get when run as root or with password-less
# sudo; otherwise the script names them and stops. Running it again changes nothing that is
# already in place. The build tree is build/ (or $BGRID_BUILD_DIR).
set -euo pipefail

job=${1:-build}
case "$job" in
  run | test | build) ;;
  *)
    echo "usage: tests/setup.sh [run|test|build]" >&2
    exit 2
    ;;
esac

source_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BGRID_BUILD_DIR:-$source_dir/build}
jobs=$(nproc 2>/dev/null || echo 2)

# What bgrid needs from Debian: compilers and CMake, Eigen, GoogleTest, nanoflann (the benchmark
# peer), gnuplot (figures), xmllint (VTK checks), valgrind (leak checks), pkg-config (install test),
# flang-16 (the second Fortran compiler of the flang tests), Open MPI (bgrid_mpi and the mpi.
# tests).
packages=(cmake make g++ gfortran pkg-config libeigen3-dev googletest libgtest-dev
  libnanoflann-dev gnuplot-nox libxml2-utils valgrind flang-16
  libopenmpi-dev openmpi-bin)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if ((${#missing[@]})); then
  if [ "$(id -u)" = 0 ]; then
    apt=(apt-get)
  elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
    apt=(sudo apt-get)
  else
    echo "bgrid needs these Debian packages: ${missing[*]}" >&2
    echo "Install them with:  sudo apt-get install -y ${missing[*]}" >&2
    exit 1
  fi
  echo "Installing Debian packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  if ! "${apt[@]}" install -y --no-install-recommends "${missing[@]}"; then
    "${apt[@]}" update
    "${apt[@]}" install -y --no-install-recommends "${missing[@]}"
  fi
fi

cmake -S "$source_dir" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build_dir" --parallel "$jobs"

case "$job" in
  build) ;;
  run) "$source_dir/tests/main_job.sh" "$build_dir" ;;
  test) ctest --test-dir "$build_dir" --output-on-failure --parallel "$jobs" ;;
esac
