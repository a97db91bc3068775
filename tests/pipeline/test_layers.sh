#!/bin/sh
# The library's folders form layers that point one way (docs/architecture.md): a file may
# include its own folder and the folders below it, never one above. Fails naming every
# include that points up, or a folder that is not in the list.
set -eu
S=$2
LAYERS="core kernels config particles neighbors geometry physics terms schemes io output model run analysis plot"
rank() { i=0; for l in $LAYERS; do [ "$l" = "$1" ] && { echo $i; return; }; i=$((i + 1)); done; echo -1; }
bad=0
for dir in "$S"/sph/*/; do
  src=$(basename "$dir")
  rs=$(rank "$src")
  [ "$rs" -ge 0 ] || { echo "sph/$src/ is not in the layer list of $0"; bad=1; continue; }
  for f in "$dir"*.h "$dir"*.cpp; do
    [ -f "$f" ] || continue
    for dst in $(sed -n 's|^#include "sph/\([a-z_]*\)/.*|\1|p' "$f" | sort -u); do
      rd=$(rank "$dst")
      if [ "$rd" -lt 0 ] || [ "$rd" -gt "$rs" ]; then
        echo "sph/$src/$(basename "$f") includes sph/$dst/: it points up ($src is below $dst)"; bad=1
      fi
    done
  done
done
[ $bad = 0 ] && echo "layers: ok ($LAYERS)"
exit $bad
