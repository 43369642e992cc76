#!/bin/sh
# Renders every reference image with the reference solution, and prints each path:
#  - scenes/references/<scene name>.png: each public scene at its own size, what the
#    students' self-check compares with, and scenes/references/scenes.txt, what each was
#    rendered from;
#  - the grading references, grader/references/<scene name>.png: each scene of the
#    rubric at the size the grader renders it (raylab_grade --list-renders).
#   sh tools/references.sh <bin folder> [output root]
# With an output root the images go below <root> instead (the staleness test renders
# there and compares). The bin folder holds raytracer_solution, raylab_check and
# raylab_grade.
set -eu
bin=$1
root=${2:-.}
render() { # scene, output, then the raytracer's other arguments
    scene=$1 out=$2
    shift 2
    mkdir -p "$(dirname "$out")"
    "$bin/raytracer_solution" "$scene" -o "$out" -q "$@"
    echo "$out"
}
# What each image was rendered from (SceneReference.h): a scene the student changes into
# another one is compared with that one's image.
contents="$root/scenes/references/scenes.txt"
mkdir -p "$(dirname "$contents")"
: >"$contents"
for scene in scenes/*.cfg; do
    name=$(basename "$scene" .cfg)
    render "$scene" "$root/scenes/references/$name.png"
    printf '%s\t%s\n' "$name.png" "$("$bin/raylab_check" --scene-content "$scene")" >>"$contents"
done
echo "$contents"
renders=$("$bin/raylab_grade" --list-renders)
tab=$(printf '\t')
while IFS=$tab read -r scene width height reference; do
    render "$scene" "$root/$reference" --width "$width" --height "$height"
done <<RENDERS
$renders
RENDERS
