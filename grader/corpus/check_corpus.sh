#!/bin/sh
# Proves that the grader discriminates: grades the solution, the skeleton, every valid
# alternative and every mutant of this corpus, and checks each score (README.md).
#
#   GRADE='<grader command>' grader/corpus/check_corpus.sh [NAME...]
#       NAME... restricts the run to those submissions (solution, skeleton, or a folder
#       name under valid/ or mutants/). The grader is run once per submission as
#           <grader command> --submission DIR --out OUTDIR
#       or, when the command contains {SUB} and {OUT}, with those replaced, e.g.
#           GRADE='make -s grade SUBMISSION={SUB} OUT={OUT}'
#       and must write OUTDIR/results.json (Gradescope's schema) and exit 0.
#   grader/corpus/check_corpus.sh --lint
#       checks the corpus itself, without a grader.
#
# Environment: CHECK_CORPUS_BIN  a built check_corpus (else check_corpus.cpp is compiled
#              with ${CXX:-c++}); KEEP=1 keeps the work folder even when all is well.
# Exit status: 0 every rule holds, 1 some rule is broken (each one is named), 2 usage or
# setup error.

set -u
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
FILES="TriangleMesh.cpp MeshLoader.cpp Triangle.cpp"
SUITES="hidden_mesh_hit hidden_mesh_shadowHit hidden_smooth_normals hidden_interpolation image"

# The file without the bodies of its assignment regions (marker lines kept).
outside_regions() {
    awk '/\/\/ BEGIN ASSIGNMENT /{print; skip=1; next} /\/\/ END ASSIGNMENT /{skip=0} !skip{print}' "$1"
}

# ------------------------------------------------------------------ --lint
if [ "${1:-}" = "--lint" ]; then
    problems=0
    problem() { echo "LINT: $*"; problems=$((problems + 1)); }
    nmut=0 nvalid=0
    for dir in "$HERE"/mutants/*/ "$HERE"/valid/*/; do
        [ -d "$dir" ] || continue
        dir=${dir%/}
        name=${dir#"$HERE"/}
        case $name in mutants/*) nmut=$((nmut + 1)) ;; *) nvalid=$((nvalid + 1)) ;; esac
        if [ ! -f "$dir/expect.txt" ]; then
            problem "$name: no expect.txt"
            continue
        fi
        head -n 1 "$dir/expect.txt" | grep -q '^#' || problem "$name: expect.txt does not start with a '#' description"
        suites=$(grep -v '^#' "$dir/expect.txt" | tr -d ' \t\r' | grep -v '^$')
        case $name in
        mutants/*)
            [ -n "$suites" ] || problem "$name: expect.txt lists no suite"
            for s in $suites; do
                case " $SUITES " in *" $s "*) ;; *) problem "$name: unknown suite '$s' in expect.txt" ;; esac
            done ;;
        *)
            [ -z "$suites" ] || problem "$name: a valid alternative lists suites: $suites" ;;
        esac
        ncpp=0
        for f in "$dir"/*; do
            b=$(basename "$f")
            [ "$b" = expect.txt ] && continue
            case " $FILES " in
            *" $b "*) ncpp=$((ncpp + 1)) ;;
            *) problem "$name: $b is not one of $FILES"; continue ;;
            esac
            cmp -s "$f" "$ROOT/solution/$b" && problem "$name: $b is the same as solution/$b"
            # Mutants keep their mistake inside the assignment regions.
            case $name in mutants/*)
                outside_regions "$f" >"${TMPDIR:-/tmp}/cc_lint_a.$$"
                outside_regions "$ROOT/solution/$b" >"${TMPDIR:-/tmp}/cc_lint_b.$$"
                cmp -s "${TMPDIR:-/tmp}/cc_lint_a.$$" "${TMPDIR:-/tmp}/cc_lint_b.$$" ||
                    problem "$name: $b differs from solution/$b outside the assignment regions"
                rm -f "${TMPDIR:-/tmp}/cc_lint_a.$$" "${TMPDIR:-/tmp}/cc_lint_b.$$" ;;
            esac
        done
        [ "$ncpp" -gt 0 ] || problem "$name: no .cpp file"
    done
    [ "$nmut" -ge 12 ] || problem "only $nmut mutants (at least 12)"
    [ "$nvalid" -ge 3 ] || problem "only $nvalid valid alternatives (at least 3)"
    echo "corpus lint: $nmut mutants, $nvalid valid alternatives, $problems problem(s)"
    [ "$problems" -eq 0 ]
    exit $?
fi

# ------------------------------------------------------------------ grading
case "${1:-}" in -h | --help | -*)
    sed -n '2,19p' "$0" | sed 's/^# \{0,1\}//'
    [ "${1:-}" = -h ] || [ "${1:-}" = --help ]
    exit $? ;;
esac
if [ -z "${GRADE:-}" ]; then
    echo "check_corpus: set GRADE to the grader command (see --help)" >&2
    exit 2
fi

WORK=$(mktemp -d "${TMPDIR:-/tmp}/check_corpus.XXXXXX") || exit 2
CHECK=${CHECK_CORPUS_BIN:-}
if [ -z "$CHECK" ]; then
    CHECK=$WORK/check_corpus
    ${CXX:-c++} -std=c++17 -O1 -o "$CHECK" "$HERE/check_corpus.cpp" || {
        echo "check_corpus: cannot compile $HERE/check_corpus.cpp" >&2
        exit 2
    }
fi

# NAME KIND OVERLAY, one line per submission; OVERLAY's .cpp files replace the solution's.
list() {
    echo "solution full -"
    echo "skeleton skeleton $ROOT/student/assignment"
    for d in "$HERE"/valid/*/; do [ -d "$d" ] && echo "$(basename "$d") full ${d%/}"; done
    for d in "$HERE"/mutants/*/; do [ -d "$d" ] && echo "$(basename "$d") mutant ${d%/}"; done
}

run_grade() { # SUBMISSION OUT
    case $GRADE in
    *'{SUB}'*) cmd=$(printf '%s\n' "$GRADE" | sed "s|{SUB}|$1|g; s|{OUT}|$2|g") ;;
    *) cmd="$GRADE --submission '$1' --out '$2'" ;;
    esac
    eval "$cmd"
}

list >"$WORK/list"
for want in "$@"; do
    grep -q "^$want " "$WORK/list" || { echo "check_corpus: no submission named '$want'" >&2; rm -rf "$WORK"; exit 2; }
done

printf '%-28s %-8s %7s   %s\n' SUBMISSION KIND SCORE "SUITES THAT LOST POINTS"
violations=0 graded=0
while read -r name kind overlay; do
    if [ $# -gt 0 ]; then
        case " $* " in *" $name "*) ;; *) continue ;; esac
    fi
    sub=$WORK/submissions/$name out=$WORK/results/$name
    mkdir -p "$sub" "$out"
    for f in $FILES; do cp "$ROOT/solution/$f" "$sub/"; done
    [ "$overlay" = - ] || cp "$overlay"/*.cpp "$sub/"
    graded=$((graded + 1))
    if ! run_grade "$sub" "$out" >"$out/grade.log" 2>&1 </dev/null; then
        printf '%-28s %-8s %7s   %s\n' "$name" "$kind" - "(grader failed)"
        echo "  VIOLATION: $name: the grader exited with an error, see $out/grade.log"
        violations=$((violations + 1))
        continue
    fi
    if [ "$kind" = mutant ]; then
        "$CHECK" --name "$name" --kind "$kind" --expect "$overlay/expect.txt" "$out/results.json"
    else
        "$CHECK" --name "$name" --kind "$kind" "$out/results.json"
    fi || violations=$((violations + 1))
done <"$WORK/list"

echo "corpus: $graded submission(s) graded, $violations with violations"
if [ "$violations" -gt 0 ] || [ "${KEEP:-0}" = 1 ]; then
    echo "work folder kept: $WORK"
else
    rm -rf "$WORK"
fi
[ "$violations" -eq 0 ]
