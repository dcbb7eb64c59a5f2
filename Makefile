# SoftAfford: `make demo` runs the default simulated experiment, `make test` every test.
# Both install missing Debian packages first (scripts/install-deps).
JOBS ?= 2
BUILD_DIR ?= build
DEMO_CONFIG ?= configs/paper/pretension_mpc.yaml
CMAKE_FLAGS ?=

.PHONY: all deps configure build test test-asan fuzz demo bench format clean

all: build

deps:
	./scripts/install-deps

configure: deps
	cmake --preset default $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD_DIR) -j$(JOBS)

# FUZZ_RUNS inputs per fuzz target from the fixed seed FUZZ_SEED (scripts/fuzz: a clang +
# libFuzzer build of tests/fuzz and of the QTM and RTDE packet parsers, about 1.5 min to build;
# it replays each committed corpus, then searches from it: the same commit, the same figures
# and verdict); FUZZ_RUNS=0 skips it. `make fuzz` is the longer random search instead.
FUZZ_RUNS ?= 40000
FUZZ_SEED ?= 1
# HW_ASAN=1: the hardware plugins' parser and driver tests (qualisys, ur) also run under
# AddressSanitizer + UBSan in a small instrumented build of just them
# (scripts/test-hardware-asan, build-asan-hw/); HW_ASAN=0 skips it.
HW_ASAN ?= 1
# ctest counts a skipped test as passed in its percentage; scripts/report-skipped-tests names
# them afterwards (SOFTAFFORD_FAIL_ON_SKIP=1: a skip fails `make test`).
test: build
	ctest --test-dir $(BUILD_DIR) --output-on-failure -j$(JOBS) --timeout 600 \
	  --output-junit $(abspath $(BUILD_DIR))/Testing/ctest-junit.xml; status=$$?; \
	  ./scripts/report-skipped-tests $(BUILD_DIR)/Testing/ctest-junit.xml || status=1; \
	  exit $$status
	@if [ "$(HW_ASAN)" != 0 ]; then ./scripts/test-hardware-asan; fi
	@if [ "$(FUZZ_RUNS)" != 0 ]; then FUZZ_RUNS=$(FUZZ_RUNS) FUZZ_SEED=$(FUZZ_SEED) ./scripts/fuzz; fi

# A random search of FUZZ_SECONDS per target (time-based seeds, corpus kept in build-fuzz/corpus
# between runs): not part of `make test`, whose verdict must not depend on chance.
FUZZ_SECONDS ?= 300
fuzz: deps
	./scripts/fuzz --random $(FUZZ_SECONDS)

# The same tests under AddressSanitizer + UndefinedBehaviorSanitizer (preset `asan`). Not
# part of `make test` (a second full build does not fit CI's budget on 2 cores); `make test`
# runs the hardware plugins' tests so (HW_ASAN above).
test-asan: deps
	./scripts/test-sanitizers

demo: build
	$(BUILD_DIR)/bin/softafford run $(DEMO_CONFIG) --out runs/demo; \
	status=$$?; cat runs/demo/summary.json; exit $$status

bench: build
	./scripts/run-benchmarks

format:
	find sdk core plugins tests examples bench -name '*.[ch]pp' | xargs clang-format -i

clean:
	rm -rf build build-asan build-asan-hw build-debug build-fuzz runs
