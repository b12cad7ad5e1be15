#!/usr/bin/env bash
# The experiments of docs/reproduction.md: each row runs `impctl simulate` on a shipped
# scenario with the stated changes and prints, per controller, contact losses / RMS impedance
# error [mm]. Usage: tools/reproduction-experiments.sh IMPCTL
set -euo pipefail
impctl=$1
cd "$(dirname "$0")/.."

row() {  # label, scenario, --set arguments...
  local label=$1 scenario=$2
  shift 2
  local sets=()
  for s in "$@"; do sets+=(--set "$s"); done
  "$impctl" simulate "configs/$scenario" "${sets[@]}" | awk -v label="$label" '
    $1 == "ideal" { ideal = $4 }
    $1 ~ /-IC$/ && $2 ~ /^[0-9.]+$/ { cell[$1] = sprintf("%s / %s", $4, $2); status[$1] = $8 }
    END {
      s = ""
      for (m in status) if (status[m] != "ok") s = s " " m ":diverged"
      printf "%-52s %-6s %-14s %-14s %-14s%s\n", label, ideal, cell["DB-IC"], cell["PB-IC"], cell["IM-IC"], s
    }'
}

printf "%-52s %-6s %-14s %-14s %-14s\n" "experiment (losses / rms error [mm])" "ideal" "DB-IC" "PB-IC" "IM-IC"
echo "-- Sec. 5.3, double load (Figs. 6-7)"
row "as printed (paper-2d-double-load.yaml)" paper-2d-double-load.yaml
row "control period 10 ms" paper-2d-double-load.yaml simulation.control_period=0.01
row "computation delay 2 samples" paper-2d-double-load.yaml simulation.computation_delay=2
row "force sensor 2 samples late" paper-2d-double-load.yaml sensor.delay_samples=2
row "gravity (a vertical plane)" paper-2d-double-load.yaml "robot.gravity=[0,-9.81]" "controller_model.gravity=[0,-9.81]"
row "point masses at the link ends" paper-2d-double-load.yaml robot.link1_com_ratio=1 robot.link2_com_ratio=1 \
  robot.link1_gyration_ratio=0 robot.link2_gyration_ratio=0 controller_model.link1_com_ratio=1 \
  controller_model.link2_com_ratio=1 controller_model.link1_gyration_ratio=0 controller_model.link2_gyration_ratio=0
row "preload 20 mm (task.depth 0.02)" paper-2d-double-load.yaml task.depth=0.02
row "approach from 10 cm (start.x 0.40)" paper-2d-double-load.yaml "start.x=[0.40,0]"
row "  and IM-IC Delta t = 10 ms (the variant)" paper-2d-double-load-fast-approach.yaml
row "  and dt = Delta t = 10 ms, P = 0.5/dt^2, D = 0.1/dt" paper-2d-double-load-fast-approach.yaml simulation.control_period=0.01 \
  "im.p_gain=[5000,5000]" "im.d_gain=[10,10]"
row "  and IM-IC gains of the 1-D example (13, 87)" paper-2d-double-load-fast-approach.yaml "im.p_gain=[13,13]" "im.d_gain=[87,87]"
echo "-- Sec. 5.4, double stiffness (Figs. 8-9)"
row "as printed (paper-2d-double-stiffness.yaml)" paper-2d-double-stiffness.yaml
row "control period 10 ms" paper-2d-double-stiffness.yaml simulation.control_period=0.01
row "computation delay 3 samples" paper-2d-double-stiffness.yaml simulation.computation_delay=3
row "force low-pass 10 Hz" paper-2d-double-stiffness.yaml sensor.cutoff_hz=10
row "force low-pass 10 Hz, nominal wall" paper-2d-double-stiffness.yaml sensor.cutoff_hz=10 wall.stiffness=1e5
row "approach from 10 cm (start.x 0.40)" paper-2d-double-stiffness.yaml "start.x=[0.40,0]"
row "PB without qddot_d feed-forward (the variant)" paper-2d-double-stiffness-servo.yaml
row "  the same, nominal wall 1e5 N/m" paper-2d-double-stiffness-servo.yaml wall.stiffness=1e5
row "  the same, wall 4e5 N/m" paper-2d-double-stiffness-servo.yaml wall.stiffness=4e5
row "  the same, wall 5e4 N/m, approach from 1 cm" paper-2d-double-stiffness-servo.yaml wall.stiffness=5e4 "start.x=[0.49,0]"
