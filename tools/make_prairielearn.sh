#!/bin/sh
# Writes the PrairieLearn package: a folder an instructor drops into a course.
#   questions/raylab-triangle-mesh/   the question (info.json: external grading;
#                                     question.html: the student's three files)
#   serverFilesCourse/raylab/         the grader tree (tools/pack_grader_tree.sh)
#   Dockerfile                        the grading image, with the grader built in
#   sh tools/make_prairielearn.sh dist/raylab-prairielearn [IMAGE] [TIMEOUT] [LANG]
# IMAGE: the grading image's name (default raylab/grader:latest: build it from the
# Dockerfile and push it under your own name); TIMEOUT: the grading's box in seconds,
# 1 to 600 (default 60); LANG: en or ja, the feedback's language (default en).
set -eu
out=$1
image=${2:-raylab/grader:latest}
timeout=${3:-60}
lang=${4:-en}
fail() { echo "make_prairielearn: $*" >&2; exit 2; }
# Only such values go into info.json, so that no quoting is needed there.
printf '%s' "$image" | grep -Eq '^[A-Za-z0-9][A-Za-z0-9._/:@-]*$' ||
    fail "IMAGE '$image' is not a Docker image name (letters, digits, . _ / : @ -)"
printf '%s' "$timeout" | grep -Eq '^[0-9]+$' && [ "$timeout" -ge 1 ] && [ "$timeout" -le 600 ] ||
    fail "TIMEOUT '$timeout' must be a whole number of seconds from 1 to 600 (PrairieLearn's range)"
case $lang in en|ja) ;; *) fail "LANG '$lang' must be en or ja" ;; esac

stage="$out.tmp"
rm -rf "$stage"
trap 'rm -rf "$stage"' EXIT
tree="$stage/serverFilesCourse/raylab"
mkdir -p "$stage/serverFilesCourse" "$stage/questions/raylab-triangle-mesh"
sh tools/pack_grader_tree.sh "$tree"
printf 'RAYLAB_TIMEOUT=%s\nRAYLAB_LANG=%s\n' "$timeout" "$lang" >"$tree/grader/prairielearn/package.conf"
chmod +x "$tree/grader/prairielearn/entrypoint"
sed -e "s|@IMAGE@|$image|" -e "s|@TIMEOUT@|$timeout|" grader/prairielearn/info.json \
    >"$stage/questions/raylab-triangle-mesh/info.json"
cp grader/prairielearn/question.html "$stage/questions/raylab-triangle-mesh/"
sed "s|@TREE@|serverFilesCourse/raylab|" grader/package/Dockerfile >"$stage/Dockerfile"
rm -rf "$out"
mv "$stage" "$out"
echo "wrote $out (image $image, timeout $timeout s)"
