cmake_minimum_required(VERSION 3.25)
# the one version number: impctl --version, impctl.__version__, the CMake package, the .deb
project(impctl VERSION 0.2.0 DESCRIPTION "Impedance control of robot manipulators" LANGUAGES CXX)
include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the static libraries also go into the Python module
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(IMPCTL_BUILD_TESTS "Build the tests" ON)
option(IMPCTL_BUILD_BENCH "Build the benchmarks (bench/, Google Benchmark)" ON)
option(IMPCTL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(IMPCTL_TSAN "Build with ThreadSanitizer (make test-tsan: the threaded code and its tests)" OFF)
if(IMPCTL_TSAN AND IMPCTL_SANITIZE)
  message(FATAL_ERROR "IMPCTL_TSAN and IMPCTL_SANITIZE: ThreadSanitizer cannot be combined with AddressSanitizer")
endif()
option(IMPCTL_FUZZ "Build the libFuzzer targets of tests/fuzz (Clang; make fuzz)" OFF)
if(IMPCTL_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "IMPCTL_FUZZ needs Clang (CXX=clang++): libFuzzer is part of Clang")
endif()
# The Python package is a shared module loaded by the system Python; under the sanitizers it
# would need the ASan runtime preloaded into python3, so the sanitizer build leaves it out. The
# ThreadSanitizer build of make test-tsan turns it on, with a python3 of its own (python/).
if(IMPCTL_SANITIZE OR IMPCTL_TSAN)
  set(_python_default OFF)
else()
  set(_python_default ON)
endif()
option(IMPCTL_BUILD_PYTHON "Build the Python package (pybind11)" ${_python_default})

# Unity build: eight sources per translation unit. The build's time is in the front end (a test
# file spends 9 of its 15 s at -O3 parsing and instantiating Eigen and GoogleTest), which a
# batch pays once (docs/performance.md: the build's time, measured).
option(IMPCTL_UNITY_BUILD "Compile the sources in batches (CMake's unity build)" ON)
if(IMPCTL_UNITY_BUILD AND NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()
# ccache, where installed, for rebuilds on a developer's machine (a fresh clone gains nothing)
find_program(IMPCTL_CCACHE ccache)
if(IMPCTL_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${IMPCTL_CCACHE})
endif()

# Warnings for project code only (imported targets such as Eigen are system includes).
add_library(impctl_warnings INTERFACE)
target_compile_options(impctl_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror
  # GCC 12 reports std::string concatenation at -O2/-O3 as overlapping memcpy (GCC bug 105329,
  # a false positive fixed in GCC 13); and it reports copies of Eigen's fixed-capacity dynamic
  # vectors (JointVector, TaskVector) as memcpy beyond the maximum object size, the size being
  # a run-time rows() it cannot bound (-Wstringop-overflow, GCC bug 106199). Those two
  # diagnostics are turned off, only for GCC 12.
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict -Wno-stringop-overflow>)

if(IMPCTL_SANITIZE)
  # float-cast-overflow is not in GCC's "undefined" group: added, since the guards meet huge values
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

if(IMPCTL_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

if(IMPCTL_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage for libFuzzer in every library
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# The git commit the build came from, recorded in every output.
execute_process(COMMAND git rev-parse --short=12 HEAD
                WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                OUTPUT_VARIABLE IMPCTL_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE _git_rc)
if(NOT _git_rc EQUAL 0 OR IMPCTL_GIT_COMMIT STREQUAL "")
  set(IMPCTL_GIT_COMMIT "unknown")
endif()

add_subdirectory(src)        # impctl::core   (Eigen + standard library only)
add_subdirectory(adapters)   # impctl::yaml   (yaml-cpp)
add_subdirectory(apps)       # impctl         (the command-line app)
if(IMPCTL_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_subdirectory(python)   # impctl         (the Python package)
endif()

if(IMPCTL_BUILD_TESTS)
  enable_testing()           # before the bench, whose smoke runs are tests of make test
endif()
# Before the examples and the tests: Ninja (1.11) starts the jobs that are ready in the order
# they are declared, and the bench's one long batch (25 s) declared last ran alone at the end of
# the build while the other core idled (docs/performance.md)
if(IMPCTL_BUILD_BENCH AND NOT IMPCTL_SANITIZE AND NOT IMPCTL_TSAN AND NOT IMPCTL_FUZZ)
  add_subdirectory(bench)    # Google Benchmark: make bench
endif()

add_subdirectory(examples)   # short programs that use the library

if(IMPCTL_BUILD_TESTS)
  add_subdirectory(tests)
endif()

include(cmake/install.cmake) # cmake --install (docs/install.md)
include(cmake/package.cmake) # make package: the .deb (CPack)
