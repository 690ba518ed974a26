# Figures of the accuracy study, from the tables of run_study.sh (run in the results folder):
#   gnuplot plots.gp
set terminal pngcairo size 1100,480 font ",10" noenhanced
set key top right
set grid
set logscale xy
set format y "%.0e"

# ---- Shock tube: L1 of density against N and against wall time, one curve per method -------
set output "tube_error_time.png"
set multiplot layout 1,2 title "Sod shock tube (Liu & Liu, free ends), t = 0.2: L1 of density over [-0.35, 0.38]"
set xlabel "particles N"
set ylabel "L1(rho)"
sel(m, k, h) = (strcol(1) eq m && strcol(2) eq k && strcol(3) eq h)
plot "tube_l1.dat" using (sel("direct","cubic","off") ? $5 : 1/0):11 with linespoints pt 4 title "direct_find", \
     "" using (sel("linklist","cubic","off") ? $5 : 1/0):11 with linespoints pt 6 title "link_list", \
     "" using (sel("bgrid","cubic","off") ? $5 : 1/0):11 with linespoints pt 7 ps 0.6 title "bgrid", \
     "" using (sel("bgrid","quintic","off") ? $5 : 1/0):11 with linespoints pt 8 title "bgrid, quintic", \
     "" using (sel("bgrid","cubic","on") ? $5 : 1/0):11 with linespoints pt 10 title "bgrid, art. heat", \
     [400:51200] 4.2/x title "slope -1" dt 2 lc rgb "gray"
set xlabel "wall time of the run (s)"
plot "tube_l1.dat" using (sel("direct","cubic","off") ? $8 : 1/0):11 with linespoints pt 4 title "direct_find", \
     "" using (sel("linklist","cubic","off") ? $8 : 1/0):11 with linespoints pt 6 title "link_list", \
     "" using (sel("bgrid","cubic","off") ? $8 : 1/0):11 with linespoints pt 7 ps 0.6 title "bgrid", \
     "" using (sel("bgrid","quintic","off") ? $8 : 1/0):11 with linespoints pt 8 title "bgrid, quintic", \
     "" using (sel("bgrid","cubic","on") ? $8 : 1/0):11 with linespoints pt 10 title "bgrid, art. heat"
unset multiplot

# ---- Cavity: centreline L1 against n and against wall time -----------------------------------
set output "cavity_error_time.png"
set multiplot layout 1,2 title "Shear cavity, Re = 1: centreline velocity L1 against the streamfunction reference (units of U)"
set xlabel "particles per side n"
set ylabel "L1(u, v) on the centrelines"
selc(m) = (strcol(1) eq m)
# The book scene (cavity.dat, run_study.sh) and the scene that converges (cavity_converging.dat,
# cavity_converging.sh: its CPU time, one thread; open symbols: projected from a short run).
selp(m, p) = (strcol(1) eq m && strcol(18) eq p)
plot "cavity.dat" using (selc("direct") ? $2 : 1/0):12 with linespoints pt 4 title "book, direct_find", \
     "" using (selc("linklist") ? $2 : 1/0):12 with linespoints pt 6 title "book, link_list", \
     "" using (selc("bgrid") ? $2 : 1/0):12 with linespoints pt 7 ps 0.6 title "book, bgrid", \
     "cavity_converging.dat" using (selp("bgrid", "no") ? $2 : 1/0):13 with linespoints pt 5 lw 2 title "converging scene", \
     [20:120] 0.55/x**0.66 title "slope -0.66" dt 2 lc rgb "gray"
set xlabel "time of the run (s; converging scene: CPU time, one thread)"
set key bottom left
plot "cavity.dat" using (selc("direct") ? $5 : 1/0):12 with linespoints pt 4 title "book, direct_find", \
     "" using (selc("linklist") ? $5 : 1/0):12 with linespoints pt 6 title "book, link_list", \
     "" using (selc("bgrid") ? $5 : 1/0):12 with linespoints pt 7 ps 0.6 title "book, bgrid", \
     "cavity_converging.dat" using (strcol(1) eq "direct" ? $6 : 1/0):13 with lines lc rgb "#d62728" notitle, \
     "" using (selp("direct", "no") ? $6 : 1/0):13 with points pt 5 lc rgb "#d62728" title "converging, direct_find", \
     "" using (selp("direct", "yes") ? $6 : 1/0):13 with points pt 4 lc rgb "#d62728" title "converging, direct_find (projected)", \
     "" using (strcol(1) eq "linklist" ? $6 : 1/0):13 with lines lc rgb "#2ca02c" notitle, \
     "" using (selp("linklist", "no") ? $6 : 1/0):13 with points pt 9 lc rgb "#2ca02c" title "converging, link_list", \
     "" using (selp("linklist", "yes") ? $6 : 1/0):13 with points pt 8 lc rgb "#2ca02c" title "converging, link_list (projected)", \
     "" using (selp("bgrid", "no") ? $6 : 1/0):13 with linespoints pt 7 lc rgb "#1f77b4" title "converging, bgrid"
unset multiplot
set key top right

# ---- Shock-tube profiles over the exact solution ---------------------------------------------
unset logscale
set format y "%g"
set terminal pngcairo size 1100,800 font ",10" noenhanced
set output "tube_profiles.png"
set key top right
set multiplot layout 2,2 title "Sod shock tube at t = 0.2 (bgrid, cubic spline): SPH particles over the exact solution with free ends"
set xrange [-0.6:0.6]
set xlabel "x"
do for [q in "2 4 6 8"] {
  qi = int(q)
  name = (qi == 2 ? "density" : qi == 4 ? "pressure" : qi == 6 ? "velocity" : "internal energy")
  set ylabel name
  plot "tube_profile_bgrid_cubic_off_N400.dat" using 1:qi with points pt 7 ps 0.35 lc rgb "#1f77b4" title "SPH N = 400", \
       "tube_profile_bgrid_cubic_off_N6400.dat" using 1:qi every 4 with points pt 7 ps 0.2 lc rgb "#d62728" title "SPH N = 6400", \
       "tube_exact.dat" using 1:(column(qi/2 + 1)) with lines lw 1.5 lc rgb "black" title "exact"
}
unset multiplot
unset xrange

# ---- Cavity centreline profiles over the reference -------------------------------------------
set terminal pngcairo size 1100,480 font ",10" noenhanced
set output "cavity_centrelines.png"
set multiplot layout 1,2 title "Shear cavity, Re = 1, bgrid: time-averaged centreline velocities over the reference"
set key top left
set xlabel "u(L/2, y) / U"
set ylabel "y / L"
plot "cavity_reference.dat" using 2:1 with lines lw 1.5 lc rgb "black" title "reference", \
     for [n in "20 30 40 60"] "cavity_centrelines_n".n.".dat" using 2:1 with points pt 7 ps 0.7 title "SPH ".n." x ".n
set xlabel "x / L"
set ylabel "v(x, L/2) / U"
set key top right
plot "cavity_reference.dat" using 1:3 with lines lw 1.5 lc rgb "black" title "reference", \
     for [n in "20 30 40 60"] "cavity_centrelines_n".n.".dat" using 1:4 with points pt 7 ps 0.7 title "SPH ".n." x ".n
unset multiplot

# ---- Cavity velocity field --------------------------------------------------------------------
set terminal pngcairo size 700,650 font ",10" noenhanced
set output "cavity_field.png"
set title "Shear cavity, Re = 1, 40 x 40 particles (bgrid), t = 0.5 s: velocity (arrows 0.05 L per U)"
set size ratio -1
set xrange [0:1]
set yrange [0:1]
set xlabel "x / L"
set ylabel "y / L"
set cblabel "|v| / U"
set palette rgbformulae 33,13,10
plot "cavity_field_n40.dat" using 1:2:($3*0.05):($4*0.05):5 with vectors head size 0.006,20 filled lc palette notitle
