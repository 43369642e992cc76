#!/bin/sh
# The grading packages' tests share one build of the packed grader tree (a CTest
# fixture): the Gradescope zip unpacked into a simulated /autograder tree, and its
# setup.sh run there, as Gradescope does once per assignment. tools/test_gradescope.sh
# grades through that tree; tools/test_prairielearn.sh and tools/test_autolab.sh use its
# build as the grader built into their container image (same PACKAGE-ID).
#   sh tools/test_grader_package_build.sh <work folder>
set -eu
work=$(mkdir -p "$1" && cd "$1" && pwd)
started=$(date +%s)
rm -rf "$work/autograder"
mkdir -p "$work/autograder/source" "$work/autograder/submission" "$work/autograder/results"
sh tools/make_gradescope.sh "$work/raylab-gradescope.zip" >/dev/null
(cd "$work/autograder/source" && cmake -E tar xf "$work/raylab-gradescope.zip")
[ ! -e "$work/autograder/source/solution" ] || { echo "packages: the zip holds the solution" >&2; exit 1; }
[ -f "$work/autograder/source/run_autograder" ] && [ -f "$work/autograder/source/setup.sh" ] ||
    { echo "packages: setup.sh and run_autograder are not at the zip's top" >&2; exit 1; }
AUTOGRADER_ROOT="$work/autograder" sh "$work/autograder/source/setup.sh" >"$work/setup.log" 2>&1 ||
    { tail -50 "$work/setup.log" >&2; exit 1; }
echo "packages: the grader tree packed and built by setup.sh in $(( $(date +%s) - started )) s"
