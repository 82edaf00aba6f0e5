# A thin wrapper: every target installs what is missing, configures, builds and runs.
# The build itself is CMake (CMakeLists.txt); tests are CTest (tests/).
JOBS    ?= 2
BUILD   ?= build
ASAN    ?= build-asan
PYTHON  ?= /usr/bin/python3
CTEST   := env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 ctest
SOURCES := $(shell git ls-files '*.cpp' '*.hpp' 2>/dev/null)

.PHONY: all deps configure build test test-asan validate bench demo format check-format clean

all: build

deps:
	@bash scripts/install-deps.sh

$(BUILD)/build.ninja: | deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release

configure: deps $(BUILD)/build.ninja

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# The default suite: everything but the long validations, then the unit tests under ASan + UBSan.
test: build
	cd $(BUILD) && $(CTEST) -j $(JOBS) --output-on-failure -LE 'validation|slow'
	$(MAKE) test-asan

$(ASAN)/build.ninja: | deps
	cmake -S . -B $(ASAN) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHAPEFLOW_SANITIZE=ON \
	      -DSHAPEFLOW_UNIT_TESTS_ONLY=ON

test-asan: deps $(ASAN)/build.ninja
	cmake --build $(ASAN) -j $(JOBS)
	cd $(ASAN) && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp:print_suppressions=0:fast_unwind_on_malloc=0 \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  $(CTEST) -j $(JOBS) --output-on-failure -L unit

validate: build
	cd $(BUILD) && $(CTEST) -j $(JOBS) --output-on-failure -L 'validation|slow'

bench: build
	@dpkg-query -W -f='$${Status}' liggghts 2>/dev/null | grep -q "install ok installed" || \
	  (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq liggghts >/dev/null)
	$(BUILD)/bin/bench_shapes --benchmark_counters_tabular=true
	$(BUILD)/bin/bench_correlations --benchmark_counters_tabular=true
	bash bench/dem_vs_liggghts.sh $(BUILD)
	bash bench/dem_scaling.sh $(BUILD)
	$(PYTHON) bench/dem_scaling_model.py $(BUILD)
	$(BUILD)/bin/bench_flow channel 20
	OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun -n 2 $(BUILD)/bin/bench_flow channel 20
	OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun -n 2 $(BUILD)/bin/bench_flow sphere 20

demo: build
	bash studies/shapes/run.sh $(BUILD) $(PYTHON)
	$(BUILD)/bin/shapeflow dem studies/dem/bed_spheres.toml -o $(BUILD)/studies/dem/bed
	$(PYTHON) studies/dem/plot_energies.py $(BUILD)/studies/dem/bed
	bash studies/dem/run_hopper.sh $(BUILD) $(PYTHON) short
	OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun -n 2 $(BUILD)/bin/shapeflow ibm \
	  studies/ibm/spheroid_re50.toml -o $(BUILD)/studies/ibm/spheroid_re50
	$(PYTHON) studies/ibm/plot_wake.py $(BUILD)/studies/ibm/spheroid_re50 \
	  $(BUILD)/studies/ibm/spheroid_re50/wake.png
	bash studies/correlations/run_demo.sh $(BUILD) $(PYTHON)
	bash studies/channel/run_demo.sh $(BUILD) $(PYTHON)
	bash studies/fluidized-bed/run_bed.sh $(BUILD) $(PYTHON) demo

format: deps
	clang-format -i $(SOURCES)

check-format: deps
	clang-format --dry-run --Werror $(SOURCES)

clean:
	rm -rf $(BUILD) $(ASAN)
