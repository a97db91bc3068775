#!/bin/sh
# Book Figs. 6.12 and 6.14: speeds at the three measuring points of Hamada's tilted box (6.3),
# with the test's largest speeds of Table 6.5.
set -eu
B=$1; OUT=$2; FIG=$3
D=$(dirname "$0")
. "$D/../common.sh"; . "$D/soil_common.sh"; . "$D/liquefaction_common.sh"
ensure_run "$B" "$OUT" shaking-table-hamada
hamada_points "$FIG/fig-6.12.png" 10 "v [cm/s]" \
  "Fig. 6.12/6.14: speed at the measuring points, Hamada's box (6.3)" \
  5.2 3.7 1.3 "test's largest (Table 6.5)"
