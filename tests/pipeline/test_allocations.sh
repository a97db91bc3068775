#!/bin/sh
# No allocation in the time loop (issue "Speed at scale"): each mode's scene runs N and 8 N
# steps under the preloaded counter of build/libmalloc_counter.so (every malloc, calloc and
# realloc), with frames and progress lines only at the end. What the longer run allocates
# more must stay below one per 20 extra steps: a list that outgrows its capacity grows (about
# a dozen times over a run as the flow spreads), nothing is allocated per step. Before the
# solver and search kept their storage the dam break allocated about 4.7 times a step.
# The sparse direct factorisations (the Bingham viscous step past its iteration budget, the
# stiff drag's kept factor) allocate when they factorise; the scenes here do not need them.
set -eu
B=$1; S=$2
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-alloc.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
LIB="$B/libmalloc_counter.so"
[ -f "$LIB" ] || fail "no $LIB (build the tests)"
N=50
count() {  # scene steps -> mallocs
  d="$W/$(basename "$(dirname "$1")")-$2"
  mkdir -p "$d"
  sed -e "s/^steps .*/steps $2/" -e '/^output_every/d' -e '/^screen_every/d' "$1" > "$d/scene.txt"
  printf 'output_every 100000\nscreen_every 100000\n' >> "$d/scene.txt"
  "$B/discretize" "$d/scene.txt" -o "$d" >/dev/null 2>&1
  "$B/fc" -C "$d" >/dev/null 2>&1
  OMP_NUM_THREADS=1 LD_PRELOAD="$LIB" "$B/dlsph" -C "$d" -q 2>&1 >/dev/null | awk '$1 == "mallocs" {print $2}'
}
# The dam break with particle shifting (and its Taylor step), which no scene of data/ runs.
mkdir -p "$W/scenes/dambreak-shifting"
{ cat "$S/data/dambreak/scene.txt"; echo "shifting 1"; } > "$W/scenes/dambreak-shifting/scene.txt"
for scene in dambreak dambreak-shifting dambreak-wc column-collapse shear-mcc shaking-table-hamada liquefied-block-coupled; do
  f="$S/data/$scene/scene.txt"
  [ -f "$f" ] || f="$W/scenes/$scene/scene.txt"
  a=$(count "$f" $N)
  b=$(count "$f" $((8 * N)))
  [ -n "$a" ] && [ -n "$b" ] || fail "$scene: no count (did the run fail?)"
  extra=$((b - a))
  echo "$scene: $a allocations in $N steps, $b in $((8 * N)): $extra for $((7 * N)) more steps"
  [ "$extra" -le $((7 * N / 20)) ] || fail "$scene allocates in its time loop ($extra for $((7 * N)) steps)"
done
