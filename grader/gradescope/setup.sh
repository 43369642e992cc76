#!/bin/sh
# Gradescope runs this once when it builds the autograder image (Ubuntu/Debian):
# installs the Debian packages and builds the grader in the autograder's source folder.
set -eu
root=${AUTOGRADER_ROOT:-/autograder}
cd "$root/source"
sh tools/install-deps.sh
cmake --preset release >/dev/null
cmake --build build/release -j "$(nproc)" --target raylab_grade
