#!/bin/sh
# CI test of the Autolab package (make autolab): each job as Autolab runs it, in an empty
# folder holding autograde.tar, autograde-Makefile renamed Makefile and the handin
# (a tar, a zip: both kinds are handed in), graded by `make`; the last line of its output
# is checked against grader/schemas/autolab-autoresult.schema.json: the solution full
# marks, the skeleton at most 10 %, a mutant in between; a grader that cannot run, and one
# that fails to grade, still end the output with valid scores of 0 and give the reason.
# The grader built into the image is the packages' shared build
# (tools/test_grader_package_build.sh): same tree, same PACKAGE-ID.
#   sh tools/test_autolab.sh <work folder of the package build>
set -eu
. tools/package_test_lib.sh
work=$(cd "$1" && pwd)
fixture="$work/autograder/source"
package="$work/raylab-autolab"
sh tools/make_autolab.sh "$package" 600 >/dev/null
[ -f "$package/autograde-Makefile" ] && [ -f "$package/autograde.tar" ]
job="$work/autolab-job"
output="$work/autolab-output.txt"
# run HANDIN PREBUILT: one job, its output in $output
run() {
    rm -rf "$job"
    mkdir -p "$job"
    cp "$package/autograde.tar" "$job/"
    cp "$package/autograde-Makefile" "$job/Makefile"
    cp "$1" "$job/"
    (cd "$job" && RAYLAB_PREBUILT="$2" make -s) >"$output"
}
handins="$work/autolab-handins"
for kind in solution skeleton mutant; do
    started=$(pkg_time)
    pkg_submission "$kind" "$handins/$kind"
    if [ "$kind" = mutant ]; then # Autolab gives the handin its base name, whatever it holds
        (cd "$handins/$kind" && cmake -E tar cf ../handin.tar --format=zip -- *.cpp)
    else
        (cd "$handins/$kind" && tar cf ../handin.tar -- *.cpp)
    fi
    run "$handins/handin.tar" "$fixture"
    cmp -s "$job/raylab/PACKAGE-ID" "$fixture/PACKAGE-ID" ||
        { echo "autolab: its grader tree is not the one the other packages carry" >&2; exit 1; }
    pkg_check autolab "$output" "$(pkg_expect "$kind")"
    echo "autolab: $kind graded as expected in $(( $(pkg_time) - started )) s"
done
for mode in exits fails; do
    pkg_broken_grader "$mode" "$fixture" "$work/broken-autolab"
    run "$handins/handin.tar" "$work/broken-autolab"
    pkg_check autolab "$output" failed --reason "$(pkg_broken_expect "$mode")"
    echo "autolab: a grader that $mode: scores of 0 and the reason"
done
