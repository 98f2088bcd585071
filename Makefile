# Two commands on a fresh Debian 12 machine: `make run` and `make test`.
BUILD   ?= build
JOBS    ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: all deps configure build run test bench reproduce clean format

all: build

deps:
	@bash scripts/install-deps.sh

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS)

configure: $(BUILD)/CMakeCache.txt

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# Installs what is missing, builds Release and runs the main job: all four
# planners on the embedded paper-default scenario.
run: deps
	$(MAKE) build
	./$(BUILD)/stwo compare

test: deps
	$(MAKE) build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: deps
	$(MAKE) build
	./$(BUILD)/bench/stwo_bench --benchmark_counters_tabular=true

# The paper's whole evaluation: Table II, Figures 2-4 and REPORT.md in out/reproduce.
reproduce: deps
	$(MAKE) build
	./$(BUILD)/stwo reproduce --out out/reproduce

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf $(BUILD)

# Live test of the Slurm job-array scripts on a one-node cluster it starts and
# stops itself (tests/cluster/slurm_sweep.sh; root, about 20 s).
.PHONY: test-cluster
test-cluster:
	@bash scripts/install-deps.sh slurm-wlm munge
	$(MAKE) build
	bash tests/cluster/slurm_sweep.sh $(BUILD)/stwo

# The Python module: build/python/stwo (PYTHONPATH=build/python /usr/bin/python3 -c "import stwo").
.PHONY: python
python: deps
	$(MAKE) configure
	cmake --build $(BUILD) -j $(JOBS) --target stwo_python
