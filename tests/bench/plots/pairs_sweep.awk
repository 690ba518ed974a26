# The data of pairs_sweep.gp from pairs_sweep.txt: per set, the measured division counts with
# their time relative to the automatic choice. Output: set dim requested ratio, one block per
# set (sets separated by two blank lines, for gnuplot's index), and per set a line "auto" with
# the first axis's divisions of the automatic choice.
!/^#/ && $1 != "set" {
  if (!($1 in seen)) { seen[$1] = 1; order[++n] = $1; dim[$1] = $2 }
  if ($4 == "auto") { auto[$1] = $7; split($5, u, "x"); used[$1] = u[1] }
  else if ($12 == "measured") { rows[$1] = rows[$1] $4 " " $7 "\n" }
}
END {
  for (i = 1; i <= n; i++) {
    s = order[i]
    if (!(s in auto) || rows[s] == "") continue
    m = split(rows[s], r, "\n")
    for (j = 1; j <= m; j++) if (r[j] != "") { split(r[j], f, " "); print s, dim[s], f[1], f[2] / auto[s] }
    print s, dim[s], "auto", used[s], 1
    printf "\n\n"
  }
}
