#!/bin/sh
# Gradescope runs this once when it builds the autograder image (Ubuntu/Debian):
# installs the Debian/Ubuntu packages and builds the grader in the autograder's source
# folder. A library the distribution does not package comes from third_party/.
set -eu
root=${AUTOGRADER_ROOT:-/autograder}
cd "$root/source"
sh tools/install-deps.sh grader
# RAYLAB_CMAKE_ARGS: more configure options (tools/test_platforms.sh passes g++-11 and
# -DRAYLAB_BUNDLED_ONLY=ON to stand in for Ubuntu 22.04 without the libraries).
# shellcheck disable=SC2086
cmake --preset release ${RAYLAB_CMAKE_ARGS:-} >/dev/null
cmake --build build/release -j "$(nproc)" --target raylab_grade
