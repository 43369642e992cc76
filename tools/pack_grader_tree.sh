#!/bin/sh
# Assembles the grader tree that every grading package carries (Gradescope, PrairieLearn,
# Autolab): the [grader] section of tools/package-files.txt (the lab's tree without the
# reference solution), copies of the third-party sources (third_party/) for
# whatever the grading image's distribution lacks (Ubuntu 22.04 has no libfast-float-dev),
# the results each platform gets when the grader cannot run at all
# (grader/package/failed/, written by this lab's raylab_grade --failed-with), and
# PACKAGE-ID, a digest of all of it, by which an entrypoint knows a grader built into its
# container image from this same tree (grader/package/common.sh).
#   sh tools/pack_grader_tree.sh DEST        (DEST must not exist)
# RAYLAB_GRADE: the lab's raylab_grade (default build/release/bin/raylab_grade).
set -eu
dest=$1
grade=${RAYLAB_GRADE:-build/release/bin/raylab_grade}
[ ! -e "$dest" ] || { echo "pack_grader_tree: $dest exists" >&2; exit 1; }
[ -x "$grade" ] || { echo "pack_grader_tree: $grade is not built (make build)" >&2; exit 1; }
mkdir -p "$dest"
. tools/package-files.sh
package_copy grader "$dest"
sh tools/bundle-third-party.sh "$dest/third_party"
[ ! -e "$dest/solution" ] || { echo "pack_grader_tree: the tree holds the solution" >&2; exit 1; }

failed="$dest/grader/package/failed"
mkdir -p "$failed"
reason=$(mktemp)
trap 'rm -f "$reason"; rm -rf "$failed.tmp"' EXIT
echo "raylab_grade could not run on the grading machine (see the grading log)." >"$reason"
for format in gradescope prairielearn autolab; do
    "$grade" --failed-with "$reason" --format "$format" --out "$failed.tmp" >/dev/null
    for f in "$failed.tmp"/*; do
        mv "$f" "$failed/$format-$(basename "$f")"
    done
done

(cd "$dest" && find . -type f -print0 | LC_ALL=C sort -z | xargs -0 sha256sum | sha256sum | cut -d' ' -f1) \
    >"$dest/PACKAGE-ID"
