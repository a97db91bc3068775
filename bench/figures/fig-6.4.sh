#!/bin/sh
# The model's side of book Fig. 6.4 (the excess pore pressure of the model test): the excess
# pore pressure pex of the soil in the coupled model of the liquefied block (6.2.3), which
# starts liquefied (EXCESS 1: pex is the buoyant weight of the soil above), at t = 0, 1, 3
# and 6 s (one colour scale, to the largest at the start), and its mean and largest over the
# soil against time: the dissipation the book names as what ends the flow (6.2.3). The mean
# dips below zero over the first half second, while the collapsing block accelerates.
set -eu
B=$1; OUT=$2; FIG=$3
D=$(dirname "$0")
. "$D/../common.sh"; . "$D/soil_common.sh"; . "$D/liquefaction_common.sh"
ensure_run "$B" "$OUT" liquefied-block-coupled
R="$OUT/liquefied-block-coupled"
col=$(sed -n 's/^# columns: //p' "$R/MOVE.MGF" | head -1 | tr ' ' '\n' | grep -n '^pex\[' | cut -d: -f1)
[ -n "$col" ] || { echo "fig-6.4: $R/MOVE.MGF has no pex column (run it again)"; exit 1; }
phase_frames "$R/MOVE.MGF" "$R" 0 1 3 6
awk -v c="$col" '/^# frame/ { if (n) printf "%g %g %g\n", t, s / n, m; t = $NF; s = 0; n = 0; m = -1e300; next }
  !/^#/ && NF >= c && $2 == 2 { s += $c; n++; if ($c > m) m = $c }
  END { if (n) printf "%g %g %g\n", t, s / n, m }' "$R/MOVE.MGF" > "$R/pex-history.dat"
top=$(awk 'NR == 1 {print $3}' "$R/pex-history.dat")
gnuplot <<GP
set terminal pngcairo size 1400,1000 font ",11"
set output "$FIG/fig-6.4.png"
set multiplot title "Excess pore pressure of the soil, 6.2.3 coupled model (geosph NNB=3), from the liquefied start"
set palette defined (0 "#2040a0", 0.5 "#f0e060", 1 "#b02020")
set cbrange [0:$top]; set cblabel "pex [Pa]"
set size ratio -1; unset key; set xlabel "x [m]"; set ylabel "y [m]"
set xrange [-0.02:1.0]; set yrange [-0.02:0.2]
i = 0
do for [t in "0 1 3 6"] {
  set origin (i % 2) * 0.5, 0.67 - int(i / 2) * 0.33; set size 0.5, 0.33
  set title "t = ".t." s"
  f = "$R/at".t.".dat"
  plot f u (\$2==0?\$3:1/0):4 w p pt 7 ps 0.3 lc rgb "#909090", \
       f u (\$2==2?\$3:1/0):4:$col w p pt 7 ps 0.5 lc palette
  i = i + 1
}
set size ratio 0; set origin 0.1, 0.0; set size 0.8, 0.33
set title "over the soil particles"; set key top right
set xlabel "t [s]"; set ylabel "pex [Pa]"; set autoscale xy
plot "$R/pex-history.dat" u 1:2 w l lw 2 t "mean", "" u 1:3 w l lw 2 t "largest"
unset multiplot
GP
