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
echo "impctl: the planar contact task of Sec. 5 (configs/paper-2d-*.yaml)"
for scenario in configs/paper-2d-*.yaml; do
  name=$(basename "$scenario" .yaml)
  echo
  "$impctl" simulate "$scenario" --csv "$out/$name.csv" | tee "$out/$name.txt"
  "$impctl" simulate "$scenario" --json > "$out/$name.json"
done
echo
echo "impctl: beyond the paper: the task of Fig. 4 on the Panda in 6-D (configs/panda-wall*.yaml)"
for scenario in configs/panda-wall*.yaml; do
  name=$(basename "$scenario" .yaml)
  echo
  "$impctl" simulate "$scenario" --csv "$out/$name.csv" | tee "$out/$name.txt"
done
echo
echo "impctl: the experiments of docs/reproduction.md"
tools/reproduction-experiments.sh "$impctl" | tee "$out/reproduction-experiments.txt"
echo
echo "impctl: the claims matrix: every claim of Sec. 5 under every open choice (python3 -m impctl.claims)"
# it rewrites the committed docs/claims-matrix.json and the generated parts of docs/reproduction.md
# and README.md (python/tests/test_claims.py checks them against a regenerated part)
PYTHONPATH="$(dirname "$impctl")/../../python" /usr/bin/python3 -m impctl.claims --out "$out/claims" --docs . \
  | tee "$out/claims.txt"
echo
echo "impctl: the report (python3 -m impctl.report)"
PYTHONPATH="$(dirname "$impctl")/../../python" /usr/bin/python3 -m impctl.report --out "$out/report" \
  --claims "$out/claims/matrix.json"
echo
echo "impctl: everything is in $out/ (paper-1d-*, analysis-1d.*, fig2-eps_B-sweep.csv, paper-2d-*.{txt,json,csv}, panda-wall*.{txt,csv}, reproduction-experiments.txt, claims/)"
echo "impctl: open the report: $out/report/index.html"
echo "impctl: make reproduce took ${SECONDS} s after the build"
