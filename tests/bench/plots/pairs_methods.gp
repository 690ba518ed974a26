# Every point set and every method of the pair-search benchmark: the time of one search (the
# full Liu pair list), log scale. Reads <results>/pairs.txt; writes pairs_methods.png.
load sprintf("%s/common.gpi", system("dirname '" . ARG0 . "'"))

f = sprintf("%s/pairs.txt", results)
if (exists_file(f)) {
  here = system("dirname '" . ARG0 . "'")
  table = sprintf("< awk -f '%s/pairs_methods.awk' '%s'", here, f)
  nsets = int(system(sprintf("awk -f '%s/pairs_methods.awk' '%s' | wc -l", here, f)))
  set output sprintf("%s/pairs_methods.png", results)
  if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) { set terminal pngcairo size 1500,720 } else { set terminal png size 1500,720 }
  set title "Pair search on every point set: time of one search (pair\\_i, pair\\_j, w, dwdx, countiac), same arrays for every method" font ",13"
  set logscale y
  set format y "10^{%L}"
  set ylabel "time of one search [s]"
  set xrange [-0.6:nsets - 0.4]
  set xtics rotate by -35 scale 0 font ",9" noenhanced
  set grid noxtics ytics mytics
  set key outside right top
  set datafile missing "-"
  set bmargin 9
  do for [i = 1:nsets - 1] {
    set arrow from i - 0.5, graph 0 to i - 0.5, graph 1 nohead lc rgb "#cccccc" lw 0.5 back
  }
  plot table using ($0 - 0.24):4:xtic(1) with points pt 7 ps 1.5 lc rgb c_direct title "direct\\_find", \
       "" using ($0 - 0.24):5 with points pt 6 ps 1.5 lc rgb c_direct title "direct\\_find, extrapolated", \
       "" using ($0 - 0.12):6 with points pt 5 ps 1.3 lc rgb c_linklist title "link\\_list", \
       "" using ($0 - 0.12):7 with points pt 4 ps 1.3 lc rgb c_linklist title "link\\_list, extrapolated", \
       "" using ($0):8 with points pt 9 ps 1.5 lc rgb c_nanoflann title "nanoflann", \
       "" using ($0 + 0.12):2 with points pt 7 ps 1.4 lc rgb c_bgrid title "bgrid, 1 thread", \
       "" using ($0 + 0.24):3 with points pt 13 ps 1.5 lc rgb c_bgrid2 title "bgrid, 2 threads"
}
