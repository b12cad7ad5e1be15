#!/usr/bin/env bash
# tools/ensure-deps.sh as a non-root user on a machine without the packages: it must print the
# one apt-get line to run and stop with a non-zero status. dpkg-query and id are replaced by
# shims on PATH, so the test runs anywhere, as any user.
set -euo pipefail
script="$1/tools/ensure-deps.sh"
shim=$(mktemp -d)
trap 'rm -rf "$shim"' EXIT
printf '#!/bin/sh\nexit 1\n' > "$shim/dpkg-query"         # nothing is installed
printf '#!/bin/sh\necho 1000\n' > "$shim/id"              # not root
chmod +x "$shim/dpkg-query" "$shim/id"

set +e
output=$(PATH="$shim:$PATH" bash "$script" 2>&1)
status=$?
set -e
echo "$output"
[[ $status -ne 0 ]] || { echo "FAIL: exit status 0 without the packages"; exit 1; }
grep -q "apt-get update && apt-get install -y --no-install-recommends .*libeigen3-dev" <<<"$output" \
  || { echo "FAIL: no apt-get line naming the packages"; exit 1; }
[[ $(grep -c "apt-get install" <<<"$output") -eq 1 ]] || { echo "FAIL: not exactly one apt-get line"; exit 1; }

# the sanitizer build's Clang is always asked for; ccache only with --mutants
grep -q "apt-get install .* clang libclang-rt-14-dev" <<<"$output" || { echo "FAIL: clang not asked for: $output"; exit 1; }
grep -q "ccache" <<<"$output" && { echo "FAIL: ccache asked for without --mutants"; exit 1; }
set +e
output=$(PATH="$shim:$PATH" bash "$script" --mutants 2>&1)
set -e
grep -q "apt-get install .* ccache" <<<"$output" || { echo "FAIL: --mutants does not ask for ccache: $output"; exit 1; }

# with everything installed it says nothing and succeeds
printf '#!/bin/sh\necho "install ok installed"\n' > "$shim/dpkg-query"
output=$(PATH="$shim:$PATH" bash "$script" 2>&1)
[[ -z "$output" ]] || { echo "FAIL: printed with all packages present: $output"; exit 1; }
echo "ok"
