#!/bin/sh
# CI test of the PrairieLearn package (make prairielearn): its info.json checked against
# grader/schemas/prairielearn-info.schema.json; its serverFilesCourse copied into a
# simulated /grade tree, as PrairieLearn's grader does, and the entrypoint named in
# info.json run there on the solution (full marks), the skeleton (at most 10 %) and a
# mutant (in between, with the failing scenes' images decodable, the file under 1 MB);
# a grader that cannot run, and one that fails to grade, still give a valid results.json
# with score 0 and the reason. The grader built into the image is the packages' shared
# build (tools/test_grader_package_build.sh): same tree, same PACKAGE-ID.
#   sh tools/test_prairielearn.sh <work folder of the package build>
set -eu
. tools/package_test_lib.sh
work=$(cd "$1" && pwd)
fixture="$work/autograder/source"
package="$work/raylab-prairielearn"
sh tools/make_prairielearn.sh "$package" raylab/grader:test 600 >/dev/null
info="$package/questions/raylab-triangle-mesh/info.json"
python3 - "$info" grader/schemas/prairielearn-info.schema.json <<'PY'
import json, sys, jsonschema
jsonschema.validate(json.load(open(sys.argv[1])), json.load(open(sys.argv[2])))
PY
grep -q 'pl-file-upload file-names="TriangleMesh.cpp, MeshLoader.cpp, Triangle.cpp"' \
    "$package/questions/raylab-triangle-mesh/question.html"
cmp -s "$package/serverFilesCourse/raylab/PACKAGE-ID" "$fixture/PACKAGE-ID" ||
    { echo "prairielearn: its grader tree is not the one the other packages carry" >&2; exit 1; }
entry=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["externalGradingOptions"]["entrypoint"])' "$info")

root="$work/grade"
rm -rf "$root"
mkdir -p "$root/serverFilesCourse"
cp -R "$package/serverFilesCourse/raylab" "$root/serverFilesCourse/"
grade() { # grade PREBUILT: the job on /grade/student, as PrairieLearn starts it
    rm -rf "$root/results"
    RAYLAB_GRADE_ROOT="$root" RAYLAB_PREBUILT="$1" "$root${entry#/grade}" >/dev/null
}
results="$root/results/results.json"
for kind in solution skeleton mutant; do
    started=$(pkg_time)
    pkg_submission "$kind" "$root/student"
    grade "$fixture"
    images=""
    [ "$kind" = solution ] || images=--images
    pkg_check prairielearn "$results" "$(pkg_expect "$kind")" $images --max-bytes 1000000
    echo "prairielearn: $kind graded as expected in $(( $(pkg_time) - started )) s ($(wc -c <"$results") bytes)"
done
for mode in exits fails; do
    pkg_broken_grader "$mode" "$fixture" "$work/broken-prairielearn"
    grade "$work/broken-prairielearn"
    pkg_check prairielearn "$results" failed --reason "$(pkg_broken_expect "$mode")"
    echo "prairielearn: a grader that $mode: score 0, not gradable, and the reason"
done
