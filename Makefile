# impctl: the two commands a user needs.
#   make reproduce   installs missing Debian packages, builds (Release) and runs the paper's analysis into out/
#   make test        installs missing Debian packages, builds (Release) and runs every test of that build
#                    (C++, Python, the docs' quoted outputs, the install, the examples, the benchmarks' smoke
#                    runs) and prints how long each stage took: the developer's and newcomer's check
# and the one CI runs:
#   make check       make test, then the AddressSanitizer + UBSan build (Clang) and its tests, then the
#                    threaded code under ThreadSanitizer, every stage timed; .ci/run calls it. It shares
#                    make test's release tree: after make test it does not rebuild it
#   make test-sanitize, make test-tsan   (parts of make check) one sanitizer stage alone
#   make soak        (optional) an hour of each method, guarded, on both arms: memory flat, outputs in limits
#   make bench       (optional) the cost of a control cycle, guarded against bare (Google Benchmark), and
#                    the 1 kHz real-time loop's jitter (examples/rt_loop.cpp)
#   make fuzz        (optional) builds the libFuzzer targets with Clang and runs each FUZZ_SECONDS (default 60);
#                    FUZZ_ONLY="config im" runs only those
#   make package     (optional) build/impctl_<version>_amd64.deb (CPack), for apt-get install ./build/impctl_*.deb
#   make mutants     (optional) each deliberate fault of tests/mutants/mutants.ini must make a test fail;
#                    MUTANTS="db-jt-sign guard-stale" runs only those
JOBS    ?= $(shell nproc 2>/dev/null || echo 2)
RELEASE := build/release
SANITIZE := build/sanitize
TSAN    := build/tsan
OUT     := out
IMPCTL  := $(RELEASE)/apps/impctl/impctl
FUZZ    := build/fuzz
FUZZ_SECONDS ?= 60
FUZZ_TARGETS := impctl_fuzz_config impctl_fuzz_db impctl_fuzz_pb impctl_fuzz_im impctl_fuzz_urdf impctl_fuzz_mjcf impctl_fuzz_cli

.PHONY: package mutants all deps build build-app build-sanitize build-tsan test check test-release test-sanitize test-tsan soak reproduce fuzz fuzz-build fuzz-merge bench clean

STAGES  := build/stages.tsv
STAGE   := tools/stage.sh $(STAGES)
# Ninja (its log times every translation unit: tools/build-times.sh); a tree configured with
# another generator is reconfigured rather than failing on the mismatch
CONFIGURE = tools/configure.sh

all: build

deps:
	@tools/ensure-deps.sh

# the prefix /usr: what cmake --install and make package lay out is Debian's (lib/<multiarch>)
build: deps
	@$(CONFIGURE) $(RELEASE) -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=/usr
	@cmake --build $(RELEASE) -j $(JOBS)

# what make reproduce needs: the app and the Python package, not the tests
build-app: deps
	@$(CONFIGURE) $(RELEASE) -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=/usr
	@cmake --build $(RELEASE) -j $(JOBS) --target impctl _impctl

# Clang's AddressSanitizer and UndefinedBehaviorSanitizer (GCC's take a third longer to compile
# here: docs/performance.md), at -O2 -g1 (AddressSanitizer's documentation asks for -O1 or
# higher; -O2 compiles in the same time here and runs the tests a tenth faster), with line
# tables enough for the sanitizers' stack traces. The test programs' own code is at -O0
# (tests/CMakeLists.txt: half the sanitizer build's test compile, linked behind the libraries).
build-sanitize: deps
	@CC=clang CXX=clang++ $(CONFIGURE) $(SANITIZE) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" -DIMPCTL_SANITIZE=ON
	@cmake --build $(SANITIZE) -j $(JOBS)

# a skipped test fails unless tests/allowed-skips.txt allows it (tools/run-ctest.sh)
test-release: build
	@tools/run-ctest.sh $(RELEASE) release -j $(JOBS)

test-sanitize: build-sanitize
	@ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp:print_suppressions=0 \
	  tools/run-ctest.sh $(SANITIZE) sanitize -j $(JOBS)

# ThreadSanitizer (Clang) on the code that runs on threads: the sweep's pool (in process, both
# plants) and impctl sweep --jobs through the command line, TSan halting on the first report.
# The command-line tests only start processes: the release build's test program runs them
# against the ThreadSanitizer build's impctl (IMPCTL_CLI_UNDER_TEST), not compiled a third time.
# The Python blocks' thread tests run against the ThreadSanitizer build's module, in a python3
# linked with TSan (python/CMakeLists.txt): the interpreter is not instrumented, so the module's
# own accesses are what is checked, and the GIL's pthread calls are seen as synchronisation
# (-s: a report is printed before TSan ends the process, not kept by pytest's capture).
TSAN_TESTS := ^Threads$$
TSAN_CLI_TESTS := Cli.Sweep*:Cli.CtrlC*
TSAN_PYTHON_TESTS := two_threads or busy_object or release_the_gil
build-tsan: deps
	@CC=clang CXX=clang++ $(CONFIGURE) $(TSAN) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DIMPCTL_TSAN=ON -DIMPCTL_BUILD_PYTHON=ON
	@cmake --build $(TSAN) -j $(JOBS) --target impctl impctl_thread_tests _impctl impctl_tsan_python

test-tsan: build-tsan build
	@TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
	  ctest --test-dir $(TSAN) -j $(JOBS) --output-on-failure --no-tests=error -R '$(TSAN_TESTS)'
	@TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 IMPCTL_CLI_UNDER_TEST=$(CURDIR)/$(TSAN)/apps/impctl/impctl \
	  $(RELEASE)/tests/impctl_cli_tests --gtest_filter='$(TSAN_CLI_TESTS)'
	@TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
	  PYTHONPATH=$(CURDIR)/$(TSAN)/python IMPCTL_CLI=$(CURDIR)/$(TSAN)/apps/impctl/impctl IMPCTL_SOURCE_DIR=$(CURDIR) \
	  PYTHONDONTWRITEBYTECODE=1 $(TSAN)/python/impctl_tsan_python -m pytest -s -q -p no:cacheprovider \
	  python/tests/test_blocks.py -k '$(TSAN_PYTHON_TESTS)'

# every stage timed; the table is printed at the end, whether the stages passed or not.
# make test: the release tree and its tests; make check: the same stages, then the sanitizers'
RELEASE_STAGES = $(STAGE) dependencies tools/ensure-deps.sh && \
	$(STAGE) "release build" $(MAKE) --no-print-directory build && \
	$(STAGE) "release tests" $(MAKE) --no-print-directory test-release
SANITIZER_STAGES = $(STAGE) "sanitizer build" $(MAKE) --no-print-directory build-sanitize && \
	$(STAGE) "sanitizer tests" $(MAKE) --no-print-directory test-sanitize && \
	$(STAGE) "thread sanitizer" $(MAKE) --no-print-directory test-tsan

test:
	@rm -f $(STAGES)
	@status=0; $(RELEASE_STAGES) || status=$$?; \
	tools/stage.sh --report $(STAGES) "make test"; exit $$status

check:
	@rm -f $(STAGES)
	@status=0; $(RELEASE_STAGES) && $(SANITIZER_STAGES) || status=$$?; \
	tools/stage.sh --report $(STAGES) "make check"; exit $$status

# libFuzzer is Clang's: Debian's clang and libclang-rt-14-dev (installed for the sanitizer build)
fuzz-build: deps
	@CC=clang CXX=clang++ $(CONFIGURE) $(FUZZ) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DIMPCTL_SANITIZE=ON \
	  -DIMPCTL_FUZZ=ON -DIMPCTL_BUILD_PYTHON=OFF
	@cmake --build $(FUZZ) -j $(JOBS) --target $(FUZZ_TARGETS)

fuzz: fuzz-build
	@tools/fuzz.sh $(FUZZ) $(FUZZ_SECONDS) $(FUZZ_ONLY)

# minimise what make fuzz found into the committed corpus (tests/fuzz/corpus), which make test replays
fuzz-merge: fuzz-build
	@for t in config db pb im urdf mjcf cli; do \
	  mkdir -p $(FUZZ)/corpus/$$t && \
	  $(FUZZ)/tests/fuzz/impctl_fuzz_$$t -merge=1 tests/fuzz/corpus/$$t $(FUZZ)/corpus/$$t 2>&1 | tail -1; \
	done

# the soak: one simulated hour per method, guarded, on the planar arm and the Panda; every output
# checked and the memory flat (tests/soak/soak.cpp; about 90 minutes; SOAK_SECONDS=600 for 15)
soak: build
	@$(RELEASE)/tests/impctl_soak --seconds $(or $(SOAK_SECONDS),3600)

# the cost of a control cycle, as ratios against baselines of the same run (tools/bench.sh)
bench: build
	@tools/bench.sh $(RELEASE)/bench/impctl_bench
	@echo "impctl: the real-time loop (examples/rt_loop.cpp), 10 s at 1 kHz"
	@$(RELEASE)/examples/rt_loop 10

# the mutation check (tools/mutants.py): a scratch copy in build/mutants, one rebuild per mutant
mutants:
	@tools/ensure-deps.sh --mutants
	@tools/mutants.py --jobs $(JOBS) $(if $(MUTANTS),--only $(shell echo $(MUTANTS) | tr ' ' ','))

# the .deb: build/impctl_<version>_amd64.deb (cmake/package.cmake; docs/install.md)
package: build
	@cd $(RELEASE) && cpack -G DEB

reproduce: build-app
	@tools/reproduce.sh $(IMPCTL) $(OUT)

clean:
	rm -rf build $(OUT)
