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
#   grader/corpus/check_corpus.sh --assemble NAME DIR
#       puts submission NAME together in DIR (a new folder), as it would be graded.
#
# Environment: REGIONS_BIN  a built raylab_regions (else tools/regions is compiled with
#              ${CXX:-c++}); CHECK_CORPUS_BIN  a built check_corpus (else check_corpus.cpp
#              is compiled); KEEP=1 keeps the work folder even when all is well.
# Exit status: 0 every rule holds, 1 some rule is broken (each one is named), 2 usage or
# setup error.

set -u
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
FILES="TriangleMesh.cpp MeshLoader.cpp Triangle.cpp"
SUITES="hidden_mesh_hit hidden_mesh_shadowHit hidden_smooth_normals hidden_interpolation image"

case "${1:-}" in --lint | --assemble) ;; -h | --help | -*)
    sed -n '2,21p' "$0" | sed 's/^# \{0,1\}//'
    [ "${1:-}" = -h ] || [ "${1:-}" = --help ]
    exit $? ;;
esac
if [ "${1:-}" = --assemble ] && [ $# -ne 3 ]; then
    echo "check_corpus: usage: check_corpus.sh --assemble NAME DIR" >&2
    exit 2
fi
if [ "${1:-}" != --lint ] && [ "${1:-}" != --assemble ] && [ -z "${GRADE:-}" ]; then
    echo "check_corpus: set GRADE to the grader command (see --help)" >&2
    exit 2
fi

WORK=$(mktemp -d "${TMPDIR:-/tmp}/check_corpus.XXXXXX") || exit 2

. "$ROOT/tools/regions/regions.sh"
regions_tool "$ROOT" "$WORK" || { rm -rf "$WORK"; exit 2; }

# assemble ENTRY SUBMISSION: the solution's files, with ENTRY's region bodies
# (<file>.regions) spliced in and its whole files (<file>) in place of the solution's.
assemble() {
    [ -d "$1" ] || { echo "check_corpus: no folder $1" >&2; return 1; }
    mkdir -p "$2"
    for f in $FILES; do
        if [ -f "$1/$f" ]; then
            cp "$1/$f" "$2/$f"
        elif [ -f "$1/$f.regions" ]; then
            "$REGIONS" splice "$ROOT/solution/$f" "$1/$f.regions" "$2/$f" || return 1
        else
            cp "$ROOT/solution/$f" "$2/$f"
        fi
    done
}

# NAME KIND ENTRY, one line per submission (ENTRY as assemble takes it).
list() {
    echo "solution full $ROOT/solution"
    echo "skeleton skeleton $ROOT/student/assignment"
    for d in "$HERE"/valid/*/; do [ -d "$d" ] && echo "$(basename "$d") full ${d%/}"; done
    for d in "$HERE"/mutants/*/; do [ -d "$d" ] && echo "$(basename "$d") mutant ${d%/}"; done
}

# ------------------------------------------------------------------ --assemble
if [ "${1:-}" = --assemble ]; then
    # read, not awk: ENTRY is a path and may hold spaces.
    entry=$(list | while read -r n k e; do [ "$n" = "$2" ] && printf '%s\n' "$e"; done)
    if [ -z "$entry" ]; then
        echo "check_corpus: no submission named '$2'" >&2
        rm -rf "$WORK"
        exit 2
    fi
    assemble "$entry" "$3"
    rc=$?
    rm -rf "$WORK"
    exit $rc
fi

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
        nfiles=0
        for f in "$dir"/*; do
            b=$(basename "$f")
            [ "$b" = expect.txt ] && continue
            nfiles=$((nfiles + 1))
            case " $FILES " in
            *" ${b%.regions} "*) ;;
            *) problem "$name: $b is neither one of $FILES nor <one of them>.regions"; continue ;;
            esac
            case $b in
            *.regions)
                # Every region it stores is one of the solution's and changes it.
                "$REGIONS" splice --only-changes "$ROOT/solution/${b%.regions}" "$f" "$WORK/lint.cpp" \
                    2>"$WORK/lint.err" || problem "$(cat "$WORK/lint.err")" ;;
            *)
                # A whole file: only for a valid alternative that must edit outside the
                # regions (what changes only inside them is stored as their bodies).
                case $name in mutants/*) problem "$name: $b: a mutant stores region bodies ($b.regions), not a whole file" ;; esac
                if cmp -s "$f" "$ROOT/solution/$b"; then
                    problem "$name: $b is the same as solution/$b"
                elif "$REGIONS" outside "$f" >"$WORK/lint_a" 2>"$WORK/lint.err" &&
                    "$REGIONS" outside "$ROOT/solution/$b" >"$WORK/lint_b" 2>>"$WORK/lint.err"; then
                    cmp -s "$WORK/lint_a" "$WORK/lint_b" &&
                        problem "$name: $b differs from solution/$b only inside the regions: store it as $b.regions"
                else
                    problem "$(cat "$WORK/lint.err")"
                fi ;;
            esac
            [ -f "$dir/${b%.regions}" ] && [ -f "$dir/${b%.regions}.regions" ] &&
                problem "$name: both ${b%.regions} and ${b%.regions}.regions"
        done
        [ "$nfiles" -gt 0 ] || problem "$name: stores no file"
    done
    [ "$nmut" -ge 12 ] || problem "only $nmut mutants (at least 12)"
    [ "$nvalid" -ge 3 ] || problem "only $nvalid valid alternatives (at least 3)"
    echo "corpus lint: $nmut mutants, $nvalid valid alternatives, $problems problem(s)"
    rm -rf "$WORK"
    [ "$problems" -eq 0 ]
    exit $?
fi

# ------------------------------------------------------------------ grading
CHECK=${CHECK_CORPUS_BIN:-}
if [ -z "$CHECK" ]; then
    CHECK=$WORK/check_corpus
    ${CXX:-c++} -std=c++17 -O1 -o "$CHECK" "$HERE/check_corpus.cpp" || {
        echo "check_corpus: cannot compile $HERE/check_corpus.cpp" >&2
        rm -rf "$WORK"
        exit 2
    }
fi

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
while read -r name kind entry; do
    if [ $# -gt 0 ]; then
        case " $* " in *" $name "*) ;; *) continue ;; esac
    fi
    sub=$WORK/submissions/$name out=$WORK/results/$name
    mkdir -p "$out"
    graded=$((graded + 1))
    if ! assemble "$entry" "$sub" 2>"$out/grade.log"; then
        printf '%-28s %-8s %7s   %s\n' "$name" "$kind" - "(not assembled)"
        echo "  VIOLATION: $name: cannot be put together, see $out/grade.log"
        violations=$((violations + 1))
        continue
    fi
    if ! run_grade "$sub" "$out" >"$out/grade.log" 2>&1 </dev/null; then
        printf '%-28s %-8s %7s   %s\n' "$name" "$kind" - "(grader failed)"
        echo "  VIOLATION: $name: the grader exited with an error, see $out/grade.log"
        violations=$((violations + 1))
        continue
    fi
    if [ "$kind" = mutant ]; then
        "$CHECK" --name "$name" --kind "$kind" --expect "$entry/expect.txt" "$out/results.json"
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
