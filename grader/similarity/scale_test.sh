#!/bin/sh
# How long similarity takes for a class of N (300 unless told): the corpus's submissions
# (solution, skeleton, valid alternatives, mutants) mixed file by file, so that
# submission i hands in entry a's TriangleMesh.cpp, entry b's MeshLoader.cpp and entry
# c's Triangle.cpp (a, b, c walking the corpus at different strides), each file with a
# comment line of its own. Not a CTest test: run it by hand, after building.
#   sh grader/similarity/scale_test.sh [--grade] [N] [WORK]
# Prints the seconds raylab_similarity took (region extraction and Dolos together).
# With --grade, the class (plus a broken zip, an empty folder and a submission that does
# not compile) is then graded as make grade-class does it, with JOBS (2 unless told) at
# once, similarity included, and the whole time is printed.
set -eu
GRADE=0
if [ "${1:-}" = --grade ]; then GRADE=1; shift; fi
N=${1:-300}
JOBS=${JOBS:-2}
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

[ "$GRADE" = 1 ] || exit 0
# Three submissions that must not stop the class: nothing to read, nothing at all, and
# code that does not compile.
printf 'PK\003\004 truncated' >"$WORK/class/broken.zip"
mkdir -p "$WORK/class/empty" "$WORK/class/no_build"
cp "$WORK/corpus/0/"*.cpp "$WORK/class/no_build/"
echo 'this is not C++' >>"$WORK/class/no_build/TriangleMesh.cpp"
start=$(date +%s.%N)
rc=0
"$BIN/raylab_grade" --class "$WORK/class" --out "$WORK/graded" --jobs "$JOBS" >"$WORK/grade.log" 2>&1 || rc=$?
end=$(date +%s.%N)
tail -n 3 "$WORK/grade.log"
echo "raylab_grade --class exited $rc (1: some submission was not graded)"
for f in gradebook.csv class.html similarity.csv similarity.html; do
    test -s "$WORK/graded/$f" || { echo "missing: $WORK/graded/$f" >&2; exit 1; }
done
graded=$(($(wc -l <"$WORK/graded/gradebook.csv") - 1))
awk -v s="$start" -v e="$end" -v n="$graded" -v j="$JOBS" 'BEGIN {
    printf "grade-class of %d submissions, JOBS=%d, similarity included: %.0f s (%.1f s a submission)\n",
           n, j, e - s, (e - s) / n }'
