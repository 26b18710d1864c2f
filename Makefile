# The user's verbs. Each installs missing Debian packages first (tools/deps.sh).
#   make test     build, run unit tests + the quick verification subset, and the sanitizer build
#   make verify   build, run the verification suite, write reports/verify/{index.html,report.md};
#                 exits 0 when every check behaves as documented (verification/known_misses.toml)
#   make bench    build, run the benchmarks (Google Benchmark), write reports/bench/
#   make cases    run Ren et al.'s (2023) five examples under both damage rules, write reports/cases/
#   make strength the peak strength with one open flaw against the intact specimen, both damage
#                 rules (cases/strength/), write reports/strength/
#   make validate the rock-mechanics tests against laboratory data, both damage rules (UCS,
#                 modulus, Brazilian disc, flawed specimens), write reports/validate/
#   make compare  every stored specimen's elastic field by FEM (DOLFINx, Gmsh), refined three
#                 times, against SPH for the examples; examples 1, 4 and the angle series
#                 cracked by SPH, peridynamics (LAMMPS PERI) and phase field; reports/compare/
#   make sweep    Ren et al.'s (2023) sensitivity sweeps (angle, width, length) with an ensemble
#                 of strength fields: the Snakemake workflow workflow/Snakefile, --cores from nproc
# The reports are the Python package reports/, run from the repository root as
# `$(PY) -m reports.<name>`.
PY        := /usr/bin/python3
JOBS      ?= $(shell nproc)
BUILD     ?= build
ASAN      ?= build-asan
CMAKE_GEN := $(shell command -v ninja >/dev/null 2>&1 && echo -G Ninja)
WERROR    ?= $(if $(CI),ON,OFF)

.PHONY: deps build build-asan test test-all verify bench cases strength validate compare sweep format clean

deps:
	@bash tools/deps.sh

build: deps
	@cmake -S . -B $(BUILD) $(CMAKE_GEN) -DCMAKE_BUILD_TYPE=Release -DSPHROCK_WERROR=$(WERROR) >/dev/null
	@cmake --build $(BUILD) -j $(JOBS)

build-asan: deps
	@cmake -S . -B $(ASAN) $(CMAKE_GEN) -DCMAKE_BUILD_TYPE=Debug -DSPHROCK_SANITIZE=ON -DSPHROCK_WERROR=$(WERROR) >/dev/null
	@cmake --build $(ASAN) -j $(JOBS) --target sphrock_unit

test: build build-asan
	@bash tools/deps.sh workflow compare   # snakemake, DOLFINx, Gmsh, LAMMPS: their tests skip without them
	@echo "== sanitizer build (ASan + UBSan): unit tests"
	@cd $(ASAN) && ctest -L unit -j $(JOBS) --output-on-failure
	@echo "== release build: unit tests and the quick verification subset"
	@cd $(BUILD) && ctest -LE slow -j $(JOBS) --output-on-failure

test-all: build
	@cd $(BUILD) && ctest -j $(JOBS) --output-on-failure

verify: build
	@bash tools/deps.sh compare   # DOLFINx and Gmsh for verify_real_geometry
	@$(PY) -m reports.verify --build $(BUILD)

bench: build
	@$(PY) -m reports.bench --build $(BUILD)

cases: build
	@$(PY) -m reports.cases --build $(BUILD)

strength: build
	@$(PY) -m reports.strength --build $(BUILD)

validate: build
	@$(PY) -m reports.validate --build $(BUILD)

compare: build
	@bash tools/deps.sh compare
	@$(PY) -m reports.compare --build $(BUILD)

sweep: build
	@bash tools/deps.sh workflow
	@command -v snakemake >/dev/null || { echo "make sweep needs snakemake: as root run bash tools/deps.sh workflow" >&2; exit 1; }
	@snakemake -s workflow/Snakefile --cores $(JOBS) --rerun-incomplete --config build=$(BUILD)

format:
	@clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf $(BUILD) $(ASAN)
