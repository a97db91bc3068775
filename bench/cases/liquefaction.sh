#!/bin/sh
# The four cases of book ch. 6 at the book's settings, each with its wall time beside its
# error measure (docs/validation-liquefaction.md):
# - 6.2.2 liquefied-block (single phase, Bingham): kinetic energy over its last second
#   against its peak (the book: at rest by 6 s);
# - 6.3 shaking-table-hamada: the tilted layer's surface against its lubrication solution
#   (mean RMS over the run, relative to the levelled subsidence);
# - 6.2.3 liquefied-block-coupled at the book's DT (3e-5 s) and at the stable step
#   (1.5e-4 s, the water's sound speed once the skeleton's modulus has decayed): the soil
#   front at 3 s, and its change against the book's DT;
# - 6.4 embankment-sweden at the scene's DT: the right front beyond the toe at 120 s
#   against the field's runout of about 60 m.
# Medians of BENCH_RUNS runs (default 3) for 6.2.2 and 6.3; the coupled runs take minutes
# each and run BENCH_LONG_RUNS times (default 1). Rows for bench.sh; OUT/error-time.dat.
set -eu
B=$1; OUT=$2
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
. "$ROOT/bench/common.sh"
RUNS=${BENCH_RUNS:-3}
LONG=${BENCH_LONG_RUNS:-1}
mkdir -p "$OUT"
: > "$OUT/error-time.dat.tmp"
echo "# columns: case particles wall[s] error[-]" >> "$OUT/error-time.dat.tmp"
steps_of() { grep -m1 ' NSTEP ' "$1/2.dat" | awk '{print $1}'; }
# front_at DIR T: the soil front [m] of the frame nearest to T s in DIR/fronts.txt.
front_at() {
  awk -v t="$2" '!/^#/ && NF == 4 { d = $1 - t; if (d < 0) d = -d; if (best == "" || d < best) { best = d; f = $2 } }
    END { print f }' "$1/fronts.txt"
}

d="$OUT/liquefied-block"
STEPS=6000 bench_point "$RUNS" "$B" "$ROOT/data/liquefied-block/scene.txt" "$d"
"$B/validate_soil" rest "$d" > "$d/rest.txt"
tail=$(awk '$1=="ke_tail_ratio"{print $2}' "$d/rest.txt")
echo "liquefied-block $NP $W $tail" >> "$OUT/error-time.dat.tmp"
echo "| liquefied-block (6.2.2) | 0.005 | $NP | 6000 | $W | $RATE | $ITS | kinetic energy over the last 1 s / its peak (book: at rest by 6 s) | $tail |"

d="$OUT/shaking-table-hamada"
n=5500
STEPS=$n bench_point "$RUNS" "$B" "$ROOT/data/shaking-table-hamada/scene.txt" "$d"
"$B/validate_liquefaction" tilted-layer "$d" > "$d/tilted.txt"
rms=$(awk '$1=="profile_rms_mean"{print $4}' "$d/tilted.txt")
echo "shaking-table-hamada $NP $W $rms" >> "$OUT/error-time.dat.tmp"
echo "| shaking-table-hamada (6.3) | 0.02 | $NP | $n | $W | $RATE | $ITS | surface RMS vs lubrication solution / levelled subsidence | $rms |"

book_front=""
for dt in 3e-5 1.5e-4; do
  d="$OUT/liquefied-block-coupled-dt$dt"
  n=$(awk -v dt="$dt" 'BEGIN{printf "%d", 6.0 / dt + 0.5}')
  every=$(awk -v n="$n" 'BEGIN{printf "%d", n / 40}')
  STEPS=$n bench_point "$LONG" "$B" "$ROOT/data/liquefied-block-coupled/scene.txt" "$d" \
    dt=$dt steps=$n output_every=$every screen_every=$((every * 4))
  "$B/validate_liquefaction" fronts "$d" > "$d/fronts.txt"
  f3=$(front_at "$d" 3)
  [ -n "$book_front" ] || book_front=$f3
  change=$(awk -v a="$f3" -v b="$book_front" -v x0=0.325 'BEGIN{printf "%.3g", (a - b) / (b - x0)}')
  ahead=$(awk '$1=="water_ahead"{print $2}' "$d/fronts.txt")
  echo "liquefied-block-coupled-dt$dt $NP $W $change" >> "$OUT/error-time.dat.tmp"
  echo "| liquefied-block-coupled (6.2.3), DT $dt s | 0.01 | $NP | $n | $W | $RATE | $ITS | soil front at 3 s (m); its travel's change against DT 3e-5 s; water ahead at 6 s (m) | $f3; $change; $ahead |"
done

d="$OUT/embankment-sweden"
n=$(grep '^steps ' "$ROOT/data/embankment-sweden/scene.txt" | awk '{print $2}')
STEPS=$n bench_point "$LONG" "$B" "$ROOT/data/embankment-sweden/scene.txt" "$d"
"$B/validate_liquefaction" fronts "$d" > "$d/fronts.txt"
beyond=$(awk '!/^#/ && NF == 4 { f = $2 } END { printf "%.4g", f - 31.0 }' "$d/fronts.txt")
err=$(awk -v b="$beyond" 'BEGIN{printf "%.3g", (b - 60.0) / 60.0}')
echo "embankment-sweden $NP $W $err" >> "$OUT/error-time.dat.tmp"
echo "| embankment-sweden (6.4) | 0.5 | $NP | $n | $W | $RATE | $ITS | right front beyond the toe at 120 s (m) against the field's 60 m | $beyond; $err |"
mv "$OUT/error-time.dat.tmp" "$OUT/error-time.dat"
