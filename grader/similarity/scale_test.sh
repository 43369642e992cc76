#!/bin/sh
# How long similarity takes for a class of N (300 unless told): the corpus's submissions
# (solution, skeleton, valid alternatives, mutants) mixed file by file, so that
# submission i hands in entry a's TriangleMesh.cpp, entry b's MeshLoader.cpp and entry
# c's Triangle.cpp (a, b, c walking the corpus at different strides), each file with a
# comment line of its own. Not a CTest test: run it by hand, after building.
#   sh grader/similarity/scale_test.sh [N] [WORK]
# Prints the seconds raylab_similarity took (region extraction and Dolos together).
set -eu
N=${1:-300}
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
WORK=${2:-$ROOT/build/similarity-scale}
BIN=${BIN:-$ROOT/build/release/bin}
export REGIONS_BIN="$BIN/raylab_regions"
rm -rf "$WORK"
mkdir -p "$WORK/corpus" "$WORK/class"

names="solution skeleton"
for d in "$ROOT"/grader/corpus/valid/*/ "$ROOT"/grader/corpus/mutants/*/; do
    names="$names $(basename "$d")"
done
count=0
for n in $names; do
    sh "$ROOT/grader/corpus/check_corpus.sh" --assemble "$n" "$WORK/corpus/$count" >/dev/null
    count=$((count + 1))
done

i=0
while [ "$i" -lt "$N" ]; do
    dir=$WORK/class/student$(printf %03d "$i")
    mkdir -p "$dir"
    a=$((i % count)) b=$(((i / 2 + 5) % count)) c=$(((i / 3 + 11) % count))
    for pick in "TriangleMesh.cpp $a" "MeshLoader.cpp $b" "Triangle.cpp $c"; do
        set -- $pick
        { echo "// student $i"; cat "$WORK/corpus/$2/$1"; } >"$dir/$1"
    done
    i=$((i + 1))
done

start=$(date +%s.%N)
"$BIN/raylab_similarity" --class "$WORK/class" --out "$WORK/out"
end=$(date +%s.%N)
awk -v s="$start" -v e="$end" -v n="$N" 'BEGIN { printf "similarity of %d submissions: %.1f s\n", n, e - s }'
