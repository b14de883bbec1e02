# SPDX-License-Identifier: Apache-2.0
# slewlife — the two commands of README.md, and a few more.
#   make run    set up (Debian packages when run as root), build the program only, run the default case
#   make test   set up, build, run every test (ctest), then the same under ASan + UBSan
#   make bench  build and run every benchmark (figures as "NAME: VALUE UNIT" lines)
#   make install  install into $(DESTDIR)$(PREFIX) (default PREFIX=/usr/local)
#   make fuzz   libFuzzer targets: the XML loader, the CSV reader, the whole run, the state reader, the HDF5 reader; a bounded run,
#               seeded (the same inputs every time; FUZZ_SEED=0 FUZZ_SECONDS=600 explores)
#   make mutate the mutation check (tests/mutate.sh, tests/mutations.txt): on demand, not in make test;
#               every mutation must make the fast tests fail (at load 19 on 2 cores: the baseline
#               17 min for the unit label alone, then 5-12 s a mutation its likely killer kills, 1.5-2 min others)
BUILD    ?= build
SANITIZE ?= build-sanitize
FUZZ     ?= build-fuzz
CASE     ?= cases/excavator-working-cycle.xml
JOBS     ?= 2
PREFIX   ?= /usr/local
FUZZ_SECONDS ?= 60
FUZZ_SEED ?= 1
PACKAGES = cmake make gcc pkg-config libxml2-dev libcairo2-dev libpango1.0-dev parallel libhdf5-dev \
           fonts-dejavu-core poppler-utils clang libclang-rt-14-dev valgrind python3 python3-jsonschema man-db g++ libsimbody-dev calculix-ccx gmsh

.PHONY: setup configure build run install test test-fast sanitize bench fuzz mutate clean

setup:
	@missing=""; for p in $(PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ]; then \
	    echo "installing:$$missing"; apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends $$missing; \
	  else echo "missing Debian packages:$$missing (run make as root or install them)"; exit 1; fi; \
	fi

configure: setup
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# the program alone, its build output kept in a log unless the build fails
run: configure
	@cmake --build $(BUILD) -j $(JOBS) --target slewlife >$(BUILD)/build-run.log 2>&1 || { cat $(BUILD)/build-run.log; exit 1; }
	$(BUILD)/slewlife run $(CASE)

# DESTDIR is honoured by cmake --install from the environment
install: build
	DESTDIR=$(DESTDIR) cmake --install $(BUILD) --prefix $(PREFIX)

test-fast: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) -LE fuzz

sanitize: setup
	cmake -S . -B $(SANITIZE) -DCMAKE_BUILD_TYPE=Debug -DSLEWLIFE_SANITIZE=ON >/dev/null
	cmake --build $(SANITIZE) -j $(JOBS)
	cd $(SANITIZE) && ctest --output-on-failure -j $(JOBS) -LE fuzz

test: test-fast sanitize

bench: build
	@for b in $(BUILD)/bench_*; do $$b || exit 1; done

fuzz: setup
	CC=clang cmake -S . -B $(FUZZ) -DCMAKE_BUILD_TYPE=Debug -DSLEWLIFE_FUZZ=ON -DSLEWLIFE_FUZZ_SECONDS=$(FUZZ_SECONDS) -DSLEWLIFE_FUZZ_SEED=$(FUZZ_SEED) >/dev/null
	cmake --build $(FUZZ) -j $(JOBS) --target fuzz_dutycycle fuzz_series fuzz_run fuzz_state fuzz_hdf5 measured_h5gen
	cd $(FUZZ) && ctest -L fuzz --output-on-failure

mutate: setup
	JOBS=$(JOBS) sh tests/mutate.sh

clean:
	rm -rf $(BUILD) $(SANITIZE) $(FUZZ)
