#!/bin/sh
# test_glsl.sh - every embedded shader, for each target GLSL version,
# passes glslangValidator (Debian glslang-tools). One test per shader.
dump=${1:-build/dump_glsl}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
pass=0
fail=0
if ! command -v glslangValidator >/dev/null 2>&1; then
    echo "test_glsl: glslangValidator not found (apt-get install glslang-tools)" >&2
    echo "test_glsl: 0 passed, 1 failed"
    exit 1
fi
for f in $("$dump" "$dir"); do
    if glslangValidator "$f" >"$dir/log" 2>&1; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: $(basename "$f")" >&2; cat "$dir/log" >&2; fi
done
echo "test_glsl: $pass passed, $fail failed"
[ "$fail" -eq 0 ] && [ "$pass" -gt 0 ]
