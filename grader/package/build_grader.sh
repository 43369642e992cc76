#!/bin/sh
# Builds the grader of a packed grader tree in TREE/build/release (the packages' one way to
# build it: Gradescope's setup.sh, the container image's Dockerfile, and a PrairieLearn or
# Autolab job that finds no grader built in its image). The packages installed by
#   sh tools/install-deps.sh grader
# must be there; nothing is downloaded.
#   sh grader/package/build_grader.sh TREE
# RAYLAB_CMAKE_ARGS: more configure options (tools/test_platforms.sh passes g++-11 and
# -DRAYLAB_BUNDLED_ONLY=ON to stand in for Ubuntu 22.04 without the libraries).
set -eu
cd "$1"
# shellcheck disable=SC2086
cmake --preset release ${RAYLAB_CMAKE_ARGS:-} >/dev/null
cmake --build build/release -j "$(nproc 2>/dev/null || echo 2)" --target raylab_grade
