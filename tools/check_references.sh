#!/bin/sh
# Fails when a committed reference image is stale: renders every scene again with the
# reference solution into a scratch folder and compares the PNG files byte for byte.
#   sh tools/check_references.sh <bin folder> <scratch folder>
set -eu
bin=$1
scratch=$2
rm -rf "$scratch"
stale=0
# One image per line: the paths may hold spaces (a lab under "My Documents").
rendered=$(sh tools/references.sh "$bin" "$scratch")
while IFS= read -r png; do
    committed=${png#"$scratch"/}
    if [ ! -f "$committed" ]; then
        echo "missing reference: $committed (run 'make references')"; stale=1
    elif ! cmp -s "$png" "$committed"; then
        echo "stale reference: $committed differs from a fresh render (run 'make references')"; stale=1
    fi
done <<RENDERED
$rendered
RENDERED
[ "$stale" -eq 0 ] && echo "every reference image matches a fresh render"
exit "$stale"
