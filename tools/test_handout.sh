#!/bin/sh
# CI test of the handout: unpacks it into an empty folder and
#   contents  proves that it holds only what tools/package-files.txt lets leave and no
#             line of the solution's answers, and that it is portable;
#   build     builds it there on its own and runs its public tests (on the skeleton: the
#             framework tests pass, exactly the assignment tests fail).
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
    # It builds on its own and its public tests run.
    cmake -S "$h" -B "$h/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
    cmake --build "$h/build" -j 2 --target public_tests_student raytracer_student raylab_check
    cmake -DTEST_BINARY="$h/build/bin/public_tests_student" -DWORK_DIR="$work/skeleton-check" \
          -P tools/check_skeleton.cmake
    "$h/build/bin/raytracer_student" "$h/scenes/mesh_test.cfg" -o "$work/skeleton.png" -q
    echo "handout: builds on its own and runs its public tests"
}

case $part in
contents) check_contents ;;
build) check_build ;;
all)
    check_contents
    check_build ;;
esac
