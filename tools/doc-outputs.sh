#!/usr/bin/env bash
# Keeps the command outputs quoted in the docs true.
#
# A block in a Markdown file that is preceded by a marker line (an impctl command, or a script
# of tools/ that takes the binary as its argument)
#     <!-- output: impctl analyze --set errors.eps_B=0.06 -->
#     ```text
#     ...
#     ```
# holds what that command prints, run from the repository root with `impctl` being the built
# binary, less the version banner (its commit changes with every commit) and trailing blanks.
#
#   tools/doc-outputs.sh --update IMPCTL [FILE.md ...]   rewrite the blocks
#   tools/doc-outputs.sh --check  IMPCTL [FILE.md ...]   exit 1 if any block differs
# docs/parameters.md is generated whole: `impctl parameters`.
set -euo pipefail
mode=$1
impctl=$(realpath "$2")
shift 2
cd "$(dirname "$0")/.."
files=("$@")
[[ ${#files[@]} -gt 0 ]] || files=(README.md docs/*.md)

render() {  # the command's output as it stands in a doc; its stdin is empty, not the doc being read
  local cmd=$1
  if [[ $cmd == impctl\ * ]]; then
    # shellcheck disable=SC2086
    eval "\"$impctl\" ${cmd#impctl }" < /dev/null
  else  # a script of tools/, given the binary
    bash "$cmd" "$impctl" < /dev/null
  fi | sed -E '/^impctl [0-9]+\.[0-9]+\.[0-9]+ \(/d; s/[[:space:]]+$//'
}

status=0
for f in "${files[@]}"; do
  [[ -f $f ]] || continue
  grep -q '^<!-- output: ' "$f" || continue
  tmp=$(mktemp)
  in_block=0
  pending=""
  while IFS= read -r line || [[ -n $line ]]; do
    if [[ $in_block -eq 1 ]]; then
      if [[ $line == '```' ]]; then
        in_block=0
        echo "$line" >> "$tmp"
      fi
      continue
    fi
    echo "$line" >> "$tmp"
    if [[ $line =~ ^\<\!--\ output:\ (.*)\ --\>$ ]]; then
      pending=${BASH_REMATCH[1]}
    elif [[ -n $pending && $line == '```text' ]]; then
      render "$pending" >> "$tmp"
      in_block=1
      pending=""
    fi
  done < "$f"
  if ! cmp -s "$f" "$tmp"; then
    if [[ $mode == --update ]]; then
      cp "$tmp" "$f"
      echo "updated $f"
    else
      echo "$f: a quoted command output is stale; run: tools/doc-outputs.sh --update <impctl>" >&2
      diff "$f" "$tmp" >&2 || true
      status=1
    fi
  fi
  rm -f "$tmp"
done

# wholly generated docs
tmp=$(mktemp)
"$impctl" parameters > "$tmp"
if ! cmp -s docs/parameters.md "$tmp"; then
  if [[ $mode == --update ]]; then
    cp "$tmp" docs/parameters.md
    echo "updated docs/parameters.md"
  else
    echo "docs/parameters.md differs from 'impctl parameters'; run: tools/doc-outputs.sh --update <impctl>" >&2
    diff docs/parameters.md "$tmp" >&2 || true
    status=1
  fi
fi
rm -f "$tmp"
exit $status
