#!/bin/sh
# Writes the Gradescope autograder zip: the lab's tree without the reference solution,
# plus setup.sh and run_autograder at the top, as Gradescope expects.
#   sh tools/make_gradescope.sh dist/raylab-gradescope.zip
set -eu
out=$1
stage=$(mktemp -d)
trap 'rm -rf "$stage"' EXIT
for f in CMakeLists.txt CMakePresets.json Makefile README.md student scenes models docs tools grader bench; do
    cp -R "$f" "$stage/"
done
[ -d tests ] && cp -R tests "$stage/"
cp grader/gradescope/setup.sh grader/gradescope/run_autograder "$stage/"
find "$stage" -name '__pycache__' -prune -exec rm -rf {} +
mkdir -p "$(dirname "$out")"
abs=$(cd "$(dirname "$out")" && pwd)/$(basename "$out")
(cd "$stage" && cmake -E tar cf "$abs.tmp" --format=zip -- *)
mv "$abs.tmp" "$abs"
echo "wrote $out"
