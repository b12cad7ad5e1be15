#!/usr/bin/env bash
# Times one stage of make test or make check and records it; `stage.sh --report` prints the table.
#   tools/stage.sh LOG NAME COMMAND...      runs COMMAND, appends "NAME<TAB>SECONDS<TAB>STATUS" to LOG
#   tools/stage.sh --report LOG [TITLE]     prints every recorded stage and the total (TITLE: make test)
set -uo pipefail

if [[ ${1:-} == --report ]]; then
  log=$2 title=${3:-make test}
  [[ -f $log ]] || exit 0
  echo "impctl: $title's stages (wall-clock seconds on $(nproc) cores):"
  awk -F'\t' '{ printf "  %-24s %7.1f s  %s\n", $1, $2, ($3 == 0 ? "" : "FAILED (exit " $3 ")"); total += $2 }
              END { printf "  %-24s %7.1f s  (%.1f min)\n", "total", total, total / 60 }' "$log"
  exit 0
fi

log=$1
name=$2
shift 2
mkdir -p "$(dirname "$log")"
start=$(date +%s.%N)
"$@"
status=$?
end=$(date +%s.%N)
printf '%s\t%s\t%s\n' "$name" "$(awk -v s="$start" -v e="$end" 'BEGIN { printf "%.1f", e - s }')" "$status" >> "$log"
exit $status
