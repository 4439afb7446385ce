#!/bin/sh
# test_scene.sh - the main example runs and writes its five stage PNGs,
# each a PNG of the expected size.
scene=${1:-build/scene}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
pass=0
fail=0
if "$scene" "$dir" 320 240 >/dev/null; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: scene exited non-zero" >&2; fi
for f in colour depth raw_ambient blurred_ambient final; do
    p="$dir/scene_$f.png"
    # bytes 16..23 of a PNG are the IHDR width and height, big-endian
    size=$(od -An -tu1 -j16 -N8 "$p" 2>/dev/null | tr -s ' ' | sed 's/^ //')
    if [ "$size" = "0 0 1 64 0 0 0 240" ]; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: $p: '$size'" >&2; fi
done
echo "test_scene: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
