#!/bin/sh
# Writes reference/*/tolerance from a spread file of bench/reference_spread.sh: for every
# column, ABS = max(10 x the largest difference measured, 1e-9 x the largest |value| of the
# column in the stored files), REL = 1e-6 (the 7 significant digits the tables are printed
# with); integer columns (step, id, pmat, free, ...) must match exactly. docs/references.md.
# usage: bench/reference_tolerances.sh reference/spread.txt
set -eu
SPREAD=$1
ROOT=$(cd "$(dirname "$0")/.." && pwd)
for d in "$ROOT"/reference/*/; do
  n=$(basename "$d")
  [ -f "$d/recipe" ] || continue
  files=""
  for f in STEP.DAT MOVE.MGF FORCE.DAT; do [ -f "$d/$f" ] && files="$files $d/$f"; done
  # shellcheck disable=SC2086
  awk -v n="$n" -v spread="$SPREAD" '
    BEGIN {
      while ((getline line < spread) > 0) {
        split(line, a, " ")
        if (a[1] == n && a[5] + 0 > s[a[4]]) s[a[4]] = a[5] + 0
      }
    }
    FNR == 1 {cols = 0}
    /^# columns:/ {
      cols = NF - 2
      for (k = 3; k <= NF; k++) {name[k - 2] = $k; sub(/\[.*/, "", name[k - 2]); seen[name[k - 2]] = 1}
      next
    }
    /^#/ || NF < cols {next}
    {
      for (k = 1; k <= cols; k++) {
        c = name[k]; v = $k + 0; if (v < 0) v = -v
        if (v > big[c]) big[c] = v
        if ($k !~ /^-?[0-9]+$/) real[c] = 1
      }
    }
    END {
      print "# Tolerances of the regression diff (compare): COLUMN ABS REL, written by"
      print "# bench/reference_tolerances.sh from the spread of bench/reference_spread.sh (2 threads,"
      print "# and a build whose fused multiply-adds round differently): ABS = max(10 x that spread,"
      print "# 1e-9 x the column'"'"'s largest value), REL = 1e-6; integer columns exactly. docs/references.md."
      print "* 0 1e-6"
      for (c in seen) {
        if (!real[c]) { printf "%s 0 0\n", c; continue }
        t = 10 * s[c]; f = 1e-9 * big[c]; if (f > t) t = f
        printf "%s %.3g 1e-6\n", c, t
      }
    }' $files | { IFS= read -r l1; IFS= read -r l2; IFS= read -r l3; IFS= read -r l4; IFS= read -r l5
                  printf '%s\n%s\n%s\n%s\n%s\n' "$l1" "$l2" "$l3" "$l4" "$l5"; sort; } > "$d/tolerance"
  echo "reference/$n/tolerance"
done
