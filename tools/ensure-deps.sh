#!/usr/bin/env bash
# Installs the Debian packages impctl needs to build and test, if any are missing.
# As root it runs apt-get; as any other user it prints the one command to run and stops.
# --fuzz: also what make fuzz needs (libFuzzer is in libclang-rt-14-dev, which the sanitizer build
# already needs); --mutants: what make mutants needs (ccache).
set -euo pipefail

packages=(
  build-essential cmake pkg-config ninja-build
  clang libclang-rt-14-dev   # the sanitizer build (Clang's ASan and UBSan: a third quicker to compile than GCC's here)
  libeigen3-dev          # core
  libyaml-cpp-dev        # adapters/yaml
  liborocos-kdl-dev libkdl-parser-dev liburdfdom-dev  # adapters/kdl (URDF robots)
  libmujoco-dev libtinyxml2-dev  # adapters/mujoco (MJCF robots and the MuJoCo plant; Debian 12: MuJoCo 2.2.2)
  libcli11-dev nlohmann-json3-dev  # apps/impctl
  help2man bash-completion         # the man page and the bash completion of impctl (cmake/install.cmake)
  libgtest-dev           # tests
  libbenchmark-dev       # bench
  pybind11-dev python3-dev python3-numpy   # python/
  python3-matplotlib python3-pytest        # the report, the Python tests
  python3-yaml                             # docs.every_option_pinned reads configs/ (tests/tools/test_options_pinned.py)
  python3-distributed                      # impctl.sweep_scenarios on a Dask cluster (tested on a LocalCluster)
  chromium               # the report's headless-browser screenshot test (never skipped: tests/allowed-skips.txt)
  strace                 # the CLI's test that an output is synced before it replaces the old one (and a failed sync)
)

# make mutants also needs ccache (make fuzz needs nothing more than make test)
if [[ ${1:-} == --mutants ]]; then
  packages+=(ccache)
fi

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if [[ ${#missing[@]} -eq 0 ]]; then
  exit 0
fi

if [[ $(id -u) -ne 0 ]]; then
  echo "impctl: these Debian packages are missing: ${missing[*]}" >&2
  echo "impctl: run this once as root, then run make again:" >&2
  echo "  apt-get update && apt-get install -y --no-install-recommends ${missing[*]}" >&2
  exit 1
fi

if ! command -v apt-get >/dev/null 2>&1; then
  echo "impctl: apt-get not found; install these packages with your package manager: ${missing[*]}" >&2
  exit 1
fi

echo "impctl: installing missing Debian packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
