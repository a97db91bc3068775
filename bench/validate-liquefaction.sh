#!/bin/sh
# The liquefied-soil validations (docs/validation-liquefaction.md), called by bench/validate.sh.
set -eu
B=$1; OUT=$2; V=${3:-/dev/null}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
. "$ROOT/bench/common.sh"
for s in shaking-table-hamada liquefied-block; do ensure_run "$B" "$OUT" $s; done
echo "== shaking-table-hamada: the tilted layer against its lubrication solution (surface RMS"
echo "   over the run / levelled subsidence), and the book's Tables 6.4, 6.5 (reported)"
check_case "$V" shaking-table-hamada 0.05 "$B/validate_liquefaction" tilted-layer \
  "$OUT/shaking-table-hamada" --hamada
echo "== liquefied-block: kinetic energy history (book 6.2.2: flow significant for 3 s, at rest by 6 s)"
check_case "$V" liquefied-block - "$B/validate_soil" rest "$OUT/liquefied-block"
