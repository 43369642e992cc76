#!/bin/sh
# Similarity on the corpus (CTest: grader.similarity.corpus).
#   sh similarity_test.sh RAYLAB_SIMILARITY RAYLAB_REGIONS WORK
#
# A class of: the solution; the skeleton twice; every valid alternative of the corpus,
# each handing in only the file it changes (its others are then the skeleton's, which
# never count); renamed_copy, a copy of valid/nearest_index with every local variable
# renamed, its comments rewritten and its lines re-indented (tests/renamed_copy/, written
# by hand); unmarked_copy, the same file with its BEGIN/END markers deleted.
# Dolos tokenises the syntax tree, without names or comments, so the copies must score
# as nearest_index itself:
#   - the three most similar pairs are those of nearest_index, renamed_copy and
#     unmarked_copy, each at least 0.9;
#   - every other pair (independent valid alternatives, solution) stays below them;
#   - the two skeletons score at most 0.2 (the template does not count).
# Then with --past (two past terms' copies of nearest_index): each is compared with this
# term's submissions (past/old_a with nearest_index scores 1), never with the other; and
# without Dolos (--node-modules of an empty folder): exit 1, the reason on one line, no
# similarity.csv nor similarity.html (old ones removed).
# Exit 0 when all hold; 1 when one does not (said on stderr); 77 (skipped) is never used:
# Dolos missing is a failure.
set -eu
SIM=$1 REGIONS=$2 WORK=$3
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
rm -rf "$WORK"
CLASS=$WORK/class
mkdir -p "$CLASS/solution" "$CLASS/skeleton_a" "$CLASS/skeleton_b"
cp "$ROOT"/solution/*.cpp "$CLASS/solution/"
cp "$ROOT"/student/assignment/*.cpp "$CLASS/skeleton_a/"
cp "$ROOT"/student/assignment/*.cpp "$CLASS/skeleton_b/"

# entry NAME FOLDER: the files FOLDER changes, as a student would hand them in.
entry() {
    mkdir -p "$CLASS/$1"
    for f in TriangleMesh.cpp MeshLoader.cpp Triangle.cpp; do
        if [ -f "$2/$f" ]; then
            cp "$2/$f" "$CLASS/$1/$f"
        elif [ -f "$2/$f.regions" ]; then
            "$REGIONS" splice "$ROOT/solution/$f" "$2/$f.regions" "$CLASS/$1/$f"
        fi
    done
}
for d in "$ROOT"/grader/corpus/valid/*/; do
    entry "$(basename "$d")" "${d%/}"
done
entry renamed_copy "$HERE/tests/renamed_copy"
mkdir -p "$CLASS/unmarked_copy"
grep -v -e '// BEGIN ASSIGNMENT' -e '// END ASSIGNMENT' "$CLASS/renamed_copy/TriangleMesh.cpp" \
    >"$CLASS/unmarked_copy/TriangleMesh.cpp"

"$SIM" --class "$CLASS" --out "$WORK/out"
CSV=$WORK/out/similarity.csv
[ -f "$CSV" ] || { echo "similarity_test: no $CSV" >&2; exit 1; }
[ -f "$WORK/out/similarity.html" ] || { echo "similarity_test: no similarity.html" >&2; exit 1; }
head -n 8 "$CSV"

awk -F, '
function copyPair(a, b) { return (a in copies) && (b in copies) }
BEGIN { copies["nearest_index"]; copies["renamed_copy"]; copies["unmarked_copy"]; bad = 0; lowest = 2; other = -1 }
NR == 1 {
    if ($0 !~ /^first,second,similarity(,|$)/) { print "header is " $0 > "/dev/stderr"; bad = 1 }
    next
}
{
    rank = NR - 1
    if (rank <= 3) {
        if (!copyPair($1, $2)) { print "pair " rank " is " $1 " & " $2 ", not two of the copies" > "/dev/stderr"; bad = 1 }
        if ($3 + 0 < 0.9) { print $1 " & " $2 " score " $3 " < 0.9" > "/dev/stderr"; bad = 1 }
        if ($3 + 0 < lowest) lowest = $3 + 0
    } else if ($3 + 0 > other) { other = $3 + 0; otherPair = $1 " & " $2 }
    if (($1 == "skeleton_a" && $2 == "skeleton_b") || ($1 == "skeleton_b" && $2 == "skeleton_a")) {
        skeletons = $3 + 0; seen = 1
    }
}
END {
    if (NR - 1 < 3) { print "fewer than 3 pairs" > "/dev/stderr"; bad = 1 }
    if (other >= lowest) { print otherPair " scores " other ", not below the copies (" lowest ")" > "/dev/stderr"; bad = 1 }
    if (!seen) skeletons = 0  # Dolos lists no pair that shares nothing outside the template
    if (skeletons > 0.2) { print "the two skeletons score " skeletons " > 0.2" > "/dev/stderr"; bad = 1 }
    printf "copies: at least %.3f; the most similar other pair: %s %.3f; skeletons: %.3f%s\n", lowest, otherPair, other, skeletons, seen ? "" : " (no pair listed)"
    exit bad
}' "$CSV"

# Past terms.
mkdir -p "$WORK/past"
cp -r "$CLASS/nearest_index" "$WORK/past/old_a"
cp -r "$CLASS/renamed_copy" "$WORK/past/old_b"
"$SIM" --class "$CLASS" --past "$WORK/past" --out "$WORK/out"
grep -q '^nearest_index,past/old_a,1\.000,' "$CSV" || { echo "similarity_test: no nearest_index,past/old_a,1.000" >&2; exit 1; }
if grep -q '^past/.*,past/' "$CSV"; then
    echo "similarity_test: two past terms' submissions were compared" >&2
    exit 1
fi

# No Dolos.
mkdir -p "$WORK/no-dolos"
set +e
line=$("$SIM" --class "$CLASS" --out "$WORK/out" --node-modules "$WORK/no-dolos")
rc=$?
set -e
echo "$line"
[ "$rc" = 1 ] || { echo "similarity_test: without Dolos the exit status is $rc, not 1" >&2; exit 1; }
case "$line" in "similarity: not computed: Dolos is not installed in $WORK/no-dolos"*) ;;
    *) echo "similarity_test: without Dolos it says: $line" >&2; exit 1 ;; esac
if [ -e "$WORK/out/similarity.csv" ] || [ -e "$WORK/out/similarity.html" ]; then
    echo "similarity_test: without Dolos similarity.csv or .html is still there" >&2
    exit 1
fi
echo "similarity_test: all hold"
