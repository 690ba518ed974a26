# results/summary.md from the tables of run_all.sh: the pair-search table, the performance targets
# and the paper comparison, in Markdown. Usage:
#   awk -f summary.awk [pairs.txt] [paper_summary.txt]
# The machine, commit and notes come from the tables' "# machine:" and "# note:" lines.

function sec(t) {
  if (t == "" || t == "-") return "-"
  return t < 1e-3 ? sprintf("%.3f ms", 1e3 * t) : (t < 1 ? sprintf("%.2f ms", 1e3 * t) : sprintf("%.2f s", t))
}
function ratio(a, b) { return (a == "" || b == "" || b == 0) ? "" : a / b }
function pct(x) {
  if (x == "" || x == "-") return "-"
  return x < 0.001 ? sprintf("%.4f %%", 100 * x) : (x < 0.1 ? sprintf("%.3f %%", 100 * x) : sprintf("%.1f %%", 100 * x))
}
function verdict(ok, by) { return ok ? "met" : "**missed** (" by ")" }
function sci(x) { return x == "" || x == "-" ? "-" : sprintf("%.3g", x) }
function conditions(file, pre,   i) {
  for (i = 1; i <= nc[file]; i++) printf "%s%s\n", pre, cond[file, i]
}

/^# (machine|note)( \([a-z_]+\))?:/ {
  sub(/^# /, "")
  nc[FILENAME]++
  cond[FILENAME, nc[FILENAME]] = $0
  next
}
/^# flags/ && FILENAME ~ /pairs\.txt$/ { sub(/^# /, ""); flags[++nflags] = $0; next }
FILENAME ~ /pairs\.txt$/ && !/^#/ && $1 != "set" {
  pairs_file = FILENAME
  if (!($1 in seen)) { seen[$1] = 1; order[++n] = $1; np[$1] = $4; pairs[$1] = $9 }
  m = $6 (($6 == "bgrid") ? $7 : "")
  t[$1, m] = $10
  x[$1, m] = ($13 == "measured") ? "" : "*"
  pps[$1, m] = $14
  bpn[$1, m] = $16
  if (m == "bgrid2") sp[$1] = $17
  next
}
FILENAME ~ /profile_[^\/]*\.txt$/ {
  if (!(FILENAME in prof_seen)) { prof_seen[FILENAME] = 1; prof[++nprof] = FILENAME }
  if (/^# [^ ]+: bgrid, 1 thread/) { line = $0; sub(/^# [^ ]+: /, "", line); prof_what[FILENAME] = line }
  if (/^# +(neighbour_search|total) /) { line = $0; sub(/^# +/, "", line); prof_what[FILENAME] = prof_what[FILENAME] (prof_what[FILENAME] == "" ? "" : ", ") line }
  if (!/^#/ && prof_rows[FILENAME] < 6) prof_row[FILENAME, ++prof_rows[FILENAME]] = $0
  next
}
FILENAME ~ /paper_summary\.txt$/ && !/^#/ && $1 != "scene" {
  paper_file = FILENAME
  ps[++np_rows] = $0
  next
}
END {
  print "# Benchmark results"
  print ""
  print "Measured by `tests/bench/run_all.sh`. Times marked * are extrapolated (the `timing` column"
  print "of `pairs.txt`, `shock_tube.txt` and `cavity.txt` says how)."
  if (n) {
    print ""
    print "## Pair search: time of one search (full Liu pair list with w and dwdx)"
    print ""
    conditions(pairs_file, "- ")
    for (i = 1; i <= nflags; i++) printf "- %s\n", flags[i]
    print "- every method's pair set agreed with bgrid's (the `verified` column of `pairs.txt`, which"
    print "  also has the minimum time, pairs per second, candidates per pair and internal memory per"
    print "  particle of every method)"
    print ""
    print "| set | particles | pairs | bgrid, 1 thread | bgrid, 2 threads | speed-up | direct_find | link_list | nanoflann | nanoflann / bgrid | bgrid pairs/s | bgrid bytes/particle |"
    print "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
    for (i = 1; i <= n; i++) {
      s = order[i]
      r = ratio(t[s, "nanoflann"], t[s, "bgrid1"])
      printf "| %s | %d | %d | %s | %s | %s | %s%s | %s%s | %s | %s | %s | %s |\n", s, np[s], pairs[s],
        sec(t[s, "bgrid1"]), sec(t[s, "bgrid2"]), sp[s] == "" ? "-" : sp[s],
        sec(t[s, "direct_find"]), x[s, "direct_find"], sec(t[s, "link_list"]), x[s, "link_list"],
        sec(t[s, "nanoflann"]), r == "" ? "-" : sprintf("%.1f", r), sci(pps[s, "bgrid1"]),
        bpn[s, "bgrid1"] == "" ? "-" : bpn[s, "bgrid1"]
    }
  }
  print ""
  print "## The performance targets"
  print ""
  print "| target | measured | |"
  print "|---|---:|---|"
  s = "lattice2d_1000x1000"
  if ((s, "bgrid1") in t) {
    v = t[s, "bgrid1"]
    printf "| 1000² lattice, 1 thread ≤ 45 ms | %s | %s |\n", sec(v), verdict(v <= 0.045, sprintf("%.1f × the target", v / 0.045))
    v = t[s, "bgrid2"]
    if (v != "") printf "| 1000² lattice, 2 threads ≤ 25 ms, identical output | %s | %s |\n", sec(v), verdict(v <= 0.025, sprintf("%.1f × the target", v / 0.025))
    r = ratio(t[s, "nanoflann"], t[s, "bgrid1"])
    if (r != "") printf "| 1000² lattice, ≥ 10 × faster than nanoflann | %.1f × | %s |\n", r, verdict(r >= 10, sprintf("%.1f × short", 10 / r))
  }
  s = "lattice3d_100x100x100"
  if ((s, "bgrid1") in t) { v = t[s, "bgrid1"]; printf "| 100³ lattice, 1 thread ≤ 0.3 s | %s | %s |\n", sec(v), verdict(v <= 0.3, sprintf("%.1f × the target", v / 0.3)) }
  s = "lattice1d_1e6"
  if ((s, "bgrid1") in t) { v = t[s, "bgrid1"]; printf "| 1-D 1e6 lattice, 1 thread ≤ 25 ms | %s | %s |\n", sec(v), verdict(v <= 0.025, sprintf("%.1f × the target", v / 0.025)) }
  if ((("cluster2d_outliers_1e6", "bgrid1") in t) && (("cluster2d_1e6", "bgrid1") in t)) {
    r = ratio(t["cluster2d_outliers_1e6", "bgrid1"], t["cluster2d_1e6", "bgrid1"])
    printf "| clustered 1e6 with outliers within 2 × of without | %.2f × | %s |\n", r, verdict(r <= 2, sprintf("%.1f × the target", r / 2))
  }
  for (i = 1; i <= np_rows; i++) {
    split(ps[i], f, " ")
    # f: scene case particles direct_t direct_timing best_div best_t best_s auto_t auto_s auto_best
    # auto2_t share floor_t claim target
    if (f[1] == "shock_tube" && f[2] == 10000 || f[1] == "cavity" && f[2] == 1000) {
      lim = (f[1] == "shock_tube") ? 0.01 : 0.001
      what = (f[1] == "shock_tube") ? "shock tube 10,000" : "cavity 1000²"
      why = sprintf("%.1f × the target", f[9] / lim)
      if (f[14] != "-" && f[14] >= lim) why = why sprintf("; the rest of bgrid's step alone, the same code in both programs, is %s of direct_find's run", pct(f[14]))
      if (f[9] != "-") printf "| %s, whole run / direct_find's < %s (automatic divisions) | %s | %s |\n", what, pct(lim), pct(f[9]), verdict(f[9] < lim, why)
      if (f[10] != "-") printf "| %s, neighbour search / direct_find's < %s (automatic) | %s | %s |\n", what, pct(lim), pct(f[10]), verdict(f[10] < lim, sprintf("%.1f × the target", f[10] / lim))
    }
    if (f[1] == "cavity" && f[2] == 200 && f[13] != "-")
      printf "| cavity 200², drop-in search < 25 %% of the step (automatic, 1 thread) | %s | %s |\n", pct(f[13]), verdict(f[13] < 0.25, sprintf("%.1f × the target", f[13] / 0.25))
  }
  if (nprof) {
    print ""
    print "## Where bgrid's time goes (perf, the sets of the targets)"
    print ""
    print "The six largest shares of self time per function: bgrid on 1 thread with the automatic"
    print "divisions on the sets of the targets, and the cavity driver with the drop-in (the files"
    print "have the list down to 0.5 %; set-up, the point set's construction and the first touch of"
    print "the arrays are in the samples too)."
    for (i = 1; i <= nprof; i++) {
      file = prof[i]
      print ""
      base = file
      sub(/.*\//, "", base)
      printf "`%s`%s:\n\n", base, prof_what[file] == "" ? "" : " (" prof_what[file] ")"
      print "```"
      for (k = 1; k <= prof_rows[file]; k++) print prof_row[file, k]
      print "```"
    }
  }
  if (np_rows) {
    print ""
    print "## The paper's parameter studies (legacy_sph drivers, bgrid drop-in on 1 thread)"
    print ""
    conditions(paper_file, "- ")
    print ""
    print "Ratios are bgrid / direct_find of the same case: of the whole run (run) or of its neighbour"
    print "search (search). \"best\" is the swept division count with the shortest whole run. The floor"
    print "of the run ratio is the automatic run's time outside the search (density, forces,"
    print "integration: the same code in both programs) over direct_find's whole run, the whole-run"
    print "ratio if the search cost nothing."
    print ""
    print "| case | particles | direct_find, whole run | best divisions | best / direct, run | best / direct, search | automatic / direct, run | automatic / direct, search | automatic / best | automatic, 2 threads / direct, run | search share of the run (automatic) | floor of the run ratio | paper's claim |"
    print "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|"
    for (i = 1; i <= np_rows; i++) {
      split(ps[i], f, " ")
      name = (f[1] == "shock_tube") ? "shock tube " f[2] : "cavity " f[2] " × " f[2]
      claim = (f[15] == "-") ? "" : (f[1] == "shock_tube" ? "< 10 % (64–128 divisions)" : "< 1 % (about 32 divisions)")
      printf "| %s | %d | %s%s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", name, f[3], sec(f[4]),
        (f[5] == "measured" || f[5] ~ /^median/) ? "" : "*", f[6], pct(f[7]), pct(f[8]), pct(f[9]), pct(f[10]),
        f[11] == "-" ? "-" : sprintf("%.2f", f[11]), pct(f[12]), pct(f[13]), pct(f[14]), claim
    }
  }
}
