# The targets a user types. Each one installs missing Debian packages first,
# so `make demo` and `make test` work on a fresh machine.
BUILD_DIR    ?= build
SANITIZE_DIR ?= build-sanitize
PREFIX       ?= /usr/local
JOBS         ?= $(shell nproc)
CMAKE_FLAGS  ?=

CANDELA := $(BUILD_DIR)/apps/candela/candela

.PHONY: all deps configure build build-without-optional demo gallery test test-sanitize bench bench-compare install format tidy clean

all: build

deps:
	@scripts/install-deps.sh

$(BUILD_DIR)/build.ninja: | deps
	cmake -S . -B $(BUILD_DIR) -G Ninja -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

configure: deps $(BUILD_DIR)/build.ninja

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

# The built-in default scene (the main job), and the raster algorithms at a
# glance (clipped lines, Bresenham vs Wu, a star under both fill rules,
# painter's algorithm against the z-buffer). Builds only the command and
# the libraries it links, not the tests and benchmarks.
demo: configure
	cmake --build $(BUILD_DIR) -j $(JOBS) --target candela_cli
	@mkdir -p out
	$(CANDELA) render -o out/demo.png
	$(CANDELA) explain overview -o out/demo-raster.png
	@echo "demo image: $(CURDIR)/out/demo.png"
	@echo "raster algorithms: $(CURDIR)/out/demo-raster.png"

# The example programs (examples/: OSMesa programs, and the GLUT programs
# of examples/glut/) each write one image of the gallery (docs/gallery.md)
# into out/gallery/, with an index.html contact sheet that headless
# Chromium must open with every image loaded.
GALLERY_DIR ?= out/gallery

gallery: configure
	@scripts/install-deps.sh gallery
	cmake --build $(BUILD_DIR) -j $(JOBS) --target candela_examples
	scripts/make-gallery.sh $(BUILD_DIR)/examples/gallery_programs.tsv $(GALLERY_DIR)

test: build
	ctest --test-dir $(BUILD_DIR) --output-on-failure -j $(JOBS)

# Every target, configured as a machine without the optional packages sees
# the build (cmake/CandelaOptions.cmake, CANDELA_HIDE_OPTIONAL_PACKAGES):
# .ci/run builds it so that a warning or a missing #ifdef that only shows
# without a package fails CI here rather than on a user's machine.
MINIMAL_DIR ?= build-without-optional

build-without-optional: deps
	cmake -S . -B $(MINIMAL_DIR) -G Ninja -DCMAKE_BUILD_TYPE=Release \
	  -DCANDELA_HIDE_OPTIONAL_PACKAGES=ON $(CMAKE_FLAGS)
	cmake --build $(MINIMAL_DIR) -j $(JOBS)

$(SANITIZE_DIR)/build.ninja: | deps
	cmake -S . -B $(SANITIZE_DIR) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCANDELA_SANITIZE=ON -DCANDELA_BUILD_BENCH=OFF $(CMAKE_FLAGS)

test-sanitize: deps $(SANITIZE_DIR)/build.ninja
	cmake --build $(SANITIZE_DIR) -j $(JOBS)
	ctest --test-dir $(SANITIZE_DIR) --output-on-failure -j $(JOBS)

bench: build
	@for b in $(BUILD_DIR)/bench/*_bench; do $$b --benchmark_min_time=0.2; done

# Candela against Mesa's OSMesa (llvmpipe): the same GL programs, medians and
# speedups as JSON lines. Options: BENCH_COMPARE_ARGS="--runs 11 --threads 1".
bench-compare: configure
	cmake --build $(BUILD_DIR) -j $(JOBS) --target gl_compare_driver
	$(BUILD_DIR)/bench/gl_compare/gl_compare_driver $(BENCH_COMPARE_ARGS)

install: build
	cmake --install $(BUILD_DIR) --prefix $(PREFIX)

format:
	@scripts/install-deps.sh lint
	@git ls-files '*.cpp' '*.hpp' '*.h' '*.c' | xargs clang-format -i

# clang-tidy over src/ and apps/, every finding an error. Its own compile
# database without precompiled headers: clang cannot read GCC's .gch files.
TIDY_DIR ?= build-tidy

tidy: deps
	@scripts/install-deps.sh lint
	cmake -S . -B $(TIDY_DIR) -G Ninja -DCMAKE_BUILD_TYPE=Release \
	  -DCMAKE_DISABLE_PRECOMPILE_HEADERS=ON $(CMAKE_FLAGS) > /dev/null
	run-clang-tidy -p $(TIDY_DIR) -j $(JOBS) -quiet -extra-arg=-fbracket-depth=1024 \
	  '$(CURDIR)/(src|apps)/.*\.cpp$$'

clean:
	rm -rf $(BUILD_DIR) $(SANITIZE_DIR) $(TIDY_DIR) $(MINIMAL_DIR)
