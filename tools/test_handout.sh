#!/bin/sh
# CI test of the handout: unpacks it into an empty folder, proves that it holds neither
# the solution's code nor the hidden tests, builds it there and runs its public tests
# (on the skeleton: the framework tests pass, exactly the assignment tests fail).
#   sh tools/test_handout.sh <work folder>
set -eu
work=$1
rm -rf "$work"
mkdir -p "$work"
sh tools/make_handout.sh "$work/raylab-handout.tar.gz" >/dev/null
mkdir "$work/unpacked"
tar -xzf "$work/raylab-handout.tar.gz" -C "$work/unpacked"
h="$work/unpacked/raylab-handout"

fail() { echo "handout: $*" >&2; exit 1; }

# Nothing of the grader's secrets by name.
bad=$(cd "$h" && find . \( -path '*solution*' -o -name 'hidden_*' -o -path '*/corpus*' \
      -o -name 'rubric.json' -o -path './grader/probe*' -o -path './grader/sandbox*' \
      -o -path './grader/grade*' -o -path './grader/scenes*' \) -print)
[ -z "$bad" ] || fail "contains files it must not: $bad"

# No line of the solution's answers: every substantial line inside the solution's
# BEGIN/END ASSIGNMENT regions, unless the public framework has the same line too
# (RecursiveRayTracer's loop over objects shares a few with TriangleMesh::hit).
for f in solution/*.cpp; do
    awk '/BEGIN ASSIGNMENT/{r=1;next} /END ASSIGNMENT/{r=0} r' "$f" |
    sed 's/^[[:space:]]*//' | awk 'length($0) >= 24 && $0 !~ /^\/\//' > "$work/answers.txt"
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

# It builds on its own and its public tests run.
cmake -S "$h" -B "$h/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$h/build" -j 2 --target public_tests_student raytracer_student raylab_check
cmake -DTEST_BINARY="$h/build/bin/public_tests_student" -DWORK_DIR="$work/skeleton-check" \
      -P tools/check_skeleton.cmake
"$h/build/bin/raytracer_student" "$h/scenes/mesh_test.cfg" -o "$work/skeleton.png" -q
echo "handout: builds, runs its public tests, holds no solution and no hidden tests"
