#!/usr/bin/env bash
# The commands only parse, call the library and print: no function in apps/ over 80 lines
# (tools/function-lengths.py). And the tool itself: it finds a long function, counts from the
# signature to the closing brace, and is not misled by braces in strings, comments or classes.
set -uo pipefail
src=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$src/tools/function-lengths.py" --over 80 "$src"/apps/impctl/*.cpp > "$tmp/out" 2>&1 ||
  fail "functions in apps/ over 80 lines (move the work into the library):
$(cat "$tmp/out")"

{
  echo '#include <string>'
  echo 'namespace a::b {'
  echo 'struct S { int f() { return 1; } };'
  echo 'namespace {'
  echo 'const char* text = "} { }";  // }'
  echo 'const char* open = "{{";'
  echo '}  // namespace'
  echo 'int long_one(int x,'
  echo '             int y) {'
  for i in $(seq 1 95); do echo "  x += y; /* } */"; done
  echo '  return x;'
  echo '}'
  echo 'int S2() { const char c = '"'"'}'"'"'; return c; }'
  echo '}  // namespace a::b'
} > "$tmp/sample.cpp"
"$src/tools/function-lengths.py" "$tmp/sample.cpp" > "$tmp/all" || fail "the listing failed: $(cat "$tmp/all")"
grep -Eq '^ +99  .*sample\.cpp:8  long_one$' "$tmp/all" || fail "long_one is not 99 lines from line 8: $(cat "$tmp/all")"
grep -Eq '^ +1  .*sample\.cpp:[0-9]+  S2$' "$tmp/all" || fail "S2 is not one line: $(cat "$tmp/all")"
[[ $(wc -l < "$tmp/all") -eq 2 ]] || fail "a member function or a brace in text counted as a function: $(cat "$tmp/all")"
if "$src/tools/function-lengths.py" --over 80 "$tmp/sample.cpp" > "$tmp/over"; then fail "--over 80 passed a 99-line function"; fi
grep -q long_one "$tmp/over" || fail "--over 80 does not name it: $(cat "$tmp/over")"
echo "ok"
