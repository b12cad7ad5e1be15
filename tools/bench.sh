#!/usr/bin/env bash
# Runs bench/ (Google Benchmark) and prints each measurement as a ratio against its baseline
# from the same run: a method behind the guard against the bare method, and the damped inverse
# against a plain LDLT solve.   tools/bench.sh BENCH_BINARY [extra benchmark flags]
set -euo pipefail
bin=$1
shift
json=$(mktemp)
"$bin" --benchmark_format=json --benchmark_repetitions=5 --benchmark_report_aggregates_only=true "$@" > "$json"
/usr/bin/python3 - "$json" <<'PY'
import json, sys
runs = {}
for b in json.load(open(sys.argv[1]))["benchmarks"]:
    if b.get("aggregate_name") == "median":
        # the sweep's threads: wall-clock time (its CPU time is the calling thread's alone)
        runs[b["run_name"]] = b["real_time"] if b["run_name"].startswith("BM_Sweep/") else b["cpu_time"]
print("median CPU time per call over 5 repetitions (the sweep: wall-clock); ratio against the baseline of the same run")
# each group only when the run has it (a --benchmark_filter may leave some out)
for m, key in ((0, "db"), (1, "pb"), (2, "im")):
    if f"BM_Cycle/{m}/0" in runs and f"BM_Cycle/{m}/1" in runs:
        bare, guarded = runs[f"BM_Cycle/{m}/0"], runs[f"BM_Cycle/{m}/1"]
        print(f"  {key}: bare {bare:8.1f} ns   guarded {guarded:8.1f} ns   guarded / bare = {guarded / bare:.3f}")
for m, key in ((0, "db"), (1, "pb"), (2, "im")):
    if f"BM_CyclePanda/{m}/0" in runs and f"BM_CyclePanda/{m}/1" in runs:
        bare, guarded = runs[f"BM_CyclePanda/{m}/0"], runs[f"BM_CyclePanda/{m}/1"]
        planar = runs.get(f"BM_Cycle/{m}/0")
        against = f"   Panda / two-link = {bare / planar:.1f}" if planar else ""
        print(f"  {key} Panda (MuJoCo): bare {bare:8.1f} ns   guarded {guarded:8.1f} ns   guarded / bare = {guarded / bare:.3f}{against}")
if "BM_Inverse/0" in runs and "BM_Inverse/1" in runs:
    plain, damped = runs["BM_Inverse/0"], runs["BM_Inverse/1"]
    print(f"  J^-1 v: plain LDLT {plain:6.1f} ns   damped (rule) {damped:6.1f} ns   damped / plain = {damped / plain:.3f}")
if "BM_Sweep/1/real_time" in runs and "BM_Sweep/2/real_time" in runs:
    one, two = runs["BM_Sweep/1/real_time"], runs["BM_Sweep/2/real_time"]
    print(f"  sweep (16 points x 3 methods, 2 s runs): 1 thread {one:7.1f} ms   2 threads {two:7.1f} ms   "
          f"speed-up = {one / two:.2f}")
if "compute/closed_forms_two_link" in runs:
    base = runs["compute/closed_forms_two_link"]
    print(f"  RobotModel::compute (pose, J, Jdot qdot, H, h): closed forms, two-link {base:7.1f} ns = 1")
    for name in ("kdl_two_link", "mujoco_two_link", "kdl_panda", "mujoco_panda"):
        if f"compute/{name}" in runs:
            t = runs[f"compute/{name}"]
            print(f"    {name:16s} {t:8.1f} ns   / closed forms two-link = {t / base:6.1f}")
PY
rm -f "$json"
