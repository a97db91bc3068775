#!/bin/sh
# make bench-scale: cost against particle count. Each case of the table below is refined to
# about 10^3, 10^4, 10^5 and 10^6 particles (SCALE_SIZES to choose; the spacing follows
# N ~ dx^-2 in 2D, dx^-3 in 3D, the step follows dx) and run for a few steps from its initial
# state; the rows give particles, steps and sub-steps, wall time (median of SCALE_RUNS runs,
# 3 by default, one run of a fifth of the steps for the 10^6 points; SCALE_CASES selects cases,
# SCALE_STEPS_FACTOR multiplies the steps), particle-steps/s over the sub-steps, pressure
# iterations and wall time per step, peak memory per particle and the threads used. OUT/scale.md holds the
# table, OUT/scale.png the time per particle-step against N on log-log axes.
set -eu
B=$(cd "$1" && pwd); OUT=$2
ROOT=$(cd "$(dirname "$0")/.." && pwd)
. "$ROOT/bench/common.sh"
mkdir -p "$OUT"; OUT=$(cd "$OUT" && pwd)
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-2}
SIZES=${SCALE_SIZES:-"1e3 1e4 1e5 1e6"}
RUNS=${SCALE_RUNS:-3}
# case label | scene | dimension | spacing of the scene | its particle count at that spacing
# (measured by a discretize at start) | DT at that spacing | steps per run | extra keys
CASES="dambreak-isph:dambreak:2:0.005:5e-4:10:
dambreak-isph-amg:dambreak:2:0.005:5e-4:10:ppe_solver=amg
dambreak-wc:dambreak:2:0.005:5e-4:10:scheme=weakly-compressible
column-collapse:column-collapse:2:0.005:4e-5:20:
bingham-slump:slump-1:2:0.01:0.005:10:
bingham-slump-amg:slump-1:2:0.01:0.005:10:ppe_solver=amg
dambreak-3d:dambreak-3d:3:0.01:1e-3:5:
soil-water:soil-water-rest:2:0.01:1e-4:10:"
table="$OUT/scale.md.tmp"
{
  echo "# geosph bench-scale, $(date -u +%Y-%m-%d), $(nproc) cores, $OMP_NUM_THREADS threads: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')"
  echo
  echo "| case | D | spacing [m] | particles | steps | sub-steps | wall [s] | particle-steps/s | s per particle-step | PPE it/step | PPE ms/step | peak memory per particle [bytes] |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
} > "$table"
: > "$OUT/scale.dat.tmp"
echo "$CASES" | while IFS=: read -r label scene dim dx0 dt0 steps extra; do
  [ -n "$label" ] || continue
  # SCALE_CASES="dambreak-wc dambreak-3d" runs only those cases.
  if [ -n "${SCALE_CASES:-}" ]; then
    case " $SCALE_CASES " in *" $label "*) ;; *) continue ;; esac
  fi
  probe="$OUT/$label/probe"
  mkdir -p "$probe"
  "$B/discretize" "$ROOT/data/$scene/scene.txt" -o "$probe" 2>/dev/null
  n0=$(awk 'NR==1{print $1}' "$probe/2.dat")
  ratio=$(awk '$2 == "H" {h = $1} $2 == "DX" {d = $1} END {print h / d}' "$probe/2.dat")
  w0=$(awk '$1 == "width" {print $2}' "$ROOT/data/$scene/scene.txt")
  for target in $SIZES; do
    dx=$(awk -v d="$dx0" -v n0="$n0" -v n="$target" -v D="$dim" 'BEGIN{printf "%.5g", d * (n0 / n) ^ (1 / D)}')
    # Walls grow as dx^-(D-1), the material as dx^-D: one correction from a trial discretize.
    trial="$OUT/$label/trial"
    mkdir -p "$trial"
    cp "$ROOT/data/$scene/scene.txt" "$trial/scene.txt"
    set_key "$trial/scene.txt" spacing "$dx"
    width_of() {  # a 3D scene's width as a whole number of spacings (at least 2)
      awk -v w="$w0" -v d="$1" 'BEGIN{k = int(w / d + 0.5); if (k < 2) k = 2; printf "%.6g", k * d}'
    }
    [ "$dim" = 3 ] && set_key "$trial/scene.txt" width "$(width_of "$dx")"
    set_key "$trial/scene.txt" smoothing_length "$(awk -v r="$ratio" -v d="$dx" 'BEGIN{printf "%.6g", r * d}')"
    "$B/discretize" "$trial/scene.txt" -o "$trial" 2>/dev/null
    nt=$(awk 'NR==1{print $1}' "$trial/2.dat")
    dx=$(awk -v d="$dx" -v nt="$nt" -v n="$target" -v D="$dim" 'BEGIN{printf "%.5g", d * (nt / n) ^ (1 / D)}')
    rm -rf "$trial"
    dt=$(awk -v t="$dt0" -v d="$dx" -v d0="$dx0" 'BEGIN{printf "%.4g", t * d / d0}')
    # The 10^6 points: one run of a fifth of the steps (at least 2).
    runs=$RUNS; n=$((steps * ${SCALE_STEPS_FACTOR:-1}))
    if [ "$target" = 1e6 ]; then runs=1; n=$(( steps / 5 > 2 ? steps / 5 : 2 )); fi
    d="$OUT/$label/N$target"
    # shellcheck disable=SC2086
    h=$(awk -v r="$ratio" -v d="$dx" 'BEGIN{printf "%.6g", r * d}')
    wkey=""; [ "$dim" = 3 ] && wkey="width=$(width_of "$dx")"
    STEPS=$n bench_point "$runs" "$B" "$ROOT/data/$scene/scene.txt" "$d" spacing=$dx dt=$dt smoothing_length=$h \
      steps=$n output_every=$n screen_every=$n checkpoint_minutes=0 $extra $wkey
    sub=$(summary_field "$d" sub-steps)
    mib=$(grep '^summary:' "$d/dlsph.log" | sed 's|.*peak memory \([0-9.]*\) MiB.*|\1|')
    pms=$(grep '^summary:' "$d/dlsph.log" | sed -n 's|.*pressure solve ms/step \([0-9.e+-]*\) .*|\1|p')
    awk -v l="$label" -v D="$dim" -v dx="$dx" -v np="$NP" -v n="$n" -v nsub="$sub" -v w="$W" \
        -v its="$ITS" -v pms="${pms:-0}" -v mib="$mib" 'BEGIN{
      ps = np * nsub; rate = (w > 0) ? ps / w : 0;
      printf "| %s | %s | %s | %d | %d | %d | %.3f | %.3g | %.3g | %s | %s | %.0f |\n", l, D, dx, np, n, nsub, w, rate, (ps > 0) ? w / ps : 0, its, pms, mib * 1048576 / np
    }' >> "$table"
    echo "$label $NP $W $sub" >> "$OUT/scale.dat.tmp"
    tail -1 "$table"
  done
done
mv "$table" "$OUT/scale.md"
mv "$OUT/scale.dat.tmp" "$OUT/scale.dat"
if command -v gnuplot >/dev/null; then
  plots=""
  for l in $(awk '{print $1}' "$OUT/scale.dat" | sort -u); do
    plots="$plots${plots:+, }'< grep \"^$l \" $OUT/scale.dat' u 2:(\$3/(\$2*\$4)) w lp pt 7 lw 2 t '$l'"
  done
  gnuplot -e "set terminal pngcairo size 800,550; set output '$OUT/scale.png'; set logscale xy; \
    set grid; set xlabel 'particles N'; set ylabel 'wall time per particle-step [s] ($OMP_NUM_THREADS threads)'; \
    set title 'geosph: cost against particle count'; set key top left; plot $plots"
  echo "figure: $OUT/scale.png"
fi
echo "table: $OUT/scale.md"
