# Two commands on a fresh machine, as root:  make run   and   make test
# Every target first installs what is missing (Debian packages only), then builds.
JOBS ?= $(shell nproc)
BUILD := build/release
SHEARBOX := $(BUILD)/shearbox

.PHONY: all setup build run test test-sanitize bench clean

all: build

setup:
	@bash scripts/setup.sh

build: setup
	@cmake --preset release >/dev/null
	@cmake --build --preset release -j $(JOBS)

# The paper's experiment (configs/paper.toml) into results/paper/, then its report.
run: build
	@bash scripts/run-paper.sh $(SHEARBOX)

test: build
	@ctest --preset release -j $(JOBS)

# The fast tests (label sanitize: all but the slow settling and shear-box runs) under
# AddressSanitizer and UndefinedBehaviorSanitizer, and the scene parser under libFuzzer (label
# fuzz, 20000 inputs). .ci/run runs it after make test.
test-sanitize: setup
	@cmake --preset sanitize >/dev/null
	@cmake --build --preset sanitize -j $(JOBS)
	@ctest --preset sanitize -j $(JOBS) -L 'sanitize|fuzz'

# LAMMPS, for bench/lammps_compare.sh, installed with the rest by the set-up.
bench: export SHEARBOX_WITH_LAMMPS = 1
bench: build
	@bash bench/run-all.sh $(BUILD)

clean:
	rm -rf build
