# A thin driver over CMake. Quick start:  make render  and  make test
#
#   make render [SCENE=scenes/x.cfg] [IMPL=solution|student] [OUT=out/x.png]
#   make test             build and run every test (CTest) but the packed trees' builds
#   make check            self-check: public tests on your code, and your renders
#                         compared with the reference images (out/check/report.html)
#   make grade SUBMISSION=<folder|archive> [OUT=<folder>] [LANG=ja]
#   make grade-class SUBMISSIONS=<folder> [OUT=<folder>] [JOBS=n] [PAST=<folder>]
#                         + gradebook.csv, class.html, similarity.csv/.html (docs/similarity.md)
#   make similarity SUBMISSIONS=<folder> [OUT=<folder>] [PAST=<folder>]
#                         similarity.csv and similarity.html alone (docs/similarity.md)
#   make references       re-render every reference image with the solution
#   make handout          dist/raylab-handout.tar.gz for students
#   make gradescope       dist/raylab-gradescope.zip (Gradescope autograder; docs/gradescope.md)
#   make prairielearn [PL_IMAGE=name] [TIMEOUT=s] [LANG=ja]
#                         dist/raylab-prairielearn/: a question, serverFilesCourse/raylab and
#                         the grading image's Dockerfile (docs/prairielearn.md)
#   make autolab [TIMEOUT=s] [LANG=ja] [UNSAFE_NO_ISOLATION=1]
#                         dist/raylab-autolab/: autograde-Makefile, autograde.tar and the
#                         grading image's Dockerfile (docs/autolab.md)
#   make bench            benchmarks (docs/performance.md)
#   make bench-grade      the phases of grading one submission, timed (docs/grader-performance.md)
#   make test-sanitize    every test in an ASan + UBSan build
#   make test-platforms   the handout and the grading packages built from their packed
#                         trees and tested: with this machine's compiler (the CTest label
#                         "package"), with mingw-w64 + wine (Windows), clang + libc++ (as on
#                         macOS) and g++-11 (Ubuntu 22.04)
#   make fuzz [FUZZ_SECONDS=60]
#   make clean

HAVE_SOLUTION := $(wildcard solution/TriangleMesh.cpp)
IMPL  ?= $(if $(HAVE_SOLUTION),solution,student)
FUZZ_SECONDS ?= 60
TEST_EXCLUDE := package
CLEAN := build out dist

# all, deps, build, render, test, check and clean: the student's Makefile, which the
# handout carries as its own.
include docs/handout/Makefile

.PHONY: grade grade-class similarity similarity-deps references handout gradescope prairielearn autolab \
        bench bench-grade test-sanitize test-platforms fuzz

grade: build
	@test -n "$(SUBMISSION)" || { echo "usage: make grade SUBMISSION=<folder or archive> [OUT=<folder>]"; exit 2; }
	"$(BIN)/raylab_grade" --submission "$(SUBMISSION)" --out "$(or $(OUT),out/grade)" $(if $(filter ja%,$(LANG)),--lang ja)

grade-class: build
	@test -n "$(SUBMISSIONS)" || { echo "usage: make grade-class SUBMISSIONS=<folder> [OUT=<folder>] [JOBS=n]"; exit 2; }
	"$(BIN)/raylab_grade" --class "$(SUBMISSIONS)" --out "$(or $(OUT),out/class)" --jobs $(JOBS) \
	   $(if $(PAST),--past "$(PAST)") $(if $(filter ja%,$(LANG)),--lang ja)

similarity: build similarity-deps
	@test -n "$(SUBMISSIONS)" || { echo "usage: make similarity SUBMISSIONS=<folder> [OUT=<folder>] [PAST=<folder>]"; exit 2; }
	"$(BIN)/raylab_similarity" --class "$(SUBMISSIONS)" --out "$(or $(OUT),out/similarity)" $(if $(PAST),--past "$(PAST)")

# Dolos (grader/similarity): make test checks the similarity of a class too.
test: similarity-deps
similarity-deps:
	@sh tools/install-deps.sh similarity

references: build
	sh tools/references.sh "$(BIN)"

handout:
	sh tools/make_handout.sh dist/raylab-handout.tar.gz

gradescope: build
	sh tools/make_gradescope.sh dist/raylab-gradescope.zip

prairielearn: build
	sh tools/make_prairielearn.sh dist/raylab-prairielearn "$(or $(PL_IMAGE),raylab/grader:latest)" \
	   "$(or $(TIMEOUT),60)" $(if $(filter ja%,$(LANG)),ja,en)

autolab: build
	sh tools/make_autolab.sh dist/raylab-autolab "$(or $(TIMEOUT),180)" $(if $(filter ja%,$(LANG)),ja,en) \
	   "$(or $(UNSAFE_NO_ISOLATION),0)"

bench: deps
	@sh tools/install-deps.sh bench
	cmake --preset release >/dev/null
	cmake --build "$(BUILD)" -j $(JOBS) --target raylab_bench
	"$(BIN)/raylab_bench"

bench-grade: build
	sh grader/bench_grade.sh $(BENCH_GRADE_ARGS) "after=$(BIN)/raylab_grade"

test-sanitize: deps
	cmake --preset sanitize >/dev/null
	cmake --build build/sanitize -j $(JOBS)
	$(CTEST) build/sanitize

test-platforms: build
	@sh tools/install-deps.sh platforms
	$(CTEST) "$(BUILD)" -L package
	sh tools/test_platforms.sh build/platforms

fuzz: deps
	@sh tools/install-deps.sh fuzz
	FUZZ_SECONDS=$(FUZZ_SECONDS) sh fuzz/run.sh
