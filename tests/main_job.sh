#!/usr/bin/env bash
# The main job of tests/setup.sh run. Usage: tests/main_job.sh BUILD_DIR
#
# Runs the bundled Liu & Liu scenes twice, once with the program's own direct_find (O(N^2)) and
# once with bgrid's drop-in in its place, checks that both write the same output files byte for
# byte, and prints the wall time of the whole run and of its neighbour search.
#
#   shock tube, the book's run:     400 particles, 40 steps
#   shear cavity, the book's set-up: 40 x 40 particles (1920 with the walls), 500 steps
#   shear cavity, scaled:           200 x 200 particles (41,600 with the walls), 10 steps
#
# The runs go into BUILD_DIR/main_job/.
set -euo pipefail
build_dir=$(cd "${1:?usage: tests/main_job.sh BUILD_DIR}" && pwd)
bin=$build_dir/legacy_sph
work=$build_dir/main_job

# run <label> <program> <input|namelist>: runs in work/<label>, leaves the output there.
run() {
  local label=$1 program=$2 input=$3 dir=$work/$1
  rm -rf "$dir" && mkdir -p "$dir"
  if [[ $input == "&run"* ]]; then
    printf '%s\n' "$input" >"$dir/run.nml"
    (cd "$dir" && "$bin/$program" run.nml >run.log 2>&1)
  else
    (cd "$dir" && printf '%b' "$input" | "$bin/$program" >run.log 2>&1)
  fi
}

# part <label> <part>: seconds the run spent in that part (the program's time table).
part() { awk -v p="$2" '$1 == "time:" && $2 == p { print $3 }' "$work/$1/run.log"; }

# same <label1> <label2>: "identical" if every output file of the two runs is the same.
same() {
  local a=$work/$1/data b=$work/$2/data f
  for f in "$a"/*.dat; do
    cmp -s "$f" "$b/$(basename "$f")" || { echo "DIFFERENT ($(basename "$f"))"; return 1; }
  done
  echo "identical ($(ls "$a"/*.dat | wc -l) files)"
}

scenes=(
  "shock_tube|shock tube, book (400 particles, 40 steps)|40\n0\n"
  "shear_cavity|shear cavity, book (40 x 40, 500 steps)|500\n0\n"
  "shear_cavity|shear cavity, 200 x 200 (10 steps)|&run n = 200, steps = 10, save_step = 10 /"
)

status=0
printf '\n%-44s %-14s %12s %12s %9s  %s\n' "scene" "search" "search [s]" "run [s]" "speed-up" \
  "output files"
for i in "${!scenes[@]}"; do
  IFS='|' read -r scene title input <<<"${scenes[$i]}"
  run "$i.direct" "${scene}_direct" "$input"
  run "$i.bgrid" "${scene}_bgrid" "$input"
  d_search=$(part "$i.direct" neighbour_search) d_total=$(part "$i.direct" total)
  b_search=$(part "$i.bgrid" neighbour_search) b_total=$(part "$i.bgrid" total)
  verdict=$(same "$i.direct" "$i.bgrid") || status=1
  speedup=$(awk -v a="$d_search" -v b="$b_search" 'BEGIN { printf "%.0fx", a / b }')
  printf '%-44s %-14s %12.4f %12.4f %9s  %s\n' "$title" "direct_find" "$d_search" "$d_total" "" ""
  printf '%-44s %-14s %12.4f %12.4f %9s  %s\n' "" "bgrid drop-in" "$b_search" "$b_total" \
    "$speedup" "$verdict"
done
echo
echo "Runs, logs and output files: $work"
exit $status
