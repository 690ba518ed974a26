# Figures of tube_pareto.sh, from tube_hdx.dat and tube_pareto.dat (run in the results folder):
#   gnuplot tube_pareto.gp
set terminal pngcairo size 1100,480 font ",10" noenhanced
set grid
set logscale xy
set format y "%.0e"

# tube_hdx.dat: 1 kernel, 3 N, 4 h_dx, 10 L1_rho, 15 cpu_bgrid, 19 cpu_linklist, 20 proj_l,
# 22 cpu_direct, 23 proj_d, 28 series (comma-separated).
has(s) = (strstrt(strcol(28), s) > 0)
kern(k) = (strcol(1) eq k)

# ---- Pareto: L1 rho against the CPU time of the whole run, every setting and each front --------
set output "tube_pareto.png"
set multiplot layout 1,2 title "Sod shock tube, t = 0.2: L1 of density against the time of the run (one thread), over N, h/dx and kernel"
set xlabel "CPU time of the run (s)"
set ylabel "L1(rho)"
set key bottom left
plot "tube_hdx.dat" using 15:($10) with points pt 7 ps 0.4 lc rgb "#9999ff" title "bgrid, every setting", \
     "" using (strcol(20) eq "no" ? $19 : 1/0):($10) with points pt 6 ps 0.5 lc rgb "#99cc99" title "link_list", \
     "" using (strcol(20) eq "yes" ? $19 : 1/0):($10) with points pt 1 ps 0.5 lc rgb "#99cc99" title "link_list (projected)", \
     "" using (strcol(23) eq "no" ? $22 : 1/0):($10) with points pt 4 ps 0.5 lc rgb "#ff9999" title "direct_find", \
     "" using (strcol(23) eq "yes" ? $22 : 1/0):($10) with points pt 2 ps 0.5 lc rgb "#ff9999" title "direct_find (projected)", \
     "tube_pareto.dat" index 0 using 2:4 with steps lw 2 lc rgb "blue" title "front: bgrid", \
     "" index 1 using 2:4 with steps lw 2 lc rgb "dark-green" title "front: link_list", \
     "" index 2 using 2:4 with steps lw 2 lc rgb "red" title "front: direct_find"
set key top right
set xlabel "CPU time of the run (s)"
set title "the fronts; labels (bgrid): kernel, N, h/dx in left spacings; circled: projected time"
plot "tube_pareto.dat" index 0 using 2:4 with linespoints pt 7 lc rgb "blue" title "bgrid", \
     "" index 1 using 2:4 with linespoints pt 6 lc rgb "dark-green" title "link_list", \
     "" index 2 using 2:4 with linespoints pt 4 lc rgb "red" title "direct_find", \
     "" index 0 using 2:4:(sprintf("%s %d %g", strcol(5), $6, $7)) with labels offset 0,-0.8 font ",7" notitle, \
     "" index 1 using (strcol(8) eq "yes" ? $2 : 1/0):4 with points pt 6 ps 1.8 lc rgb "black" title "projected time", \
     "" index 2 using (strcol(8) eq "yes" ? $2 : 1/0):4 with points pt 6 ps 1.8 lc rgb "black" notitle
unset title
unset multiplot

# ---- h/dx: L1 rho at fixed N against h/dx, and against N for the series -----------------------
set output "tube_hdx.png"
set multiplot layout 1,2 title "Sod shock tube, t = 0.2: L1 of density against h/dx (dx = the left spacing) and against N"
set xlabel "h / dx (left spacings; the book: 8)"
set ylabel "L1(rho)"
set key top right
fx(k, n) = (kern(k) && has("fixed") && $3 == n && strcol(10) ne "-")
plot "tube_hdx.dat" using (fx("cubic", 6400) ? $4 : 1/0):10 with linespoints pt 7 lc 1 title "cubic, N = 6400", \
     "" using (fx("cubic", 25600) ? $4 : 1/0):10 with linespoints pt 7 dt 2 lc 1 title "cubic, N = 25600", \
     "" using (fx("gauss", 6400) ? $4 : 1/0):10 with linespoints pt 5 lc 2 title "Gauss, N = 6400", \
     "" using (fx("gauss", 25600) ? $4 : 1/0):10 with linespoints pt 5 dt 2 lc 2 title "Gauss, N = 25600", \
     "" using (fx("quintic", 6400) ? $4 : 1/0):10 with linespoints pt 9 lc 3 title "quintic, N = 6400", \
     "" using (fx("quintic", 25600) ? $4 : 1/0):10 with linespoints pt 9 dt 2 lc 3 title "quintic, N = 25600"
set xlabel "particles N"
sr(k, s) = (kern(k) && has(s) && strcol(10) ne "-")
plot "tube_hdx.dat" using (sr("cubic", "book") ? $3 : 1/0):10 with linespoints pt 7 lc 1 title "cubic, h/dx = 8", \
     "" using (sr("cubic", "third") ? $3 : 1/0):10 with linespoints pt 7 dt 2 lc 1 title "cubic, h/dx = 8 (N/400)^(1/3)", \
     "" using (sr("cubic", "half") ? $3 : 1/0):10 with linespoints pt 7 dt 3 lc 1 title "cubic, h/dx = 8 (N/400)^(1/2)", \
     "" using (sr("gauss", "book") ? $3 : 1/0):10 with linespoints pt 5 lc 2 title "Gauss, h/dx = 8", \
     "" using (sr("gauss", "third") ? $3 : 1/0):10 with linespoints pt 5 dt 2 lc 2 title "Gauss, (N/400)^(1/3)", \
     "" using (sr("gauss", "half") ? $3 : 1/0):10 with linespoints pt 5 dt 3 lc 2 title "Gauss, (N/400)^(1/2)", \
     "" using (sr("quintic", "book") ? $3 : 1/0):10 with linespoints pt 9 lc 3 title "quintic, h/dx = 8", \
     "" using (sr("quintic", "third") ? $3 : 1/0):10 with linespoints pt 9 dt 2 lc 3 title "quintic, (N/400)^(1/3)", \
     "" using (sr("quintic", "half") ? $3 : 1/0):10 with linespoints pt 9 dt 3 lc 3 title "quintic, (N/400)^(1/2)"
unset multiplot
