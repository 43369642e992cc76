#!/bin/sh
# CI test of `make check` (the students' self-check): in a scratch copy of what the
# target uses, in a folder whose name has a space and Japanese characters, it must run
# the public tests on the student's code (the skeleton: the assignment tests fail) and
# write the image report.
#   sh tools/test_make_check.sh <build folder> <work folder>
set -eu
build=$(cd "$1" && pwd)
work=$2
rm -rf "$work"
scratch="$work/copy of the lab 実験"
mkdir -p "$scratch/tools"
cp Makefile "$scratch/"
cp tools/install-deps.sh "$scratch/tools/"
cp -R scenes "$scratch/"

fail() { echo "make check: $*" >&2; exit 1; }

make -C "$scratch" check BUILD="$build" >"$work/check.log" 2>&1 || true
grep -q 'tests from .* ran' "$work/check.log" || { cat "$work/check.log"; fail "ran no public test"; }
grep -q 'FAILED.*assignment_' "$work/check.log" ||
    { cat "$work/check.log"; fail "the skeleton's open TODOs did not show as failing assignment tests"; }
[ -f "$scratch/out/check/report.html" ] || { cat "$work/check.log"; fail "wrote no out/check/report.html"; }
echo "make check: ran $(sed -n 's/.*\[==========\] \([0-9]*\) tests from .* ran.*/\1/p' "$work/check.log") public tests and wrote the image report"
