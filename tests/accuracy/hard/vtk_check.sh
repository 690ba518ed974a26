#!/bin/sh
# Validates the VTK XML files of a run (namelist vtk = .true.) with xmllint.
#
#   vtk_check.sh WORK POINTS SAVES
#
# WORK holds sph.pvd and its .vtu files. Checks: every file is well-formed XML; sph.pvd lists
# SAVES data sets, each file existing; every .vtu has one Piece with NumberOfPoints = POINTS and
# NumberOfCells = POINTS, POINTS coordinate triples, and the point arrays density, pressure,
# internal_energy, velocity (3 components), mass, smoothing_length and type with POINTS values
# each (3 POINTS for velocity). Exit status 77 (the test's skip code) without xmllint.
set -u
if ! command -v xmllint >/dev/null 2>&1; then
  echo "vtk_check.sh: SKIPPED: xmllint not found (Debian package libxml2-utils)"
  exit 77
fi
work=$1
points=$2
saves=$3
fail=0
bad() {
  echo "vtk_check.sh: FAILED: $*"
  fail=1
}
count() {  # count FILE ARRAY-XPATH: number of whitespace-separated values in the array
  xmllint --xpath "string($2)" "$1" | wc -w | tr -d ' '
}

pvd=$work/sph.pvd
[ -f "$pvd" ] || { echo "vtk_check.sh: FAILED: no $pvd"; exit 1; }
xmllint --noout "$pvd" || bad "$pvd is not well-formed"
listed=$(xmllint --xpath 'count(/VTKFile[@type="Collection"]/Collection/DataSet)' "$pvd")
[ "$listed" = "$saves" ] || bad "sph.pvd lists $listed data sets, expected $saves"
files=$(xmllint --xpath '/VTKFile/Collection/DataSet/@file' "$pvd" | sed 's/ *file="\([^"]*\)"/\1 /g')
for f in $files; do
  vtu=$work/$f
  [ -f "$vtu" ] || { bad "sph.pvd lists $f, which is missing"; continue; }
  xmllint --noout "$vtu" || { bad "$f is not well-formed"; continue; }
  piece=/VTKFile[@type=\"UnstructuredGrid\"]/UnstructuredGrid/Piece
  [ "$(xmllint --xpath "count($piece)" "$vtu")" = 1 ] || bad "$f: not one Piece"
  np=$(xmllint --xpath "string($piece/@NumberOfPoints)" "$vtu")
  nc=$(xmllint --xpath "string($piece/@NumberOfCells)" "$vtu")
  [ "$np" = "$points" ] || bad "$f: NumberOfPoints $np, expected $points"
  [ "$nc" = "$points" ] || bad "$f: NumberOfCells $nc, expected $points"
  n=$(count "$vtu" "$piece/Points/DataArray[@NumberOfComponents=3]")
  [ "$n" = $((3 * points)) ] || bad "$f: $n coordinates, expected $((3 * points))"
  for a in density pressure internal_energy mass smoothing_length type velocity; do
    want=$points
    [ "$a" = velocity ] && want=$((3 * points))
    n=$(count "$vtu" "$piece/PointData/DataArray[@Name=\"$a\"]")
    [ "$n" = "$want" ] || bad "$f: array $a has $n values, expected $want"
  done
  for a in connectivity offsets types; do
    n=$(count "$vtu" "$piece/Cells/DataArray[@Name=\"$a\"]")
    [ "$n" = "$points" ] || bad "$f: cell array $a has $n values, expected $points"
  done
  echo "vtk_check.sh: $f: $np points, arrays checked"
done
[ "$fail" -eq 0 ] && echo "vtk_check.sh: ok ($listed files)"
exit "$fail"
