#!/usr/bin/env bash
# Configures a build tree with Ninja: tools/configure.sh DIR CMAKE_ARGS...
# A tree first configured with another generator or compiler (an older checkout's build/) is
# emptied and configured afresh instead of stopping at CMake's mismatch error.
set -euo pipefail
dir=$1
shift
cache=$dir/CMakeCache.txt
if [[ -f $cache ]]; then
  want_cxx=$(command -v "${CXX:-c++}" || true)
  if ! grep -q '^CMAKE_GENERATOR:INTERNAL=Ninja$' "$cache" ||
     { [[ -n $want_cxx ]] && ! grep -q "^CMAKE_CXX_COMPILER:[A-Z]*=$want_cxx\$" "$cache"; }; then
    echo "impctl: $dir was configured with another generator or compiler; configuring it afresh"
    rm -rf "$dir"
  fi
fi
cmake -G Ninja -S . -B "$dir" "$@" >/dev/null
