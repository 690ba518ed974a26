# The paper's Figures 4 and 6 with our drivers: time of the whole run and of its neighbour search
# against the division count, for each case, with direct_find (and link_list) as horizontal
# lines. Reads <results>/shock_tube.txt and cavity.txt; writes shock_tube_divisions.png and
# cavity_divisions.png.
load sprintf("%s/common.gpi", system("dirname '" . ARG0 . "'"))

# rows(f, scene, c, cond): the rows of one case that match an awk condition, for plot.
rows(f, scene, c, cond) = sprintf("< awk '$1 == \"%s\" && $2 == %s && (%s)' '%s'", scene, c, cond, f)
# cell(f, scene, c, cond, col): one column of the first such row.
cell(f, scene, c, cond, col) = first(sprintf("awk '$1 == \"%s\" && $2 == %s && (%s) { print $%d; exit }' '%s'", scene, c, cond, col, f))
timing(f, scene, c, cond) = text(sprintf("awk '$1 == \"%s\" && $2 == %s && (%s) { print $15; exit }' '%s'", scene, c, cond, f))
# note(t): how direct_find's time was obtained, for the key: nothing when it ran in full.
note(t) = (t eq "measured" || t eq "" || t[1:6] eq "median") ? "" : (t[1:5] eq "model" ? " (model, N^2)" : " (per step)")

is_direct = "$4 == \"direct_find\""
is_linklist = "$4 == \"link_list\""
is_sweep = "$4 == \"bgrid\" && $5 == 1 && $6 != \"auto\""
is_auto = "$4 == \"bgrid\" && $5 == 1 && $6 == \"auto\""
is_auto2 = "$4 == \"bgrid\" && $5 == 2 && $6 == \"auto\""

do for [scene in "shock_tube cavity"] {
  f = sprintf("%s/%s.txt", results, scene)
  if (exists_file(f)) {
    cases = system(sprintf("awk '!/^#/ && $1 != \"scene\" { if (!($2 in s)) { s[$2] = 1; printf \"%%s \", $2 } }' '%s'", f))
    ncases = words(cases)
    if (scene eq "shock_tube") {
      set output sprintf("%s/shock_tube_divisions.png", results)
      set terminal push
      if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) { set terminal pngcairo size 1500,640 } else { set terminal png size 1500,640 }
      set multiplot layout 1, ncases title "Shock tube (Sod, 1-D): time against the divisions of the tube (cf. the paper's Figure 4)" font ",13"
      set xrange [1.4:370]
      set xtics (2, 4, 6, 8, 16, 32, 64, 128, 256)
      set xlabel "divisions of the tube (BGRID\\_DIVISIONS)"
    } else {
      set output sprintf("%s/cavity_divisions.png", results)
      set terminal push
      if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) { set terminal pngcairo size 1300,1250 } else { set terminal png size 1300,1250 }
      set multiplot layout 2, (ncases + 1) / 2 title "Shear-driven cavity (2-D): time against the divisions per side (cf. the paper's Figure 6)" font ",13"
      set xrange [1.4:180]
      set xtics (2, 4, 8, 16, 32, 64, 128)
      set xlabel "divisions per side (BGRID\\_DIVISIONS)"
    }
    set logscale xy
    set format y "10^{%L}"
    set ylabel "time [s] (wall clock of the time integration)"
    # The key under each panel, so that it hides no curve; some room above the highest line.
    set key outside below center horizontal maxcols 2 width -3
    set autoscale yfix
    set offsets 0, 0, graph 0.08, graph 0.05
    do for [i = 1:ncases] {
      c = word(cases, i)
      particles = cell(f, scene, c, "1", 3)
      steps = cell(f, scene, c, "1", 7)
      if (scene eq "shock_tube") {
        set title sprintf("%s particles, %d steps", c, steps)
      } else {
        set title sprintf("%s x %s particles (%d with the walls), %d steps", c, c, particles, steps)
      }
      d_t = cell(f, scene, c, is_direct, 10)
      d_s = cell(f, scene, c, is_direct, 9)
      l_t = cell(f, scene, c, is_linklist, 10)
      a_t = cell(f, scene, c, is_auto, 10)
      a2_t = cell(f, scene, c, is_auto2, 10)
      d_note = note(timing(f, scene, c, is_direct))
      plot \
        d_t with lines lw 2 lc rgb c_direct title "direct\\_find, whole run" . d_note, \
        d_s with lines lw 1.5 dt 2 lc rgb c_direct title "direct\\_find, neighbour search", \
        l_t with lines lw 1.5 dt 4 lc rgb c_linklist title "link\\_list, whole run", \
        rows(f, scene, c, is_sweep) using 6:10 with linespoints pt 7 ps 1.1 lw 2 lc rgb c_bgrid title "bgrid drop-in, whole run", \
        rows(f, scene, c, is_sweep) using 6:9 with linespoints pt 6 ps 1.1 lw 1.5 dt 2 lc rgb c_bgrid title "bgrid drop-in, neighbour search", \
        a_t with lines lw 1.5 dt 3 lc rgb c_bgrid title "bgrid, automatic divisions", \
        a2_t with lines lw 1.5 dt 3 lc rgb c_bgrid2 title "bgrid, automatic, 2 threads"
    }
    unset multiplot
    set terminal pop
    unset logscale
    set format y "% h"
  }
}
