# impctl: the two commands a user needs.
#   make reproduce   installs missing Debian packages, builds (Release) and runs the paper's analysis into out/
#   make test        installs missing Debian packages, builds (Release and ASan+UBSan) and runs every test
JOBS    ?= $(shell nproc 2>/dev/null || echo 2)
RELEASE := build/release
SANITIZE := build/sanitize
OUT     := out
IMPCTL  := $(RELEASE)/apps/impctl/impctl

.PHONY: all deps build build-app build-sanitize test test-release test-sanitize reproduce clean

all: build

deps:
	@tools/ensure-deps.sh

build: deps
	@cmake -S . -B $(RELEASE) -DCMAKE_BUILD_TYPE=Release >/dev/null
	@cmake --build $(RELEASE) -j $(JOBS)

# what make reproduce needs: the app and the Python package, not the tests
build-app: deps
	@cmake -S . -B $(RELEASE) -DCMAKE_BUILD_TYPE=Release >/dev/null
	@cmake --build $(RELEASE) -j $(JOBS) --target impctl _impctl

build-sanitize: deps
	@cmake -S . -B $(SANITIZE) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DIMPCTL_SANITIZE=ON >/dev/null
	@cmake --build $(SANITIZE) -j $(JOBS)

test-release: build
	@ctest --test-dir $(RELEASE) --output-on-failure -j $(JOBS)

test-sanitize: build-sanitize
	@ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --test-dir $(SANITIZE) --output-on-failure -j $(JOBS)

test: test-release test-sanitize

reproduce: build-app
	@tools/reproduce.sh $(IMPCTL) $(OUT)

clean:
	rm -rf build $(OUT)
