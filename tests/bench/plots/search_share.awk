# The data of search_share.gp from the paper-study tables: one line per case, its label, then
# the share (neighbour search / whole run, in %) of direct_find, link_list and the bgrid drop-in
# with the automatic divisions on 1 and on 2 threads ("-" where a run is missing).
!/^#/ && $1 != "scene" {
  k = $1 " " $2
  if (!(k in seen)) { seen[k] = 1; order[++n] = k }
  m = $4
  if (m == "bgrid") {
    if ($6 != "auto") next
    m = ($5 == 1) ? "auto" : "auto2"
  }
  share[k, m] = 100 * $14
}
END {
  split("direct_find link_list auto auto2", methods, " ")
  for (i = 1; i <= n; i++) {
    split(order[i], c, " ")
    label = (c[1] == "shock_tube") ? "shock tube " c[2] : "cavity " c[2] "x" c[2]
    printf "\"%s\"", label
    for (j = 1; j <= 4; j++) printf " %s", ((order[i], methods[j]) in share) ? share[order[i], methods[j]] : "-"
    printf "\n"
  }
}
