#!/bin/sh
# The dam break in a 3D channel (data/dambreak-3d, weakly compressible, eq. 6.2) at about
# 10^5 particles: spacing 5 mm, the channel 0.15 m wide, the first 0.1 s (the speed, not the
# error, is measured here; the error is that of docs/validation-3d.md). Reports particles,
# steps, sub-steps, wall time (median of BENCH_RUNS runs), particle-steps/s counted over the
# sub-steps the scheme takes, and the peak memory per particle of the run.
set -eu
B=$1; OUT=$2
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
. "$ROOT/bench/common.sh"
RUNS=${BENCH_RUNS:-3}
mkdir -p "$OUT"
d="$OUT/dx0.005"
n=200
STEPS=$n bench_point "$RUNS" "$B" "$ROOT/data/dambreak-3d/scene.txt" "$d" spacing=0.005 width=0.15 \
  dt=5e-4 steps=$n output_every=$n
sub=$(summary_field "$d" sub-steps)
rate=$(awk -v np="$NP" -v n="$sub" -v w="$W" 'BEGIN{printf "%.3g", (w > 0) ? np*n/w : 0}')
mib=$(grep '^summary:' "$d/dlsph.log" | sed 's|.*peak memory \([0-9.]*\) MiB.*|\1|')
bpp=$(awk -v m="$mib" -v np="$NP" 'BEGIN{printf "%.0f", m * 1048576 / np}')
echo "| dambreak 3D ($OMP_NUM_THREADS threads, $sub sub-steps) | 0.005 | $NP | $n | $W | $rate | - | peak memory per particle [bytes] | $bpp |"
