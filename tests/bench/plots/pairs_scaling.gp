# Time of one pair search against the number of particles, log-log, for every method, on the
# lattice families: the O(N^2) of direct_find against the O(N) of the grids and the tree.
# Reads <results>/pairs.txt; writes pairs_scaling.png.
load sprintf("%s/common.gpi", system("dirname '" . ARG0 . "'"))

f = sprintf("%s/pairs.txt", results)
rows(family, cond) = sprintf("< awk '$2 == \"%s\" && (%s)' '%s'", family, cond, f)
cell(family, cond, col) = first(sprintf("awk '$2 == \"%s\" && (%s) { print $%d; exit }' '%s'", family, cond, col, f))

is_bgrid1 = "$6 == \"bgrid\" && $7 == 1"
is_bgrid2 = "$6 == \"bgrid\" && $7 == 2"
is_direct_m = "$6 == \"direct_find\" && $13 == \"measured\""
is_direct = "$6 == \"direct_find\""
is_direct_x = "$6 == \"direct_find\" && $13 != \"measured\""
is_link = "$6 == \"link_list\" && $13 == \"measured\""
is_link_x = "$6 == \"link_list\" && $13 != \"measured\""
is_nano = "$6 == \"nanoflann\""

if (exists_file(f)) {
  families = system(sprintf("awk '$2 ~ /^lattice/ && !($2 in s) { s[$2] = 1; printf \"%%s \", $2 }' '%s'", f))
  nf = words(families)
  set output sprintf("%s/pairs_scaling.png", results)
  if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) { set terminal pngcairo size 1500,560 } else { set terminal png size 1500,560 }
  set multiplot layout 1, nf title "Pair search (full Liu pair list with w and dwdx) against the number of particles, lattices" font ",13"
  set logscale xy
  set format x "10^{%L}"
  set format y "10^{%L}"
  set xlabel "particles N"
  set ylabel "time of one search [s]"
  set key top left
  do for [i = 1:nf] {
    fam = word(families, i)
    dim = cell(fam, "1", 3)
    set title sprintf("%d-D lattice (%s)", dim, dim == 1 ? "dx 0.0075, h 0.015" : (dim == 2 ? "h = dx" : "h = 1.2 dx"))
    # Guides through the first bgrid point (slope 1) and the first direct_find point (slope 2).
    n0 = cell(fam, is_bgrid1, 4)
    t1 = cell(fam, is_bgrid1, 10)
    nd = cell(fam, is_direct, 4)
    t2 = cell(fam, is_direct, 10)
    g1(x) = t1 * (x / n0)
    g2(x) = t2 * (x / nd) ** 2
    plot \
      g2(x) with lines lw 1 dt 3 lc rgb "#999999" title "∝ N^2", \
      g1(x) with lines lw 1 dt 2 lc rgb "#999999" title "∝ N", \
      rows(fam, is_direct) using 4:10 with lines lw 1.5 lc rgb c_direct notitle, \
      rows(fam, is_direct_m) using 4:10 with points pt 7 ps 1.2 lc rgb c_direct title "direct\\_find (legacy)", \
      rows(fam, is_direct_x) using 4:10 with points pt 6 ps 1.4 lc rgb c_direct title "direct\\_find, extrapolated N^2", \
      rows(fam, "$6 == \"link_list\"") using 4:10 with lines lw 1.5 lc rgb c_linklist notitle, \
      rows(fam, is_link) using 4:10 with points pt 5 ps 1.1 lc rgb c_linklist title "link\\_list (legacy)", \
      rows(fam, is_link_x) using 4:10 with points pt 4 ps 1.3 lc rgb c_linklist title "link\\_list, extrapolated", \
      rows(fam, is_nano) using 4:10 with linespoints pt 9 ps 1.2 lw 1.5 lc rgb c_nanoflann title "nanoflann k-d tree", \
      rows(fam, is_bgrid1) using 4:10 with linespoints pt 7 ps 1.1 lw 2 lc rgb c_bgrid title "bgrid, 1 thread", \
      rows(fam, is_bgrid2) using 4:10 with linespoints pt 13 ps 1.2 lw 1.5 dt 2 lc rgb c_bgrid2 title "bgrid, 2 threads"
  }
  unset multiplot
}
