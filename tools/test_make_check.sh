#!/bin/sh
# CI test of `make check` (the students' self-check), in scratch copies of what the target
# uses, in folders whose names have a space and Japanese characters:
#  1. the skeleton (the assignment tests fail), with one scene's model path wrong: make
#     check exits non-zero, its last line counts the failed tests and the differing
#     images, the report holds the failed tests with their messages, and the scene
#     without image shows the raytracer's own message; all in English under
#     RAYLAB_LANG=en and LANG=C;
#  2. the handout's README followed to the end: the solution's code and line 13 of
#     scenes/mesh_test.cfg switched to `shading_type = smooth;`: every public test
#     passes (none skipped: the tests of the handout's block read the copy's file,
#     RAYLAB_TEST_TREE), all 7 images match and make check exits 0;
#  3. under RAYLAB_LANG=ja the console and the report are in Japanese.
# The lab's built programs stand in for the copy's: public_tests_solution and
# raytracer_solution are what the copy's build would make of the solution's three files.
#   sh tools/test_make_check.sh <build folder> <work folder>
set -eu
build=$(cd "$1" && pwd)
work=$2
rm -rf "$work"
mkdir -p "$work"
work=$(cd "$work" && pwd)

fail() { echo "make check: $*" >&2; exit 1; }

# The BVH and grid's agreement with brute force takes most of the public tests' time
# (45 s) and is run by CTest itself (solution.* and student.*): GoogleTest leaves it out
# here, so that three runs of make check stay short.
GTEST_FILTER='-framework_AcceleratorAgreement.*'
export GTEST_FILTER
show() { cat "$1" >&2; }

# A copy of what make check uses, in $1, with the handout's Makefile (the lab's includes it).
copy_lab() {
    mkdir -p "$1/tools"
    cp docs/handout/Makefile "$1/Makefile"
    cp tools/install-deps.sh "$1/tools/"
    cp -R scenes "$1/"
}

# make check in the copy $1, its console in $2; the rest of the arguments are make's.
# Prints make's exit status.
make_check() {
    dir=$1 log=$2
    shift 2
    status=0
    make -C "$dir" --no-print-directory check BUILD="$build" "$@" >"$log" 2>&1 || status=$?
    echo "$status"
}

# What make check printed last of its own (make's "*** ... Error" line after it aside,
# "make[1]: ***" where this runs under make, as in make test).
last_line() { grep -Ev '^make(\[[0-9]+\])?: \*\*\*' "$1" | tail -n 1; }

# Whether a file holds Japanese (the UTF-8 lead bytes of kana and kanji, E3 to E9),
# the copy's folder name aside.
has_japanese() { sed "s|$work/[^/]*|COPY|g" "$1" | LC_ALL=C grep -q "$(printf '[\343-\351]')"; }

# ---- 1. the skeleton, one model path wrong, in English -------------------------------
skeleton="$work/skeleton copy 実験"
copy_lab "$skeleton"
sed 's|filename = "\([^"]*\)"|filename = "no_such_mesh.obj"|' scenes/textured.cfg >"$skeleton/scenes/textured.cfg"
log="$work/skeleton.log"
status=$(RAYLAB_LANG=en LANG=C LC_ALL= make_check "$skeleton" "$log")
report="$skeleton/out/check/report.html"
[ "$status" -ne 0 ] || { show "$log"; fail "exited 0 with the skeleton's failing tests"; }
[ -f "$report" ] || { show "$log"; fail "wrote no out/check/report.html"; }
summary=$(last_line "$log")
echo "$summary" | grep -Eq '^[1-9][0-9]* of [1-9][0-9]* tests failed, [1-7] of 7 images differ$' ||
    { show "$log"; fail "the last line is not the count of failed tests and differing images: $summary"; }
! grep -q 'ignored' "$log" || { show "$log"; fail "make says an error was ignored"; }
grep -q '<h1>Self-check</h1>' "$report" || fail "the report is not titled Self-check"
! grep -q 'Grading report' "$report" || fail "the self-check's report calls itself a grading report"
grep -q 'No tests\.' "$report" && fail "the report says 'No tests.'"
grep -q 'class="suites".*' "$report" && grep -q 'assignment_TriangleMesh_hit</a>' "$report" ||
    fail "the report's summary has no row for the suite assignment_TriangleMesh_hit"
grep -q '<span class="status fail">failed</span>' "$report" || fail "the report shows no failed test"
# The raytracer's own words for the missing mesh, under NO IMAGE, on the console and in
# the report (core/InputError: file:line:column, the name, "not found").
grep -q 'textured *NO IMAGE' "$log" || { show "$log"; fail "textured.cfg with a wrong model path is not NO IMAGE"; }
grep -q 'textured.cfg:[0-9]*:[0-9]*: .*no_such_mesh.obj.*not found' "$log" ||
    { show "$log"; fail "the console lacks the raytracer's message about no_such_mesh.obj"; }
grep -q 'no_such_mesh.obj.*not found' "$report" || fail "the report lacks the raytracer's message"
# Each differing scene's worst pixel (the framed region's centre) traced with raytracer
# --pixel: the skeleton's TriangleMesh::hit finds nothing, so the trace's finding is
# missed_hit, shown under the images, and its likely cause on the console.
grep -q '<h4>Pixel trace at ([0-9]*, [0-9]*), the centre of the framed region' "$report" ||
    fail "the report shows no pixel trace"
grep -q '<code>missed_hit</code> TriangleMesh::hit found no hit' "$report" ||
    fail "the report's pixel trace lacks the skeleton's missed_hit"
grep -q 'triangles are missed: see how TriangleMesh::hit asks every triangle' "$log" ||
    { show "$log"; fail "the console does not name the likely cause the trace found"; }
! has_japanese "$log" || { show "$log"; fail "Japanese on the console under RAYLAB_LANG=en"; }
! has_japanese "$report" || fail "Japanese in the report under RAYLAB_LANG=en"
echo "make check (skeleton): $summary"

# ---- 2. the README to the end ------------------------------------------------------------
finished="$work/finished copy 実験"
copy_lab "$finished"
sed 's/^shading_type = flat;$/shading_type = smooth;/' scenes/mesh_test.cfg >"$finished/scenes/mesh_test.cfg"
sed -n 13p "$finished/scenes/mesh_test.cfg" | grep -qx 'shading_type = smooth;' || fail "could not switch line 13"
bin="$work/solution bin"
mkdir -p "$bin"
ln -s "$build/bin/public_tests_solution" "$bin/public_tests_student"
ln -s "$build/bin/raytracer_solution" "$bin/raytracer_student"
ln -s "$build/bin/raylab_check" "$bin/raylab_check"
log="$work/finished.log"
status=$(RAYLAB_TEST_TREE="$finished" RAYLAB_LANG=en make_check "$finished" "$log" BIN="$bin")
summary=$(last_line "$log")
echo "$summary" | grep -Eq '^0 of [1-9][0-9]* tests failed, 0 of 7 images differ$' ||
    { show "$log"; fail "with the solution and smooth shading: $summary"; }
[ "$status" -eq 0 ] || { show "$log"; fail "exited $status with every test passing and every image matching"; }
! grep -q '"SKIPPED"' "$finished/out/check/public_tests.json" ||
    fail "public tests were skipped: $(grep -o '"name": "[^"]*"' "$finished/out/check/public_tests.json" | head -3)"
grep -q 'same scene as mesh_test_smooth.cfg' "$log" ||
    { show "$log"; fail "mesh_test.cfg made smooth was not compared with mesh_test_smooth's reference"; }
echo "make check (README to the end): $summary"

# ---- 3. in Japanese --------------------------------------------------------------------
# The skeleton's copy again: its build and its renders are the same; only the words differ.
log="$work/ja.log"
status=$(RAYLAB_LANG=ja make_check "$skeleton" "$log")
summary=$(last_line "$log")
echo "$summary" | grep -Eq '^テスト [0-9]+ 個中 [1-9][0-9]* 個が失敗、画像 7 枚中 [1-7] 枚が参照画像と異なります$' ||
    { show "$log"; fail "the last line under RAYLAB_LANG=ja: $summary"; }
[ "$status" -ne 0 ] || fail "exited 0 under RAYLAB_LANG=ja with failing tests"
grep -q 'textured *画像なし' "$log" || { show "$log"; fail "no 画像なし for textured under RAYLAB_LANG=ja"; }
report="$skeleton/out/check/report.html"
grep -q '<h1>自己チェック</h1>' "$report" || fail "the report is not titled 自己チェック under RAYLAB_LANG=ja"
grep -q '<span class="status fail">失敗</span>' "$report" || fail "no 失敗 in the report under RAYLAB_LANG=ja"
grep -q '<b>考えられる原因</b>' "$report" && grep -q '<code>missed_hit</code> TriangleMesh::hit は交点なし' "$report" ||
    fail "the report's pixel trace is not in Japanese under RAYLAB_LANG=ja"
echo "make check (ja): $summary"
