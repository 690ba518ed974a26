# The plots of tests/mpi/scale (run.sh runs this in results/): halo_volume.png from
# halo_volume.dat (index 0 the 1000 x 1000 cavity, index 1 the 100^3 lattice) and step_time.png
# from step_time.dat.
set terminal pngcairo size 1200,520 font ",11"
set encoding utf8

# The mean ghosts per rank at the largest P of each set, through which the surface law
# c (N/P)^((d-1)/d) is drawn.
stats 'halo_volume.dat' index 0 using 4:9 nooutput
P0 = STATS_max_x
stats 'halo_volume.dat' index 0 using ($4 == P0 ? $9 : NaN) nooutput
g0 = STATS_max
stats 'halo_volume.dat' index 0 using 3 nooutput
N0 = STATS_max
stats 'halo_volume.dat' index 1 using 4:9 nooutput
P1 = STATS_max_x
stats 'halo_volume.dat' index 1 using ($4 == P1 ? $9 : NaN) nooutput
g1 = STATS_max
stats 'halo_volume.dat' index 1 using 3 nooutput
N1 = STATS_max
surface2(P) = g0 * ((N0 / P) / (N0 / P0))**0.5
surface3(P) = g1 * ((N1 / P) / (N1 / P1))**(2.0 / 3)

set output 'halo_volume.png'
set multiplot layout 1,2 title "bgrid\\_mpi: halo of P ranks (the library's partition and ghost selection, counted in one process)"
set logscale xy
set xrange [0.8:1500]
set xtics (1, 2, 4, 8, 16, 32, 64, 128, 256, 512, 1024)
set format y "10^{%T}"
set grid
set key top right box opaque
set xlabel "ranks P"
set yrange [10:1e9]
set ylabel "particles per rank"
set title "locals and ghosts per rank"
plot 'halo_volume.dat' index 0 using 4:6 with linespoints lw 2 pt 7 lc rgb '#1f77b4' title 'cavity 1000² (2-D): locals (under the lattice’s)', \
     '' index 0 using 4:9 with linespoints lw 2 pt 5 lc rgb '#ff7f0e' title '  ghosts, mean', \
     '' index 0 using 4:8 with linespoints lw 1 pt 4 lc rgb '#ff7f0e' dt 2 title '  ghosts, largest rank', \
     '' index 1 using 4:6 with linespoints lw 2 pt 9 lc rgb '#2ca02c' title 'lattice 100³ (3-D): locals', \
     '' index 1 using 4:9 with linespoints lw 2 pt 13 lc rgb '#d62728' title '  ghosts, mean', \
     '' index 1 using 4:8 with linespoints lw 1 pt 12 lc rgb '#d62728' dt 2 title '  ghosts, largest rank', \
     [2:1024] surface2(x) with lines lc rgb '#7f7f7f' dt 3 title '∝ (N/P)^{1/2}', \
     [2:1024] surface3(x) with lines lc rgb '#000000' dt 3 title '∝ (N/P)^{2/3}'
set yrange [1e3:1e11]
set ylabel "bytes received per step"
set title "bytes per step (Liu step: 104 B per ghost in 2-D, 144 B in 3-D)"
plot 'halo_volume.dat' index 0 using 4:($15 > 0 ? $15 : NaN) with linespoints lw 2 pt 5 lc rgb '#ff7f0e' title 'cavity: largest rank', \
     '' index 0 using 4:($16 > 0 ? $16 : NaN) with linespoints lw 1 pt 4 lc rgb '#ff7f0e' dt 2 title '  all ranks', \
     '' index 0 using 4:17 with lines lw 1 lc rgb '#ff7f0e' dt 3 title '  each rank, one partition', \
     '' index 1 using 4:($15 > 0 ? $15 : NaN) with linespoints lw 2 pt 13 lc rgb '#d62728' title 'lattice: largest rank', \
     '' index 1 using 4:($16 > 0 ? $16 : NaN) with linespoints lw 1 pt 12 lc rgb '#d62728' dt 2 title '  all ranks', \
     '' index 1 using 4:17 with lines lw 1 lc rgb '#d62728' dt 3 title '  each rank, one partition'
unset multiplot

set output 'step_time.png'
set terminal pngcairo size 1200,520 font ",11"
unset logscale
unset format
set xrange [*:*]
set yrange [0:*]
set xtics auto
set ylabel "seconds per step"
set xlabel ""
set style data histograms
set style histogram rowstacked
set style fill solid 0.8 border -1
set boxwidth 0.6
set key top left box opaque
set multiplot layout 1,2 title "the shear cavity per step on this machine (2 shared cores, one thread per rank; median)"
set title "shear\\_cavity\\_mpi, the whole Liu step"
plot 'step_time.dat' index 0 using 6:xticlabels(sprintf("%d² on %d", $2, $4)) title 'neighbour search (rank 0)', \
     '' index 0 using ($5 - $6) title 'the rest of the step'
set title "bgrid\\_mpi\\_step\\_time, the distributed part alone (slowest rank)"
plot 'step_time.dat' index 1 using 6:xticlabels(sprintf("%d² on %d", $2, $4)) title 'partition + migrate', \
     '' index 1 using 7 title 'halo', \
     '' index 1 using 8 title 'find', \
     '' index 1 using 9 title 'ghost updates'
unset multiplot
