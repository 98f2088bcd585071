# Two commands on a fresh Debian 12 machine: `make run` (the main job) and `make test` (the suite).
BUILD   ?= build
# ccache (when installed) shares objects between checkouts: paths below the
# checkout are hashed relative to it.
export CCACHE_BASEDIR ?= $(CURDIR)
# Left out of `make sanitize` (each still runs in `make test`):
# - the Python module (an ASan library cannot load into a plain python3);
# - the service's crash loop: it SIGKILLs the server (nothing for a sanitizer
#   to report) and restarts it 50 times;
# - the end-to-end CLI runs that take over 20 s sanitized (together 1 070 of
#   the 1 480 s of test time the sanitized suite took): the full reproduce run and its quick
#   form, NC's progress line, the Ctrl-C and kill-and-resume sweeps, the paper's
#   claims at N = 200, the handover/own-traffic plan, the figure
#   and report scripts, the browser and ns-3 checks. Their C++ paths (sweeps,
#   resume, NC, handover, own traffic, reports) are the unit tests' paths,
#   which do run sanitized.
SANITIZE_SLOW := Hardening.ReproduceRunsTheReportBuilderWithoutAShellAndSaysWhyItFailed \
  FirstHour.ReproduceQuickRunsOneSeedWithoutTheBeyondSweeps FirstHour.NcShowsProgressOnATerminal \
  Hardening.CtrlCDuringASweepSaysHowToResumeAndKeepsFinishedJobs CliSweep.KilledSweepResumesToTheSameFiles \
  Report.Browser Cli.DefaultScenarioShowsThePapersClaimsAtN200 Beyond.HandoverCostAndOwnTrafficPlanAndPassCheck \
  Ns3.TraceMatchesPaths CliSweep.FigureScriptDrawsEveryPanelFromASmallSweep \
  Beyond.ReportAddsTheBeyondTable
SANITIZE_SKIP ?= ^($(subst $(eval) ,|,$(strip $(SANITIZE_SLOW)))|ServiceCrash.*)$$
# NATIVE=ON: `make run` tunes the build for this CPU (-march=native; same results).
# Off by default, so that `make run` and `make test` share one build.
NATIVE  ?= OFF
JOBS    ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release
# The test suite is configured where GoogleTest is installed (CMake requires it
# for the tests); `make run` needs only the run packages, `make test` installs it.
STWO_TESTS ?= $(if $(wildcard /usr/lib/*/cmake/GTest/GTestConfig.cmake /usr/lib/cmake/GTest/GTestConfig.cmake \
                   /usr/local/lib/cmake/GTest/GTestConfig.cmake),ON,OFF)

.PHONY: all deps deps-test configure build run test bench reproduce clean format sanitize tsan fuzz package tidy

all: build

# Package groups of scripts/install-deps.sh: each target installs what it needs.
deps:
	@bash scripts/install-deps.sh run
deps-test:
	@bash scripts/install-deps.sh test

# Configures once; reconfigures only to switch the tests on once GoogleTest is there.
configure:
	@if [ ! -f $(BUILD)/CMakeCache.txt ]; then \
	  cmake -S . -B $(BUILD) $(CMAKE_FLAGS) -DSTWO_BUILD_TESTS=$(STWO_TESTS); \
	elif [ $(STWO_TESTS) = ON ] && grep -q '^STWO_BUILD_TESTS:BOOL=OFF$$' $(BUILD)/CMakeCache.txt; then \
	  cmake -S . -B $(BUILD) -DSTWO_BUILD_TESTS=ON; fi

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# Installs the missing run packages, builds the two binaries (Release) and runs
# the main job: all four planners on the embedded paper-default scenario. Only
# here is the build tuned for this CPU (-march=native, faster; the same bytes
# out, CMakeLists.txt); every other target builds for any x86-64.
run: deps
	$(MAKE) configure
	@grep -q '^STWO_NATIVE:BOOL=$(NATIVE)$$' $(BUILD)/CMakeCache.txt || cmake -S . -B $(BUILD) -DSTWO_NATIVE=$(NATIVE)
	cmake --build $(BUILD) -j $(JOBS) --target stwo stwo-geo
	./$(BUILD)/stwo compare

# Targets that install packages configure again, so that CMake finds what they installed.
# The suite (and CI) runs the portable build, also after a `make run`.
test: deps-test
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS) -DSTWO_BUILD_TESTS=ON -DSTWO_NATIVE=OFF
	cmake --build $(BUILD) -j $(JOBS)
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench:
	@bash scripts/install-deps.sh bench
	$(MAKE) configure
	cmake -S . -B $(BUILD)
	cmake --build $(BUILD) -j $(JOBS) --target stwo_bench
	./$(BUILD)/bench/stwo_bench --benchmark_counters_tabular=true

# The paper's whole evaluation: Table II, Figures 2-4 and REPORT.md in out/reproduce.
reproduce:
	@bash scripts/install-deps.sh reproduce
	$(MAKE) configure
	cmake --build $(BUILD) -j $(JOBS) --target stwo stwo-geo
	./$(BUILD)/stwo reproduce --out out/reproduce

# The whole test suite under ASan + UBSan (incl. float-cast-overflow), in its
# own build dir; -O1 keeps it fast enough for CI.
SANITIZE_BUILD ?= build-sanitize
sanitize: deps-test
	cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
	  -DSTWO_SANITIZE=ON -DSTWO_NATIVE=OFF -DSTWO_BUILD_BENCH=OFF -DSTWO_BUILD_PYTHON=OFF
	cmake --build $(SANITIZE_BUILD) -j $(JOBS)
	cd $(SANITIZE_BUILD) && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS) -E '$(SANITIZE_SKIP)'

# ThreadSanitizer over every test that runs two threads (model, search, sweep
# binaries: the kept worker, split DP layers and table rows, World lists, NC, sweeps).
TSAN_BUILD ?= build-tsan
TSAN_TESTS := ^(Coarse|RegionDp|Negotiated|Threads|SparseRadio|Heuristic)\.|^Sweep\.ResultsDoNotDependOnTheThreadCount$$
tsan: deps-test
	cmake -S . -B $(TSAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
	  -DSTWO_TSAN=ON -DSTWO_NATIVE=OFF -DSTWO_BUILD_BENCH=OFF -DSTWO_BUILD_PYTHON=OFF
	cmake --build $(TSAN_BUILD) -j $(JOBS) --target stwo_model_tests stwo_search_tests stwo_sweep_tests
	cd $(TSAN_BUILD) && TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
	  ctest --output-on-failure -j $(JOBS) -R '$(TSAN_TESTS)'

# libFuzzer harnesses (fuzz/) built with clang-14 + ASan + UBSan in build-fuzz,
# each run for FUZZ_SECONDS from its seed corpus (fuzz/corpus/<harness>/).
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
fuzz:
	@bash scripts/install-deps.sh fuzz
	cmake -S . -B $(FUZZ_BUILD) -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DSTWO_FUZZ=ON -DSTWO_SANITIZE=ON -DSTWO_NATIVE=OFF -DSTWO_BUILD_TESTS=OFF -DSTWO_BUILD_BENCH=OFF
	cmake --build $(FUZZ_BUILD) -j $(JOBS) --target stwo_fuzzers
	bash scripts/run-fuzzers.sh $(FUZZ_BUILD) $(FUZZ_SECONDS)

# A Debian package of the binaries and the library (docs/INSTALL.md):
# $(BUILD)/stwo_<version>_amd64.deb, built portable (-DSTWO_NATIVE=OFF).
package:
	@bash scripts/install-deps.sh package
	$(MAKE) configure
	cmake -S . -B $(BUILD) -DSTWO_NATIVE=OFF
	cmake --build $(BUILD) -j $(JOBS) --target package

# The house style is .clang-format; the suite's Format.TreeFollowsClangFormat
# fails when a tracked C++ file differs from it.
format:
	clang-format-14 -i $$(git ls-files '*.cpp' '*.hpp')

# clang-tidy-14 (.clang-tidy: bugprone, performance) over the sources of src/, from the
# build's compile_commands.json; TIDY_FILES narrows it (a regex of paths).
TIDY_FILES ?= src/
tidy: configure
	@bash scripts/install-deps.sh tidy
	run-clang-tidy-14 -quiet -p $(BUILD) '$(TIDY_FILES)'

clean:
	rm -rf $(BUILD)

# Live test of the Slurm job-array scripts on a one-node cluster it starts and
# stops itself (tests/cluster/slurm_sweep.sh; root, about 20 s).
.PHONY: test-cluster
test-cluster:
	@bash scripts/install-deps.sh cluster
	$(MAKE) configure
	cmake --build $(BUILD) -j $(JOBS) --target stwo stwo-geo
	bash tests/cluster/slurm_sweep.sh $(BUILD)/stwo

# The Python module: build/python/stwo (PYTHONPATH=build/python /usr/bin/python3 -c "import stwo").
.PHONY: python
python:
	@bash scripts/install-deps.sh python
	$(MAKE) configure
	cmake -S . -B $(BUILD)
	cmake --build $(BUILD) -j $(JOBS) --target stwo_python
