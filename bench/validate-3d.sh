#!/bin/sh
# The 3D validations (docs/validation-3d.md), called by bench/validate.sh: the tank at rest
# and the dam break in a 3D channel at 1 cm and 5 mm, each against theory or experiment and
# the channel's front against the 2D run of the same section, spacing, kernel and h.
set -eu
B=$1; OUT=$2; V=${3:-/dev/null}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
. "$ROOT/bench/common.sh"
for s in tank-3d dambreak-3d; do ensure_run "$B" "$OUT" $s; done
echo "== tank-3d: pressure against rho g (H - z), spurious speeds against sqrt(g H)"
check_measure "$V" tank-3d-pressure 0.02 pressure_rms_error_largest_frame 2 "$B/validate" hydrostatic "$OUT/tank-3d"
check_measure "$V" tank-3d-speed 0.02 max_velocity_over_sqrt_gH 2 "$B/validate" hydrostatic "$OUT/tank-3d"
# The channel at 5 mm (63,008 particles, 2-4 minutes on 2 threads) and the 2D sections.
d5="$OUT/dambreak-3d-5mm"
if stale "$B" "$ROOT/data/dambreak-3d/scene.txt" "$d5"; then
  run_scene "$B" "$ROOT/data/dambreak-3d/scene.txt" "$d5" spacing=0.005 dt=5e-4 steps=600 output_every=20
fi
for dx in 0.01 0.005; do
  d2="$OUT/dambreak-3d-section-$dx"
  sed -e '/^dimension/d' -e '/^width/d' -e 's/^gravity 0 0 -9.8/gravity 0 -9.8/' \
    "$ROOT/data/dambreak-3d/scene.txt" > "$OUT/dambreak-3d-section.txt"
  printf 'kernel wendland\nsmoothing_ratio 1.5\n' >> "$OUT/dambreak-3d-section.txt"
  case $dx in 0.01) n=300 dt=1e-3 ;; *) n=600 dt=5e-4 ;; esac
  run_scene "$B" "$OUT/dambreak-3d-section.txt" "$d2" spacing=$dx dt=$dt steps=$n output_every=$((n / 30))
done
for run in "$OUT/dambreak-3d:0.01:0.08" "$d5:0.005:0.03"; do
  d=${run%%:*}; rest=${run#*:}; dx=${rest%%:*}; bound=${rest#*:}
  echo "== dambreak-3d at $dx m: Martin and Moyce (1952)"
  check_case "$V" "dambreak-3d-$dx" 0.15 "$B/validate" martin-moyce "$d"
  "$B/validate" martin-moyce "$d" --series "$d/mm.txt" > /dev/null
  "$B/validate" martin-moyce "$OUT/dambreak-3d-section-$dx" --series "$d/mm2d.txt" > /dev/null
  diff=$(paste "$d/mm.txt" "$d/mm2d.txt" | awk '!/^#/ && $1 > 0.1 {d = $3 / $8 - 1; if (d < 0) d = -d; if (d > m) m = d} END {printf "%.4f", m}')
  echo "front_vs_2D $diff (largest relative difference of the front Z after 0.1 s)"
  if awk -v x="$diff" -v b="$bound" 'BEGIN{exit !(x <= b)}'; then
    echo "   -> PASS (front_vs_2D $diff, bound $bound)"; echo "PASS dambreak-3d-vs-2d-$dx" >> "$V"
  else
    echo "   -> FAIL (front_vs_2D $diff, bound $bound)"; echo "FAIL dambreak-3d-vs-2d-$dx" >> "$V"
  fi
done
# halves LABEL CASE COARSE FINE: the period error of validate_ep CASE must at least halve from
# the run in COARSE (5 mm) to the run in FINE (2.5 mm).
halves() {
  _e5=$("$B/validate_ep" "$2" "$3" | awk '$1 == "period_rel_error" {print $2}')
  _e25=$("$B/validate_ep" "$2" "$4" | awk '$1 == "period_rel_error" {print $2}')
  echo "== $1: the period error from 5 to 2.5 mm, $_e5 -> $_e25"
  if awk -v a="$_e5" -v b="$_e25" 'BEGIN{exit !(a != "" && b != "" && b <= 0.5 * a)}'; then
    echo "   -> PASS (falls by at least half)"; echo "PASS $1-converges" >> "$V"
  else
    echo "   -> FAIL (does not fall by half)"; echo "FAIL $1-converges" >> "$V"
  fi
}
# The elasto-plastic modes in 3D: simple shear, the cantilever beam (2.5 and 5 mm), the bar in
# axial vibration (5, 3.33, 2.5 mm) and the axisymmetric column collapse (a = 0.5 and 1, at 2 and 1 cm).
for s in shear-elastic-3d elastic-beam-3d column-axisymmetric; do ensure_run "$B" "$OUT" $s; done
# The box to gamma = 0.3 is judged, the book's gamma = 0.6 reported (docs/validation-3d.md).
g3="$OUT/shear-elastic-3d-g03"
if stale "$B" "$ROOT/data/shear-elastic-3d/scene.txt" "$g3"; then
  run_scene "$B" "$ROOT/data/shear-elastic-3d/scene.txt" "$g3" steps=3000
fi
echo "== shear-elastic-3d to gamma 0.3: Hooke (eq. 4.15) and the exact Jaumann simple shear, in the x-z plane"
check_case "$V" shear-elastic-3d-g03 0.01 "$B/validate_ep" shear-elastic "$g3"
echo "== shear-elastic-3d to gamma 0.6 (the book's): reported"
check_case "$V" shear-elastic-3d - "$B/validate_ep" shear-elastic "$OUT/shear-elastic-3d"
b5="$OUT/elastic-beam-3d-5mm"
if stale "$B" "$ROOT/data/elastic-beam-3d/scene.txt" "$b5"; then
  run_scene "$B" "$ROOT/data/elastic-beam-3d/scene.txt" "$b5" spacing=0.005 dt=3.2e-5 steps=12500 output_every=100
fi
# The 2.5 mm beam (eight particles across) is judged against 2 %, the 5 mm one reported; and the
# error must at least halve from 5 to 2.5 mm (docs/validation-3d.md, "The beam").
echo "== elastic-beam-3d-5mm: period of the tip against Euler-Bernoulli beam theory"
check_case "$V" elastic-beam-3d-5mm - "$B/validate_ep" plate "$b5"
echo "== elastic-beam-3d (2.5 mm): period of the tip against Euler-Bernoulli beam theory"
check_case "$V" elastic-beam-3d 0.02 "$B/validate_ep" plate "$OUT/elastic-beam-3d"
halves elastic-beam-3d plate "$b5" "$OUT/elastic-beam-3d"
# The bar in axial vibration (the beam's section and clamp, its first longitudinal mode) at
# 5, 3.33 and 2.5 mm: each against the clamped-free bar within 2 %, and the error falling
# from 5 to 2.5 mm (docs/validation-3d.md, "The bar").
ensure_run "$B" "$OUT" elastic-bar-3d
for run in 0.005:3.2e-5:1875:12 0.0033333333:2.1333e-5:2813:19; do
  dx=${run%%:*}; rest=${run#*:}; dt=${rest%%:*}; rest=${rest#*:}; n=${rest%%:*}; every=${rest#*:}
  d="$OUT/elastic-bar-3d-$dx"
  if stale "$B" "$ROOT/data/elastic-bar-3d/scene.txt" "$d"; then
    run_scene "$B" "$ROOT/data/elastic-bar-3d/scene.txt" "$d" spacing=$dx dt=$dt steps=$n history_every=$every
  fi
  echo "== elastic-bar-3d at $dx m: period of the tip's axial motion against the clamped-free bar"
  check_case "$V" "elastic-bar-3d-$dx" 0.02 "$B/validate_ep" bar "$d"
done
echo "== elastic-bar-3d (2.5 mm): period of the tip's axial motion against the clamped-free bar"
check_case "$V" elastic-bar-3d 0.02 "$B/validate_ep" bar "$OUT/elastic-bar-3d"
halves elastic-bar-3d bar "$OUT/elastic-bar-3d-0.005" "$OUT/elastic-bar-3d"
# The tip's history at 5 and 2.5 mm against the bar's mode (docs/img/elastic-bar-3d.png).
"$B/validate_ep" bar "$OUT/elastic-bar-3d-0.005" --series "$OUT/elastic-bar-3d-5mm.txt" > /dev/null
"$B/validate_ep" bar "$OUT/elastic-bar-3d" --series "$OUT/elastic-bar-3d-2.5mm.txt" > "$OUT/elastic-bar-3d.txt"
T=$(awk '$1 == "period_theory_s" {print $2}' "$OUT/elastic-bar-3d.txt")
gnuplot -e "set terminal pngcairo size 960,420; set output '$OUT/elastic-bar-3d.png';
  set xlabel 't [s]'; set ylabel 'u_x at the tip [mm]'; set key outside right top vertical;
  set title 'Clamped bar in its first axial mode (3D, data/elastic-bar-3d): the tip';
  T = $T; A = 0.4472136 / (2 * pi / T) * 1000; f(x) = A * sin(2 * pi * x / T);
  plot f(x) w l lw 2 dt 2 lc rgb 'black' t sprintf('clamped-free bar, T = %.5f s', T),
  '$OUT/elastic-bar-3d-5mm.txt' u 1:(\$2 * 1000) w l lw 1.5 t 'SPH, 5 mm',
  '$OUT/elastic-bar-3d-2.5mm.txt' u 1:(\$2 * 1000) w l lw 1.5 t 'SPH, 2.5 mm'" &&
  echo "   figure: $OUT/elastic-bar-3d.png"
for a in 0.5 1; do
  for dx in 0.02 0.01; do
    d="$OUT/column-axisymmetric-a$a-$dx"
    [ "$a" = 0.5 ] && [ "$dx" = 0.01 ] && d="$OUT/column-axisymmetric"
    if stale "$B" "$ROOT/data/column-axisymmetric/scene.txt" "$d"; then
      # a = 1: the column 0.1 m high on a floor of radius 0.32 m (Lube: r_inf = 0.224 m), 0.8 s.
      if [ "$a" = 1 ]; then
        sed -e 's/^  0.25 0.0$/  0.32 0.0/' -e 's/^  0.1 0.05$/  0.1 0.1/' -e 's/^  0.0 0.05$/  0.0 0.1/' \
          "$ROOT/data/column-axisymmetric/scene.txt" > "$OUT/column-axisymmetric-a1.txt"
        scene="$OUT/column-axisymmetric-a1.txt"; n=8000
      else
        scene="$ROOT/data/column-axisymmetric/scene.txt"; n=6000
      fi
      case $dx in 0.02) dt=2e-4; n=$((n / 2)) ;; *) dt=1e-4 ;; esac
      run_scene "$B" "$scene" "$d" spacing=$dx dt=$dt steps=$n output_every=$((n / 6))
    fi
    h=0.05; [ "$a" = 1 ] && h=0.1
    echo "== column-axisymmetric a = $a at $dx m: runout against Lube et al. (2004)"
    check_case "$V" "column-axisymmetric-a$a-$dx" 0.15 "$B/validate_ep" column "$d" --axisymmetric --length 0.1 --height $h
  done
done
