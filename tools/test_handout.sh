#!/bin/sh
# CI test of the handout: unpacks it into an empty folder and
#   contents  proves that it holds only what tools/package-files.txt lets leave and no
#             line of the solution's answers, and that it is portable;
#   build     builds it there on its own with its own Makefile and runs its public tests
#             (on the skeleton: the framework tests pass, exactly the assignment tests
#             fail, none is skipped), make render, make check and make test.
#   sh tools/test_handout.sh <work folder> [contents|build]   (default: both)
set -eu
work=$1
part=${2:-all}
case $part in all | contents | build) ;; *) echo "handout: unknown part '$part' (contents or build)" >&2; exit 2 ;; esac
rm -rf "$work"
mkdir -p "$work"
sh tools/make_handout.sh "$work/raylab-handout.tar.gz" >/dev/null
mkdir "$work/unpacked"
tar -xzf "$work/raylab-handout.tar.gz" -C "$work/unpacked"
h="$work/unpacked/raylab-handout"

fail() { echo "handout: $*" >&2; exit 1; }

check_contents() {
    # Exactly the files the [handout] section of tools/package-files.txt names (and the
    # third-party copies): every file of the handout comes from the list, every listed file
    # is in it.
    . tools/package-files.sh
    package_files handout >"$work/listed.txt"
    while read -r src dest; do
        if [ -d "$src" ]; then
            (cd "$src" && find . -type f ! -path '*/__pycache__/*') | sed "s|^\.|$dest|"
        else
            echo "$dest"
        fi
    done <"$work/listed.txt" | sort >"$work/expected.txt"
    for dest in $(package_excluded handout); do
        grep -v -e "^$dest\$" -e "^$dest/" "$work/expected.txt" >"$work/expected.tmp" || true
        mv "$work/expected.tmp" "$work/expected.txt"
    done
    (cd "$h" && find . -type f ! -path './third_party/*' | sed 's|^\./||' | sort) >"$work/packed.txt"
    extra=$(comm -13 "$work/expected.txt" "$work/packed.txt")
    [ -z "$extra" ] || fail "holds files tools/package-files.txt does not list: $extra"
    missing=$(comm -23 "$work/expected.txt" "$work/packed.txt")
    [ -z "$missing" ] || fail "lacks files tools/package-files.txt lists: $missing"

    # No line of the solution's answers: every substantial line of the bodies of the
    # solution's assignment regions, unless the public framework has the same line too
    # (RecursiveRayTracer's loop over objects shares a few with TriangleMesh::hit).
    . tools/regions/regions.sh
    regions_tool "$(pwd)" "$work"
    for f in solution/*.cpp; do
        "$REGIONS" inside "$f" >"$work/bodies.txt"
        sed 's/^[[:space:]]*//' "$work/bodies.txt" | awk 'length($0) >= 24 && $0 !~ /^\/\//' > "$work/answers.txt"
        while IFS= read -r line; do
            grep -rqF -- "$line" student && continue
            if grep -rqF -- "$line" "$h"; then
                fail "contains a line of $f's answer: $line"
            fi
        done < "$work/answers.txt"
    done

    # Portable: no operating-system header outside the guarded place, no CMake too new.
    sh tools/check_portable.sh "$h"
    [ -f "$h/third_party/README.md" ] || fail "carries no third_party/"
    echo "handout: holds only its listed files and no solution, and is portable"
}

check_build() {
    # It builds on its own, through its own Makefile as a student runs it (make build,
    # make check, make render, make test), and its public tests run, none skipped.
    make -C "$h" build JOBS=2 >"$work/build.log" 2>&1 || { tail -50 "$work/build.log"; fail "make build failed"; }
    bin="$h/build/release/bin"
    [ ! -e "$bin/raylab_bench" ] || fail "make build built raylab_bench: a student's build leaves the benchmark out"
    cmake -DTEST_BINARY="$bin/public_tests_student" -DWORK_DIR="$work/skeleton-check" \
          -P tools/check_skeleton.cmake
    skipped=$(cmake -DREPORT="$work/skeleton-check/skeleton-results.json" -P tools/gtest_skipped.cmake)
    [ -z "$skipped" ] || fail "public tests skipped in the handout (they need what it lacks): $skipped"

    make -C "$h" render OUT="$work/skeleton.png" >"$work/render.log" 2>&1 ||
        { cat "$work/render.log"; fail "make render failed"; }
    [ -f "$work/skeleton.png" ] || fail "make render wrote no image"
    # On the skeleton the assignment tests fail, so make check and make test fail too:
    # make check says how many (in English here), make test runs them through CTest.
    if RAYLAB_LANG=en make -C "$h" check >"$work/check.log" 2>&1; then
        cat "$work/check.log"; fail "make check passed on the skeleton"
    fi
    grep -Eq '^[1-9][0-9]* of [0-9]+ tests failed, [0-9]+ of 7 images differ$' "$work/check.log" ||
        { cat "$work/check.log"; fail "make check did not end with how many tests failed and images differ"; }
    [ -f "$h/out/check/report.html" ] || { cat "$work/check.log"; fail "make check wrote no out/check/report.html"; }
    make -C "$h" test JOBS=2 >"$work/test.log" 2>&1 && { cat "$work/test.log"; fail "make test passed on the skeleton"; }
    grep -q 'tests failed out of' "$work/test.log" || { cat "$work/test.log"; fail "make test ran no CTest test"; }
    others=$(sed -n 's/^ *[0-9]* - \([^ ]*\) (Failed).*/\1/p' "$work/test.log" | grep -v '^student\.assignment_' || true)
    [ -z "$others" ] || fail "make test: tests other than the assignment tests failed on the skeleton: $others"
    echo "handout: builds on its own; make render, make check and make test run its public tests, none skipped"
}

case $part in
contents) check_contents ;;
build) check_build ;;
all)
    check_contents
    check_build ;;
esac
