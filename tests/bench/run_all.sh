#!/usr/bin/env bash
# Runs the benchmarks and draws their figures: one command for every table and
# figure of tests/bench/README.md.
#
#   tests/bench/run_all.sh [options] BUILD_DIR [section...]
#
# Sections (default: all of them, in this order):
#   pairs1d pairs2d pairs3d   the pair-search benchmark on the 1-, 2- and 3-D sets (pairs: all three)
#   shock_tube cavity         the paper's parameter studies with the legacy_sph drivers (paper: both)
#   plots                     the figures, from the tables that exist
#   profile                   perf profiles of bgrid on the sets of the performance targets
#
# Options:
#   --quick          tiny sizes and steps, for the smoke tests (ctest -R bench)
#   --results DIR    tables and figures (default: tests/bench/results; with --quick:
#                    BUILD_DIR/bench_quick/results)
#   --work DIR       runs, logs and finished units (default: BUILD_DIR/bench_work, with --quick
#                    BUILD_DIR/bench_quick/work)
#   --fresh          measure the chosen sections again instead of reusing finished units
#   --pair-limit S   pair search: a legacy call predicted over S seconds is timed on a prefix and
#                    extrapolated (default 60)
#   --run-limit S    paper study: a driver run predicted over S seconds is shortened to fewer
#                    steps and extrapolated per step (default 300)
#   --note TEXT      a remark on the conditions of the measurement (e.g. a shared machine),
#                    kept with every unit measured in this run and printed in the table headers
#   --plan           print the units and the expected time, run nothing
#
# The work is split into units (one point set, or one driver run). A finished unit is kept in
# the work folder with the checksum of its program and its options, so that an interrupted run
# resumes where it stopped, and a rebuilt program is measured again. The expected time comes from
# tests/bench/expected_times.txt (the wall time of every unit in a reference run); each run writes
# the times it measured to WORK/unit_times.txt, which can replace that file.
#
# The script needs bash, awk, md5sum, gnuplot and the programs of the CMake target
# bgrid_benchmarks (cmake --build BUILD_DIR --target bgrid_benchmarks).
set -euo pipefail

script_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source_dir=$(cd "$script_dir/../.." && pwd)

usage() {
  sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d; s/^# \{0,1\}//' >&2
  exit 2
}

quick=0 fresh=0 plan=0 note="" results="" work="" pair_limit="" run_limit="" build_dir="" sections=()
while (($#)); do
  case "$1" in
    --quick) quick=1 ;;
    --fresh) fresh=1 ;;
    --plan) plan=1 ;;
    --note) note=${2:?--note needs a text}; shift ;;
    --results) results=${2:?--results needs a folder}; shift ;;
    --work) work=${2:?--work needs a folder}; shift ;;
    --pair-limit) pair_limit=${2:?--pair-limit needs seconds}; shift ;;
    --run-limit) run_limit=${2:?--run-limit needs seconds}; shift ;;
    -h | --help) usage ;;
    -*) echo "run_all.sh: unknown option $1" >&2; usage ;;
    *)
      if [[ -z $build_dir ]]; then build_dir=$1; else sections+=("$1"); fi
      ;;
  esac
  shift
done
[[ -n $build_dir ]] || usage
build_dir=$(cd "$build_dir" && pwd)
if ((quick)); then
  results=${results:-$build_dir/bench_quick/results}
  work=${work:-$build_dir/bench_quick/work}
  # So small that the quick runs take the shortening and the model paths too.
  run_limit=${run_limit:-0.0005}
else
  results=${results:-$script_dir/results}
  work=${work:-$build_dir/bench_work}
fi
pair_limit=${pair_limit:-60}
# Paper study: a driver run shorter than this (wall clock, seconds) is made five times and the
# median (by whole-run time) is kept.
repeat_below=2
run_limit=${run_limit:-300}
mkdir -p "$results" "$work"
results=$(cd "$results" && pwd)
work=$(cd "$work" && pwd)

((${#sections[@]})) || sections=(pairs shock_tube cavity plots profile)
expanded=()
for s in "${sections[@]}"; do
  case "$s" in
    pairs) expanded+=(pairs1d pairs2d pairs3d) ;;
    paper) expanded+=(shock_tube cavity) ;;
    pairs1d | pairs2d | pairs3d | shock_tube | cavity | plots | profile) expanded+=("$s") ;;
    *) echo "run_all.sh: unknown section '$s'" >&2; usage ;;
  esac
done
sections=("${expanded[@]}")

bench_bin=$build_dir/tests/bench
sph_bin=$build_dir/legacy_sph
for f in "$bench_bin"/bgrid_bench_pairs_{1,2,3}d "$sph_bin"/{shock_tube,shear_cavity}_{direct,linklist,bgrid}; do
  if [[ ! -x $f ]]; then
    echo "run_all.sh: $f is missing; build it with: cmake --build $build_dir --target bgrid_benchmarks" >&2
    exit 1
  fi
done
command -v gnuplot >/dev/null || { echo "run_all.sh: gnuplot is missing (Debian: gnuplot-nox)" >&2; exit 1; }

# ----------------------------------------------------------------------------------------------
# Clock, progress, expected times.

now() { date +%s.%N; }
start_time=$(now)
elapsed() { awk -v a="$start_time" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }
clock() { awk -v s="$1" 'BEGIN { s = int(s + 0.5); printf "%d:%02d:%02d", s / 3600, (s % 3600) / 60, s % 60 }'; }
say() { printf '[%s] %s\n' "$(clock "$(elapsed)")" "$*" >&2; }
die() { say "FAILED: $*"; exit 1; }

expected_file=$script_dir/expected_times.txt
if ((quick)) || [[ ! -f $expected_file ]]; then expected_file=/dev/null; fi
unit_times=$work/unit_times.txt
# expected <unit> <default>: the unit's seconds in the reference run.
expected() {
  awk -v u="$1" -v d="$2" '$1 == u { t = $2 } END { print (t == "" ? d : t) }' "$expected_file"
}

md5() { md5sum "$1" | cut -d' ' -f1; }
declare -A program_md5
program_key() {
  [[ -n ${program_md5[$1]:-} ]] || program_md5[$1]=$(md5 "$1")
  echo "${program_md5[$1]}"
}

# ----------------------------------------------------------------------------------------------
# Units: the list of work, each with a name, the section, and the expected seconds.

units=() unit_section=()
add_unit() { units+=("$1"); unit_section+=("$2"); }

pair_sets() { "$bench_bin/bgrid_bench_pairs_$1d" --list $( ((quick)) && echo --quick); }
declare -A set_dim
for d in 1 2 3; do for set in $(pair_sets $d); do set_dim[$set]=$d; done; done
pairs_exe_of_set() { echo "$bench_bin/bgrid_bench_pairs_${set_dim[$1]}d"; }

# The paper's cases (Tables 1 and 2): particles per case (shock tube: all; cavity: per side),
# steps, and division counts (cavity: per side).
if ((quick)); then
  shock_cases=(100 200) shock_steps=(5 5) shock_divisions=(2 8)
  cavity_cases=(10 20) cavity_steps=(3 2) cavity_divisions=(2 4)
else
  shock_cases=(100 1000 10000) shock_steps=(1000 1000 1000) shock_divisions=(2 4 6 8 16 32 64 128 256)
  cavity_cases=(50 100 200 1000) cavity_steps=(1000 1000 1000 10) cavity_divisions=(2 4 8 16 32 64 128)
fi

particles_of() { if [[ $1 == shock_tube ]]; then echo "$2"; else echo $(($2 * $2 + 8 * $2)); fi; }
steps_of() {
  local scene=$1 n=$2 i
  if [[ $scene == shock_tube ]]; then
    for i in "${!shock_cases[@]}"; do [[ ${shock_cases[$i]} == "$n" ]] && echo "${shock_steps[$i]}"; done
  else
    for i in "${!cavity_cases[@]}"; do [[ ${cavity_cases[$i]} == "$n" ]] && echo "${cavity_steps[$i]}"; done
  fi
  return 0
}
program_of() { echo "$sph_bin/$( [[ $1 == shock_tube ]] && echo shock_tube || echo shear_cavity)_$2"; }
# record_file <scene> <n> <method> <div> <threads>: the record of that run.
record_file() { echo "$work/paper/records/$1_$2_$3_$4_$5.rec"; }

# The runs of one case, in the order they are made: bgrid with the automatic divisions first
# (the model of an unaffordable direct_find needs its non-search time), the sweep, the automatic
# choice on 2 threads, link_list, direct_find.
case_runs() {
  local scene=$1 divisions=$2 d
  echo "bgrid auto 1"
  for d in $divisions; do echo "bgrid $d 1"; done
  echo "bgrid auto 2"
  echo "linklist - 1"
  echo "direct - 1"
}

for s in "${sections[@]}"; do
  case "$s" in
    pairs?d)
      for set in $(pair_sets "${s:5:1}"); do add_unit "pairs:$set" "$s"; done
      ;;
    shock_tube | cavity)
      if [[ $s == shock_tube ]]; then cases=("${shock_cases[@]}") divs="${shock_divisions[*]}"; else
        cases=("${cavity_cases[@]}") divs="${cavity_divisions[*]}"; fi
      for n in "${cases[@]}"; do
        while read -r method d threads; do add_unit "run:$s:$n:$method:$d:$threads" "$s"; done \
          < <(case_runs "$s" "$divs")
      done
      ;;
    plots) add_unit "plots" plots ;;
    profile) add_unit "profile" profile ;;
  esac
done

unit_default() { case "$1" in pairs:*) echo 60 ;; run:*) echo 30 ;; profile) echo 60 ;; *) echo 5 ;; esac; }

# The keys that mark a finished unit: the checksum of its program and the options that change
# its result. unit_key <unit>; unit_key_file <unit>.
pairs_options() {
  local o=(--limit "$pair_limit")
  ((quick)) && o+=(--quick)
  echo "${o[*]}"
}
unit_key() {
  local u=$1 f
  IFS=: read -r -a f <<<"$u"
  case "${f[0]}" in
    pairs) echo "$(program_key "$(pairs_exe_of_set "${f[1]}")") $(pairs_options)" ;;
    run) echo "$(program_key "$(program_of "${f[1]}" "${f[3]}")") limit=$run_limit quick=$quick" ;;
    *) echo "-" ;;
  esac
}
unit_key_file() {
  local u=$1 f
  IFS=: read -r -a f <<<"$u"
  case "${f[0]}" in
    pairs) echo "$work/pairs/${f[1]}.key" ;;
    run) echo "$(record_file "${f[1]}" "${f[2]}" "${f[3]}" "${f[4]}" "${f[5]}").key" ;;
    *) echo /nonexistent ;;
  esac
}
unit_finished() {
  local kf
  ((fresh)) && return 1
  kf=$(unit_key_file "$1")
  [[ -f $kf && $(cat "$kf") == "$(unit_key "$1")" ]]
}

total_expected=0 reused=0
for u in "${units[@]}"; do
  if unit_finished "$u"; then reused=$((reused + 1)); continue; fi
  total_expected=$(awk -v a="$total_expected" -v b="$(expected "$u" "$(unit_default "$u")")" \
    'BEGIN { print a + b }')
done

if ((plan)); then
  for i in "${!units[@]}"; do
    printf '%-12s %-48s %8.1f s\n' "${unit_section[$i]}" "${units[$i]}" \
      "$(expected "${units[$i]}" "$(unit_default "${units[$i]}")")"
  done
  echo "expected in total: $(clock "$total_expected") (h:mm:ss) for ${#units[@]} units, before" \
    "finished ones are reused"
  exit 0
fi

if [[ $expected_file == /dev/null ]]; then
  basis="no reference times: $(unit_default pairs:) s per point set and $(unit_default run:) s per run assumed"
else
  basis="from the reference times of tests/bench/$(basename "$expected_file")"
fi
say "sections: ${sections[*]}; ${#units[@]} units, $reused of them finished earlier and reused;" \
  "expected $(clock "$total_expected") (h:mm:ss; $basis)"
say "results: $results; work: $work"

done_units=0 remaining_expected=$total_expected
# unit_reused <unit>: progress line of a unit finished earlier.
unit_reused() {
  done_units=$((done_units + 1))
  say "($done_units/${#units[@]}) $1: finished earlier, reused"
}
# unit_done <unit> <seconds taken>: progress line, unit time record.
unit_done() {
  local u=$1 took=$2 exp
  exp=$(expected "$u" "$(unit_default "$u")")
  done_units=$((done_units + 1))
  remaining_expected=$(awk -v a="$remaining_expected" -v b="$exp" 'BEGIN { r = a - b; print r < 0 ? 0 : r }')
  say "($done_units/${#units[@]}) $u: $(printf '%.1f' "$took") s (expected $(printf '%.1f' "$exp") s);" \
    "about $(clock "$remaining_expected") left"
  if ! awk -v u="$u" '$1 == u { found = 1 } END { exit !found }' "$unit_times" 2>/dev/null; then
    printf '%s %.1f\n' "$u" "$took" >>"$unit_times"
  else
    awk -v u="$u" -v t="$took" '$1 == u { $2 = sprintf("%.1f", t) } 1' "$unit_times" >"$unit_times.new"
    mv "$unit_times.new" "$unit_times"
  fi
}

# ----------------------------------------------------------------------------------------------
# Section: the pair-search benchmark, one unit per point set.

pairs_section() {
  local dim=$1 exe=$bench_bin/bgrid_bench_pairs_$1d dir=$work/pairs set key t0 opts
  mkdir -p "$dir"
  read -r -a opts <<<"$(pairs_options)"
  for set in $(pair_sets "$dim"); do
    if unit_finished "pairs:$set"; then
      unit_reused "pairs:$set"
      continue
    fi
    key=$(unit_key "pairs:$set")
    t0=$(now)
    rm -f "$dir/$set.key"
    unit_env "$dir/$set.env.tmp" "pair limit $pair_limit s"
    if ! "$exe" "${opts[@]}" --set "$set" --pairs "$dir/$set.pairs.tmp" --sweep "$dir/$set.sweep.tmp" \
      2> >(tee "$dir/$set.log" | sed 's/^/    /' >&2); then
      die "bgrid_bench_pairs_${dim}d --set $set (log: $dir/$set.log)"
    fi
    mv "$dir/$set.pairs.tmp" "$dir/$set.pairs"
    mv "$dir/$set.sweep.tmp" "$dir/$set.sweep"
    mv "$dir/$set.env.tmp" "$dir/$set.env"
    echo "$key" >"$dir/$set.key"
    unit_done "pairs:$set" "$(awk -v a="$t0" -v b="$(now)" 'BEGIN { print b - a }')"
  done
}

# The tables pairs.txt and pairs_sweep.txt from every finished set, in the order of the sets.
assemble_pairs() {
  local dir=$work/pairs out=$results/pairs.txt sweep=$results/pairs_sweep.txt d set files=() sweeps=()
  local envs=()
  for d in 1 2 3; do
    for set in $(pair_sets "$d"); do
      if [[ -f $dir/$set.key ]]; then
        files+=("$dir/$set.pairs") sweeps+=("$dir/$set.sweep") envs+=("$dir/$set.env")
      fi
    done
  done
  ((${#files[@]})) || return 0
  {
    echo "# pair-search benchmark (tests/bench/bench_pairs.cpp): one row per set and method"
    "$bench_bin/bgrid_bench_pairs_1d" --flags --limit "$pair_limit" | sed 1d
    echo "# $(machine_line "${envs[@]}")"
    awk 'FNR == 1 && NR != 1 { next } 1' "${files[@]}"
  } >"$out"
  {
    echo "# bgrid on 1 thread against the divisions per axis (requested, and used after the"
    echo "# finder's caps); 'skipped': estimated over the sweep's candidate budget; 'auto': the"
    echo "# automatic choice. Every measured row has the automatic row's pairs, bit for bit."
    echo "# $(machine_line "${envs[@]}")"
    awk 'FNR == 1 && NR != 1 { next } 1' "${sweeps[@]}"
  } >"$sweep"
  say "wrote $out and $sweep"
}

# The source tree the build was configured from (its commit is the one measured).
build_source=$(awk -F= '/^CMAKE_HOME_DIRECTORY:/ { print $2 }' "$build_dir/CMakeCache.txt" 2>/dev/null || true)
build_source=${build_source:-$source_dir}
commit_line() {
  local c
  c=$(git -C "$build_source" rev-parse --short HEAD 2>/dev/null || echo unknown)
  # The tables and figures this script writes do not count: a run that resumes after some are
  # written measures the same program.
  git -C "$build_source" diff --quiet HEAD -- cpp fortran legacy_sph tests/bench \
    ':(exclude)tests/bench/results' ':(exclude)tests/bench/README.md' 2>/dev/null ||
    c="$c (with uncommitted changes)"
  echo "$c"
}
build_commit=$(commit_line)
cpu_line() {
  local cpu
  cpu=$(awk -F': ' '/^model name/ { print $2; exit }' /proc/cpuinfo 2>/dev/null || true)
  echo "${cpu:-unknown CPU}, $(nproc) cores"
}
# unit_env <file> <limit>: the conditions of a unit's measurement, kept beside its result: the
# commit of the build, the time (UTC), the load average before it, the run's --note, the limit.
unit_env() {
  printf '%s\t%s\t%s\t%s\t%s\n' "$build_commit" "$(date -u +%Y-%m-%dT%H:%MZ)" \
    "$(cut -d' ' -f1 /proc/loadavg 2>/dev/null || echo -)" "${note:--}" "$2" >"$1"
}
# machine_line <env files...>: one header line from the units' conditions (the current ones for
# units measured before they were kept).
machine_line() {
  local cpu
  cpu=$(cpu_line)
  {
    for f in "$@"; do
      if [[ -f $f ]]; then cat "$f"; else
        printf '%s\t%s\t%s\t%s\n' "$build_commit" "$(date -u +%Y-%m-%dT%H:%MZ)" - "${note:--}"; fi
    done
    (($#)) || printf '%s\t%s\t%s\t%s\n' "$build_commit" "$(date -u +%Y-%m-%dT%H:%MZ)" - "${note:--}"
  } | awk -F'\t' -v cpu="$cpu" '
    !($1 in c) { c[$1] = 1; cs = cs (cs == "" ? "" : ", ") $1 }
    first == "" || $2 < first { first = $2 }
    last == "" || $2 > last { last = $2 }
    $3 != "-" { if (lo == "" || $3 < lo) lo = $3; if (hi == "" || $3 > hi) hi = $3 }
    $4 != "-" && !($4 in n) { n[$4] = 1; ns = ns (ns == "" ? "" : "; ") $4 }
    $5 != "" && !($5 in l) { l[$5] = 1; ls = ls (ls == "" ? "" : ", ") $5 }
    END {
      printf "machine: %s; commit %s; measured %s", cpu, cs, first
      if (last != first) printf " to %s", last
      if (lo != "") printf "; load average before a unit %s to %s", lo, hi
      if (ls != "") printf "; %s", ls
      if (ns != "") printf "\n# note: %s", ns
      printf "\n"
    }'
}

# ----------------------------------------------------------------------------------------------
# Section: the paper's parameter studies with the real drivers.
#
# A record holds one run, extrapolated to the case's full step count where it was shortened:
#   scene case particles method threads divisions steps steps_run search_s total_s wall_s timing
#   checksum
# timing: measured; per_step_from_<s> (s steps run, times scaled by steps/s; the start-up, i.e.
# wall minus total, kept once); model_N2_from_<case> (direct_find only, when one step is over
# the limit: its per-step search time at the previous case scaled by the square of the particle
# count, plus the rest of the step and the start-up of this case's bgrid run).


# drive <dir> <scene> <n> <method> <divisions> <threads> <steps>: one run of a driver in <dir>;
# prints "search_s total_s wall_s checksum". The output files are removed after the checksum.
drive() {
  local dir=$1 scene=$2 n=$3 method=$4 div=$5 threads=$6 steps=$7 program t0 t1 status=0
  program=$(program_of "$scene" "$method")
  rm -rf "$dir" && mkdir -p "$dir/data"
  if [[ $scene == shock_tube ]]; then
    echo "&run n = $n, dt = 0.00015, steps = $steps, output_dir = 'data' /" >"$dir/run.nml"
  else
    echo "&run n = $n, steps = $steps, output_dir = 'data' /" >"$dir/run.nml"
  fi
  t0=$(now)
  (
    cd "$dir"
    unset BGRID_DIVISIONS
    [[ $div != auto && $div != - ]] && export BGRID_DIVISIONS=$div
    export OMP_NUM_THREADS=$threads
    exec "$program" run.nml >run.log 2>&1 </dev/null
  ) || status=$?
  t1=$(now)
  local search total
  search=$(awk '$1 == "time:" && $2 == "neighbour_search" { print $3 }' "$dir/run.log")
  total=$(awk '$1 == "time:" && $2 == "total" { print $3 }' "$dir/run.log")
  if ((status)) || [[ -z $search || -z $total ]] || grep -q '>>> ERROR\|>>> Error' "$dir/run.log"; then
    tail -20 "$dir/run.log" >&2
    die "$(basename "$program") $(cat "$dir/run.nml") (BGRID_DIVISIONS=$div, OMP_NUM_THREADS=$threads): exit status $status (log: $dir/run.log)"
  fi
  local sum
  sum=$(cd "$dir/data" && cat f_xv.dat f_state.dat f_other.dat | md5sum | cut -d' ' -f1)
  rm -rf "$dir/data"
  echo "$search $total $(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.6f", b - a }') $sum"
}


paper_section() {
  local scene=$1 cases divs n method d threads
  mkdir -p "$work/paper/records" "$work/paper/runs"
  if [[ $scene == shock_tube ]]; then cases=("${shock_cases[@]}") divs="${shock_divisions[*]}"; else
    cases=("${cavity_cases[@]}") divs="${cavity_divisions[*]}"; fi
  local previous=""
  for n in "${cases[@]}"; do
    while read -r method d threads; do
      paper_unit "$scene" "$n" "$method" "$d" "$threads" "$previous"
    done < <(case_runs "$scene" "$divs")
    previous=$n
  done
}

# paper_unit <scene> <n> <method> <div> <threads> <previous case or "">
paper_unit() {
  local scene=$1 n=$2 method=$3 div=$4 threads=$5 prev=$6
  local unit="run:$scene:$n:$method:$div:$threads" rec key program steps particles t0
  rec=$(record_file "$scene" "$n" "$method" "$div" "$threads")
  program=$(program_of "$scene" "$method")
  steps=$(steps_of "$scene" "$n")
  particles=$(particles_of "$scene" "$n")
  if unit_finished "$unit"; then
    unit_reused "$unit"
    return
  fi
  key=$(unit_key "$unit")
  t0=$(now)
  # A check of an earlier, shortened direct_find would be compared with this run's steps.
  rm -f "$rec.key" "$rec.check"
  unit_env "$rec.env.tmp" "run limit $run_limit s"
  local dir=$work/paper/runs/${scene}_${n}_${method}_${div}_${threads}
  local per_step_pred="" full_pred="" prev_rec=""
  # A prediction from the previous case of the same run: per-step time times (N / N_prev)^2,
  # exact for direct_find and an upper bound for the others.
  if [[ -n $prev ]]; then
    prev_rec=$(record_file "$scene" "$prev" "$method" "$div" "$threads")
    if [[ -f $prev_rec ]]; then
      per_step_pred=$(awk -v p="$particles" -v q="$(particles_of "$scene" "$prev")" \
        '{ printf "%.6g", $10 / $7 * (p / q) ^ 2 }' "$prev_rec")
      full_pred=$(awk -v s="$per_step_pred" -v n="$steps" 'BEGIN { printf "%.6g", s * n }')
    fi
  fi
  local line search total wall sum steps_run timing
  if [[ $method == direct && -n $per_step_pred ]] && awk -v a="$per_step_pred" -v l="$run_limit" 'BEGIN { exit !(a > l) }'; then
    # One step of direct_find is over the limit: the N^2 model.
    local brec
    brec=$(record_file "$scene" "$n" bgrid auto 1)
    [[ -f $brec ]] || die "$unit: the model needs the bgrid run of the same case first"
    read -r search total wall < <(awk -v p="$particles" -v q="$(particles_of "$scene" "$prev")" \
      -v steps="$steps" 'FNR == NR { prev_search_step = $9 / $7; next }
      { rest_step = ($10 - $9) / $7; startup = $11 - $10
        s = prev_search_step * (p / q) ^ 2 * steps; t = s + rest_step * steps
        printf "%.6f %.6f %.6f\n", s, t, t + startup }' "$prev_rec" "$brec")
    steps_run=0 timing="model_N2_from_$prev" sum="-"
    say "$unit: one step predicted at $(printf '%.3g' "$per_step_pred") s, over the $run_limit s" \
      "limit: modelled (N^2 from case $prev)"
  else
    steps_run=$steps
    if [[ -z $full_pred ]] || awk -v a="$full_pred" -v l="$run_limit" 'BEGIN { exit !(a > l / 4) }'; then
      # Probe one step to see whether the whole run fits the limit.
      line=$(drive "$dir" "$scene" "$n" "$method" "$div" "$threads" 1)
      local probe_step
      probe_step=$(echo "$line" | awk '{ print $2 }')
      steps_run=$(awk -v t="$probe_step" -v n="$steps" -v l="$run_limit" \
        'BEGIN { if (t * n <= l) print n; else { s = int(l / t); print s < 1 ? 1 : (s > n ? n : s) } }')
    fi
    if [[ $steps_run == 1 && -n ${line:-} && $steps != 1 ]]; then
      :  # the probe is the run
    else
      line=$(drive "$dir" "$scene" "$n" "$method" "$div" "$threads" "$steps_run")
    fi
    timing=measured
    if ((steps_run == steps)) && awk -v w="$(echo "$line" | awk '{ print $3 }')" -v r="$repeat_below" \
      'BEGIN { exit !(w < r) }'; then
      # A short run is at the mercy of anything else on the machine: the median of five.
      local lines=$line k
      for k in 2 3 4 5; do lines+=$'\n'$(drive "$dir" "$scene" "$n" "$method" "$div" "$threads" "$steps"); done
      [[ $(echo "$lines" | awk '{ print $4 }' | sort -u | wc -l) == 1 ]] ||
        die "$unit: the repeated runs wrote different output files"
      line=$(echo "$lines" | sort -g -k2,2 | sed -n 3p)
      timing=median_of_5
    fi
    read -r search total wall sum <<<"$line"
    if ((steps_run < steps)); then
      timing="per_step_from_$steps_run"
      read -r search total wall < <(awk -v s="$search" -v t="$total" -v w="$wall" -v r="$steps_run" \
        -v n="$steps" 'BEGIN { printf "%.6f %.6f %.6f\n", s * n / r, t * n / r, w - t + t * n / r }')
      say "$unit: shortened to $steps_run of $steps steps (one step took $(printf '%.3g' \
        "$(awk -v t="$total" -v n="$steps" 'BEGIN { print t / n }')") s), extrapolated per step"
    fi
  fi
  printf '%s %s %s %s %s %s %s %s %s %s %s %s %s\n' "$scene" "$n" "$particles" "$method" "$threads" \
    "$div" "$steps" "$steps_run" "$search" "$total" "$wall" "$timing" "$sum" >"$rec"
  # A shortened direct_find is checked against bgrid with the same steps.
  if [[ $method == direct && $steps_run != 0 && $steps_run != "$steps" ]]; then
    local check
    check=$(drive "$dir.check" "$scene" "$n" bgrid auto 1 "$steps_run")
    echo "$check" | awk '{ print $4 }' >"$rec.check"
  fi
  mv "$rec.env.tmp" "$rec.env"
  echo "$key" >"$rec.key"
  unit_done "$unit" "$(awk -v a="$t0" -v b="$(now)" 'BEGIN { print b - a }')"
}

# The records of a scene's finished runs, in the order of the units.
scene_records() {
  local scene=$1 cases divs n method d threads r
  if [[ $scene == shock_tube ]]; then cases=("${shock_cases[@]}") divs="${shock_divisions[*]}"; else
    cases=("${cavity_cases[@]}") divs="${cavity_divisions[*]}"; fi
  for n in "${cases[@]}"; do
    while read -r method d threads; do
      r=$(record_file "$scene" "$n" "$method" "$d" "$threads")
      [[ -f $r.key ]] && echo "$r"
    done < <(case_runs "$scene" "$divs")
  done
  return 0
}

# The table <scene>.txt from the finished records; fails if the output files of bgrid and
# direct_find runs of one case with the same steps differ.
assemble_paper() {
  local scene=$1 out=$results/$1.txt recs=()
  mapfile -t recs < <(scene_records "$scene")
  ((${#recs[@]})) || return 0
  local bad
  bad=$(for r in "${recs[@]}"; do
    cat "$r"
    if [[ -f $r.check ]]; then
      awk -v c="$(cat "$r.check")" '{ $4 = "bgrid"; $6 = "auto(check)"; $13 = c; print }' "$r"
    fi
  done | awk '($4 == "bgrid" || $4 == "direct") && $13 != "-" {
      k = "case " $2 " with " $8 " steps"
      if ((k in sum) && sum[k] != $13) print k ": " $4 " " $6 " differs from " who[k]
      if (!(k in sum)) { sum[k] = $13; who[k] = $4 " " $6 } }')
  [[ -z $bad ]] || die "$scene: output files differ between bgrid and direct_find runs: $bad"
  local flags_f=$build_dir/tests/bench/generated/driver_flags_Fortran.txt
  local flags_c=$build_dir/tests/bench/generated/driver_flags_CXX.txt
  {
    echo "# $scene: the legacy_sph drivers, whole run (time: total) and its neighbour search"
    echo "# ratios: this row's time / direct_find's time of the same case (the paper's measure);"
    echo "# share: neighbour search / whole run. bgrid: the drop-in, BGRID_DIVISIONS = divisions"
    echo "# per axis (auto: unset), OMP_NUM_THREADS = threads; direct_find and link_list: 1 thread."
    echo "# wall: the whole process (start-up and output included). timing: measured (one run);"
    echo "# median_of_5: a run under $repeat_below s made five times, the one of median whole-run time;"
    echo "# per_step_from_<s>: s of the steps run, times scaled by steps / s (start-up kept once);"
    echo "# model_N2_from_<case>: direct_find's search per step at that case times (N / N_case)^2,"
    echo "# plus this case's non-search step time and start-up from its bgrid auto run."
    echo "# flags: Fortran drivers ($(awk '$1 == "compiler" { $1 = ""; print }' "$flags_f" | sed 's/^ //')):" \
      "$(awk '$1 == "base" || $1 == "drivers" { $1 = ""; printf "%s", $0 }' "$flags_f" | sed 's/ -W[^ ]*//g; s/^ *//')" \
      "| bgrid library (C++):" \
      "$(awk '$1 == "base" || $1 == "bgrid" { $1 = ""; printf "%s", $0 }' "$flags_c" | sed 's/ -W[^ ]*//g; s/^ *//')"
    echo "# the output files of every bgrid run and of direct_find with the same steps are identical (checked)"
    echo "# $(machine_line "${recs[@]/%/.env}")"
    printf '%-10s %6s %9s %-11s %7s %9s %6s %9s %13s %13s %13s %12s %12s %8s %s\n' scene case \
      particles method threads divisions steps steps_run search_s total_s wall_s search_ratio \
      total_ratio share timing
    cat "${recs[@]}" | awk '
      { row[NR] = $0; if ($4 == "direct") { ds[$2] = $9; dt[$2] = $10 } }
      END {
        for (i = 1; i <= NR; i++) {
          split(row[i], f, " ")
          sr = (f[2] in ds) ? sprintf("%.6f", f[9] / ds[f[2]]) : "-"
          tr = (f[2] in dt) ? sprintf("%.6f", f[10] / dt[f[2]]) : "-"
          m = f[4] == "linklist" ? "link_list" : (f[4] == "direct" ? "direct_find" : f[4])
          printf "%-10s %6s %9s %-11s %7s %9s %6s %9s %13.6f %13.6f %13.6f %12s %12s %8.4f %s\n",
            f[1], f[2], f[3], m, f[5], f[6], f[7], f[8], f[9], f[10], f[11], sr, tr, f[9] / f[10], f[12]
        }
      }'
  } >"$out"
  say "wrote $out"
  summarise_paper
}

# paper_summary.txt: per case, direct_find, the best swept division count and the automatic
# choice, as ratios to direct_find; the paper's claims and our targets.
summarise_paper() {
  local out=$results/paper_summary.txt files=() s
  for s in shock_tube cavity; do [[ -f $results/$s.txt ]] && files+=("$results/$s.txt"); done
  ((${#files[@]})) || return 0
  {
    echo "# The paper's parameter studies, per case: direct_find's whole run, the best swept division"
    echo "# count and the automatic choice (bgrid drop-in, 1 thread; auto2: 2 threads). Ratios are"
    echo "# bgrid / direct_find of the whole run (t) or of the neighbour search (s); auto_best ="
    echo "# automatic / best swept whole run; share = search / whole run of the automatic choice;"
    echo "# floor_t = (whole run - search) of the automatic choice / direct_find's whole run: the"
    echo "# whole-run ratio if bgrid's search cost nothing (the rest of the step is the same code)."
    echo "# Paper (Kawada et al.): shock tube 10,000 below 10 % (64-128 divisions), cavity 1000 x 1000"
    echo "# below 1 % (about 32). Targets: ten times better (1 %, 0.1 %); at 200 x 200 share < 25 %."
    for s in "${files[@]}"; do
      grep -h '^# machine:\|^# note:' "$s" | sed "s/^# machine: /# machine ($(basename "$s" .txt)): /"
    done | awk '!seen[$0]++'
    awk '
      function r(a, b) { return (a == "" || b == "" || b == 0) ? "-" : sprintf("%.5f", a / b) }
      /^#/ || $1 == "scene" { next }
      { k = $1 " " $2; if (!(k in part)) { order[++n] = k; part[k] = $3 } }
      $4 == "direct_find" { dt[k] = $10; ds[k] = $9; dtim[k] = $15 }
      $4 == "bgrid" && $6 != "auto" && (!(k in bt) || $10 < bt[k]) { bt[k] = $10; bs[k] = $9; bd[k] = $6 }
      $4 == "bgrid" && $6 == "auto" && $5 == 1 { at[k] = $10; as[k] = $9 }
      $4 == "bgrid" && $6 == "auto" && $5 == 2 { a2[k] = $10 }
      END {
        f = "%-10s %6s %9s %12s %-20s %8s %9s %9s %9s %9s %9s %9s %8s %9s %-12s %s\n"
        printf f, "scene", "case", "particles", "direct_t_s", "direct_timing", "best_div", "best_t",
          "best_s", "auto_t", "auto_s", "auto_best", "auto2_t", "share", "floor_t", "claim", "target"
        for (i = 1; i <= n; i++) {
          k = order[i]; split(k, c, " ")
          claim = "-"; target = "-"
          if (c[1] == "shock_tube" && c[2] == 10000) { claim = "t<0.10"; target = "t,s<0.01" }
          if (c[1] == "cavity" && c[2] == 1000) { claim = "t<0.01"; target = "t,s<0.001" }
          if (c[1] == "cavity" && c[2] == 200) target = "share<0.25"
          printf f, c[1], c[2], part[k], (k in dt) ? sprintf("%.6g", dt[k]) : "-",
            (k in dtim) ? dtim[k] : "-", (k in bd) ? bd[k] : "-", r(bt[k], dt[k]), r(bs[k], ds[k]),
            r(at[k], dt[k]), r(as[k], ds[k]), r(at[k], bt[k]), r(a2[k], dt[k]),
            (k in at) ? sprintf("%.4f", as[k] / at[k]) : "-",
            (k in dt && k in at) ? sprintf("%.5f", (at[k] - as[k]) / dt[k]) : "-", claim, target
        }
      }' "${files[@]}"
  } >"$out"
  say "wrote $out"
}

# ----------------------------------------------------------------------------------------------
# Section: the figures.

plots_section() {
  local t0 n=0 script
  t0=$(now)
  for script in "$script_dir"/plots/*.gp; do
    if ! gnuplot -e "results='$results'" "$script" 2>"$work/$(basename "$script" .gp).log"; then
      cat "$work/$(basename "$script" .gp).log" >&2
      die "gnuplot $(basename "$script")"
    fi
    n=$((n + 1))
  done
  say "drew $(ls "$results"/*.png 2>/dev/null | wc -l) figures with $n gnuplot scripts into $results"
  unit_done plots "$(awk -v a="$t0" -v b="$(now)" 'BEGIN { print b - a }')"
}

# ----------------------------------------------------------------------------------------------
# Section: profiles of bgrid (perf, cpu-clock sampling) on the sets of the performance targets, so
# that a missed target comes with the profile that shows where the time goes.

if ((quick)); then
  profile_sets=$(pair_sets 2 | head -1)
else
  profile_sets="lattice2d_1000x1000 lattice3d_100x100x100 lattice1d_1e6 cluster2d_outliers_1e6"
fi

# The cavity driver with the drop-in at the case of the share target (200 x 200), 100 steps: where
# a step's time goes, the search against the rest of the SPH step.
profile_driver() {
  local n=200 steps=100 dir=$work/profile/cavity_run out env program
  ((quick)) && n=20 steps=5
  out=$results/profile_cavity_$n.txt env=$work/profile/cavity_$n.env
  program=$(program_of cavity bgrid)
  rm -rf "$dir" && mkdir -p "$dir/data"
  echo "&run n = $n, steps = $steps, output_dir = 'data' /" >"$dir/run.nml"
  unit_env "$env" ""
  if ! (cd "$dir" && OMP_NUM_THREADS=1 exec perf record -q -e cpu-clock -F 999 -o perf.data -- \
    "$program" run.nml >run.log 2>perf.log </dev/null); then
    say "perf record failed on $(basename "$program") (log: $dir/perf.log): no profile of it"
    return 0
  fi
  {
    echo "# profile of the cavity driver with the bgrid drop-in: perf record -e cpu-clock -F 999 of"
    echo "# $(basename "$program") with &run n = $n, steps = $steps /, 1 thread, automatic divisions"
    echo "# (set-up and output files in the samples too); the driver's own time table:"
    awk '$1 == "time:" { printf "#   %s %s %s\n", $2, $3, $4 }' "$dir/run.log"
    echo "# self time per function (dso, symbol), above 0.5 %"
    echo "# $(machine_line "$env")"
    perf report -i "$dir/perf.data" --no-children --sort dso,symbol --stdio --percent-limit 0.5 \
      -g none 2>/dev/null | awk '/^#/ || !/%/ { next } { sub(/[ -]+$/, ""); sub(/^ +/, ""); print }'
  } >"$out"
  rm -rf "$dir/data" "$dir/perf.data"
  say "wrote $out"
}

profile_section() {
  local t0 set exe data out env
  t0=$(now)
  mkdir -p "$work/profile"
  if ! command -v perf >/dev/null; then
    say "perf is missing (Debian: linux-perf): no profiles"
  else
    for set in $profile_sets; do
      exe=$(pairs_exe_of_set "$set")
      data=$work/profile/$set.data out=$results/profile_$set.txt env=$work/profile/$set.env
      unit_env "$env" ""
      # bgrid alone: the reference run (1 thread, automatic divisions), repeated for 5 s.
      if ! OMP_NUM_THREADS=1 perf record -q -e cpu-clock -F 999 -o "$data" -- "$exe" --set "$set" \
        --methods none --budget 5 --max-reps 200 $( ((quick)) && echo --quick) \
        >"$work/profile/$set.out" 2>"$work/profile/$set.log"; then
        say "perf record failed on $set (log: $work/profile/$set.log): no profile of it"
        continue
      fi
      {
        echo "# profile of bgrid on $set: perf record -e cpu-clock -F 999 of"
        echo "# $(basename "$exe") --set $set --methods none --budget 5: bgrid_find on 1 thread with"
        echo "# the automatic divisions, repeated for about 5 s; the point set's construction, the"
        echo "# pair count and the first touch of the arrays are in the samples too."
        echo "# $(awk '/bgrid, 1 thread/ { sub(/^ *\[[^]]*\] */, ""); print; exit }' "$work/profile/$set.log")"
        echo "# self time per function (dso, symbol), above 0.5 %"
        echo "# $(machine_line "$env")"
        perf report -i "$data" --no-children --sort dso,symbol --stdio --percent-limit 0.5 -g none \
          2>/dev/null | awk '/^#/ || !/%/ { next } { sub(/[ -]+$/, ""); sub(/^ +/, ""); print }'
      } >"$out"
      rm -f "$data" "$data.old"
      say "wrote $out"
    done
    profile_driver
  fi
  unit_done profile "$(awk -v a="$t0" -v b="$(now)" 'BEGIN { print b - a }')"
}

# ----------------------------------------------------------------------------------------------
# summary.md: the main tables in Markdown, from whatever tables exist (summary.awk).

write_summary() {
  local inputs=() f
  for f in pairs.txt paper_summary.txt; do
    if [[ -f $results/$f ]]; then inputs+=("$results/$f"); fi
  done
  for f in "$results"/profile_*.txt; do
    if [[ -f $f ]]; then inputs+=("$f"); fi
  done
  ((${#inputs[@]})) || return 0
  awk -f "$script_dir/summary.awk" "${inputs[@]}" >"$results/summary.md"
  say "wrote $results/summary.md"
  # A full run into tests/bench/results/ also puts the digest into the README's results section.
  if ((!quick)) && [[ $results == "$script_dir/results" ]]; then
    awk -v digest="$results/summary.md" '
      /<!-- bench-results:begin -->/ {
        print
        while ((getline line < digest) > 0) {
          if (line ~ /^# /) continue
          if (line ~ /^## /) line = "#" line
          if (!started && line == "") continue
          started = 1
          print line
        }
        skip = 1
        next
      }
      /<!-- bench-results:end -->/ { skip = 0 }
      !skip' "$script_dir/README.md" >"$script_dir/README.md.new"
    mv "$script_dir/README.md.new" "$script_dir/README.md"
    say "wrote the results section of $script_dir/README.md"
  fi
}

# ----------------------------------------------------------------------------------------------

for s in "${sections[@]}"; do
  case "$s" in
    pairs?d) pairs_section "${s:5:1}"; assemble_pairs; write_summary ;;
    shock_tube | cavity) paper_section "$s"; assemble_paper "$s"; write_summary ;;
    plots) plots_section ;;
    profile) profile_section; write_summary ;;
  esac
done
say "done: took $(clock "$(elapsed)"), expected $(clock "$total_expected"); tables and figures in $results"
