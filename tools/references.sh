#!/bin/sh
# Renders every reference image with the reference solution, and prints each path:
#  - scenes/references/<scene name>.png: each public scene at its own size, what the
#    students' self-check compares with;
#  - the grading references, grader/references/<scene name>.png: each scene of the
#    rubric at the size the grader renders it (raylab_grade --list-renders).
#   sh tools/references.sh <bin folder> [output root]
# With an output root the images go below <root> instead (the staleness test renders
# there and compares). The bin folder holds raytracer_solution and raylab_grade.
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
for scene in scenes/*.cfg; do
    render "$scene" "$root/scenes/references/$(basename "$scene" .cfg).png"
done
renders=$("$bin/raylab_grade" --list-renders)
tab=$(printf '\t')
while IFS=$tab read -r scene width height reference; do
    render "$scene" "$root/$reference" --width "$width" --height "$height"
done <<RENDERS
$renders
RENDERS
