# The student's Makefile, a thin driver over CMake (the handout's own; the lab's has the
# instructors' targets too). Quick start:  make render  and  make test
#
#   make render [SCENE=scenes/x.cfg] [OUT=out/x.png]
#                         render a scene with your code (default: scenes/mesh_test.cfg
#                         to out/mesh_test.png)
#   make test             build and run the public tests (CTest)
#   make check            self-check: the public tests on your code, and your renders
#                         compared with the reference images (out/check/report.html)
#   make build            build only
#   make clean            remove build/ and out/

SCENE ?= scenes/mesh_test.cfg
JOBS  ?= $(shell nproc 2>/dev/null || echo 2)
BUILD := build/release
BIN   := $(BUILD)/bin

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
	"$(BIN)/raytracer_student" "$(SCENE)" -o "$$out"

test: build
	ctest --output-on-failure -j $(JOBS) --test-dir "$(BUILD)"

# The same recipe as the lab's Makefile's check target.
check: build
	-"$(BIN)/public_tests_student" --gtest_brief=1
	"$(BIN)/raylab_check" --raytracer "$(BIN)/raytracer_student" --out "$(or $(OUT),out/check)" scenes/*.cfg

clean:
	rm -rf build out
