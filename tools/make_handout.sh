#!/bin/sh
# Writes the student handout: the skeleton and framework, public tests, public scenes
# with their reference images, models, the self-check, the student README, IDE
# settings (Visual Studio 2022, VS Code), and copies of the third-party sources
# (third_party/, from this machine's Debian packages) so that it builds with CMake and
# a compiler alone. Never the solution, the hidden tests, the rubric or the grader's
# own parts.
#   sh tools/make_handout.sh dist/raylab-handout.tar.gz
set -eu
out=$1
stage=$(mktemp -d)
trap 'rm -rf "$stage"' EXIT
dest="$stage/raylab-handout"
mkdir -p "$dest/docs" "$dest/tools" "$dest/grader"

cp CMakeLists.txt CMakePresets.json Makefile .gitignore "$dest/"
cp -R cmake "$dest/"
cp docs/handout/README.md "$dest/README.md"
cp -R docs/handout/.vscode docs/handout/.vs "$dest/"
sh tools/bundle-third-party.sh "$dest/third_party"
cp docs/scene-format.md "$dest/docs/"
cp tools/install-deps.sh "$dest/tools/"
cp -R student scenes models bench "$dest/"
cp docs/performance.md "$dest/docs/"
[ -d tests/malformed ] && mkdir -p "$dest/tests" && cp -R tests/malformed "$dest/tests/"
cp -R grader/imgdiff "$dest/grader/"
# The grader's own tests (they run only where the solution is).
(cd "$dest/grader/imgdiff" && rm imgdiff_test.cpp report_in_browser.cmake report_check.js report_in_browser_bad.html)
find "$dest" -name '__pycache__' -prune -exec rm -rf {} +

mkdir -p "$(dirname "$out")"
tar -czf "$out.tmp" -C "$stage" raylab-handout
mv "$out.tmp" "$out"
echo "wrote $out"
