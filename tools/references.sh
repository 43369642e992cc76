#!/bin/sh
# Renders the reference image of every scene with the reference solution:
# <scene folder>/references/<scene name>.png, for scenes/ and grader/scenes/.
#   sh tools/references.sh <raytracer_solution> [output root]
# With an output root the images go to <root>/<scene folder>/references/ instead
# (the staleness test renders there and compares).
set -eu
raytracer=$1
root=${2:-.}
for scene in scenes/*.cfg grader/scenes/*.cfg; do
    [ -f "$scene" ] || continue
    dir="$root/$(dirname "$scene")/references"
    mkdir -p "$dir"
    "$raytracer" "$scene" -o "$dir/$(basename "$scene" .cfg).png" -q
    echo "$dir/$(basename "$scene" .cfg).png"
done
