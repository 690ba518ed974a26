# The neighbour search's share of the whole run, per case, for direct_find, link_list and the
# bgrid drop-in (automatic divisions, 1 and 2 threads), with the target of 25 % at the cavity's
# 200 x 200. Reads <results>/shock_tube.txt and cavity.txt; writes search_share.png.
load sprintf("%s/common.gpi", system("dirname '" . ARG0 . "'"))

f_shock = sprintf("%s/shock_tube.txt", results)
f_cavity = sprintf("%s/cavity.txt", results)
files = ""
if (exists_file(f_shock)) files = files . " '" . f_shock . "'"
if (exists_file(f_cavity)) files = files . " '" . f_cavity . "'"

if (strlen(files) > 0) {
  # One line per case: its label and the share of each method (search_share.awk).
  table = sprintf("< awk -f '%s/search_share.awk' %s", system("dirname '" . ARG0 . "'"), files)
  set output sprintf("%s/search_share.png", results)
  if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) { set terminal pngcairo size 1300,640 } else { set terminal png size 1300,640 }
  set title "Share of the neighbour search in the whole run (the legacy\\_sph drivers)" font ",13"
  set style data histograms
  set style histogram clustered gap 1.5
  set style fill solid 0.85 border rgb "#333333"
  set boxwidth 0.9
  ncases = int(system(sprintf("awk -f '%s/search_share.awk' %s | wc -l", system("dirname '" . ARG0 . "'"), files)))
  set xrange [-0.6:ncases - 0.4]
  set yrange [0:100]
  set ytics 0, 20, 100
  set ylabel "neighbour search / whole run [%]"
  set xtics rotate by -20 scale 0
  set grid noxtics ytics
  set key outside below center horizontal maxrows 1
  set datafile missing "-"
  plot table using 2:xtic(1) lc rgb c_direct title "direct\\_find", \
       "" using 3 lc rgb c_linklist title "link\\_list", \
       "" using 4 lc rgb c_bgrid title "bgrid drop-in, automatic, 1 thread", \
       "" using 5 lc rgb c_bgrid2 title "bgrid drop-in, automatic, 2 threads", \
       25 with lines lw 2 dt 2 lc rgb c_target title "target at 200 x 200: < 25 %"
}
