# A thin driver over CMake. Quick start:  make render  and  make test
#
#   make render [SCENE=scenes/x.cfg] [OUT=out/x.png]
#                         render a scene with your code (default: scenes/mesh_test.cfg
#                         to out/mesh_test.png)
#   make test             build and run the public tests (CTest)
#   make check            self-check: the public tests on your code, and your renders
#                         compared with the reference images (out/check/report.html)
#   make build            build only
#   make clean            remove build/ and out/
#
# (The lab's own Makefile includes this file for these targets and adds the instructors'.)

SCENE ?= scenes/mesh_test.cfg
IMPL  ?= student
JOBS  ?= $(shell nproc 2>/dev/null || echo 2)
BUILD := build/release
BIN   := $(BUILD)/bin
# Every test target runs CTest the same way; only the build folder and the labels differ.
CTEST  = ctest --output-on-failure -j $(JOBS) --test-dir
# The labels `make test` leaves out (the lab's own tree: its packed trees' builds).
TEST_EXCLUDE ?=
CLEAN ?= build out

.PHONY: all deps build render test check clean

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
	$(CTEST) "$(BUILD)" $(if $(TEST_EXCLUDE),-LE $(TEST_EXCLUDE))

# One command runs the public tests and the renders, and its status is make's.
check: build
	@"$(BIN)/raylab_check" --tests "$(BIN)/public_tests_student" --raytracer "$(BIN)/raytracer_student" \
	   --out "$(or $(OUT),out/check)" scenes/*.cfg

clean:
	rm -rf $(CLEAN)
