#!/bin/bash
# Regenerates tests/mpi/scale/results: the halo volume of 1 to 1024 ranks (halo_volume.dat), the
# time of the distributed part of a cavity step on 1 and 2 ranks (step_time.dat) and both plots.
#
#   tests/mpi/scale/run.sh BUILD_DIR
#
# BUILD_DIR is a build tree configured with BGRID_ENABLE_MPI=ON in which the targets
# bgrid_mpi_halo_volume and bgrid_mpi_step_time are built. The halo volume runs at nice 19 (about
# a minute on one free core); the step times run at the normal priority, since they are timings:
# each case is run 3 times with 3 timed steps, and the file holds, for each part of the step, the
# median over the runs of each run's median step. The load average before and after is recorded.
# Threads: OMP_NUM_THREADS=1 for every rank, so that 2 ranks use the 2 cores 1 rank could not.
set -euo pipefail

if (($# != 1)); then
  echo "usage: $0 BUILD_DIR" >&2
  exit 2
fi
here=$(cd "$(dirname "$0")" && pwd)
bin=$(cd "$1" && pwd)/tests/mpi/scale
results=$here/results
for tool in bgrid_mpi_halo_volume bgrid_mpi_step_time; do
  if [[ ! -x $bin/$tool ]]; then
    echo "$0: $bin/$tool is missing: build it (cmake --build $1 --target $tool)" >&2
    exit 1
  fi
done
command -v mpiexec >/dev/null || { echo "$0: mpiexec not found (openmpi-bin)" >&2; exit 1; }
command -v gnuplot >/dev/null || { echo "$0: gnuplot not found (gnuplot-nox)" >&2; exit 1; }
mkdir -p "$results"

# Open MPI refuses to run as root unless told, and containers often forbid the single-copy
# mechanism (CMA), as in tests/mpi/CMakeLists.txt.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_btl_vader_single_copy_mechanism=none OMP_NUM_THREADS=1

echo "halo volume (P = 1 .. 1024) ..."
nice -n 19 "$bin/bgrid_mpi_halo_volume" "$results/halo_volume.dat"

# The median of the numbers on standard input.
median() {
  sort -g | awk '{ v[NR] = $1 } END { if (NR == 0) exit 1; print v[int((NR + 1) / 2)] }'
}

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
steps=3
runs=3
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
{
  echo "# Time per step of the distributed part of a Liu step on the shear cavity (bgrid_mpi_step_time):"
  echo "# partition and migrate (x, gid, 5 state doubles, itype), halo, find, ghost updates (5"
  echo "# doubles and itype, rho, the 3 strain components). The particles do not move, so every"
  echo "# step does the same work. Seconds of the slowest rank; for each column the median over"
  echo "# $runs runs of each run's median of $steps timed steps (after one untimed step)."
  echo "# One thread per rank, mpiexec --oversubscribe, on this machine: $(getconf _NPROCESSORS_ONLN) cores, shared."
  echo "# load average (1, 5, 15 min) before: $load_before"
  echo "# set M N ranks total_s partition_migrate_s halo_s find_s update_s ghosts"
} >"$work/step_time.dat"
for m in 200 1000; do
  for np in 1 2; do
    echo "step time: cavity ${m}x$m on $np rank(s) ..."
    for ((r = 1; r <= runs; ++r)); do
      mpiexec -n "$np" --oversubscribe "$bin/bgrid_mpi_step_time" "$m" "$steps" >"$work/run_$r.txt"
    done
    line="cavity$m $m"
    n=$(awk '{ print $4; exit }' "$work/run_1.txt")
    line="$line $n $np"
    # Columns of the driver's lines: total 8, partition_migrate 10, halo 12, find 14, update 16.
    for col in 8 10 12 14 16; do
      for ((r = 1; r <= runs; ++r)); do
        awk -v c="$col" '{ print $c }' "$work/run_$r.txt" | median
      done >"$work/col.txt"
      line="$line $(median <"$work/col.txt")"
    done
    line="$line $(awk '{ print $20; exit }' "$work/run_1.txt")"
    echo "$line" >>"$work/step_time.dat"
  done
done
echo "# load average (1, 5, 15 min) after: $(cut -d' ' -f1-3 /proc/loadavg)" >>"$work/step_time.dat"
cp "$work/step_time.dat" "$results/step_time.dat"

(cd "$results" && gnuplot "$here/plot.gp")
echo "wrote $results/halo_volume.dat, step_time.dat, halo_volume.png, step_time.png"
