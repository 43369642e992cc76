#!/bin/sh
# Writes the Gradescope autograder zip: the lab's tree without the reference solution,
# plus setup.sh and run_autograder at the top, as Gradescope expects, and copies of the
# third-party sources (third_party/) for whatever the image's distribution lacks
# (Ubuntu 22.04, Gradescope's default, has no libfast-float-dev).
#   sh tools/make_gradescope.sh dist/raylab-gradescope.zip
set -eu
out=$1
stage=$(mktemp -d)
trap 'rm -rf "$stage"' EXIT
for f in CMakeLists.txt CMakePresets.json Makefile README.md cmake student scenes models docs tools grader bench; do
    cp -R "$f" "$stage/"
done
[ -d tests ] && cp -R tests "$stage/"
sh tools/bundle-third-party.sh "$stage/third_party" --grader
cp grader/gradescope/setup.sh grader/gradescope/run_autograder "$stage/"
find "$stage" -name '__pycache__' -prune -exec rm -rf {} +
mkdir -p "$(dirname "$out")"
abs=$(cd "$(dirname "$out")" && pwd)/$(basename "$out")
(cd "$stage" && cmake -E tar cf "$abs.tmp" --format=zip -- *)
mv "$abs.tmp" "$abs"
echo "wrote $out"
