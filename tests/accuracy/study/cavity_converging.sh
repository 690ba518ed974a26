#!/bin/sh
# The cavity that converges (outside CTest): scene shear_cavity_converging (Re = 1, n x n particles
# in the 1 mm box, refine, dt = 2.5e-5 (40/n)^2, to t = 0.5 s) with the three searches, its
# centreline L1 against the reference flow of the study, and what each search needs in time.
# The time step is half the book study's viscous limit 5e-5 (40/n)^2, the same rule for every n:
# with that limit the 120 x 120 run blows up at the corner of the lid and the right wall (speed
# guard at step 39,616, t = 0.220 s, a particle at 11 U), with half of it the run reaches t = 0.5 s.
#
#   tests/accuracy/study/cavity_converging.sh BUILD [RESULTS]
#
# BUILD is a CMake build folder of the project (with tests on), RESULTS the folder of the tables
# (default: tests/accuracy/results next to this script) and of cavity_reference.dat, which
# run_study.sh writes (made here if missing). Runs one program at a time on one thread
# (OMP_NUM_THREADS=1). Besides the wall time it records the CPU time of each run (user + system,
# by /usr/bin/time when it is there): on one thread the two agree on an idle machine, and on a
# shared one the CPU time is what still compares the searches. The times to an error use it.
#
#   CONV_NS            n of the bgrid runs, whole runs to t = 0.5 s ("20 30 40 60 80 120")
#   CONV_NS_LINKLIST   n of the link_list whole runs ("20 30 40 60 80 120")
#   CONV_NS_DIRECT     n of the direct_find whole runs ("20 30 40 60")
#   CONV_PROJ_LINKLIST n where link_list is timed on a short run and projected ("120", beside its
#                      whole run there, to check the projection)
#   CONV_PROJ_DIRECT   n where direct_find is timed on a short run and projected ("60 80 120";
#                      60 beside its whole run)
#   CONV_PROJ_BGRID    n where bgrid is projected too, to check the projection against its whole
#                      runs ("20 40 80")
#   CONV_PROJ_STEPS    steps of a short run (200)
#   CONV_WORK          keeps the runs (default: a temporary folder); with the same CONV_WORK a
#                      later call may add the direct_find run at an n, and the column "same" of
#                      the earlier runs at that n is then filled in from the files kept there
#   CONV_NEW=1         writes the table anew (default: appends)
#
# A projected point is the short run's time per step (its wall and CPU time, and the integrator's
# parts, over its steps) times the steps of the whole run, and its L1 is that of the bgrid run at
# the same n: the three searches find the same pairs, and direct_find's files are bgrid's byte for
# byte (the column "same" checks it wherever both ran whole). RESULTS/cavity_converging.dat, one
# line per run: method, n, steps, dt, wall time, CPU time, integrator time ("time: total"),
# search time, centreline L1 and Linf of u and v, L1 and Linf of both, the largest standard
# deviation over the saves, the largest speed over the saves in units of U, "same" (yes/no: files
# identical to direct_find's; "-") and "projected" (yes/no). The time each search needs to reach an L1 (interpolated in log-log
# between the two runs that bracket it) goes to RESULTS/cavity_converging_time.txt, with the
# observed orders of the bgrid runs.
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
work=${CONV_WORK:-$(mktemp -d)}
mkdir -p "$work"
CONV_NS=${CONV_NS-20 30 40 60 80 120}
CONV_NS_LINKLIST=${CONV_NS_LINKLIST-20 30 40 60 80 120}
CONV_NS_DIRECT=${CONV_NS_DIRECT-20 30 40 60}
CONV_PROJ_LINKLIST=${CONV_PROJ_LINKLIST-120}
CONV_PROJ_DIRECT=${CONV_PROJ_DIRECT-60 80 120}
CONV_PROJ_BGRID=${CONV_PROJ_BGRID-20 40 80}
CONV_PROJ_STEPS=${CONV_PROJ_STEPS:-200}
table=$results/cavity_converging.dat

for p in accuracy_cavity_conv_bgrid accuracy_cavity_conv_linklist accuracy_cavity_conv_direct \
  accuracy_cavity_error accuracy_cavity_reference; do
  if [ ! -x "$bin/$p" ]; then
    echo "$0: $bin/$p is missing (build the project first)" >&2
    exit 1
  fi
done
OMP_NUM_THREADS=1
export OMP_NUM_THREADS
now() { date +%s.%N; }
# timed DIR PROGRAM NAMELIST: run it with its screen and error in DIR, the CPU time in DIR/cpu.txt
timed() {
  if [ -x /usr/bin/time ]; then
    /usr/bin/time -f '%U %S' -o "$1/cpu.txt" "$2" "$3" >"$1/screen.txt" 2>"$1/stderr.txt"
  else
    echo '- -' >"$1/cpu.txt"
    "$2" "$3" >"$1/screen.txt" 2>"$1/stderr.txt"
  fi
}
cpu() { tail -n 1 "$1/cpu.txt" | awk '{ if ($1 == "-") print "-"; else printf "%.2f", $1 + $2 }'; }
part() { sed -n "s/^ *time: $2 *\([0-9.eE+-]*\) s.*/\1/p" "$1" | tail -n 1; }

if [ ! -f "$results/cavity_reference.dat" ]; then
  "$bin/accuracy_cavity_reference" --profiles "$results/cavity_reference.dat" >/dev/null
fi
if [ "${CONV_NEW:-0}" = 1 ] || [ ! -f "$table" ]; then
  {
    printf '# scene shear_cavity_converging, Re = 1, n x n, refine, dt = 2.5e-5 (40/n)^2, to t = 0.5 s, speed_guard = 10\n'
    printf '# centreline L1 as in cavity.dat (saves of t = 0.3 ... 0.5 s, units of U); projected: time per step of a short run times the steps, L1 of the bgrid run\n'
    printf '# method n steps dt wall_s cpu_s total_s search_s L1_u Linf_u L1_v Linf_v L1 Linf fluct max_speed same projected\n'
  } >"$table"
fi

# full METHOD N: one whole run to t = 0.5 s, its line in the table.
full() {
  n=$2
  dt=$(awk -v n="$n" 'BEGIN { printf "%.17g", 2.5e-5 * (40 / n) ^ 2 }')
  steps=$(awk -v dt="$dt" 'BEGIN { printf "%d", 0.5 / dt + 0.5 }')
  save=$((steps / 25))
  from=$((steps * 3 / 5))
  dir=$work/$1_$n
  rm -rf "$dir"
  mkdir -p "$dir"
  printf '&run n = %s, dt = %s, steps = %s, refine = .true., print_step = 1000000, save_step = %s, series = .true., series_from = %s, speed_guard = 10.0, output_dir = %s /\n' \
    "$n" "$dt" "$steps" "$save" "$from" "'$dir'" >"$dir/run.nml"
  echo "cavity converging: $1 n = $n ($steps steps)"
  t0=$(now)
  timed "$dir" "$bin/accuracy_cavity_conv_$1" "$dir/run.nml" || {
    echo "$0: $1 n = $n stopped: $(head -n 1 "$dir/stderr.txt")" >&2
    exit 1
  }
  t1=$(now)
  wall=$(echo "$t0 $t1" | awk '{ printf "%.2f", $2 - $1 }')
  "$bin/accuracy_cavity_error" --reference "$results/cavity_reference.dat" \
    --profile "$dir/centrelines.dat" "$dir"/f_xv_*.dat >"$dir/error.txt"
  same=-
  ref=$work/direct_$n
  if [ "$1" != direct ] && [ -f "$ref/f_xv.dat" ]; then
    if cmp -s "$ref/f_xv.dat" "$dir/f_xv.dat" && cmp -s "$ref/f_state.dat" "$dir/f_state.dat"; then
      same=yes
    else
      same=no
    fi
  fi
  awk -v m="$1" -v n="$n" -v s="$steps" -v dt="$dt" -v wall="$wall" -v cpu="$(cpu "$dir")" \
    -v tot="$(part "$dir/screen.txt" total)" -v srch="$(part "$dir/screen.txt" neighbour_search)" \
    -v same="$same" '
    /^centreline u/ { l1u = $5; liu = $7 }
    /^centreline v/ { l1v = $5; liv = $7 }
    /^centrelines L1/ { l1 = $3; li = $5 }
    /^largest standard/ { fl = $7 }
    /^largest particle/ { ms = $4 }
    END { printf "%-8s %4d %6d %.6e %9.2f %9s %9.2f %9.2f %.6e %.6e %.6e %.6e %.6e %.6e %.3e %.6e %s no\n",
          m, n, s, dt, wall, cpu, tot, srch, l1u, liu, l1v, liv, l1, li, fl, ms, same }' \
    "$dir/error.txt" >>"$table"
  if [ "$1" = bgrid ]; then
    cp "$dir/centrelines.dat" "$results/cavity_converging_centrelines_n$n.dat"
  fi
}

# projected METHOD N: CONV_PROJ_STEPS steps, the whole run's time from the time per step, the L1
# of the bgrid run at N (which must be in the table).
projected() {
  n=$2
  dt=$(awk -v n="$n" 'BEGIN { printf "%.17g", 2.5e-5 * (40 / n) ^ 2 }')
  steps=$(awk -v dt="$dt" 'BEGIN { printf "%d", 0.5 / dt + 0.5 }')
  dir=$work/$1_short_$n
  rm -rf "$dir"
  mkdir -p "$dir"
  printf '&run n = %s, dt = %s, steps = %s, refine = .true., print_step = 1000000, save_step = 1000000, output_dir = %s /\n' \
    "$n" "$dt" "$CONV_PROJ_STEPS" "'$dir'" >"$dir/run.nml"
  echo "cavity converging: $1 n = $n, $CONV_PROJ_STEPS of $steps steps (projected)"
  t0=$(now)
  timed "$dir" "$bin/accuracy_cavity_conv_$1" "$dir/run.nml"
  t1=$(now)
  line=$(awk -v n="$n" '$1 == "bgrid" && $2 == n && $18 == "no"' "$table" | tail -n 1)
  if [ -z "$line" ]; then
    echo "$0: no bgrid run at n = $n in $table to take the L1 of the projected $1 run from" >&2
    exit 1
  fi
  echo "$line" | awk -v m="$1" -v s="$steps" -v k="$CONV_PROJ_STEPS" -v t0="$t0" -v t1="$t1" \
    -v cpu="$(cpu "$dir")" \
    -v tot="$(part "$dir/screen.txt" total)" -v srch="$(part "$dir/screen.txt" neighbour_search)" '
    { c = (cpu == "-") ? "-" : sprintf("%.1f", cpu / k * s)
      printf "%-8s %4d %6d %s %9.1f %9s %9.1f %9.1f %s %s %s %s %s %s %s %s - yes\n",
        m, $2, s, $4, (t1 - t0) / k * s, c, tot / k * s, srch / k * s, $9, $10, $11, $12, $13,
        $14, $15, $16 }' \
    >>"$table"
}

for n in $CONV_NS_DIRECT; do full direct "$n"; done
for n in $CONV_NS; do full bgrid "$n"; done
for n in $CONV_NS_LINKLIST; do full linklist "$n"; done
for n in $CONV_PROJ_DIRECT; do projected direct "$n"; done
for n in $CONV_PROJ_LINKLIST; do projected linklist "$n"; done
for n in $CONV_PROJ_BGRID; do projected bgrid "$n"; done

# "same" of the whole runs that came before the direct_find run at their n (a later call, in the
# same CONV_WORK, may add the direct_find run): compared now, from the files kept in CONV_WORK,
# against a direct_find run only once its whole run is in the table (one still running, or one
# that stopped, has files of an earlier step).
marks=
for d in "$work"/bgrid_* "$work"/linklist_*; do
  m=${d##*/}
  n=${m#*_}
  m=${m%%_*}
  case $n in *[!0-9]* | '') continue ;; esac
  whole=$(awk -v n="$n" '$1 == "direct" && $2 == n && $18 == "no"' "$table")
  if [ -n "$whole" ] && [ -f "$d/f_xv.dat" ] && [ -f "$work/direct_$n/f_xv.dat" ]; then
    if cmp -s "$work/direct_$n/f_xv.dat" "$d/f_xv.dat" &&
      cmp -s "$work/direct_$n/f_state.dat" "$d/f_state.dat"; then
      marks="$marks $m:$n:yes"
    else
      marks="$marks $m:$n:no"
    fi
  fi
done
awk -v marks="$marks" '
  BEGIN { k = split(marks, ms, " "); for (i = 1; i <= k; i++) { split(ms[i], p, ":"); mk[p[1] ":" p[2]] = p[3] } }
  !/^#/ && $17 == "-" && $18 == "no" && (($1 ":" $2) in mk) { sub(/ - no$/, " " mk[$1 ":" $2] " no") }
  { print }' "$table" >"$table.same"
mv "$table.same" "$table"

# The table sorted by method, whole or projected, and n (the runs of several calls are appended), so that
# each method's points follow each other for the tables and the figure.
{
  grep '^#' "$table"
  grep -v '^#' "$table" | sort -k1,1 -k18,18 -k2,2n
} >"$table.sorted"
mv "$table.sorted" "$table"

# The observed order of the bgrid runs and the time each search needs to reach a given L1.
awk '
  /^#/ { next }
  $1 == "bgrid" && $18 == "no" { nb++; bn[nb] = $2; bl[nb] = $13 }
  # Per method, one point per n: the whole run, else the projection; the CPU time when measured.
  {
    k = $1; t = ($6 == "-") ? $5 : $6
    if ((k, $2) in at) { if ($18 == "yes") next; i = at[k, $2] } else { c[k]++; i = c[k]; at[k, $2] = i }
    nn[k, i] = $2; wl[k, i] = t; l1[k, i] = $13; pj[k, i] = $18
  }
  END {
    print "# observed order of the centreline L1, bgrid, between successive n"
    for (i = 2; i <= nb; i++)
      printf "order %d -> %d: %.2f\n", bn[i-1], bn[i], log(bl[i-1] / bl[i]) / log(bn[i] / bn[i-1])
    if (nb >= 2)
      printf "order %d -> %d: %.2f\n", bn[1], bn[nb], log(bl[1] / bl[nb]) / log(bn[nb] / bn[1])
    print "# CPU time (one thread) to reach L1 (log-log interpolation between the runs that bracket it; p: a projected run is one of them)"
    split("4e-2 3e-2 2.5e-2 2e-2", targets, " ")
    split("direct linklist bgrid", ms, " ")
    for (t = 1; t <= 4; t++) {
      e = targets[t] + 0
      for (q = 1; q <= 3; q++) {
        m = ms[q]; found = 0
        for (i = 2; i <= c[m]; i++) {
          a = l1[m, i-1]; b = l1[m, i]
          if (a >= e && b <= e && a > b) {
            f = log(a / e) / log(a / b)
            w = exp(log(wl[m, i-1]) + f * (log(wl[m, i]) - log(wl[m, i-1])))
            p = (pj[m, i-1] == "yes" || pj[m, i] == "yes") ? " p" : ""
            printf "L1 = %s: %-8s %8.1f s (between n = %d and %d)%s\n", targets[t], m, w, nn[m, i-1], nn[m, i], p
            found = 1
          }
        }
        if (!found) printf "L1 = %s: %-8s not reached by the runs\n", targets[t], m
      }
    }
  }' "$table" >"$results/cavity_converging_time.txt"
cat "$results/cavity_converging_time.txt"
echo "cavity converging: $table"
