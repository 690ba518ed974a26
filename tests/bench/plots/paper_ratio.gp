# The ratio the paper plots: bgrid's whole run (and its neighbour search) over direct_find's, for
# every case and division count, with the paper's claims and our targets. Reads
# <results>/shock_tube.txt and cavity.txt; writes paper_ratio.png.
load sprintf("%s/common.gpi", system("dirname '" . ARG0 . "'"))

rows(f, c, cond) = sprintf("< awk '!/^#/ && $1 != \"scene\" && $2 == %s && (%s)' '%s'", c, cond, f)
is_sweep = "$4 == \"bgrid\" && $5 == 1 && $6 != \"auto\" && $13 != \"-\""

f_shock = sprintf("%s/shock_tube.txt", results)
f_cavity = sprintf("%s/cavity.txt", results)
have_shock = exists_file(f_shock)
have_cavity = exists_file(f_cavity)

if (have_shock || have_cavity) {
  set output sprintf("%s/paper_ratio.png", results)
  if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) { set terminal pngcairo size 1500,620 } else { set terminal png size 1500,620 }
  set multiplot layout 1, have_shock + have_cavity title "bgrid drop-in against direct\\_find: time ratio (bgrid / direct\\_find) against divisions, 1 thread" font ",13"
  set logscale xy
  set format y "10^{%L}"
  set ylabel "bgrid time / direct\\_find time"
  set key bottom left
  do for [scene in "shock_tube cavity"] {
    f = sprintf("%s/%s.txt", results, scene)
    if (exists_file(f)) {
      cases = system(sprintf("awk '!/^#/ && $1 != \"scene\" { if (!($2 in s)) { s[$2] = 1; printf \"%%s \", $2 } }' '%s'", f))
      n = words(cases)
      if (scene eq "shock_tube") {
        set title "Shock tube: paper's claim at 10,000 particles < 10 %, target < 1 %"
        set xrange [1.4:370]
        set xtics (2, 4, 6, 8, 16, 32, 64, 128, 256)
        set xlabel "divisions of the tube"
        claim = 0.10
      } else {
        set title "Cavity: paper's claim at 1000 x 1000 < 1 %, target < 0.1 %"
        set xrange [1.4:180]
        set xtics (2, 4, 8, 16, 32, 64, 128)
        set xlabel "divisions per side"
        claim = 0.01
      }
      # Down to the smallest ratio of the table (and at least a decade under the target).
      lo = first(sprintf("awk '!/^#/ && $1 != \"scene\" && $4 == \"bgrid\" && $5 == 1 && $6 != \"auto\" { if ($12 + 0 > 0 && (m == \"\" || $12 + 0 < m)) m = $12 + 0; if ($13 + 0 > 0 && $13 + 0 < m) m = $13 + 0 } END { print m }' '%s'", f))
      lo = (lo == lo && lo < claim / 40) ? lo / 2 : claim / 40
      set yrange [lo:*]
      plot \
        for [i = 1:n] rows(f, word(cases, i), is_sweep) using 6:13 with linespoints pt 7 ps 1 lw 2 lc i \
          title sprintf("%s, whole run", scene eq "cavity" ? word(cases, i) . " x " . word(cases, i) : word(cases, i) . " particles"), \
        for [i = 1:n] rows(f, word(cases, i), is_sweep) using 6:12 with linespoints pt 6 ps 1 lw 1.2 dt 2 lc i \
          title sprintf("%s, search", scene eq "cavity" ? word(cases, i) . " x " . word(cases, i) : word(cases, i) . " particles"), \
        claim with lines lw 2 dt 4 lc rgb c_paper title "paper's claim", \
        claim / 10 with lines lw 2 dt 4 lc rgb c_target title "target (10 x better)", \
        1 with lines lw 1 lc rgb "black" notitle
    }
  }
  unset multiplot
}
