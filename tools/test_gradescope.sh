#!/bin/sh
# CI test of the Gradescope package, in the simulated /autograder tree that
# tools/test_grader_package_build.sh unpacked and built (setup.sh): run_autograder
# grades the solution (full marks), the skeleton (at most 10 %) and a mutant (in
# between); a grader that cannot run, and one that fails to grade, still give a valid
# results.json with score 0 and the reason. Each results.json is checked against
# grader/schemas/gradescope-results.schema.json (tools/check_results.py).
#   sh tools/test_gradescope.sh <work folder of the package build>
# Run alone (tools/test_platforms.sh does), it makes that build first.
set -eu
. tools/package_test_lib.sh
work=$(mkdir -p "$1" && cd "$1" && pwd)
root="$work/autograder"
[ -x "$root/source/build/release/bin/raylab_grade" ] || sh tools/test_grader_package_build.sh "$work"
results="$root/results/results.json"
for kind in solution skeleton mutant; do
    started=$(pkg_time)
    pkg_submission "$kind" "$root/submission/lab"
    AUTOGRADER_ROOT="$root" RAYLAB_PREBUILT="$work/none" sh "$root/source/run_autograder" >/dev/null
    pkg_check gradescope "$results" "$(pkg_expect "$kind")"
    echo "gradescope: $kind graded as expected in $(( $(pkg_time) - started )) s"
done
for mode in exits fails; do
    pkg_broken_grader "$mode" "$root/source" "$work/broken-gradescope"
    AUTOGRADER_ROOT="$root" RAYLAB_PREBUILT="$work/broken-gradescope" sh "$root/source/run_autograder" >/dev/null
    pkg_check gradescope "$results" failed --reason "$(pkg_broken_expect "$mode")"
    echo "gradescope: a grader that $mode: score 0 and the reason"
done
echo "gradescope: run_autograder graded the solution 100, the skeleton and a mutant as expected, and a broken grader 0 with the reason"
