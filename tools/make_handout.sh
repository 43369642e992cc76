#!/bin/sh
# Writes the student handout: the [handout] section of tools/package-files.txt (the
# skeleton and framework, public tests, public scenes with their reference images,
# models, the self-check, the student README, IDE settings for Visual Studio 2022 and
# VS Code) and copies of the third-party sources (third_party/, from this machine's
# Debian packages) so that it builds with CMake and a compiler alone. Nothing else: not
# the solution, the hidden tests, the rubric or the grader's own parts.
#   sh tools/make_handout.sh dist/raylab-handout.tar.gz
set -eu
out=$1
stage=$(mktemp -d)
trap 'rm -rf "$stage"' EXIT
dest="$stage/raylab-handout"
mkdir -p "$dest"

. tools/package-files.sh
package_copy handout "$dest"
sh tools/bundle-third-party.sh "$dest/third_party"

mkdir -p "$(dirname "$out")"
tar -czf "$out.tmp" -C "$stage" raylab-handout
mv "$out.tmp" "$out"
echo "wrote $out"
