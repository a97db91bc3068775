#!/bin/sh
# Dam break (book Fig. 4.1) at three spacings: surge-front error against Martin and Moyce
# (1952) against wall time. Rows for bench.sh; curves in OUT/error-time.dat. SCHEME selects
# the water scheme (projection, the default, or weakly-compressible: dambreak-wc.sh).
set -eu
B=$1; OUT=$2
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
. "$ROOT/bench/common.sh"
RUNS=${BENCH_RUNS:-3}
SCHEME=${SCHEME:-projection}
label=dambreak; [ "$SCHEME" = projection ] || label="dambreak ($SCHEME)"
mkdir -p "$OUT"
: > "$OUT/error-time.dat.tmp"
echo "# columns: spacing[m] particles wall[s] front_error[-] height_error[-]" >> "$OUT/error-time.dat.tmp"
for dx in 0.01 0.005 0.0025; do
  case $dx in 0.01) dt=1e-3; n=300 ;; 0.005) dt=5e-4; n=600 ;; 0.0025) dt=2.5e-4; n=1200 ;; esac
  d="$OUT/dx$dx"
  STEPS=$n bench_point "$RUNS" "$B" "$ROOT/data/dambreak/scene.txt" "$d" spacing=$dx dt=$dt steps=$n output_every=$((n / 30)) scheme=$SCHEME
  w=$W; np=$NP; rate=$RATE; its=$ITS
  err=$("$B/validate" martin-moyce "$d" | awk '$1=="front_Z"{f=$3} $1=="height_H"{h=$3} END{print f, h}')
  echo "$dx $np $w $err" >> "$OUT/error-time.dat.tmp"
  echo "| $label | $dx | $np | $n | $w | $rate | $its | front / height vs Martin-Moyce (mean rel.) | $(echo $err | awk '{printf "%.3f / %.3f", $1, $2}') |"
done
mv "$OUT/error-time.dat.tmp" "$OUT/error-time.dat"
