# The data of pairs_methods.gp from pairs.txt: one line per point set, its name, then the time
# of bgrid (1 thread), bgrid (2 threads), direct_find measured, direct_find extrapolated,
# link_list measured, link_list extrapolated and nanoflann ("-" where there is none).
!/^#/ && $1 != "set" {
  if (!($1 in seen)) { seen[$1] = 1; order[++n] = $1 }
  m = $6
  if (m == "bgrid") m = m $7
  else if (m != "nanoflann") m = m ($13 == "measured" ? "" : "_x")
  t[$1, m] = $10
}
END {
  split("bgrid1 bgrid2 direct_find direct_find_x link_list link_list_x nanoflann", methods, " ")
  for (i = 1; i <= n; i++) {
    printf "%s", order[i]
    for (j = 1; j <= 7; j++) printf " %s", ((order[i], methods[j]) in t) ? t[order[i], methods[j]] : "-"
    printf "\n"
  }
}
