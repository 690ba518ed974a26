#!/bin/sh
# The search for the cause of the cavity's missing convergence (outside CTest): the cavity of the
# study (Re = 1, n x n particles in the 1 mm box, refine, dt = 5e-5 (40/n)^2, to t = 0.5 s), each
# variant changing one thing from the book scene, with the speed guard on (speed_guard = 10: no
# particle faster than 10 times the lid), so that a run that blows up stops with a message that
# names the particle and the step instead of running on.
#
#   tests/accuracy/study/cavity_causes.sh BUILD [RESULTS]
#
# BUILD is a CMake build folder of the project (with tests on), RESULTS the folder of the table
# (default: tests/accuracy/results next to this script) and of cavity_reference.dat, which
# run_study.sh writes (it is made here if missing). CAUSES_NS ("40 80") sizes it, CAUSES_VARIANTS
# picks variants (default: all), CAUSES_WORK keeps the runs. Variants:
#
#   book       the book scene (accuracy_cavity_bgrid)
#   no_xsph    XSPH off (scene cavity_no_xsph)
#   art_visc   Monaghan's artificial viscosity on (scene cavity_art_visc)
#   dt_half    the time step halved (namelist dt, twice the steps)
#   sound2     the sound speed doubled (namelist sound_scale = 2)
#   rows2      two rows of virtual (wall) particles (scene cavity_rows2)
#   rows3      three rows (scene cavity_rows3)
#   mirror3    three rows with no-slip (mirrored) velocities (scene cavity_rows3_mirror)
#   wall_d     the wall force's strength D scaled with the spacing (scene cavity_wall_d)
#
# Appends one line per run to RESULTS/cavity_causes.dat (written anew when CAUSES_NEW=1): variant,
# n, steps, wall time, the centreline L1 of u, v and both, Linf, the largest speed over the saves in
# units of U, and the step and message of a guard that stopped the run ("-" for a finished run).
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
work=${CAUSES_WORK:-$(mktemp -d)}
mkdir -p "$work"
CAUSES_NS=${CAUSES_NS:-40 80}
CAUSES_VARIANTS=${CAUSES_VARIANTS:-book no_xsph art_visc dt_half sound2 rows2 rows3 mirror3 wall_d}
table=$results/cavity_causes.dat

for p in accuracy_cavity_bgrid accuracy_cavity_bgrid_no_xsph accuracy_cavity_bgrid_art_visc \
  accuracy_cavity_bgrid_rows2 accuracy_cavity_bgrid_rows3 accuracy_cavity_bgrid_rows3_mirror \
  accuracy_cavity_bgrid_wall_d accuracy_cavity_error accuracy_cavity_reference; do
  if [ ! -x "$bin/$p" ]; then
    echo "$0: $bin/$p is missing (build the project first)" >&2
    exit 1
  fi
done
OMP_NUM_THREADS=1
export OMP_NUM_THREADS
now() { date +%s.%N; }

if [ ! -f "$results/cavity_reference.dat" ]; then
  "$bin/accuracy_cavity_reference" --profiles "$results/cavity_reference.dat" >/dev/null
fi
if [ "${CAUSES_NEW:-0}" = 1 ] || [ ! -f "$table" ]; then
  {
    printf '# shear cavity Re = 1, n x n, refine, to t = 0.5 s, speed_guard = 10; one change from the book scene per variant\n'
    printf '# centreline L1 as in cavity.dat (saves of t = 0.3 ... 0.5 s); max_speed over the saves in units of U\n'
    printf '# variant n steps wall_s L1_u L1_v L1 Linf max_speed stopped_at message\n'
  } >"$table"
fi

for n in $CAUSES_NS; do
  for v in $CAUSES_VARIANTS; do
    dt=$(awk -v n="$n" 'BEGIN { printf "%.17g", 5e-5 * (40 / n) ^ 2 }')
    program=accuracy_cavity_bgrid
    extra=
    case $v in
      book) ;;
      no_xsph) program=accuracy_cavity_bgrid_no_xsph ;;
      art_visc) program=accuracy_cavity_bgrid_art_visc ;;
      dt_half) dt=$(awk -v d="$dt" 'BEGIN { printf "%.17g", d / 2 }') ;;
      sound2) extra=", sound_scale = 2.0" ;;
      rows2) program=accuracy_cavity_bgrid_rows2 ;;
      rows3) program=accuracy_cavity_bgrid_rows3 ;;
      mirror3) program=accuracy_cavity_bgrid_rows3_mirror ;;
      wall_d) program=accuracy_cavity_bgrid_wall_d ;;
      *) echo "$0: unknown variant $v" >&2; exit 2 ;;
    esac
    steps=$(awk -v dt="$dt" 'BEGIN { printf "%d", 0.5 / dt + 0.5 }')
    save=$((steps / 25))
    from=$((steps * 3 / 5))
    dir=$work/${v}_$n
    rm -rf "$dir"
    mkdir -p "$dir"
    printf '&run n = %s, dt = %s, steps = %s, refine = .true., print_step = 1000, save_step = %s, series = .true., series_from = %s, speed_guard = 10.0%s, output_dir = %s /\n' \
      "$n" "$dt" "$steps" "$save" "$from" "$extra" "'$dir'" >"$dir/run.nml"
    echo "cavity causes: $v n = $n ($steps steps)"
    t0=$(now)
    status=0
    "$bin/$program" "$dir/run.nml" >"$dir/screen.txt" 2>"$dir/stderr.txt" || status=$?
    t1=$(now)
    wall=$(echo "$t0 $t1" | awk '{ printf "%.1f", $2 - $1 }')
    if [ "$status" -ne 0 ]; then
      stop=$(sed -n 's/^.*guard: step \([0-9][0-9]*\) .*$/\1/p' "$dir/stderr.txt" | head -n 1)
      msg=$(head -n 1 "$dir/stderr.txt")
      printf '%-9s %4d %6d %8s - - - - - %s "%s"\n' "$v" "$n" "$steps" "$wall" "${stop:--}" "$msg" >>"$table"
      continue
    fi
    "$bin/accuracy_cavity_error" --reference "$results/cavity_reference.dat" \
      "$dir"/f_xv_*.dat >"$dir/error.txt"
    awk -v v="$v" -v n="$n" -v s="$steps" -v wall="$wall" '
      /^centreline u/ { l1u = $5 }
      /^centreline v/ { l1v = $5 }
      /^centrelines L1/ { l1 = $3; li = $5 }
      /^largest particle/ { ms = $4 }
      END { printf "%-9s %4d %6d %8s %.3e %.3e %.3e %.3e %.3f - -\n", v, n, s, wall, l1u, l1v, l1, li, ms }' \
      "$dir/error.txt" >>"$table"
  done
done
echo "cavity causes: $table"
