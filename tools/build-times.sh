#!/usr/bin/env bash
# The compile time of each translation unit of a build tree, from Ninja's log (the last build of
# each output), slowest first, and their sum: tools/build-times.sh build/release [N]
set -euo pipefail
log=$1/.ninja_log
[[ -f $log ]] || { echo "build-times: no $log (configure the tree with Ninja: make build)" >&2; exit 2; }
awk -v n="${2:-15}" 'NR > 1 && $4 ~ /\.o$/ { t[$4] = ($2 - $1) / 1000 }
     END { for (k in t) { s += t[k]; c++ } printf "%d objects, %.0f s of compiler time in all\n", c, s
           for (k in t) printf "%7.1f s  %s\n", t[k], k }' "$log" | { read -r head; echo "$head"; sort -rn | head -n "${2:-15}"; }
