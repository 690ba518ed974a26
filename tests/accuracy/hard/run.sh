#!/bin/sh
# One run of a legacy_sph driver for the hard-case tests.
#
#   run.sh WORK PROGRAM "NAMELIST KEYS" [EXPECTED-ERROR-REGEX]
#
# Empties WORK, writes WORK/run.nml with the keys and output_dir = WORK, runs PROGRAM on it and
# keeps its screen (WORK/screen.txt) and standard error (WORK/stderr.txt). Without a regex the run
# must succeed; with one it must stop with exit status 1 and a standard error that matches it.
set -u
if [ $# -lt 3 ]; then
  echo "usage: $0 WORK PROGRAM 'NAMELIST KEYS' [EXPECTED-ERROR-REGEX]" >&2
  exit 2
fi
work=$1
program=$2
keys=$3
expect=${4:-}
rm -rf "$work"
mkdir -p "$work"
printf '&run %s, output_dir = %s /\n' "$keys" "'$work'" >"$work/run.nml"
"$program" "$work/run.nml" >"$work/screen.txt" 2>"$work/stderr.txt"
status=$?
cat "$work/stderr.txt"
if [ -z "$expect" ]; then
  if [ "$status" -ne 0 ]; then
    echo "run.sh: $program stopped with exit status $status" >&2
    exit 1
  fi
  echo "run.sh: $program ran ($keys)"
  exit 0
fi
if [ "$status" -ne 1 ]; then
  echo "run.sh: expected exit status 1 and an error matching '$expect', got status $status" >&2
  exit 1
fi
if ! grep -Eq "$expect" "$work/stderr.txt"; then
  echo "run.sh: the error does not match '$expect'" >&2
  exit 1
fi
echo "run.sh: $program stopped as expected"
