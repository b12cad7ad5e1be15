#!/usr/bin/env bash
# Runs every libFuzzer target of tests/fuzz for a set time, starting from the committed corpus.
#   tools/fuzz.sh BUILD_DIR SECONDS [TARGET ...]     (targets: config db pb im urdf mjcf cli; default all)
# New inputs go to BUILD_DIR/corpus/<target> (tests/fuzz/corpus is not touched: `make fuzz-merge`
# minimises them into it). A crash or a violated invariant leaves BUILD_DIR/crash-<target>-*
# and fails the run. The summary (cases run per target) is printed and kept in
# BUILD_DIR/summary.txt.
set -euo pipefail
build=$1
seconds=$2
shift 2
targets=("$@")
[[ ${#targets[@]} -gt 0 ]] || targets=(config db pb im urdf mjcf cli)
cd "$(dirname "$0")/.."
status=0
summary="$build/summary.txt"
printf '%-8s %12s %10s %8s %s\n' target cases "exec/s" corpus result > "$summary"
for t in "${targets[@]}"; do
  work="$build/corpus/$t"
  mkdir -p "$work"
  log="$build/fuzz-$t.log"
  echo "impctl fuzz: $t for ${seconds} s (log: $log)"
  result=ok
  if ! ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp:print_suppressions=0 \
      "$build/tests/fuzz/impctl_fuzz_$t" -max_total_time="$seconds" -print_final_stats=1 -max_len=16384 \
      -artifact_prefix="$build/crash-$t-" "$work" "tests/fuzz/corpus/$t" > "$log" 2>&1; then
    result=FAILED
    status=1
  fi
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  speed=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  corpus=$(find "$work" "tests/fuzz/corpus/$t" -type f | wc -l)
  printf '%-8s %12s %10s %8s %s\n' "$t" "${runs:-?}" "${speed:-?}" "$corpus" "$result" >> "$summary"
done
cat "$summary"
exit $status
