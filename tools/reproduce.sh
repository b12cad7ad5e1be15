#!/usr/bin/env bash
# make reproduce: the paper's 1-D analysis, written under OUT.
set -euo pipefail
impctl=$1
out=$2
mkdir -p "$out"

echo "impctl: the paper's printed numbers beside impctl's (Eqs. 11-15, 24, Table 1)"
"$impctl" paper | tee "$out/paper-1d-comparison.txt"
"$impctl" paper --json > "$out/paper-1d-comparison.json"
echo
echo "impctl: the 1-D analysis of the paper's example (configs/paper-1d.yaml)"
"$impctl" analyze --config configs/paper-1d.yaml | tee "$out/analysis-1d.txt"
"$impctl" analyze --config configs/paper-1d.yaml --json > "$out/analysis-1d.json"
"$impctl" analyze --config configs/paper-1d.yaml --sweep eps_B=-0.8:0.8:161 --csv "$out/fig2-eps_B-sweep.csv" > /dev/null
echo
echo "impctl: results written to $out/: paper-1d-comparison.{txt,json}, analysis-1d.{txt,json}, fig2-eps_B-sweep.csv"
