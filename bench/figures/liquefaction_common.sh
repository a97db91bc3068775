# Helpers of the chapter 6 figure scripts (sourced after bench/common.sh and soil_common.sh).
# phase_frames MOVE DIR T...: the frames nearest to the times T as DIR/at<T>.dat (plain rows
# of MOVE.MGF: id pmat x y vx vy ...).
phase_frames() {
  _m=$1; _d=$2; shift 2
  for _t in "$@"; do frame_at "$_m" "$_t" > "$_d/at$_t.dat"; done
}
# panels FIG TITLE DIR XR YR LAYOUT PLOT T...: one panel per time of the frames in DIR/at<T>.dat,
# the walls in grey and then PLOT (gnuplot plot items reading the file f).
panels() {
  _fig=$1; _title=$2; _d=$3; _xr=$4; _yr=$5; _lay=$6; _items=$7; shift 7
  gnuplot <<GP
set terminal pngcairo size 1400,900 font ",11"
set output "$_fig"
set multiplot layout $_lay title "$_title"
set size ratio -1; unset key; set xlabel "x [m]"; set ylabel "y [m]"
set xrange [$_xr]; set yrange [$_yr]
do for [t in "$*"] {
  set title "t = ".t." s"
  f = "$_d/at".t.".dat"
  plot f u (\$2==0?\$3:1/0):4 w p pt 7 ps 0.3 lc rgb "#909090", $_items
}
unset multiplot
GP
}
# configurations FIG TITLE DIR XR YR LAYOUT T...: water blue, soil brown (a single-phase run
# has its material in brown).
configurations() {
  _a=$1; _b=$2; _c=$3; _x=$4; _y=$5; _l=$6; shift 6
  panels "$_a" "$_b" "$_c" "$_x" "$_y" "$_l" \
    'f u ($2==2?$3:1/0):4 w p pt 7 ps 0.5 lc rgb "#a0522d", f u ($2==1?$3:1/0):4 w p pt 7 ps 0.25 lc rgb "#1e64c8"' "$@"
}
# vectors FIG TITLE DIR XR YR LAYOUT PMAT SCALE T...: velocity vectors of material PMAT
# (an arrow's length is the distance covered in SCALE seconds).
vectors() {
  _a=$1; _b=$2; _c=$3; _x=$4; _y=$5; _l=$6; _pm=$7; _sc=$8; shift 8
  panels "$_a" "$_b" "$_c" "$_x" "$_y" "$_l" \
    "f u (\$2==$_pm?\$3:1/0):4:(\$5*$_sc):(\$6*$_sc) w vectors head size 0.004,20 lc rgb \"#b03060\"" "$@"
}
# hamada_points FIG COLUMN YLABEL TITLE R1 R2 R3 RLABEL: one STEP.DAT column (x 100) of the three
# measuring points of Hamada's box (6.3) against time, with the test's values R1-R3.
hamada_points() {
  _fig=$1; _col=$2; _yl=$3; _title=$4; _r1=$5; _r2=$6; _r3=$7; _rl=$8
  _d="$OUT/shaking-table-hamada"
  _k=1
  # One file per measuring point (the rows of STEP.DAT interleave the tracks).
  for _id in $(awk '$2 == "TRACK" && $3 ~ /^point/ {print $1}' "$_d/2.dat"); do
    awk -v id="$_id" '!/^#/ && $3 == id' "$_d/STEP.DAT" > "$_d/track$_k.dat"; _k=$((_k + 1))
  done
  gnuplot <<GP
set terminal pngcairo size 1100,700 font ",11"
set output "$_fig"
set title "$_title"
set xlabel "t [s]"; set ylabel "$_yl"; set key top left
plot "$_d/track1.dat" u 2:(100*\$$_col) w l lw 2 lc rgb "#b03060" t "point 1 (SPH)", \
     "$_d/track2.dat" u 2:(100*\$$_col) w l lw 2 lc rgb "#2e8b57" t "point 2 (SPH)", \
     "$_d/track3.dat" u 2:(100*\$$_col) w l lw 2 lc rgb "#1e64c8" t "point 3 (SPH)", \
     $_r1 w l dt 2 lc rgb "#b03060" t "point 1, $_rl", \
     $_r2 w l dt 2 lc rgb "#2e8b57" t "point 2, test", \
     $_r3 w l dt 2 lc rgb "#1e64c8" t "point 3, test"
GP
}
