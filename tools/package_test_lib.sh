# Shell functions the grading packages' tests share (sourced by tools/test_gradescope.sh,
# tools/test_prairielearn.sh, tools/test_autolab.sh; run in the lab's root).

# The mutant graded through every package: a realistic mistake that loses points in a
# hidden suite and in images (grader/corpus/mutants/clockwise/expect.txt).
PKG_MUTANT=clockwise

# pkg_submission solution|skeleton|mutant DEST: a folder holding that submission's three
# files (a mutant: the solution with its region bodies spliced in, as the corpus check
# grades it).
pkg_submission() {
    rm -rf "$2"
    mkdir -p "$2"
    case $1 in
        solution) cp solution/TriangleMesh.cpp solution/MeshLoader.cpp solution/Triangle.cpp "$2/" ;;
        skeleton) cp student/assignment/TriangleMesh.cpp student/assignment/MeshLoader.cpp \
                     student/assignment/Triangle.cpp "$2/" ;;
        mutant)   sh grader/corpus/check_corpus.sh --assemble "$PKG_MUTANT" "$2" ;;
    esac
}

# pkg_expect solution|skeleton|mutant: what check_results.py expects of its score, and
# whether a failing scene's images go with it.
pkg_expect() {
    case $1 in
        solution) echo full ;;
        skeleton) echo low ;;
        mutant)   echo between ;;
    esac
}

# pkg_check FORMAT FILE EXPECT [options]: tools/check_results.py, showing the file when
# it fails.
pkg_check() {
    python3 tools/check_results.py "$@" || {
        echo "--- $2:" >&2
        head -c 4000 "$2" >&2
        echo >&2
        exit 1
    }
}

# pkg_broken_grader MODE FIXTURE DIR: in DIR, a stand-in for a grader built into the
# image (RAYLAB_PREBUILT) from the same tree as FIXTURE (its PACKAGE-ID) whose
# raylab_grade is broken. MODE exits: it cannot run at all (exits 1 for everything), so
# only the results made when the package was packed can stand in; MODE fails: it fails
# to grade (as with a missing rubric) but --failed-with works (FIXTURE's real one).
PKG_BROKEN_REASON="cannot read grader/rubric.json: No such file or directory"
pkg_broken_grader() {
    rm -rf "$3"
    mkdir -p "$3/build/release/bin"
    cp "$2/PACKAGE-ID" "$3/"
    if [ "$1" = exits ]; then
        printf '#!/bin/sh\nexit 1\n' >"$3/build/release/bin/raylab_grade"
    else
        printf '#!/bin/sh\ncase " $* " in *" --failed-with "*) exec "%s" "$@" ;; esac\necho "raylab_grade: %s" >&2\nexit 1\n' \
            "$2/build/release/bin/raylab_grade" "$PKG_BROKEN_REASON" >"$3/build/release/bin/raylab_grade"
    fi
    chmod +x "$3/build/release/bin/raylab_grade"
}

# The reason each broken grader's results must give.
pkg_broken_expect() {
    [ "$1" = exits ] && echo "raylab_grade could not run" || echo "$PKG_BROKEN_REASON"
}

# pkg_time: seconds since the epoch, for the times the tests print.
pkg_time() { date +%s; }
