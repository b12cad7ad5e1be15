#!/usr/bin/env bash
# Rewrites tests/golden/scenario-metrics.json from `impctl simulate --json` for every
# configs/paper-2d-*.yaml. Run it only when a change to the metrics is intended, and say why in
# the commit.   tools/update-golden.sh build/release/apps/impctl/impctl
set -euo pipefail
impctl=$(realpath "$1")
cd "$(dirname "$0")/.."
mkdir -p tests/golden
{
  echo "{"
  first=1
  for f in configs/paper-2d-*.yaml; do
    [[ $first -eq 1 ]] || echo ","
    first=0
    printf '  "%s": ' "$(basename "$f")"
    "$impctl" simulate "$f" --json | /usr/bin/env python3 -c 'import json,sys; print(json.dumps([{"key": r["key"], "metrics": r["metrics"]} for r in json.load(sys.stdin)["runs"]]))'
  done
  echo "}"
} > tests/golden/scenario-metrics.json
echo "wrote tests/golden/scenario-metrics.json"
