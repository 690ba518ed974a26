#!/bin/sh
# The accuracy-against-time study (outside CTest; about 15 minutes).
#
#   tests/accuracy/study/run_study.sh BUILD [RESULTS]
#
# BUILD is a CMake build folder of the project (with tests on), RESULTS the folder of the tables
# and figures (default: tests/accuracy/results next to this script). The runs go to a temporary
# folder (STUDY_WORK to keep them elsewhere), one at a time and on one thread each, so that their
# wall times do not disturb each other.
#
# Shock tube (Sod, Liu & Liu's free ends) on the book's tube [-0.6, 0.6] at N = 400 k with the
# spacing, h and dt divided by k (namelist refine), to t = 0.2 (40 k steps), against the exact
# solution: direct_find up to k = TUBE_KMAX_DIRECT (16), link_list and bgrid up to TUBE_KMAX (128),
# and with bgrid the quintic kernel and artificial heat. Cavity (Re = 1) at n x n particles in the
# 1 mm box, dt = 5e-5 (40/n)^2 (the viscous limit), to t = 0.5 s, the centreline velocities
# averaged over t = 0.3 ... 0.5 s against the streamfunction reference: direct_find at n in
# CAVITY_NS_DIRECT ("20 30 40"), link_list and bgrid at n in CAVITY_NS ("20 30 40 60"). (At n = 80
# the book's scheme is not stable to t = 0.5 s: a particle meets a wall and the run blows up.)
#
# STUDY_PARTS (default "tube cavity") runs one part only; the other part's tables stay.
#
# Writes RESULTS/tube_l1.dat, tube_waves.dat, cavity.dat, cavity_reference.txt and the PNGs of
# plots.gp (gnuplot).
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
work=${STUDY_WORK:-$(mktemp -d)}
mkdir -p "$work"
TUBE_KMAX=${TUBE_KMAX:-128}
TUBE_KMAX_DIRECT=${TUBE_KMAX_DIRECT:-16}
CAVITY_NS=${CAVITY_NS:-20 30 40 60}
CAVITY_NS_DIRECT=${CAVITY_NS_DIRECT:-20 30 40}
STUDY_PARTS=${STUDY_PARTS:-tube cavity}
has_part() { case " $STUDY_PARTS " in *" $1 "*) return 0 ;; esac; return 1; }

for p in accuracy_tube_direct accuracy_tube_linklist accuracy_tube_bgrid \
  accuracy_tube_bgrid_quintic accuracy_tube_bgrid_heat accuracy_cavity_direct \
  accuracy_cavity_linklist accuracy_cavity_bgrid accuracy_tube_error accuracy_cavity_error \
  accuracy_cavity_reference; do
  if [ ! -x "$bin/$p" ]; then
    echo "$0: $bin/$p is missing (build the project first)" >&2
    exit 1
  fi
done

# One thread for every method (bgrid would take the OpenMP default): the comparison is per core.
OMP_NUM_THREADS=1
export OMP_NUM_THREADS

now() { date +%s.%N; }
part() { awk -v p="$2" '$1 == "time:" && $2 == p { print $3 }' "$1"; }

# run PROGRAM DIR NAMELIST-BODY: runs in DIR, prints the wall time of the process.
run() {
  mkdir -p "$2"
  printf '&run %s, output_dir = %s /\n' "$3" "'$2'" >"$2/run.nml"
  t0=$(now)
  if ! "$bin/$1" "$2/run.nml" >"$2/screen.txt" 2>"$2/stderr.txt"; then
    echo "$0: $1 failed in $2:" >&2
    cat "$2/stderr.txt" >&2
    exit 1
  fi
  t1=$(now)
  echo "$t0 $t1" | awk '{ printf "%.3f", $2 - $1 }'
}

echo "study: runs in $work, results in $results"

# ---- Shock tube ------------------------------------------------------------------------------
tube=$results/tube_l1.dat
waves=$results/tube_waves.dat
if has_part tube; then
printf '# Sod shock tube (Liu & Liu, free ends) to t = 0.2, N = 400 k, h = 0.015/k, dt = 0.005/k\n' >"$tube"
printf '# L1: particle-averaged over [-0.35, 0.38], each quantity at its own time level\n' >>"$tube"
printf '# same: the output files are byte-identical to direct_find'"'"'s at the same k (- : no direct run)\n' >>"$tube"
printf '# method kernel heat k N steps dt wall_s total_s search_s L1_rho L1_p L1_v L1_e same\n' >>"$tube"
printf '# per-wave L1 (particle-averaged): method kernel heat k N wave lo hi particles L1_rho L1_p L1_v L1_e\n' >"$waves"
fi

tube_runs() {  # method program kernel heat kmax
  k=1
  while [ "$k" -le "$5" ]; do
    n=$((400 * k))
    steps=$((40 * k))
    dt=$(awk -v k="$k" 'BEGIN { printf "%.17g", 0.005 / k }')
    dir=$work/tube_$1_$3_$4_$k
    echo "tube: $1 kernel $3 heat $4 N = $n ($steps steps)"
    wall=$(run "$2" "$dir" "n = $n, steps = $steps, refine = .true., print_step = 1000000, save_step = 100000000")
    "$bin/accuracy_tube_error" --time 0.2 --dt "$dt" --profile "$dir/profile.dat" "$dir" >"$dir/error.txt"
    same=-
    ref=$work/tube_direct_$3_$4_$k
    if [ "$1" != direct ] && [ -f "$ref/f_xv.dat" ]; then
      if cmp -s "$ref/f_xv.dat" "$dir/f_xv.dat" && cmp -s "$ref/f_state.dat" "$dir/f_state.dat"; then
        same=yes
      else
        same=no
      fi
    fi
    awk -v m="$1" -v kr="$3" -v ht="$4" -v k="$k" -v n="$n" -v s="$steps" -v dt="$dt" \
      -v wall="$wall" -v tot="$(part "$dir/screen.txt" total)" \
      -v srch="$(part "$dir/screen.txt" neighbour_search)" -v same="$same" \
      '$1 == "window" && $2 == "all" { printf "%-8s %-7s %-3s %4d %6d %6d %.6e %9.3f %9.3f %9.3f %.6e %.6e %.6e %.6e %s\n",
         m, kr, ht, k, n, s, dt, wall, tot, srch, $9, $11, $13, $15, same }' "$dir/error.txt" >>"$tube"
    awk -v m="$1" -v kr="$3" -v ht="$4" -v k="$k" -v n="$n" \
      '$1 == "window" && $2 != "all" { printf "%-8s %-7s %-3s %4d %6d %-12s %9s %9s %6d %.6e %.6e %.6e %.6e\n",
         m, kr, ht, k, n, $2, $3, $4, $6, $9, $11, $13, $15 }' "$dir/error.txt" >>"$waves"
    if [ "$k" -le 16 ]; then cp "$dir/profile.dat" "$results/tube_profile_$1_$3_$4_N$n.dat"; fi
    k=$((2 * k))
  done
}

if has_part tube; then
  tube_runs direct accuracy_tube_direct cubic off "$TUBE_KMAX_DIRECT"
  tube_runs linklist accuracy_tube_linklist cubic off "$TUBE_KMAX"
  tube_runs bgrid accuracy_tube_bgrid cubic off "$TUBE_KMAX"
  tube_runs bgrid accuracy_tube_bgrid_quintic quintic off "$TUBE_KMAX"
  tube_runs bgrid accuracy_tube_bgrid_heat cubic on "$TUBE_KMAX"
  "$bin/accuracy_tube_error" --time 0.2 --exact "$results/tube_exact.dat" "$work/tube_bgrid_cubic_off_1" >/dev/null
  # Keep only the profiles the figures show.
  find "$results" -name 'tube_profile_*.dat' ! -name 'tube_profile_bgrid_cubic_off_N400.dat' \
    ! -name 'tube_profile_bgrid_cubic_off_N6400.dat' -exec rm {} +
fi

# ---- Cavity ----------------------------------------------------------------------------------
cavity=$results/cavity.dat
if has_part cavity; then
echo "cavity: reference (streamfunction, N = 80, 160, 320)"
"$bin/accuracy_cavity_reference" --check --profiles "$results/cavity_reference.dat" \
  >"$results/cavity_reference.txt"
printf '# shear cavity Re = 1, n x n particles in the 1 mm box, h = dx = 1e-3/n, dt = 5e-5 (40/n)^2, to t = 0.5 s\n' >"$cavity"
printf '# centreline velocities (Shepard interpolation at y, x = k/20) averaged over the saves of t = 0.3 ... 0.5 s, in units of U\n' >>"$cavity"
printf '# L1 = mean over both lines; fluct: largest standard deviation over the saves; same: files identical to direct_find'"'"'s\n' >>"$cavity"
printf '# method n steps dt wall_s total_s search_s L1_u Linf_u L1_v Linf_v L1 Linf fluct max_speed same\n' >>"$cavity"
fi

cavity_runs() {  # method program "n ..."
  for n in $3; do
    dt=$(awk -v n="$n" 'BEGIN { printf "%.17g", 5e-5 * (40 / n) ^ 2 }')
    steps=$(awk -v dt="$dt" 'BEGIN { printf "%d", 0.5 / dt + 0.5 }')
    save=$((steps / 25))
    from=$((steps * 3 / 5))
    dir=$work/cavity_$1_$n
    echo "cavity: $1 n = $n ($steps steps)"
    wall=$(run "$2" "$dir" "n = $n, steps = $steps, refine = .true., print_step = 1000000, save_step = $save, series = .true., series_from = $from")
    "$bin/accuracy_cavity_error" --reference "$results/cavity_reference.dat" \
      --profile "$dir/centrelines.dat" --field "$dir/field.dat" "$dir"/f_xv_*.dat >"$dir/error.txt"
    same=-
    ref=$work/cavity_direct_$n
    if [ "$1" != direct ] && [ -f "$ref/f_xv.dat" ]; then
      if cmp -s "$ref/f_xv.dat" "$dir/f_xv.dat" && cmp -s "$ref/f_state.dat" "$dir/f_state.dat"; then
        same=yes
      else
        same=no
      fi
    fi
    awk -v m="$1" -v n="$n" -v s="$steps" -v dt="$dt" -v wall="$wall" \
      -v tot="$(part "$dir/screen.txt" total)" -v srch="$(part "$dir/screen.txt" neighbour_search)" \
      -v same="$same" '
      /^centreline u/ { l1u = $5; liu = $7 }
      /^centreline v/ { l1v = $5; liv = $7 }
      /^centrelines L1/ { l1 = $3; li = $5 }
      /^largest standard/ { fl = $7 }
      /^largest particle/ { ms = $4 }
      END { printf "%-8s %4d %6d %.6e %9.3f %9.3f %9.3f %.6e %.6e %.6e %.6e %.6e %.6e %.3e %.6e %s\n",
            m, n, s, dt, wall, tot, srch, l1u, liu, l1v, liv, l1, li, fl, ms, same }' \
      "$dir/error.txt" >>"$cavity"
    if [ "$1" = bgrid ]; then
      cp "$dir/centrelines.dat" "$results/cavity_centrelines_n$n.dat"
      if [ "$n" -eq 40 ]; then cp "$dir/field.dat" "$results/cavity_field_n40.dat"; fi
    fi
  done
}

if has_part cavity; then
  cavity_runs direct accuracy_cavity_direct "$CAVITY_NS_DIRECT"
  cavity_runs linklist accuracy_cavity_linklist "$CAVITY_NS"
  cavity_runs bgrid accuracy_cavity_bgrid "$CAVITY_NS"
fi

# ---- Figures ---------------------------------------------------------------------------------
if command -v gnuplot >/dev/null 2>&1; then
  (cd "$results" && gnuplot "$here/plots.gp")
  echo "study: figures written"
else
  echo "study: gnuplot not found, no figures (apt-get install gnuplot-nox)"
fi
echo "study: done ($results)"
