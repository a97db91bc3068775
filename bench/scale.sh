#!/bin/sh
# make bench-scale: cost against particle count. Each case of the table below is refined to
# about 10^3, 10^4, 10^5 and 10^6 particles (SCALE_SIZES to choose; the spacing follows
# N ~ dx^-2 in 2D, dx^-3 in 3D, the step follows dx) and run for a few steps from its initial
# state; the rows give particles, steps and sub-steps, wall time (median of SCALE_RUNS runs,
# 3 by default, 1 for the 10^6 points), particle-steps/s over the sub-steps, pressure
# iterations per step, peak memory per particle and the threads used. OUT/scale.md holds the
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
dambreak-wc:dambreak:2:0.005:5e-4:10:scheme=weakly-compressible
column-collapse:column-collapse:2:0.005:4e-5:20:
bingham-slump:slump-1:2:0.01:0.005:10:
dambreak-3d:dambreak-3d:3:0.01:1e-3:5:"
table="$OUT/scale.md.tmp"
{
  echo "# geosph bench-scale, $(date -u +%Y-%m-%d), $(nproc) cores, $OMP_NUM_THREADS threads: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')"
  echo
  echo "| case | D | spacing [m] | particles | steps | sub-steps | wall [s] | particle-steps/s | s per particle-step | PPE it/step | peak memory per particle [bytes] |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|"
} > "$table"
: > "$OUT/scale.dat.tmp"
echo "$CASES" | while IFS=: read -r label scene dim dx0 dt0 steps extra; do
  [ -n "$label" ] || continue
  probe="$OUT/$label/probe"
  mkdir -p "$probe"
  "$B/discretize" "$ROOT/data/$scene/scene.txt" -o "$probe" 2>/dev/null
  n0=$(awk 'NR==1{print $1}' "$probe/2.dat")
  for target in $SIZES; do
    dx=$(awk -v d="$dx0" -v n0="$n0" -v n="$target" -v D="$dim" 'BEGIN{printf "%.5g", d * (n0 / n) ^ (1 / D)}')
    dt=$(awk -v t="$dt0" -v d="$dx" -v d0="$dx0" 'BEGIN{printf "%.4g", t * d / d0}')
    runs=$RUNS; [ "$target" = 1e6 ] && runs=1
    d="$OUT/$label/N$target"
    # shellcheck disable=SC2086
    STEPS=$steps bench_point "$runs" "$B" "$ROOT/data/$scene/scene.txt" "$d" spacing=$dx dt=$dt \
      steps=$steps output_every=$steps screen_every=$steps checkpoint_minutes=0 $extra
    sub=$(summary_field "$d" sub-steps)
    mib=$(grep '^summary:' "$d/dlsph.log" | sed 's|.*peak memory \([0-9.]*\) MiB.*|\1|')
    awk -v l="$label" -v D="$dim" -v dx="$dx" -v np="$NP" -v n="$steps" -v sub="$sub" -v w="$W" \
        -v its="$ITS" -v mib="$mib" 'BEGIN{
      ps = np * sub; rate = (w > 0) ? ps / w : 0;
      printf "| %s | %s | %s | %d | %d | %d | %.3f | %.3g | %.3g | %s | %.0f |\n", l, D, dx, np, n, sub, w, rate, (ps > 0) ? w / ps : 0, its, mib * 1048576 / np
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
