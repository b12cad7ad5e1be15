#!/usr/bin/env bash
# Runs CTest in a build directory, then fails if any test was skipped (or not run) that
# tests/allowed-skips.txt does not allow for this build, naming it.
#   tools/run-ctest.sh BUILD_DIR WHERE [ctest options...]     WHERE: release or sanitize
set -uo pipefail
build=$1 where=$2
shift 2
src=$(cd "$(dirname "$0")/.." && pwd)
log=$(mktemp)
trap 'rm -f "$log"' EXIT
ctest --test-dir "$build" --output-on-failure "$@" 2>&1 | tee "$log"
status=${PIPESTATUS[0]}
"$src/tools/check-skips.sh" "$where" "$log" || status=1
exit "$status"
