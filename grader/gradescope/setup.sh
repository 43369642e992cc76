#!/bin/sh
# Gradescope runs this once when it builds the autograder image (Ubuntu/Debian):
# installs the Debian/Ubuntu packages and builds the grader in the autograder's source
# folder. A library the distribution does not package comes from third_party/.
set -eu
root=${AUTOGRADER_ROOT:-/autograder}
cd "$root/source"
sh tools/install-deps.sh grader
sh grader/package/build_grader.sh "$root/source"
