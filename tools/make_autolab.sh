#!/bin/sh
# Writes the Autolab package: autograde-Makefile and autograde.tar (the grader tree of
# tools/pack_grader_tree.sh as raylab/), and the Dockerfile of the grading image with
# the grader built in (docker build needs the tree: tar xf autograde.tar beside it).
#   sh tools/make_autolab.sh dist/raylab-autolab [TIMEOUT] [LANG] [UNSAFE_NO_ISOLATION]
# TIMEOUT: the assessment's autograding timeout in seconds (default 180); LANG: en or ja
# (default en); UNSAFE_NO_ISOLATION: 1 to grade where the submission cannot be isolated
# (no bubblewrap and not root; the feedback then says UNSAFE), default 0.
set -eu
out=$1
timeout=${2:-180}
lang=${3:-en}
unsafe=${4:-0}
fail() { echo "make_autolab: $*" >&2; exit 2; }
printf '%s' "$timeout" | grep -Eq '^[0-9]+$' && [ "$timeout" -ge 1 ] || fail "TIMEOUT '$timeout' must be a whole number of seconds"
case $lang in en|ja) ;; *) fail "LANG '$lang' must be en or ja" ;; esac
case $unsafe in 0|1) ;; *) fail "UNSAFE_NO_ISOLATION must be 0 or 1" ;; esac

stage="$out.tmp"
rm -rf "$stage"
trap 'rm -rf "$stage"' EXIT
mkdir -p "$stage/tar"
sh tools/pack_grader_tree.sh "$stage/tar/raylab"
printf 'RAYLAB_TIMEOUT=%s\nRAYLAB_LANG=%s\nRAYLAB_UNSAFE_NO_ISOLATION=%s\n' "$timeout" "$lang" "$unsafe" \
    >"$stage/tar/raylab/grader/autolab/package.conf"
(cd "$stage/tar" && tar cf ../autograde.tar raylab)
rm -rf "$stage/tar"
cp grader/autolab/autograde-Makefile "$stage/"
sed "s|@TREE@|raylab|" grader/package/Dockerfile >"$stage/Dockerfile"
rm -rf "$out"
mv "$stage" "$out"
echo "wrote $out (timeout $timeout s)"
