# A thin driver over CMake. Quick start:  make render  and  make test
#
#   make render [SCENE=scenes/x.cfg] [IMPL=solution|student] [OUT=out/x.png]
#   make test             build and run every test (CTest) but the packed trees' builds
#   make check            self-check: public tests on your code, and your renders
#                         compared with the reference images (out/check/report.html)
#   make grade SUBMISSION=<folder|archive> [OUT=<folder>] [LANG=ja]
#   make grade-class SUBMISSIONS=<folder> [OUT=<folder>] [JOBS=n]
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
SCENE ?= scenes/mesh_test.cfg
IMPL  ?= $(if $(HAVE_SOLUTION),solution,student)
JOBS  ?= $(shell nproc 2>/dev/null || echo 2)
BUILD := build/release
BIN   := $(BUILD)/bin
FUZZ_SECONDS ?= 60
# Every test target runs CTest the same way; only the build folder and the labels differ.
CTEST  = ctest --output-on-failure -j $(JOBS) --test-dir

.PHONY: all deps build render test check grade grade-class references handout gradescope prairielearn autolab \
        bench bench-grade test-sanitize test-platforms fuzz clean

all: build

deps:
	@sh tools/install-deps.sh

# No target is named after $(BUILD): make cannot handle a file name with a space, and
# BUILD may be a full path (a folder named "My Documents", or Japanese with a space).
build: deps
	@test -f "$(BUILD)/CMakeCache.txt" || cmake --preset release >/dev/null
	cmake --build "$(BUILD)" -j $(JOBS)

render: build
	@out="$(or $(OUT),out/$(basename $(notdir $(SCENE))).png)"; mkdir -p "$$(dirname "$$out")"; \
	"$(BIN)/raytracer_$(IMPL)" "$(SCENE)" -o "$$out"

test: build
	$(CTEST) "$(BUILD)" -LE package

# One command runs the public tests and the renders, and its status is make's.
check: build
	@"$(BIN)/raylab_check" --tests "$(BIN)/public_tests_student" --raytracer "$(BIN)/raytracer_student" \
	   --out "$(or $(OUT),out/check)" scenes/*.cfg

grade: build
	@test -n "$(SUBMISSION)" || { echo "usage: make grade SUBMISSION=<folder or archive> [OUT=<folder>]"; exit 2; }
	"$(BIN)/raylab_grade" --submission "$(SUBMISSION)" --out "$(or $(OUT),out/grade)" $(if $(filter ja%,$(LANG)),--lang ja)

grade-class: build
	@test -n "$(SUBMISSIONS)" || { echo "usage: make grade-class SUBMISSIONS=<folder> [OUT=<folder>] [JOBS=n]"; exit 2; }
	"$(BIN)/raylab_grade" --class "$(SUBMISSIONS)" --out "$(or $(OUT),out/class)" --jobs $(JOBS) $(if $(filter ja%,$(LANG)),--lang ja)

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

clean:
	rm -rf build out dist
