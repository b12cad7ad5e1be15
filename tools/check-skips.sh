#!/usr/bin/env bash
# Reads a CTest log and fails, naming each one, if a test was skipped or not run without a line
# in tests/allowed-skips.txt for this build (WHERE: release or sanitize).
#   tools/check-skips.sh WHERE CTEST_LOG
set -euo pipefail
where=$1 log=$2
allowed=$(dirname "$0")/../tests/allowed-skips.txt
# CTest's summary: "The following tests did not run:" then "\t <n> - <name> (Skipped|Not Run|Disabled)"
skipped=$(sed -n 's/^[[:space:]]*[0-9]\{1,\} - \([^ ]*\) (\(Skipped\|Not Run\|Disabled\))$/\1/p' "$log" | sort -u)
bad=0
count=0
for t in $skipped; do
  count=$((count + 1))
  if grep -v '^#' "$allowed" | awk -F'|' -v t="$t" -v w="$where" \
       '$1 == "ctest" && ($2 == w || $2 == "any") && $3 == t { found = 1 } END { exit !found }'; then
    reason=$(grep -v '^#' "$allowed" | awk -F'|' -v t="$t" '$1 == "ctest" && $3 == t { print $4; exit }')
    echo "impctl: skipped as allowed ($where): $t: $reason"
  else
    echo "impctl: error: test $t was skipped in the $where build, and tests/allowed-skips.txt does not allow it" >&2
    bad=1
  fi
done
echo "impctl: $count skipped test(s) in the $where build"
exit $bad
