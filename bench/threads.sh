#!/bin/sh
# make bench-threads: each mode's speed-up from 1 to 2 threads. The cases of `make
# bench-scale` at THREADS_SIZE particles (1e5 by default; THREADS_CASES selects, the AMG cases
# left out by default: hypre's MPI start is a fixed cost) run with six times their bench-scale
# steps (frames only at the start and the end, which at 10^5 particles would otherwise take
# most of the time), THREADS_RUNS runs each (median, 3 by default), on 1 and on 2 threads.
# OUT/threads.md holds the table; the outputs must be the same on both (the data lines of
# MOVE.MGF and STEP.DAT), or the script fails.
set -eu
B=$(cd "$1" && pwd); OUT=$2
ROOT=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$OUT"; OUT=$(cd "$OUT" && pwd)
SIZE=${THREADS_SIZE:-1e5}
CASES=${THREADS_CASES:-"dambreak-isph dambreak-wc column-collapse bingham-slump dambreak-3d soil-water"}
for t in 1 2; do
  OMP_NUM_THREADS=$t SCALE_SIZES=$SIZE SCALE_RUNS=${THREADS_RUNS:-3} SCALE_STEPS_FACTOR=6 \
    SCALE_CASES="$CASES" "$ROOT/bench/scale.sh" "$B" "$OUT/t$t" > "$OUT/t$t.log" 2>&1 \
    || { cat "$OUT/t$t.log"; exit 1; }
done
table="$OUT/threads.md.tmp"
{
  echo "# geosph bench-threads, $(date -u +%Y-%m-%d), $(nproc) cores: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')"
  echo
  echo "| case | D | particles | steps | 1 thread [s] | 2 threads [s] | speed-up | PPE it/step |"
  echo "|---|---|---|---|---|---|---|---|"
} > "$table"
for c in $CASES; do
  for t in 1 2; do
    d="$OUT/t$t/$c/N$SIZE"
    grep -hv '^#' "$d/MOVE.MGF" "$d/STEP.DAT" | md5sum | cut -d' ' -f1 > "$OUT/$c.t$t.digest"
  done
  cmp -s "$OUT/$c.t1.digest" "$OUT/$c.t2.digest" || { echo "FAIL: $c differs on 1 and 2 threads"; exit 1; }
  r1=$(grep "^| $c |" "$OUT/t1/scale.md"); r2=$(grep "^| $c |" "$OUT/t2/scale.md")
  printf '%s\n%s\n' "$r1" "$r2" | awk -F'|' '
    NR == 1 {c = $2; D = $3; np = $5; n = $6; w1 = $8; its = $11}
    NR == 2 {w2 = $8; printf "|%s|%s|%s|%s| %.3f | %.3f | %.2f |%s|\n", c, D, np, n, w1, w2, (w2 > 0) ? w1 / w2 : 0, its}' >> "$table"
done
mv "$table" "$OUT/threads.md"
cat "$OUT/threads.md"
echo "table: $OUT/threads.md"
