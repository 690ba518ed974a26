# bgrid alone (1 thread) against the divisions per axis, per point set, relative to its
# automatic choice (the filled circle on the line at 1). Reads <results>/pairs_sweep.txt;
# writes pairs_sweep.png.
load sprintf("%s/common.gpi", system("dirname '" . ARG0 . "'"))

f = sprintf("%s/pairs_sweep.txt", results)
if (exists_file(f)) {
  here = system("dirname '" . ARG0 . "'")
  data(d) = sprintf("< awk -f '%s/pairs_sweep.awk' '%s' | awk '$2 == %d && $3 != \"auto\"'", here, f, d)
  autos(d) = sprintf("< awk -f '%s/pairs_sweep.awk' '%s' | awk '$2 == %d && $3 == \"auto\"'", here, f, d)
  sets(d) = system(sprintf("awk -f '%s/pairs_sweep.awk' '%s' | awk '$2 == %d && !($1 in s) { s[$1] = 1; printf \"%%s \", $1 }'", here, f, d))
  dims = ""
  do for [d = 1:3] { if (words(sets(d)) > 0) { dims = dims . sprintf("%d ", d) } }
  set output sprintf("%s/pairs_sweep.png", results)
  if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) { set terminal pngcairo size 1500,560 } else { set terminal png size 1500,560 }
  set multiplot layout 1, words(dims) title "bgrid alone, 1 thread: time against the divisions per axis, relative to the automatic choice (filled: automatic)" font ",13"
  set logscale xy
  set format x "2^{%L}"
  set xlabel "divisions per axis"
  set ylabel "time / time with the automatic divisions"
  set key top right font ",8" noenhanced
  do for [k = 1:words(dims)] {
    d = int(word(dims, k))
    set title sprintf("%d-D sets", d)
    set logscale x 2
    ss = sets(d)
    plot for [i = 1:words(ss)] sprintf("< awk -f '%s/pairs_sweep.awk' '%s' | awk '$1 == \"%s\" && $3 != \"auto\"'", here, f, word(ss, i)) \
           using 3:4 with linespoints pt 6 ps 0.8 lw 1.5 lc i title word(ss, i), \
         for [i = 1:words(ss)] sprintf("< awk -f '%s/pairs_sweep.awk' '%s' | awk '$1 == \"%s\" && $3 == \"auto\"'", here, f, word(ss, i)) \
           using 4:5 with points pt 7 ps 1.6 lc i notitle, \
         1 with lines lw 1 dt 2 lc rgb "black" notitle
  }
  unset multiplot
}
