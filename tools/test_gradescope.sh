#!/bin/sh
# CI test of the Gradescope package: unpacks the autograder zip into a simulated
# /autograder tree, runs setup.sh and run_autograder on the reference solution handed
# in as a submission, and checks results.json: full marks.
#   sh tools/test_gradescope.sh <work folder>
set -eu
work=$(mkdir -p "$1" && cd "$1" && pwd)
rm -rf "$work/autograder"
mkdir -p "$work/autograder/source" "$work/autograder/submission/lab" "$work/autograder/results"
sh tools/make_gradescope.sh "$work/raylab-gradescope.zip" >/dev/null
(cd "$work/autograder/source" && cmake -E tar xf "$work/raylab-gradescope.zip")
[ ! -e "$work/autograder/source/solution" ] || { echo "gradescope: the zip holds the solution" >&2; exit 1; }
cp solution/*.cpp "$work/autograder/submission/lab/"
AUTOGRADER_ROOT="$work/autograder" sh "$work/autograder/source/setup.sh"
AUTOGRADER_ROOT="$work/autograder" sh "$work/autograder/source/run_autograder" >/dev/null
results="$work/autograder/results/results.json"
grep -q '"score": 100' "$results" || grep -q '"score": 100.0' "$results" || {
    echo "gradescope: the solution did not score 100:" >&2; head -c 3000 "$results" >&2; exit 1; }
echo "gradescope: setup.sh and run_autograder graded the solution 100/100"
