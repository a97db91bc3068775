#!/bin/sh
# Fixed walls of the solid scheme take their stress from the material (wall_stress_extrapolation.h;
# issue "numerical defects", item 1). A Drucker-Prager column at rest in a box
# (tests/pipeline/scenes/column-at-rest.txt, 0.2 m of aluminium bars, K0 start):
#  - the lowest material row carries sigma_yy = rho g (H - y) within 2 %, and so does the first
#    wall row below it (rho g (H + dx/2)): the floor carries the column;
#  - the lowest row stays at half a spacing above the bed line (0.45-0.55 dx);
#  - the same column with the walls' own integrated stress carries 8 % too little (the defect):
#    the check is not passed by construction;
#  - the collapse of a column of aspect ratio 2 (tests/pipeline/scenes/column-collapse-a2.txt)
#    converges: its toe (the deposit a tenth of the initial height thick) moves between 5 and
#    2.5 mm by less than half what it moved between 10 and 5 mm.
set -eu
B=$1; S=$2
. "$S/bench/common.sh"
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-wallstress.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
measure() {  # DIR: lowest-row y, lowest-row sigma_yy, first-wall-row sigma_yy (last frame)
  awk -v dx=0.005 '/^# columns:/{for (k = 3; k <= NF; k++) {c = $k; sub(/\[.*/, "", c); col[c] = k - 2}; next}
       /^# frame/{f = $3; delete s; n = nw = y = sy = sw = 0; next} /^#/ || NF < 5 {next}
       $col["pmat"] > 0 && $col["y"] < dx {n++; y += $col["y"]; sy += $col["syy"]}
       $col["pmat"] == 0 && $col["y"] < 0 && $col["y"] > -dx && $col["x"] > 2 * dx && $col["x"] < 0.1 - 2 * dx {nw++; sw += $col["syy"]}
       END{printf "%.6g %.6g %.6g\n", y / n, sy / n, sw / nw}' "$1/MOVE.MGF"
}
run_scene "$B" "$S/tests/pipeline/scenes/column-at-rest.txt" "$W/rest" || fail "run: $(tail -1 "$W/rest/dlsph.log")"
grep -q "stress extrapolated from the material" "$W/rest/dlsph.log" || fail "the term list does not name the wall stress"
set -- $(measure "$W/rest")
echo "column at rest: lowest row at y = $1 m, sigma_yy $2 Pa; first wall row sigma_yy $3 Pa"
awk -v y="$1" -v s="$2" -v w="$3" 'BEGIN{rgh = 2650 * 9.81
  e1 = -s / (rgh * (0.2 - y)) - 1; e2 = -w / (rgh * 0.2025) - 1
  printf "errors: lowest row %.4f, wall row %.4f, lowest row height %.3f dx\n", e1, e2, y / 0.005
  exit !(e1 * e1 < 0.02 * 0.02 && e2 * e2 < 0.02 * 0.02 && y > 0.45 * 0.005 && y < 0.55 * 0.005)}' ||
  fail "the floor does not carry the column (bounds: 2 %, 0.45-0.55 dx)"
run_scene "$B" "$S/tests/pipeline/scenes/column-at-rest.txt" "$W/int" wall_stress=integrated || fail "integrated run"
set -- $(measure "$W/int")
awk -v w="$3" 'BEGIN{e = -w / (2650 * 9.81 * 0.2025) - 1; printf "integrated wall stress: wall row error %.4f\n", e; exit !(e * e > 0.02 * 0.02)}' ||
  fail "the integrated wall stress should miss the bound (the defect this guards)"
for dx in 0.01 0.005 0.0025; do
  case $dx in 0.01) dt=8e-5; n=8000 ;; 0.005) dt=4e-5; n=16000 ;; 0.0025) dt=2e-5; n=32000 ;; esac
  run_scene "$B" "$S/tests/pipeline/scenes/column-collapse-a2.txt" "$W/a2-$dx" spacing=$dx dt=$dt steps=$n output_every=$((n / 8)) ||
    fail "collapse at $dx: $(tail -1 "$W/a2-$dx/dlsph.log")"
  "$B/validate_ep" column "$W/a2-$dx" --length 0.1 --height 0.2 | awk -v dx=$dx '$1 == "runout_toe_tenth_height_m" {print dx, $2}' >> "$W/toes"
done
cat "$W/toes"
awk '{t[NR] = $2} END{d1 = t[2] - t[1]; d2 = t[3] - t[2]; if (d1 < 0) d1 = -d1; if (d2 < 0) d2 = -d2
     printf "toe change 10 -> 5 mm %.4f m, 5 -> 2.5 mm %.4f m\n", d1, d2; exit !(d2 < 0.5 * d1 || (d1 == 0 && d2 == 0))}' "$W/toes" ||
  fail "the collapse runout does not converge"
echo "wall stress: ok"
