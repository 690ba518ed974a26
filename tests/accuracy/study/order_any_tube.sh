#!/bin/sh
# What bit-for-bit exactness costs in accuracy (outside CTest; under a minute).
#
#   tests/accuracy/study/order_any_tube.sh BUILD [RESULTS]
#
# BUILD is a CMake build folder of the project (with tests on), RESULTS the folder of the table
# (default: tests/accuracy/results next to this script). The shock tube of the study at
# N = 6400 (k = 16: spacing, h and dt divided by 16, 640 steps to t = 0.2, the cubic spline) runs
# with bgrid's drop-in three times: in direct_find's order (BGRID_ORDER unset), and with
# BGRID_ORDER=any on one and on two threads (the any order may change with the thread count).
# Each run's L1 of rho, p, v and e against the exact solution comes from accuracy_tube_error, as
# in run_study.sh; then each any-order run's output files are compared with the canonical run's,
# field by field: the largest absolute difference and the largest relative one,
# |a - b| / max(|a|, |b|), over the particles (0 where both are 0).
#
# Writes RESULTS/order_any_tube.dat. ORDER_WORK keeps the runs (default: a temporary folder).
set -eu

if [ $# -lt 1 ]; then
  echo "usage: $0 BUILD [RESULTS]" >&2
  exit 2
fi
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "$1" && pwd)
results=${2:-$here/../results}
mkdir -p "$results"
results=$(cd "$results" && pwd)
bin=$build/tests/accuracy
work=${ORDER_WORK:-$(mktemp -d)}
mkdir -p "$work"
for p in accuracy_tube_bgrid accuracy_tube_error; do
  if [ ! -x "$bin/$p" ]; then
    echo "$0: $bin/$p is missing (build the project first)" >&2
    exit 1
  fi
done

k=16
n=$((400 * k))
steps=$((40 * k))
dt=$(awk -v k="$k" 'BEGIN { printf "%.17g", 0.005 / k }')

# run NAME THREADS ORDER: the tube in $work/NAME with OMP_NUM_THREADS and BGRID_ORDER (ORDER
# "unset" leaves the variable out of the environment), then its L1 errors.
run() {
  dir=$work/$1
  mkdir -p "$dir"
  printf "&run n = %d, steps = %d, refine = .true., print_step = 1000000, save_step = 100000000, output_dir = '%s' /\n" \
    "$n" "$steps" "$dir" >"$dir/run.nml"
  echo "order_any_tube: $1 (N = $n, $steps steps, $2 thread(s), BGRID_ORDER $3)"
  if [ "$3" = unset ]; then
    env -u BGRID_ORDER OMP_NUM_THREADS="$2" "$bin/accuracy_tube_bgrid" "$dir/run.nml" \
      >"$dir/screen.txt" 2>&1 || { cat "$dir/screen.txt" >&2; exit 1; }
  else
    env BGRID_ORDER="$3" OMP_NUM_THREADS="$2" "$bin/accuracy_tube_bgrid" "$dir/run.nml" \
      >"$dir/screen.txt" 2>&1 || { cat "$dir/screen.txt" >&2; exit 1; }
  fi
  "$bin/accuracy_tube_error" --time 0.2 --dt "$dt" "$dir" >"$dir/error.txt"
}

run canonical 1 unset
run any_1thread 1 any
run any_2threads 2 any

out=$results/order_any_tube.dat
{
  printf '# Sod shock tube (Liu & Liu, free ends) to t = 0.2, N = %d, h = 0.015/%d, dt = 0.005/%d, cubic spline, bgrid drop-in\n' "$n" "$k" "$k"
  printf '# canonical: BGRID_ORDER unset (direct_find'"'"'s order); any: BGRID_ORDER=any on 1 and 2 threads\n'
  printf '# L1: particle-averaged over [-0.35, 0.38] against the exact solution, each quantity at its own time level\n'
  printf '# run threads L1_rho L1_p L1_v L1_e same_files_as_canonical\n'
  for r in canonical:1 any_1thread:1 any_2threads:2; do
    name=${r%:*}
    threads=${r#*:}
    same=yes
    for f in f_xv.dat f_state.dat f_other.dat; do
      cmp -s "$work/canonical/$f" "$work/$name/$f" || same=no
    done
    awk -v m="$name" -v t="$threads" -v same="$same" \
      '$1 == "window" && $2 == "all" { printf "%-13s %d %.6e %.6e %.6e %.6e %s\n", m, t, $9, $11, $13, $15, same }' \
      "$work/$name/error.txt"
  done
  printf '#\n# the any-order runs against the canonical run, field by field over the %d particles\n' "$n"
  printf '# run file field max_abs_diff max_rel_diff particles_that_differ\n'
  for name in any_1thread any_2threads; do
    for spec in "f_xv.dat:x,v" "f_state.dat:mass,rho,p,e" "f_other.dat:type,h"; do
      f=${spec%%:*}
      fields=${spec#*:}
      # f_xv.dat starts with the particle count; every other record is: index, the fields.
      awk -v m="$name" -v f="$f" -v fields="$fields" '
        FNR == NR { if (NF > 1) { for (c = 2; c <= NF; c++) a[FNR, c] = $c }; next }
        NF > 1 {
          for (c = 2; c <= NF; c++) {
            x = a[FNR, c] + 0; y = $c + 0; d = x - y; if (d < 0) d = -d
            s = (x < 0 ? -x : x); t = (y < 0 ? -y : y); if (t > s) s = t
            r = s > 0 ? d / s : 0
            if (d > dmax[c]) dmax[c] = d
            if (r > rmax[c]) rmax[c] = r
            if (d > 0) nd[c]++
            if (c > last) last = c
          }
        }
        END {
          k = split(fields, name, ",")
          if (k != last - 1) { printf "field count %d, expected %d in %s\n", last - 1, k, f > "/dev/stderr"; exit 1 }
          for (c = 2; c <= last; c++)
            printf "%-13s %-12s %-5s %.3e %.3e %d\n", m, f, name[c - 1], dmax[c], rmax[c], nd[c] + 0
        }' "$work/canonical/$f" "$work/$name/$f"
    done
  done
} >"$out"
cat "$out"
echo "order_any_tube: done ($out; runs in $work)"
