#!/usr/bin/env bash
# tests/layers_test.sh SOURCE: core's folders stand in layers (docs/architecture.md), each
# including only itself and the folders below it, so no two folders include each other
# by any path. Fails naming the first include that reaches up (or into a folder not in
# the list), and fails too if the check found nothing to check.
set -euo pipefail
source=$1
layers=(math image shading texture record camera scene shadow raster trace pipeline lesson measure io)
declare -A rank
for i in "${!layers[@]}"; do rank[${layers[$i]}]=$i; done
checked=0
for dir in "$source"/core/*/; do
  folder=$(basename "$dir")
  [ -n "${rank[$folder]+x}" ] || { echo "FAIL: core/$folder is in no layer of tests/layers_test.sh"; exit 1; }
  for file in "$dir"*.h "$dir"*.cpp; do
    [ -e "$file" ] || continue
    while IFS= read -r line; do
      used=$(sed -E 's|.*#include "core/([a-z_]+)/.*|\1|' <<<"$line")
      [ -n "${rank[$used]+x}" ] || { echo "FAIL: ${file#$source/} includes core/$used, a folder in no layer"; exit 1; }
      if [ "${rank[$used]}" -gt "${rank[$folder]}" ]; then
        echo "FAIL: ${file#$source/} ($folder) includes core/$used/, a layer above it: $line"
        exit 1
      fi
      checked=$((checked + 1))
    done < <(grep -h '^#include "core/[a-z_]*/' "$file" || true)
  done
done
[ "$checked" -gt 100 ] || { echo "FAIL: only $checked includes checked"; exit 1; }
echo "layers hold: $checked includes of core checked, none reaches up"
