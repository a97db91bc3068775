#!/bin/sh
# A 3D landslide at the spacing a hazard map needs: data/landslide-tangjiashan at 5 m (about
# 480,000 particles, 165,000 sliding) instead of the book's 20 m, the scene's dt and at-rest
# stop, then `runout` for the maps. It takes over an hour on two cores, so it runs only when
# named: BENCH_CASES=landslide-5m make bench. Reports the wall time, the peak memory and the
# front travel against the book's 225 m (docs/benchmarks.md, "A 3D landslide at 5 m").
set -eu
case " ${BENCH_CASES:-} " in *" landslide-5m "*) ;; *) exit 0 ;; esac
B=$1; OUT=$2
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
. "$ROOT/bench/common.sh"
d="$OUT/tangjiashan-5m"
STEPS=100000 bench_point 1 "$B" "$ROOT/data/landslide-tangjiashan/scene.txt" "$d" spacing=5 screen_every=20
steps=$(summary_field "$d" steps)
rate=$(awk -v np="$NP" -v n="$steps" -v w="$W" 'BEGIN{printf "%.3g", (w > 0) ? np*n/w : 0}')
mem=$(grep '^summary:' "$d/dlsph.log" | sed 's|.*peak memory \([0-9.]*\) MiB.*|\1|')
"$B/runout" -C "$d" --no-plots > "$d/RUNOUT.TXT.out" 2>/dev/null
front=$(awk '$1 == "runout_m" { printf "%.0f", $2 }' "$d/RUNOUT.TXT.out")
echo "| landslide-tangjiashan at 5 m (3D, to rest; peak memory $mem MiB) | 5 | $NP | $steps | $W | $rate | $ITS | front travel [m] (book 225 m at 20 m) | $front |"
