#!/bin/sh
# The shock tube's h/dx study and the Pareto front of each search (outside CTest).
#
#   tests/accuracy/study/tube_pareto.sh BUILD [RESULTS]
#
# BUILD is a CMake build folder of the project (with tests on), RESULTS the folder of the tables
# and the figure (default: tests/accuracy/results next to this script). The runs go to
# PARETO_WORK (default: a temporary folder); a setting whose row is already there is not run
# again, so an interrupted study resumes where it stopped.
#
# The tube of run_study.sh (Sod, Liu & Liu's free ends, [-0.6, 0.6], N = 400 k, refine, to
# t = 0.2) with h set by the namelist's h_factor: h = h_factor left spacings, dx = the spacing of
# the dense (left) gas, 0.001875/k; the book's h is 8 of them (the right gas has 4 times that
# spacing, so h/dx there is a quarter). The time step follows h below the book's h: dt = 0.005/k
# times h_factor/8 (the acoustic limit scales with h; at the book's dt, h_factor = 4 blows up in
# 3 steps), rounded so that a whole number of steps reaches t = 0.2; from 8 up the book's dt.
#
# Settings, for each kernel of KERNELS (cubic: skf = 1, gauss: 2, quintic: 3):
#   fixed  N in HDX_NS (6400 25600), h_factor in HDX_VALUES (1.2 2 4 8 12)
#   book   h_factor = 8, N = 400 k for k = 1, 2, 4, ... KMAX (64)
#   third  h_factor = 8 k^(1/3), k up to KMAX: h -> 0 while the neighbours grow as N^(1/3)
#   half   h_factor = 8 k^(1/2), k up to KMAX_HALF (32; 64 for the cubic spline)
# HDX_EXTRA (16 32) adds fixed h_factor values for the cubic spline only.
#
# Each setting runs with bgrid's drop-in to t = 0.2; its files give the L1 of rho, p, v, e against
# the exact solution (accuracy_tube_error, as run_study.sh). The same setting runs with link_list
# and with direct_find for their times: to the end while N <= LINK_FULL_N (6400) and N <=
# DIRECT_FULL_N (1600), beyond that a short run (a tenth of the steps for link_list,
# DIRECT_STEPS = 10 steps for direct_find) whose time is projected to the whole run: the time
# outside the integrator, plus the integrator's time per step times the steps (column proj).
# direct_find's files are bgrid's byte for byte and link_list's L1 equals bgrid's to 4 digits
# (run_study.sh; checked again here at every full run), so one L1 serves the three searches.
#
# Times: wall (s) of the whole process and its CPU time (user + system, /usr/bin/time), one
# thread each (OMP_NUM_THREADS=1). On a shared machine the wall time includes waiting for a core;
# the CPU time of a one-thread process is its wall time on a core of its own, so the front is
# drawn over the CPU time.
#
# Writes RESULTS/tube_hdx.dat (every setting), tube_pareto.dat (each search's front: the settings
# no faster setting beats in L1 rho; and the best L1 rho within given times) and, with gnuplot,
# tube_pareto.png and tube_pareto_hdx.png (tube_pareto.gp).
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
work=${PARETO_WORK:-$(mktemp -d)}
mkdir -p "$work"
work=$(cd "$work" && pwd)
KERNELS=${KERNELS:-cubic gauss quintic}
HDX_NS=${HDX_NS:-6400 25600}
HDX_VALUES=${HDX_VALUES:-1.2 2 4 8 12}
HDX_EXTRA=${HDX_EXTRA:-16 32}
KMAX=${KMAX:-64}
KMAX_HALF=${KMAX_HALF:-32}
KMAX_HALF_CUBIC=${KMAX_HALF_CUBIC:-64}
LINK_FULL_N=${LINK_FULL_N:-6400}
DIRECT_FULL_N=${DIRECT_FULL_N:-1600}
DIRECT_STEPS=${DIRECT_STEPS:-10}

program() {  # search kernel
  case $2 in
    cubic) echo "$bin/accuracy_tube_$1" ;;
    *) echo "$bin/accuracy_tube_$1_$2" ;;
  esac
}
for kr in $KERNELS; do
  for s in bgrid linklist direct; do
    p=$(program "$s" "$kr")
    if [ ! -x "$p" ]; then
      echo "$0: $p is missing (build the project first)" >&2
      exit 1
    fi
  done
done
if [ ! -x "$bin/accuracy_tube_error" ]; then
  echo "$0: $bin/accuracy_tube_error is missing (build the project first)" >&2
  exit 1
fi
timer=
if [ -x /usr/bin/time ]; then timer=/usr/bin/time; fi

# One thread for every search: the comparison is per core.
OMP_NUM_THREADS=1
export OMP_NUM_THREADS

part() { awk -v p="$2" '$1 == "time:" && $2 == p { print $3 }' "$1"; }

# run PROGRAM DIR STEPS KEYS: one run in DIR; writes DIR/times ("wall cpu total search") and
# returns 1 if the program failed (the guard stopped it: DIR/stderr.txt says why).
run() {
  mkdir -p "$2"
  printf '&run %s, steps = %s, output_dir = %s /\n' "$4" "$3" "'$2'" >"$2/run.nml"
  t0=$(date +%s.%N)
  rc=0
  if [ -n "$timer" ]; then
    $timer -f '%U %S' -o "$2/cpu.txt" "$1" "$2/run.nml" >"$2/screen.txt" 2>"$2/stderr.txt" ||
      rc=$?
  else
    "$1" "$2/run.nml" >"$2/screen.txt" 2>"$2/stderr.txt" || rc=$?
    echo "- -" >"$2/cpu.txt"
  fi
  t1=$(date +%s.%N)
  cpu=$(awk 'NF == 2 && $1 != "-" { c = $1 + $2 } END { if (c == "") print "-"; else printf "%.3f", c }' \
    "$2/cpu.txt")
  tot=$(part "$2/screen.txt" total)
  srch=$(part "$2/screen.txt" neighbour_search)
  echo "$t0 $t1 $cpu ${tot:--} ${srch:--}" | awk '{ printf "%.3f %s %s %s\n", $2 - $1, $3, $4, $5 }' \
    >"$2/times"
  return $rc
}

# project DIR STEPS: the times of a short run in DIR scaled to STEPS steps (wall, cpu).
project() {
  awk -v steps="$2" -v s="$(cat "$1/steps")" '{
      wall = $1; cpu = $2; tot = $3
      full = (wall - tot) + tot * steps / s
      if (cpu == "-") c = "-"; else c = sprintf("%.3f", cpu * full / wall)
      printf "%.3f %s\n", full, c }' "$1/times"
}

hdx=$results/tube_hdx.dat
rows=$work/rows
mkdir -p "$rows"

# setting KERNEL SERIES K HFACTOR: runs one setting (unless its row exists) and writes its row.
setting() {
  kr=$1 series=$2 k=$3 hf=$4
  n=$((400 * k))
  key=${kr}_${n}_${hf}
  row=$rows/$key
  if [ -f "$row" ]; then
    # The same setting in two series (book k = 16 and fixed N = 6400) runs once.
    if ! grep -q " $series\$" "$row.series" 2>/dev/null; then echo " $series" >>"$row.series"; fi
    return 0
  fi
  if awk -v h="$hf" 'BEGIN { exit !(h < 8) }'; then
    steps=$(awk -v k="$k" -v h="$hf" 'BEGIN { s = 40 * k * 8 / h; i = int(s); if (i < s) i++; print i }')
    dt=$(awk -v s="$steps" 'BEGIN { printf "%.17g", 0.2 / s }')
    keys="n = $n, refine = .true., h_factor = $hf, dt = $dt"
  else
    steps=$((40 * k))
    dt=$(awk -v k="$k" 'BEGIN { printf "%.17g", 0.005 / k }')
    keys="n = $n, refine = .true., h_factor = $hf"
  fi
  keys="$keys, guard = 0.05, print_step = 1000000, save_step = 100000000"
  echo "pareto: $kr $series N = $n h/dx = $hf ($steps steps)"
  d=$work/$key
  status=ok
  if run "$(program bgrid "$kr")" "$d/bgrid" "$steps" "$keys"; then
    "$bin/accuracy_tube_error" --time 0.2 --dt "$dt" "$d/bgrid" >"$d/bgrid/error.txt"
    l1=$(awk '$1 == "window" && $2 == "all" { print $9, $11, $13, $15 }' "$d/bgrid/error.txt")
  else
    status=unstable
    l1="- - - -"
  fi
  # link_list and direct_find: the whole run, or a short one projected.
  for s in linklist direct; do
    if [ "$s" = linklist ]; then full=$LINK_FULL_N; else full=$DIRECT_FULL_N; fi
    if [ "$n" -le "$full" ] || [ "$status" != ok ]; then
      run "$(program "$s" "$kr")" "$d/$s" "$steps" "$keys" || true
      echo "$steps" >"$d/$s/steps"
      awk '{ print $1, $2, "no" }' "$d/$s/times" >"$d/$s/result"
    else
      if [ "$s" = linklist ]; then short=$((steps / 10)); else short=$DIRECT_STEPS; fi
      run "$(program "$s" "$kr")" "$d/$s" "$short" "$keys" || true
      echo "$short" >"$d/$s/steps"
      echo "$(project "$d/$s" "$steps") yes" >"$d/$s/result"
    fi
  done
  same_d=- same_l=- l1_link=-
  if [ "$status" = ok ] && [ "$(cat "$d/direct/steps")" -eq "$steps" ]; then
    same_d=no
    if cmp -s "$d/bgrid/f_xv.dat" "$d/direct/f_xv.dat" &&
      cmp -s "$d/bgrid/f_state.dat" "$d/direct/f_state.dat"; then same_d=yes; fi
  fi
  if [ "$status" = ok ] && [ "$(cat "$d/linklist/steps")" -eq "$steps" ]; then
    same_l=no
    if cmp -s "$d/bgrid/f_xv.dat" "$d/linklist/f_xv.dat" &&
      cmp -s "$d/bgrid/f_state.dat" "$d/linklist/f_state.dat"; then same_l=yes; fi
    "$bin/accuracy_tube_error" --time 0.2 --dt "$dt" "$d/linklist" >"$d/linklist/error.txt" &&
      l1_link=$(awk '$1 == "window" && $2 == "all" { printf "%.6e", $9 }' "$d/linklist/error.txt")
  fi
  case $kr in cubic) reach=2 ;; *) reach=3 ;; esac
  echo "$kr $k $n $hf $steps $dt $reach $l1 $(cat "$d/bgrid/times") $(cat "$d/linklist/result") \
$(cat "$d/direct/result") $same_d $same_l $l1_link $status" | awk '{
    printf "%-7s %4d %6d %7.3f %7.3f %.4e %6d %.6e %4d %-12s %-12s %-12s %-12s %9.3f %9s %9s %9s %9.3f %9s %-3s %9.3f %9s %-3s %-3s %-3s %12s %s\n",
      $1, $2, $3, $4, $4 / 4, 0.015 / $2 * $4 / 8, $5, $6, 2 * $7 * $4, $8, $9, $10, $11,
      $12, $13, $14, $15, $16, $17, $18, $19, $20, $21, $22, $23, $24, $25 }' >"$row.tmp"
  echo " $series" >"$row.series"
  mv "$row.tmp" "$row"
}

# ---- The run list, cheapest first within each kernel -------------------------------------------
powers() {  # kmax: 1 2 4 ... kmax
  k=1
  while [ "$k" -le "$1" ]; do
    echo "$k"
    k=$((2 * k))
  done
}
grown() {  # k exponent: 8 k^exponent to 3 digits
  awk -v k="$1" -v e="$2" 'BEGIN { printf "%.3g", 8 * k ^ e }'
}

# check_projection SEARCH KERNEL K: the book's h at N = 400 K, run both ways, the projection of a
# short run against the whole run (the check in tube_pareto.dat).
check_projection() {
  d=$work/${2}_$((400 * $3))_8/$1
  c=$work/check_$1_$2_$((400 * $3))
  if [ -f "$c/result" ] || [ ! -f "$d/result" ]; then return 0; fi
  steps=$((40 * $3))
  keys="n = $((400 * $3)), refine = .true., h_factor = 8, guard = 0.05, print_step = 1000000, save_step = 100000000"
  if [ "$(cut -d' ' -f3 "$d/result")" = no ]; then
    if [ "$1" = linklist ]; then short=$((steps / 10)); else short=$DIRECT_STEPS; fi
    run "$(program "$1" "$2")" "$c" "$short" "$keys" || true
    echo "$short" >"$c/steps"
    echo "$(project "$c" "$steps") $(cut -d' ' -f1,2 "$d/result")" >"$c/result"
  else
    run "$(program "$1" "$2")" "$c" "$steps" "$keys" || true
    echo "$(cut -d' ' -f1,2 "$d/result") $(cut -d' ' -f1,2 "$c/times")" >"$c/result"
  fi
}

echo "pareto: runs in $work, results in $results"
# PARETO_TABLES_ONLY=1 writes the tables and figures from the rows already in PARETO_WORK (e.g. of
# several instances run side by side, one kernel each) without running anything.
if [ "${PARETO_TABLES_ONLY:-0}" = 1 ]; then KERNELS=; fi
for kr in $KERNELS; do
  kh=$KMAX_HALF
  if [ "$kr" = cubic ]; then kh=$KMAX_HALF_CUBIC; fi
  for k in $(powers "$KMAX"); do
    n=$((400 * k))
    # At the sizes of HDX_NS the h/dx values first, then the series, then the extra values.
    extra=
    for nn in $HDX_NS; do
      if [ "$n" -eq "$nn" ]; then
        for hf in $HDX_VALUES; do setting "$kr" fixed "$k" "$hf"; done
        if [ "$kr" = cubic ]; then extra=$HDX_EXTRA; fi
      fi
    done
    setting "$kr" book "$k" 8
    if [ "$k" -gt 1 ]; then
      setting "$kr" third "$k" "$(grown "$k" 0.333333333333)"
      if [ "$k" -le "$kh" ]; then setting "$kr" half "$k" "$(grown "$k" 0.5)"; fi
    fi
    for hf in $extra; do setting "$kr" fixed "$k" "$hf"; done
  done
  if [ "$kr" = cubic ]; then
    check_projection direct cubic 8
    check_projection linklist cubic 16
    check_projection linklist cubic 64
  fi
done

# ---- Tables ------------------------------------------------------------------------------------
{
  printf '# Sod shock tube (Liu & Liu, free ends) to t = 0.2, N = 400 k on [-0.6, 0.6] (refine), h = h_dx left spacings\n'
  printf '# (dx = 0.001875/k, the dense gas; h_dx_right = h/dx of the right gas = h_dx/4); dt = 0.005/k, times h_dx/8 below 8\n'
  printf '# L1: particle-averaged over [-0.35, 0.38], each quantity at its own time level (bgrid run; direct_find = bgrid byte for byte)\n'
  printf '# neighbours: nominal count of a left particle, 2 x reach x h_dx (reach 2h cubic, 3h gauss and quintic)\n'
  printf '# times (s): wall of the process and its CPU time (user + system), one thread; proj = yes: a short run projected to the whole\n'
  printf '# same_d, same_l: bgrid'"'"'s files = direct_find'"'"'s, link_list'"'"'s (- : not run to the end); L1_rho_link: link_list'"'"'s own L1 rho\n'
  printf '# kernel k N h_dx h_dx_right h steps dt neighbours L1_rho L1_p L1_v L1_e wall_bgrid cpu_bgrid total_bgrid search_bgrid wall_linklist cpu_linklist proj_l wall_direct cpu_direct proj_d same_d same_l L1_rho_link status series\n'
  for f in "$rows"/*; do
    case $f in *.series | *.tmp) continue ;; esac
    printf '%s %s\n' "$(cat "$f")" "$(tr -d '\n' <"$f.series" | sed 's/^ //; s/ /,/g')"
  done | sort -k1,1 -k3,3n -k4,4n
} >"$hdx"

# The front of each search: over the settings sorted by time, those that lower the best L1 rho so
# far; then the best L1 rho within a few time budgets, read off the fronts.
pareto=$results/tube_pareto.dat
fronts=$work/fronts
for s in bgrid linklist direct; do
  awk -v s="$s" '!/^#/ && $10 != "-" {
      if (s == "bgrid") { c = $15; w = $14; p = "no" }
      else if (s == "linklist") { c = $19; w = $18; p = $20 }
      else { c = $22; w = $21; p = $23 }
      if (c == "-") c = w
      print c, w, $10, $1, $3, $4, p }' "$hdx" | sort -g -k1,1 |
    awk -v s="$s" 'BEGIN { best = 1e300 } $3 + 0 < best { best = $3 + 0
      printf "%-8s %10.3f %10.3f %.6e %-7s %6d %7.3f %s\n", s, $1, $2, $3, $4, $5, $6, $7 }' \
    >"$fronts.$s"
done
{
  printf '# Pareto front of each search over the settings of tube_hdx.dat: on it, a setting that no faster\n'
  printf '# setting of the same search beats in L1 rho; time = CPU s of the whole run, one thread; proj = yes: projected\n'
  printf '# search cpu_s wall_s L1_rho kernel N h_dx proj\n'
  for s in bgrid linklist direct; do
    cat "$fronts.$s"
    printf '\n\n'
  done
  for c in "$work"/check_*/result; do
    [ -f "$c" ] || continue
    name=$(basename "$(dirname "$c")")
    awk -v nm="$name" '{ printf "# projection check %s: projected wall %s s, CPU %s s; the whole run: wall %s s, CPU %s s\n", nm, $1, $2, $3, $4 }' "$c"
  done
  printf '# best L1 rho within a time budget (CPU s): search budget L1_rho kernel N h_dx proj\n'
  for s in bgrid linklist direct; do
    for b in 1 3 10 30 100 300 1000 3000; do
      awk -v s="$s" -v b="$b" '$2 + 0 <= b + 0 { l = $4; r = $5 " " $6 " " $7 " " $8 }
        END { if (l == "") printf "#B %-8s %5d -\n", s, b; else printf "#B %-8s %5d %s %s\n", s, b, l, r }' \
        "$fronts.$s"
    done
  done
} >"$pareto"

# ---- Figures -----------------------------------------------------------------------------------
if command -v gnuplot >/dev/null 2>&1; then
  (cd "$results" && gnuplot "$here/tube_pareto.gp")
  echo "pareto: figures written"
else
  echo "pareto: gnuplot not found, no figures (apt-get install gnuplot-nox)"
fi
echo "pareto: done ($results)"
