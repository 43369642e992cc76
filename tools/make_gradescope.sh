#!/bin/sh
# Writes the Gradescope autograder zip: the grader tree (tools/pack_grader_tree.sh) with
# setup.sh and run_autograder at the top, as Gradescope expects.
#   sh tools/make_gradescope.sh dist/raylab-gradescope.zip
set -eu
out=$1
stage=$(mktemp -d)
trap 'rm -rf "$stage"' EXIT
sh tools/pack_grader_tree.sh "$stage/tree"
cp grader/gradescope/setup.sh grader/gradescope/run_autograder "$stage/tree/"
mkdir -p "$(dirname "$out")"
abs=$(cd "$(dirname "$out")" && pwd)/$(basename "$out")
(cd "$stage/tree" && cmake -E tar cf "$abs.tmp" --format=zip -- *)
mv "$abs.tmp" "$abs"
echo "wrote $out"
