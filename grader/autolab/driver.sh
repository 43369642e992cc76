#!/bin/sh
# Autolab's grading of one handin (run by autograde-Makefile in the job's folder, beside
# the handin): grades it and prints the feedback, whose last line is
# {"scores": {...}}, one entry per rubric suite and one, "images", for all images. Should
# the grader itself fail, the feedback says why and every score is 0
# (grader/package/common.sh).
#
# The handin is the one file in the folder besides the Makefile and autograde.tar,
# whatever Autolab named it: a zip or a tar archive (told apart by their content), or
# one .cpp file. The grading ends within the job's timeout (package.conf, written by
# tools/make_autolab.sh) less a margin. RAYLAB_PREBUILT stands for the image's
# /opt/raylab-grader in tests.
set -u
started=$(date +%s)
tree=$(cd "$(dirname "$0")/../.." && pwd)
root=$(dirname "$tree")
. "$tree/grader/package/common.sh"
. "$tree/grader/autolab/package.conf"
log="$root/raylab-grade.log"
: >"$log"

handin=""
for f in "$root"/* "$root"/.[!.]*; do
    case $(basename "$f") in
        Makefile|autograde.tar|autograde-Makefile|raylab|raylab-*) continue ;;
    esac
    [ -f "$f" ] && { handin=$f; break; }
done
submission="$root/raylab-submission"
rm -rf "$submission" "$submission.zip" "$submission.tar"
if [ -z "$handin" ]; then
    mkdir -p "$submission"
    echo "raylab: no handin found beside the Makefile" >>"$log"
elif [ "$(head -c 2 "$handin")" = "PK" ]; then
    cp "$handin" "$submission.zip" && submission="$submission.zip"
else
    case $handin in
        *.cpp) mkdir -p "$submission" && cp "$handin" "$submission/" ;;
        *)     cp "$handin" "$submission.tar" && submission="$submission.tar" ;;
    esac
fi

# The unpacked tree holds the rubric, the references and the hidden tests: closed to the
# users the submission runs as (where this user may). The grader reads the handin's copy
# itself (an archive member by member: grader/README.md, "What a submission may be").
chmod 700 "$tree" 2>/dev/null || true
set -- --lang "$RAYLAB_LANG"
[ "$RAYLAB_UNSAFE_NO_ISOLATION" = 1 ] && set -- "$@" --unsafe-no-isolation
grade=$(raylab_grader "$tree" 2>>"$log") || grade=""
results=$(raylab_grade_package "$grade" "$tree" autolab "$submission" "$root/raylab-results" \
                               "$(raylab_deadline "$RAYLAB_TIMEOUT" "$started")" "$log" "$@")
cat "$results"
