# slamsph: `make demo` and `make test` work on a fresh Debian 12 machine as root.
BUILD_DIR := build
JOBS ?= $(shell nproc)
PYTHON := /usr/bin/python3

# Debian 12 packages: to build and test, and (demo) to plot.
BUILD_PACKAGES := cmake make g++ libtomlplusplus-dev libcli11-dev nlohmann-json3-dev libfmt-dev \
                  libgtest-dev libbenchmark-dev libpng-dev python3-matplotlib
DEMO_PACKAGES := python3-matplotlib
# The case-loader fuzz target: clang with libFuzzer, and clang's OpenMP runtime.
FUZZ_PACKAGES := clang libclang-rt-14-dev libomp-dev

DEMO_RUN := runs/demo

.PHONY: all deps demo-deps fuzz-deps build test test-sanitize test-fuzz validate validate-quick demo bench clean

all: build

define install_missing
	@missing=""; for p in $(1); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "installing Debian packages:$$missing"; \
	  if [ "$$(id -u)" -ne 0 ]; then echo "error: run as root (or install:$$missing)"; exit 1; fi; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $$missing; \
	fi
endef

deps:
	$(call install_missing,$(BUILD_PACKAGES))

demo-deps:
	$(call install_missing,$(DEMO_PACKAGES))

fuzz-deps:
	$(call install_missing,$(FUZZ_PACKAGES))

build: deps
	cmake --preset release
	cmake --build --preset release -j $(JOBS)

test: build
	ctest --preset release

# The same suite built with AddressSanitizer and UndefinedBehaviorSanitizer (CI runs it too).
test-sanitize: deps
	cmake --preset sanitize
	cmake --build --preset sanitize -j $(JOBS)
	ctest --preset sanitize

# The case loader fuzzed with libFuzzer (+ ASan/UBSan) for a bounded time (60 s).
test-fuzz: deps fuzz-deps
	cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DSLAMSPH_FUZZ=ON -DSLAMSPH_BUILD_BENCH=OFF
	cmake --build build-fuzz -j $(JOBS) --target slamsph slamsph_case_fuzz
	ctest --test-dir build-fuzz -L fuzz --output-on-failure

# The validation suite (docs/validation.md): quick = coarse set for CI, full = the committed page.
validate-quick: build demo-deps
	$(PYTHON) scripts/validate.py --quick --jobs 2

validate: build demo-deps
	$(PYTHON) scripts/validate.py

# The default air-cushion case (P45 with air) at a coarse resolution, then its plots.
demo: build demo-deps
	./$(BUILD_DIR)/slamsph run cases/plate_drop.toml --set resolution.dp=0.01 --out $(DEMO_RUN) --force
	$(PYTHON) scripts/plot_run.py $(DEMO_RUN)
	@echo "demo results: $(DEMO_RUN)/ (timeseries.csv, summary.json, plots/*.png, particles.pvd for ParaView)"

bench: build
	./$(BUILD_DIR)/bench/bench_plate_drop
	./$(BUILD_DIR)/bench/bench_dambreak
	./$(BUILD_DIR)/bench/bench_pair_groups
	./$(BUILD_DIR)/bench/bench_compact_list

clean:
	rm -rf $(BUILD_DIR) build-sanitize build-fuzz
