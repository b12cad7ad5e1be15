#!/usr/bin/env bash
# The examples run; each Python twin prints what its C++ program prints; the plot is written.
set -euo pipefail
src=$1 bin=$2 python=${3:-} pythonpath=${4:-}
cd "$src"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

cpp_analysis=$("$bin/analyze_my_plant")
echo "$cpp_analysis"
grep -q "^DB-IC: pair" <<<"$cpp_analysis" && grep -q "^IM-IC: pair" <<<"$cpp_analysis"
cpp_sim=$("$bin/simulate_contact" "$tmp/run.csv")
echo "$cpp_sim"
[[ $(wc -l < "$tmp/run.csv") -eq 4002 ]] || { echo "FAIL: the CSV has $(wc -l < "$tmp/run.csv") lines"; exit 1; }

cpp_guard=$("$bin/guarded_loop")
echo "$cpp_guard"
grep -q "^t = 1.000 s: fault non_finite_force; holding" <<<"$cpp_guard" || { echo "FAIL: guarded_loop did not fault at 1 s"; exit 1; }

cpp_models=$("$bin/urdf_and_mjcf" models/panda.urdf models/panda.xml)
echo "$cpp_models"
grep -q "^models/panda.urdf: 7 joints (KDL), 7 joints (MuJoCo)$" <<<"$cpp_models" || { echo "FAIL: urdf_and_mjcf's joints"; exit 1; }
# the two files and the two libraries agree on H, h and the pose (docs/robots.md: the cross-checks)
awk '/max \|H_KDL/ { gsub(",", ""); if (!($6 < 1e-6 && $14 < 1e-6)) exit 1 } /max \|p_KDL/ { if (!($6 < 1e-9)) exit 1 }' <<<"$cpp_models" \
  || { echo "FAIL: urdf_and_mjcf: KDL and MuJoCo disagree"; exit 1; }

# the real-time loop runs and reports (no timing is asserted: a test machine is not a robot PC);
# its arm reaches the ideal impedance's steady force, K_m K_e / (K_m + K_e) x 5 mm
cpp_rt=$("$bin/rt_loop" 1.2)
echo "$cpp_rt"
for line in "^scheduling: " "^wake-up latency \[us\]: median .*, p99 .*, p99.99 .*, worst " \
            "^controller's share of the period: median " "^overruns .*: [0-9]+; guard holding: 0 cycles$"; do
  grep -Eq "$line" <<<"$cpp_rt" || { echo "FAIL: rt_loop printed no line like '$line'"; exit 1; }
done
awk '/^contact force at t = 1 s:/ { f = $8; s = $15; found = 1; if (!(f > 0.98 * s && f < 1.02 * s && s > 192 && s < 193)) exit 1 }
     END { if (!found) exit 1 }' <<<"$cpp_rt" || { echo "FAIL: rt_loop's arm did not settle on the contact force"; exit 1; }

if [[ -n $python && -n $pythonpath ]]; then
  py_analysis=$(PYTHONPATH=$pythonpath "$python" examples/analyze_my_plant.py)
  [[ "$py_analysis" == "$cpp_analysis" ]] || { echo "FAIL: analyze_my_plant.py differs:"; echo "$py_analysis"; exit 1; }
  py_sim=$(PYTHONPATH=$pythonpath "$python" examples/simulate_contact.py "$tmp/plot.png")
  [[ "$py_sim" == "$cpp_sim" ]] || { echo "FAIL: simulate_contact.py differs:"; echo "$py_sim"; exit 1; }
  [[ $(head -c 4 "$tmp/plot.png" | od -An -c | tr -d ' ') == '211PNG' ]] || { echo "FAIL: no PNG plot"; exit 1; }
fi
echo ok
