# A thin driver over CMake. Quick start:  make render  and  make test
#
#   make render [SCENE=scenes/x.cfg] [IMPL=solution|student] [OUT=out/x.png]
#   make test            build and run every test (CTest)
#   make build           build everything (release)
#   make clean

SCENE ?= scenes/mesh_test.cfg
IMPL  ?= solution
OUT   ?= out/$(basename $(notdir $(SCENE))).png
JOBS  ?= $(shell nproc 2>/dev/null || echo 2)
BUILD := build/release

.PHONY: all deps configure build render test clean

all: build

deps:
	@sh tools/install-deps.sh

$(BUILD)/CMakeCache.txt: | deps
	cmake --preset release >/dev/null

configure: deps
	cmake --preset release

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

render: build
	@mkdir -p $(dir $(OUT))
	$(BUILD)/bin/raytracer_$(IMPL) $(SCENE) -o $(OUT)

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

clean:
	rm -rf build out dist
