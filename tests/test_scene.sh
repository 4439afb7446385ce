#!/bin/sh
# test_scene.sh - the main example runs and writes its five stage PNGs,
# each a PNG of the expected size.
scene=${1:-build/scene}
case $scene in /*) ;; *) scene=$PWD/$scene ;; esac # run from other directories below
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
# An output directory too long for its longest stage's path (4095
# characters and the end) is refused before any file: cut short, a path
# would name another file (here, run from an empty directory, one beside).
# One at the limit, 4069 characters, writes all five.
mkdir "$dir/cwd"
pad=$(printf '%2035s' '' | sed 's| |./|g') # 4070 characters: "./" 2035 times
if (cd "$dir/cwd" && "$scene" "$pad" 64 64 >/dev/null 2>"$dir/err"); then fail=$((fail + 1)); echo "FAIL: a directory too long: exit 0" >&2
elif [ -n "$(ls -A "$dir/cwd")" ]; then fail=$((fail + 1)); echo "FAIL: a directory too long: wrote $(ls -A "$dir/cwd")" >&2
elif ! grep -q 'an output directory of 4070 characters: at most 4069' "$dir/err"; then fail=$((fail + 1)); echo "FAIL: a directory too long: '$(cat "$dir/err")'" >&2
else pass=$((pass + 1)); fi
if (cd "$dir/cwd" && "$scene" "${pad%/}" 64 64 >/dev/null) && [ "$(ls "$dir/cwd" | wc -l)" -eq 5 ]; then pass=$((pass + 1))
else fail=$((fail + 1)); echo "FAIL: a directory of 4069 characters: $(ls "$dir/cwd")" >&2; fi
echo "test_scene: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
