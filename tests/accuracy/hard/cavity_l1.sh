#!/bin/sh
# The centreline L1 of cavity runs against the reference flow, for the tests.
#
#   cavity_l1.sh TOOL REFERENCE max BOUND DIR
#   cavity_l1.sh TOOL REFERENCE falls FACTOR COARSE_DIR FINE_DIR
#
# TOOL is accuracy_cavity_error, REFERENCE the reference profiles (results/cavity_reference.dat),
# each DIR a run folder with the numbered saves f_xv_*.dat (namelist series). "max" fails unless
# the L1 of DIR (both centrelines, units of U) is at most BOUND; "falls" fails unless the L1 of
# FINE_DIR is at most FACTOR times that of COARSE_DIR. Both print the L1 they compare.
set -u
if [ $# -lt 5 ]; then
  echo "usage: $0 TOOL REFERENCE max BOUND DIR | TOOL REFERENCE falls FACTOR COARSE FINE" >&2
  exit 2
fi
tool=$1
reference=$2
mode=$3
limit=$4
shift 4

l1() {
  set -- "$1"/f_xv_*.dat
  if [ ! -f "$1" ]; then
    echo "cavity_l1.sh: no saves f_xv_*.dat in $(dirname "$1")" >&2
    exit 1
  fi
  out=$("$tool" --reference "$reference" "$@") || {
    echo "cavity_l1.sh: $tool failed on $(dirname "$1")" >&2
    exit 1
  }
  echo "$out" | sed -n 's/^centrelines L1 \([^ ]*\) .*/\1/p'
}

case $mode in
  max)
    a=$(l1 "$1") || exit 1
    echo "centreline L1 $a (bound $limit)"
    awk -v a="$a" -v b="$limit" 'BEGIN { exit !(a != "" && a + 0 <= b + 0) }' || {
      echo "cavity_l1.sh: L1 $a of $1 exceeds $limit" >&2
      exit 1
    }
    ;;
  falls)
    if [ $# -lt 2 ]; then
      echo "usage: $0 TOOL REFERENCE falls FACTOR COARSE FINE" >&2
      exit 2
    fi
    a=$(l1 "$1") || exit 1
    b=$(l1 "$2") || exit 1
    echo "centreline L1 $a (coarse) -> $b (fine), ratio $(awk -v a="$a" -v b="$b" 'BEGIN { printf "%.3f", b / a }') (bound $limit)"
    awk -v a="$a" -v b="$b" -v f="$limit" 'BEGIN { exit !(a != "" && b != "" && b + 0 <= f * a) }' || {
      echo "cavity_l1.sh: the L1 does not fall by the factor $limit from $1 to $2" >&2
      exit 1
    }
    ;;
  *)
    echo "cavity_l1.sh: unknown mode $mode (max, falls)" >&2
    exit 2
    ;;
esac
