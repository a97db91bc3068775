#!/bin/sh
# Book Figs. 6.11 and 6.13: horizontal displacements at the three measuring points of
# Hamada's tilted box (6.3), with the test's stable values of Table 6.4.
set -eu
B=$1; OUT=$2; FIG=$3
D=$(dirname "$0")
. "$D/../common.sh"
ensure_run "$B" "$OUT" shaking-table-hamada
S="$OUT/shaking-table-hamada/STEP.DAT"
ids=$(awk '$2 == "TRACK" {printf "%s ", $1}' "$OUT/shaking-table-hamada/2.dat")
set -- $ids
# One file per measuring point (the rows of STEP.DAT interleave the tracks).
k=1
for id in "$@"; do
  awk -v id="$id" '!/^#/ && $3 == id' "$S" > "$OUT/shaking-table-hamada/track$k.dat"; k=$((k + 1))
done
T="$OUT/shaking-table-hamada/track"
gnuplot <<GP
set terminal pngcairo size 1100,700 font ",11"
set output "$FIG/fig-6.11.png"
set title "Fig. 6.11/6.13: horizontal displacement at the measuring points, Hamada's box (6.3; the tilt is at t = 0 of the run)"
set xlabel "t [s]"; set ylabel "u_x [cm]"; set key top left
plot "${T}1.dat" u 2:(100*\$6) w l lw 2 lc rgb "#b03060" t "point 1 (SPH)", \
     "${T}2.dat" u 2:(100*\$6) w l lw 2 lc rgb "#2e8b57" t "point 2 (SPH)", \
     "${T}3.dat" u 2:(100*\$6) w l lw 2 lc rgb "#1e64c8" t "point 3 (SPH)", \
     9.6 w l dt 2 lc rgb "#b03060" t "point 1, test (Table 6.4)", \
     2.5 w l dt 2 lc rgb "#2e8b57" t "point 2, test", \
     1.0 w l dt 2 lc rgb "#1e64c8" t "point 3, test"
GP
