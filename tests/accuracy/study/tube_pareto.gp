# Figures of tube_pareto.sh, from tube_hdx.dat and tube_pareto.dat (run in the results folder):
#   gnuplot tube_pareto.gp
set terminal pngcairo size 1100,480 font ",10" noenhanced
set grid
set logscale xy
set format y "%.0e"

# tube_hdx.dat: 1 kernel, 3 N, 4 h_dx, 10 L1_rho, 15 cpu_bgrid, 19 cpu_linklist, 20 proj_l,
# 22 cpu_direct, 23 proj_d, 28 series (comma-separated).

# ---- Pareto: L1 rho against the CPU time of the whole run, every setting and each front --------
set output "tube_pareto.png"
set multiplot layout 1,2 title "Sod shock tube, t = 0.2: L1 of density against the time of the run (one thread), over N, h/dx and kernel"
set xlabel "CPU time of the run (s)"
set ylabel "L1(rho)"
set key top right font ",8"
plot "tube_hdx.dat" using 15:($10) with points pt 7 ps 0.4 lc rgb "#9999ff" title "bgrid, every setting", \
     "" using (strcol(20) eq "no" ? $19 : 1/0):($10) with points pt 6 ps 0.5 lc rgb "#99cc99" title "link_list", \
     "" using (strcol(20) eq "yes" ? $19 : 1/0):($10) with points pt 1 ps 0.5 lc rgb "#99cc99" title "link_list (projected)", \
     "" using (strcol(23) eq "no" ? $22 : 1/0):($10) with points pt 4 ps 0.5 lc rgb "#ff9999" title "direct_find", \
     "" using (strcol(23) eq "yes" ? $22 : 1/0):($10) with points pt 2 ps 0.5 lc rgb "#ff9999" title "direct_find (projected)", \
     "tube_pareto.dat" index 0 using 2:4 with steps lw 2 lc rgb "blue" title "front: bgrid", \
     "" index 1 using 2:4 with steps lw 2 lc rgb "dark-green" title "front: link_list", \
     "" index 2 using 2:4 with steps lw 2 lc rgb "red" title "front: direct_find"
set key top right font ",10"
set xlabel "CPU time of the run (s)"
set title "the fronts; labels: kernel, N, h/dx (bgrid); circled: projected"
plot "tube_pareto.dat" index 0 using 2:4 with linespoints pt 7 lc rgb "blue" title "bgrid", \
     "" index 1 using 2:4 with linespoints pt 6 lc rgb "dark-green" title "link_list", \
     "" index 2 using 2:4 with linespoints pt 4 lc rgb "red" title "direct_find", \
     "" index 0 using 2:4:(sprintf("%s %d %g", strcol(5), $6, $7)) with labels offset 0,-0.8 font ",7" notitle, \
     "" index 1 using (strcol(8) eq "yes" ? $2 : 1/0):4 with points pt 6 ps 1.8 lc rgb "black" title "projected time", \
     "" index 2 using (strcol(8) eq "yes" ? $2 : 1/0):4 with points pt 6 ps 1.8 lc rgb "black" notitle
unset title
unset multiplot

# ---- h/dx: L1 rho at fixed N against h/dx, and against N for the series -----------------------
# The rows of one curve are not adjacent in the table: awk selects them and sort orders them by x.
# rows(kernel, series, N, x): "x L1_rho" of the kernel's rows in the series (N = 0: every N).
rows(k, s, n, x) = sprintf("< awk '$1 == \"%s\" && $28 ~ /%s/ && (%d == 0 || $3 == %d) && $10 != \"-\" { print $%d, $10 }' tube_hdx.dat | sort -g", k, s, n, n, x)
set output "tube_pareto_hdx.png"
set multiplot layout 1,2 title "Sod shock tube, t = 0.2: L1 of density against h/dx (dx = the left spacing) and against N"
set xlabel "h / dx (left spacings; the book: 8)"
set xrange [1:40]
set ylabel "L1(rho)"
set key top right
plot rows("cubic", "fixed", 6400, 4) using 1:2 with linespoints pt 7 lc 1 title "cubic, N = 6400", \
     rows("cubic", "fixed", 25600, 4) using 1:2 with linespoints pt 7 dt 2 lc 1 title "cubic, N = 25600", \
     rows("gauss", "fixed", 6400, 4) using 1:2 with linespoints pt 5 lc 2 title "Gauss, N = 6400", \
     rows("gauss", "fixed", 25600, 4) using 1:2 with linespoints pt 5 dt 2 lc 2 title "Gauss, N = 25600", \
     rows("quintic", "fixed", 6400, 4) using 1:2 with linespoints pt 9 lc 3 title "quintic, N = 6400", \
     rows("quintic", "fixed", 25600, 4) using 1:2 with linespoints pt 9 dt 2 lc 3 title "quintic, N = 25600"
set xlabel "particles N"
set xrange [300:40000]
plot rows("cubic", "book", 0, 3) using 1:2 with linespoints pt 7 lc 1 title "cubic, h/dx = 8", \
     rows("cubic", "third", 0, 3) using 1:2 with linespoints pt 7 dt 2 lc 1 title "cubic, h/dx = 8 (N/400)^(1/3)", \
     rows("cubic", "half", 0, 3) using 1:2 with linespoints pt 7 dt 3 lc 1 title "cubic, h/dx = 8 (N/400)^(1/2)", \
     rows("gauss", "book", 0, 3) using 1:2 with linespoints pt 5 lc 2 title "Gauss, h/dx = 8", \
     rows("gauss", "third", 0, 3) using 1:2 with linespoints pt 5 dt 2 lc 2 title "Gauss, (N/400)^(1/3)", \
     rows("gauss", "half", 0, 3) using 1:2 with linespoints pt 5 dt 3 lc 2 title "Gauss, (N/400)^(1/2)", \
     rows("quintic", "book", 0, 3) using 1:2 with linespoints pt 9 lc 3 title "quintic, h/dx = 8", \
     rows("quintic", "third", 0, 3) using 1:2 with linespoints pt 9 dt 2 lc 3 title "quintic, (N/400)^(1/3)", \
     rows("quintic", "half", 0, 3) using 1:2 with linespoints pt 9 dt 3 lc 3 title "quintic, (N/400)^(1/2)"
unset multiplot
