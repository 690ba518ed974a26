#!/bin/bash
# Regenerates tests/mpi/scale/results: the halo volume of 1 to 1024 ranks (halo_volume.dat), the
# time of the distributed part of a cavity step on 1 and 2 ranks (step_time.dat) and both plots.
#
#   tests/mpi/scale/run.sh BUILD_DIR
#
# BUILD_DIR is a build tree configured with BGRID_ENABLE_MPI=ON in which the targets
# bgrid_mpi_halo_volume and bgrid_mpi_step_time are built, and shear_cavity_mpi if the program's
# step is to be timed too. The halo volume runs at nice 19 (about a minute on one free core); the
# step times run at the normal priority, since they are timings:
#   shear_cavity_mpi   the whole Liu step of the 200 x 200 and 1000 x 1000 cavity on 1 and 2
#                      ranks, from the program's own timers (rank 0's "time: total" of the time
#                      loop and "time: neighbour_search") in runs of S1 and S2 steps,
#                      (t2 - t1) / (S2 - S1), so that the first step (which spreads every
#                      particle from rank 0) and the saves cancel; the median of 3 pairs of runs;
#   bgrid_mpi_step_time  the distributed part of the step alone, in parts; 3 runs of 3 timed
#                      steps, for each part the median over the runs of each run's median step.
# The load average before and after is recorded. Threads: OMP_NUM_THREADS=1 for every rank, so
# that 2 ranks use the 2 cores 1 rank could not.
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
program=$(cd "$1" && pwd)/legacy_sph/mpi/shear_cavity_mpi

# Runs shear_cavity_mpi on NP ranks for STEPS steps of the M x M cavity in a fresh folder; prints
# the program's timers of the time loop and of the neighbour search, in seconds.
run_program() {
  local m=$1 np=$2 nsteps=$3 dir
  dir=$(mktemp -d "$work/run.XXXX")
  echo "&run n = $m, steps = $nsteps /" >"$dir/run.nml"
  (cd "$dir" && mpiexec -n "$np" --oversubscribe "$program" run.nml >out.txt 2>err.txt) || {
    echo "$0: shear_cavity_mpi failed on $np ranks:" >&2
    tail -5 "$dir/err.txt" "$dir/out.txt" >&2
    exit 1
  }
  awk '/time: total/ { t = $3 } /time: neighbour_search/ { s = $3 }
       END { if (t == "" || s == "") exit 1; print t, s }' "$dir/out.txt" || {
    echo "$0: no timer table in the output of shear_cavity_mpi" >&2
    exit 1
  }
  rm -rf "$dir"
}

{
  echo "# Time per step of a Liu step on the shear cavity, M x M water and 8M virtual particles."
  echo "# One thread per rank, mpiexec --oversubscribe, on this machine: $(getconf _NPROCESSORS_ONLN) cores, shared."
  echo "# load average (1, 5, 15 min) before: $load_before"
  echo "# Block 0 (index 0): the whole step of shear_cavity_mpi, (t(S2) - t(S1)) / (S2 - S1) from"
  echo "# the program's timer of the time loop (rank 0) in runs of S1 and S2 steps, median of $runs"
  echo "# such pairs; search_s the same for its neighbour_search timer (halo, find and the ghost"
  echo "# updates before the density)."
  echo "# set M N ranks step_s search_s S1 S2"
} >"$work/step_time.dat"
if [[ -x $program ]]; then
  for m in 200 1000; do
    if ((m == 200)); then s1=2 s2=12; else s1=1 s2=4; fi
    for np in 1 2; do
      echo "shear_cavity_mpi: cavity ${m}x$m on $np rank(s), $s1 and $s2 steps ..."
      : >"$work/step.txt"
      : >"$work/search.txt"
      for ((r = 1; r <= runs; ++r)); do
        first=$(run_program "$m" "$np" "$s1")
        second=$(run_program "$m" "$np" "$s2")
        read -r a sa <<<"$first"
        read -r b sb <<<"$second"
        awk -v a="$a" -v b="$b" -v n=$((s2 - s1)) 'BEGIN { printf "%.4f\n", (b - a) / n }' >>"$work/step.txt"
        awk -v a="$sa" -v b="$sb" -v n=$((s2 - s1)) 'BEGIN { printf "%.4f\n", (b - a) / n }' >>"$work/search.txt"
      done
      echo "cavity$m $m $((m * m + 8 * m)) $np $(median <"$work/step.txt") $(median <"$work/search.txt") $s1 $s2" >>"$work/step_time.dat"
    done
  done
else
  echo "# (not run: $program is not built)" >>"$work/step_time.dat"
fi
{
  echo ""
  echo ""
  echo "# Block 1 (index 1): the distributed part of the step alone (bgrid_mpi_step_time):"
  echo "# partition and migrate (x, gid, 5 state doubles, itype), halo, find, ghost updates (5"
  echo "# doubles and itype, rho, the 3 strain components). The particles do not move, so every"
  echo "# step does the same work. Seconds of the slowest rank; for each column the median over"
  echo "# $runs runs of each run's median of $steps timed steps (after one untimed step)."
  echo "# set M N ranks total_s partition_migrate_s halo_s find_s update_s ghosts"
} >>"$work/step_time.dat"
for m in 200 1000; do
  for np in 1 2; do
    echo "bgrid_mpi_step_time: cavity ${m}x$m on $np rank(s) ..."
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
