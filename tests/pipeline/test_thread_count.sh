#!/bin/sh
# The same bits on any number of threads (issue "Speed at scale"): the parallel pair and
# cell-search builds give the serial lists exactly, the IC(0) blocks follow the system's size
# alone and its dot products sum by block, and the other particle loops write only their own
# rows. Each scene runs on 1 and on 3 threads (3 splits the rows unevenly and, on a 2-core
# machine, oversubscribes: OMP_WAIT_POLICY=PASSIVE keeps that from spinning) and the data
# lines of MOVE.MGF and STEP.DAT must be identical. The refined dam break has 47,000 water
# particles, so that its pressure solve runs in two IC(0) blocks.
set -eu
B=$1; S=$2
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-threads.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
run() {  # label scene threads key=value... -> digest of the data lines
  label=$1; scene=$2; threads=$3; shift 3
  d="$W/$label-$threads"
  mkdir -p "$d"
  cp "$S/data/$scene/scene.txt" "$d/scene.txt"
  for kv in "$@"; do
    k=${kv%%=*}; v=${kv#*=}
    if grep -q "^$k " "$d/scene.txt"; then sed -i "s|^$k .*|$k $v|" "$d/scene.txt"; else echo "$k $v" >> "$d/scene.txt"; fi
  done
  "$B/discretize" "$d/scene.txt" -o "$d" >/dev/null 2>&1 || fail "$label: discretize"
  "$B/fc" -C "$d" >/dev/null 2>&1 || fail "$label: fc"
  OMP_NUM_THREADS=$threads OMP_WAIT_POLICY=PASSIVE "$B/dlsph" -C "$d" -q >/dev/null 2>&1 || fail "$label: dlsph on $threads threads"
  grep -hv '^#' "$d/MOVE.MGF" "$d/STEP.DAT" | md5sum | cut -d' ' -f1
}
check_scene() {  # label scene key=value...
  label=$1; scene=$2; shift 2
  one=$(run "$label" "$scene" 1 "$@"); three=$(run "$label" "$scene" 3 "$@")
  [ "$one" = "$three" ] || fail "$label: the outputs on 1 and 3 threads differ"
  echo "$label: the same on 1 and 3 threads"
}
check_scene dambreak dambreak steps=100 output_every=50
check_scene dambreak-47k dambreak spacing=0.00065 dt=6.5e-5 smoothing_length=0.00078 steps=4 output_every=4
check_scene dambreak-wc dambreak-wc steps=100 output_every=50
check_scene column-collapse column-collapse steps=500 output_every=250
check_scene shear-mcc shear-mcc steps=300 output_every=150
check_scene slump slump-1 steps=50 output_every=25
check_scene coupled liquefied-block-coupled steps=200 output_every=100
check_scene dambreak-3d dambreak-3d steps=30 output_every=15
