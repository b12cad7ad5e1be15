#!/usr/bin/env bash
# Runs bench/ (Google Benchmark) once and prints one table: every figure of issue 14 as a ratio
# against a baseline measured in the same run, beside its goal.
#   tools/bench.sh BENCH_BINARY [extra benchmark flags, e.g. --benchmark_filter=...]
# Each benchmark is repeated 10 times for at least 0.1 s, the repetitions of all of them
# interleaved in a random order (so that a slow spell of a shared machine does not fall on one
# side of a ratio), and its median taken (the latency runs: once, 10^6 cycles).
# IMPCTL_BENCH_JSON=FILE keeps Google Benchmark's JSON.
set -euo pipefail
bin=$1
shift
json=${IMPCTL_BENCH_JSON:-$(mktemp)}
"$bin" --benchmark_format=json --benchmark_repetitions=10 --benchmark_min_time=0.1 --benchmark_enable_random_interleaving=true \
  --benchmark_report_aggregates_only=true "$@" > "$json"
commit=$(git -C "$(dirname "$0")/.." describe --always --dirty 2>/dev/null || echo unknown)
/usr/bin/python3 - "$json" "$commit" <<'PY'
import json, sys
doc = json.load(open(sys.argv[1]))
ctx = doc["context"]
runs, counters = {}, {}
for b in doc["benchmarks"]:
    if b.get("aggregate_name", "median") != "median":
        continue
    name = b["run_name"]
    # benchmarks timed in real time (threads, whole simulations, the latency runs) by their real time
    t = b["real_time"] if "real_time" in name or "manual_time" in name else b["cpu_time"]
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[b["time_unit"]]
    runs[name] = t * scale  # ns
    counters[name] = b
cpu = "unknown CPU"
try:
    for line in open("/proc/cpuinfo"):
        if line.startswith("model name"):
            cpu = line.split(":", 1)[1].strip()
            break
except OSError:
    pass
print(f"impctl make bench, {ctx['date']}, commit {sys.argv[2]}")
print(f"  {cpu}, {ctx['num_cpus']} CPUs; {ctx.get('compiler', '?')}, {ctx.get('build_type', '?')}; "
      f"each figure the median of 10 interleaved repetitions unless said")

def get(name):
    for k in (name, name + "/real_time", name + "/manual_time"):
        if k in runs:
            return runs[k], counters[k]
    return None, None

def mark(ratio, goal):
    return "meets" if ratio <= goal else "misses"

def ns(x):
    return f"{x / 1e3:8.2f} us" if x >= 1e4 else f"{x:8.1f} ns"

keys = (("db", 0), ("pb", 1), ("im", 2))

print("\nAgainst the limit: one update / one RobotModel::compute at the same recorded states (goal <= 1.3)")
robots = [("planar (closed forms)", "BM_PlanarCompute", lambda m, g: f"BM_Cycle/{m}/{g}")]
robots += [(f"Panda ({lib})", f"BM_PandaCompute/{b}", lambda m, g, b=b: f"BM_CyclePanda/{m}/{g}/{b}")
           for lib, b in (("KDL", 0), ("MuJoCo", 1))]
for label, compute_name, cycle in robots:
    base, _ = get(compute_name)
    if base is None:
        continue
    print(f"  {label}: compute {ns(base)}")
    for key, m in keys:
        cells = []
        for g, what in ((0, "bare"), (1, "guarded")):
            t, _ = get(cycle(m, g))
            if t is not None:
                cells.append(f"{what} {ns(t)} = {t / base:5.2f} ({mark(t / base, 1.3)})")
        if cells:
            guard = ""
            b, _ = get(cycle(m, 0)); gd, _ = get(cycle(m, 1))
            if b and gd:
                guard = f"   guard's cost {gd / b - 1:+.0%}"
            print(f"    {key}: " + "   ".join(cells) + guard)

held, _ = get("BM_PlanarDbHeld")
floor, _ = get("BM_PlanarDbFloor")
if held and floor:
    print("\nThe floor: impctl's DB-IC against DB-IC hand-written for the planar arm, same law, x_0 held (goal <= 1.5)")
    print(f"  hand-written {ns(floor)}   impctl {ns(held)}   impctl / hand-written = {held / floor:.2f} ({mark(held / floor, 1.5)})")
    paper, _ = get("BM_Cycle/0/0")
    if paper:
        print(f"  impctl's DB-IC on the paper's task (its virtual trajectory) {ns(paper)} = {paper / floor:.2f} x the floor")

rows = []
for task, tname in ((0, "planar"), (1, "Panda")):
    bare, _ = get(f"BM_PlantStep/2/{task}")
    builtin, _ = get(f"BM_PlantStep/0/{task}")
    plant, _ = get(f"BM_PlantStep/1/{task}")
    if bare:
        rows.append((tname, bare, builtin, plant))
if rows:
    print("\nPlant step, the same arm and wall (held at the start by its bias torque): against a bare mj_step")
    for tname, bare, builtin, plant in rows:
        line = f"  {tname:6s} mj_step {ns(bare)}"
        if builtin:
            line += f"   built-in (RK4) {ns(builtin)} = {builtin / bare:5.2f}"
        if plant:
            line += f"   impctl's MuJoCo plant {ns(plant)} = {plant / bare:5.2f}"
        print(line)

rt = [(k, v) for k, v in runs.items() if k.startswith("BM_RealTime/")]
if rt:
    print("\nReal-time factor: simulated seconds per second, one simulated second as impctl simulate runs it")
    for task, tname in ((0, "paper task"), (1, "Panda wall")):
        for engine, ename in ((0, "built-in"), (1, "MuJoCo")):
            cells = []
            for key, m in keys:
                for g in (0, 1):
                    t, _ = get(f"BM_RealTime/{task}/{engine}/{m}/{g}")
                    if t is not None:
                        cells.append(f"{key}{' guarded' if g else ''} {1e9 / t:6.1f}")
            if cells:
                print(f"  {tname}, {ename:8s} plant: " + "   ".join(cells))

native, nat = get("BM_PandaNative")
mine, me = get("BM_RealTime/1/1/0/0")
if native and mine:
    print("\nThe Panda wall task's first second, DB-IC on MuJoCo: impctl against the same law written over MuJoCo's functions")
    print(f"  written over MuJoCo {native / 1e6:7.1f} ms   impctl (plant, controller, ideal impedance, metrics) {mine / 1e6:7.1f} ms"
          f"   impctl / written over MuJoCo = {mine / native:.2f}")
    print(f"  the same task: peak contact force {nat['peak_force_N']:.1f} N written over MuJoCo, {me['peak_force_N']:.1f} N impctl")

lat = [(k, c) for k, c in counters.items() if k.startswith("BM_Latency")]
if lat:
    clock = lat[0][1]["clock_ns"]
    print(f"\nLatency of one bare update over 10^6 recorded cycles, pinned to one CPU (one run; the clock pair costs {clock:.0f} ns,"
          f" included); goal p99.99 <= 3 x median")
    for k, c in sorted(lat):
        robot = "planar" if "Planar" in k else "Panda (KDL)"
        m = ["db", "pb", "im"][int(k.split("/")[1])]
        r = c["p9999_ns"] / c["median_ns"]
        print(f"  {robot:12s} {m}: median {ns(c['median_ns'])}  p99 {ns(c['p99_ns'])}  p99.99 {ns(c['p9999_ns'])}"
              f"  max {ns(c['max_ns'])}   p99.99 / median = {r:.2f} ({mark(r, 3.0)})")

eig, ec = get("BM_EigenAnalysis1d")
an, _ = get("BM_Analyze1d")
if eig or an:
    print("\nThe 1-D analysis")
    if eig:
        print(f"  closed-loop eigen analyses (one method at one model error): {ec['analyses']:,.0f} per second ({ns(eig / 3)} each)")
    if an:
        print(f"  impctl analyze of the paper's example (every method: eigenvalues, stable intervals, accuracy): {1e9 / an:,.0f} per second")

one, oc = get("BM_Sweep/1")
two, tc = get("BM_Sweep/2")
if one and two:
    print("\nimpctl sweep's engine (16 points x 3 methods of the paper's task, 2 s runs)")
    print(f"  1 thread {oc['runs_per_s']:6.1f} runs/s   2 threads {tc['runs_per_s']:6.1f} runs/s   speed-up = {one / two:.2f}")

base, _ = get("compute/closed_forms_two_link")
if base:
    print("\nRobotModel::compute (pose, J, Jdot qdot, H, h) at 64 seeded states: against the closed forms' two-link")
    for name in ("closed_forms_two_link", "kdl_two_link", "mujoco_two_link", "kdl_panda", "mujoco_panda"):
        t, _ = get(f"compute/{name}")
        if t is not None:
            print(f"  {name:22s} {ns(t)} = {t / base:6.1f}")

plain, _ = get("BM_Inverse/0")
damped, _ = get("BM_Inverse/1")
if plain and damped:
    print(f"\nJ^-1 v on the planar arm: plain LDLT {ns(plain)}   damped (rule) {ns(damped)}   damped / plain = {damped / plain:.2f}")
PY
[ -n "${IMPCTL_BENCH_JSON:-}" ] || rm -f "$json"
