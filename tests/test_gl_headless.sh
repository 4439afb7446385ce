#!/bin/sh
# test_gl_headless.sh - the headless GL example renders the scene and
# writes its PNG into the current directory by default.
exe=$(cd "$(dirname "${1:-build/gl_headless}")" && pwd)/$(basename "${1:-build/gl_headless}")
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
pass=0
fail=0
if (cd "$dir" && "$exe" >"$dir/log" 2>&1) && [ -s "$dir/gl_final.png" ]; then pass=$((pass + 1)); else fail=$((fail + 1)); cat "$dir/log" >&2; echo "FAIL: gl_headless" >&2; fi
# 800x600 in the PNG's IHDR
if [ "$(od -An -tu1 -j16 -N8 "$dir/gl_final.png" 2>/dev/null | tr -s ' ' | sed 's/^ //')" = "0 0 3 32 0 0 2 88" ]; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: gl_final.png size" >&2; fi
echo "test_gl_headless: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
