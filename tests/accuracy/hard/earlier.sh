#!/bin/sh
# Compares the steps at which two guards stopped two runs of the hard-case tests.
#
#   earlier.sh WORK-A WORK-B
#
# Reads the step of the guard's message ("... guard: step N ...") in WORK-A/stderr.txt and
# WORK-B/stderr.txt (written by run.sh) and succeeds when run A stopped at an earlier step than run
# B. Prints both messages.
set -u
if [ $# -ne 2 ]; then
  echo "usage: $0 WORK-A WORK-B" >&2
  exit 2
fi
step() { sed -n 's/^.*guard: step \([0-9][0-9]*\) .*$/\1/p' "$1/stderr.txt" | head -n 1; }
a=$(step "$1")
b=$(step "$2")
cat "$1/stderr.txt" "$2/stderr.txt"
if [ -z "$a" ] || [ -z "$b" ]; then
  echo "earlier.sh: no guard message with a step in $1 or $2" >&2
  exit 1
fi
if [ "$a" -ge "$b" ]; then
  echo "earlier.sh: $1 stopped at step $a, not before $2 (step $b)" >&2
  exit 1
fi
echo "earlier.sh: step $a before step $b"
