#!/bin/sh
# The elasto-plastic validations (docs/validation-ep.md), called by bench/validate.sh.
set -eu
B=$1; OUT=$2; V=${3:-/dev/null}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
. "$ROOT/bench/common.sh"
for s in shear-elastic shear-mcc elastic-plate column-collapse; do ensure_run "$B" "$OUT" $s; done
echo "== shear-elastic: Hooke (eq. 4.15) and the exact Jaumann simple shear"
check_case "$V" shear-elastic 0.01 "$B/validate_ep" shear-elastic "$OUT/shear-elastic"
echo "== shear-mcc: the same law at one material point and the undrained critical state"
check_case "$V" shear-mcc 0.03 "$B/validate_ep" shear-mcc "$OUT/shear-mcc"
echo "== elastic-plate: period against thin-plate theory"
check_case "$V" elastic-plate 0.05 "$B/validate_ep" plate "$OUT/elastic-plate"
echo "== column-collapse: runout against the scaling of Lube et al. (2005)"
check_case "$V" column-collapse 0.25 "$B/validate_ep" column "$OUT/column-collapse"
