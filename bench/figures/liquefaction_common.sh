# Helpers of the chapter 6 figure scripts (sourced after bench/common.sh and soil_common.sh).
# phase_frames MOVE DIR T...: the frames nearest to the times T as DIR/at<T>.dat (plain rows
# of MOVE.MGF: id pmat x y vx vy ...).
phase_frames() {
  _m=$1; _d=$2; shift 2
  for _t in "$@"; do frame_at "$_m" "$_t" > "$_d/at$_t.dat"; done
}
# configurations FIG TITLE DIR XR YR LAYOUT T...: one panel per time, walls grey, water blue,
# soil brown (a single-phase run has its material in brown).
configurations() {
  _fig=$1; _title=$2; _d=$3; _xr=$4; _yr=$5; _lay=$6; shift 6
  gnuplot <<GP
set terminal pngcairo size 1400,900 font ",11"
set output "$_fig"
set multiplot layout $_lay title "$_title"
set size ratio -1; unset key; set xlabel "x [m]"; set ylabel "y [m]"
set xrange [$_xr]; set yrange [$_yr]
do for [t in "$*"] {
  set title "t = ".t." s"
  f = "$_d/at".t.".dat"
  plot f u (\$2==0?\$3:1/0):4 w p pt 7 ps 0.3 lc rgb "#909090", \
       f u (\$2==2?\$3:1/0):4 w p pt 7 ps 0.5 lc rgb "#a0522d", \
       f u (\$2==1?\$3:1/0):4 w p pt 7 ps 0.25 lc rgb "#1e64c8"
}
unset multiplot
GP
}
# vectors FIG TITLE DIR XR YR LAYOUT PMAT SCALE T...: velocity vectors of material PMAT
# (arrows of SCALE seconds: an arrow's length is the distance covered in SCALE s).
vectors() {
  _fig=$1; _title=$2; _d=$3; _xr=$4; _yr=$5; _lay=$6; _pm=$7; _sc=$8; shift 8
  gnuplot <<GP
set terminal pngcairo size 1400,900 font ",11"
set output "$_fig"
set multiplot layout $_lay title "$_title"
set size ratio -1; unset key; set xlabel "x [m]"; set ylabel "y [m]"
set xrange [$_xr]; set yrange [$_yr]
do for [t in "$*"] {
  set title "t = ".t." s"
  f = "$_d/at".t.".dat"
  plot f u (\$2==0?\$3:1/0):4 w p pt 7 ps 0.3 lc rgb "#909090", \
       f u (\$2==$_pm?\$3:1/0):4:(\$5*$_sc):(\$6*$_sc) w vectors head size 0.004,20 lc rgb "#b03060"
}
unset multiplot
GP
}
