#!/usr/bin/env bash
# tools/check-skips.sh on CTest logs: an allowed skip passes, any other skip fails by name.
set -uo pipefail
src=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
summary() {  # a CTest summary with the given "name (Status)" lines
  printf '95%% tests passed, 0 tests failed out of 20\n\nThe following tests did not run:\n'
  local i=1
  for line in "$@"; do printf '\t%3d - %s\n' "$i" "$line"; i=$((i + 1)); done
}
fail() { echo "FAIL: $*"; exit 1; }

printf '100%% tests passed, 0 tests failed out of 20\n' > "$tmp/none.log"
"$src/tools/check-skips.sh" release "$tmp/none.log" > "$tmp/out" 2>&1 || fail "no skip was refused: $(cat "$tmp/out")"

summary "examples.python_twins (Skipped)" > "$tmp/allowed.log"
"$src/tools/check-skips.sh" sanitize "$tmp/allowed.log" > "$tmp/out" 2>&1 || fail "the allowed skip was refused: $(cat "$tmp/out")"
grep -q "skipped as allowed (sanitize): examples.python_twins: the sanitizer build has no Python module" "$tmp/out" ||
  fail "the allowed skip's reason is not printed: $(cat "$tmp/out")"

# allowed in the sanitizer build only
if "$src/tools/check-skips.sh" release "$tmp/allowed.log" > "$tmp/out" 2>&1; then fail "a skip allowed only under sanitize passed in release"; fi
grep -q "test examples.python_twins was skipped in the release build" "$tmp/out" || fail "not named: $(cat "$tmp/out")"

for status in Skipped "Not Run" Disabled; do
  summary "examples.python_twins (Skipped)" "Scenarios.Deterministic ($status)" > "$tmp/other.log"
  if "$src/tools/check-skips.sh" sanitize "$tmp/other.log" > "$tmp/out" 2>&1; then fail "an unlisted '$status' test passed"; fi
  grep -q "test Scenarios.Deterministic was skipped" "$tmp/out" || fail "not named: $(cat "$tmp/out")"
done
echo ok
