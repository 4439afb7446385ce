#!/bin/sh
# test_soft_game.sh - the software-rendered game (examples/soft_game.c),
# headless: two threads give one thread's bytes, the shadows darken the
# frame and never lighten it, the sky far from every layer stays as drawn,
# quality levels run and differ; with SDL2 (build/soft_game_sdl, the dummy
# video driver) the window's frames are the same bytes.
# usage: tests/test_soft_game.sh build/soft_game [build/soft_game_sdl]
exe=${1:-build/soft_game}
sdl=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
pass=0
fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*" >&2; }
# pixel X Y FILE: "R G B" of a 640x360 PPM (a 15-byte header)
pixel() { od -An -tu1 -j $((15 + 3 * ($2 * 640 + $1))) -N3 "$3" | tr -s ' ' | sed 's/^ //'; }
if [ -n "$sdl" ]; then
    if SDL_VIDEODRIVER=dummy "$sdl" --frames 12 --save "$dir/sdl.ppm" >"$dir/log" 2>&1 &&
       "$exe" --frames 12 --save "$dir/plain.ppm" >>"$dir/log" 2>&1 && cmp -s "$dir/sdl.ppm" "$dir/plain.ppm"; then ok
    else bad "SDL2 window's frames: $(cat "$dir/log")"; fi
    echo "test_soft_game_sdl: $pass passed, $fail failed"
    [ "$fail" -eq 0 ]
    exit
fi
if "$exe" --frames 40 --save "$dir/two.ppm" >"$dir/log" 2>&1 && [ "$(head -c 15 "$dir/two.ppm" | tr '\n' ' ')" = "P6 640 360 255 " ]; then ok
else bad "the game did not run: $(cat "$dir/log")"; fi
if "$exe" --frames 40 --threads 1 --save "$dir/one.ppm" >>"$dir/log" 2>&1 && cmp -s "$dir/one.ppm" "$dir/two.ppm"; then ok
else bad "two threads differ from one"; fi
"$exe" --frames 40 --strength 0.01 --save "$dir/flat.ppm" >>"$dir/log" 2>&1
counts=$( (od -An -tu1 -v -j 15 "$dir/two.ppm"; echo SPLIT; od -An -tu1 -v -j 15 "$dir/flat.ppm") | awk '
    $1 == "SPLIT" { second = 1; i = 0; next }
    { for (k = 1; k <= NF; ++k) { if (!second) a[i++] = $k; else { if ($k + 8 < a[i]) lighter++; if (a[i] + 8 < $k) darker++; i++ } } }
    END { print darker + 0, lighter + 0 }')
set -- $counts
if [ "$1" -gt 2000 ] && [ "$2" -eq 0 ]; then ok; else bad "shading: $1 bytes darker, $2 lighter than unshaded"; fi
if [ "$(pixel 0 0 "$dir/two.ppm")" = "$(pixel 0 0 "$dir/flat.ppm")" ] && [ "$(pixel 0 0 "$dir/two.ppm")" = "120 170 235" ]; then ok
else bad "the sky at (0,0): $(pixel 0 0 "$dir/two.ppm")"; fi
for q in 1 2 3 4; do
    if "$exe" --frames 40 --quality $q --save "$dir/q$q.ppm" >>"$dir/log" 2>&1 && ! cmp -s "$dir/q$q.ppm" "$dir/two.ppm" &&
       ! cmp -s "$dir/q$q.ppm" "$dir/flat.ppm"; then ok; else bad "--quality $q"; fi
done
if ! "$exe" --quality 9 >/dev/null 2>&1 && ! "$exe" --bogus >/dev/null 2>&1; then ok; else bad "bad arguments accepted"; fi
# a value the library refuses: said, exit 1, nothing saved
if ! "$exe" --frames 1 --strength 0 --save "$dir/s0.ppm" >/dev/null 2>"$dir/err" && grep -q 'strength 0' "$dir/err" &&
   [ ! -e "$dir/s0.ppm" ]; then ok; else bad "--strength 0 accepted"; fi
echo "test_soft_game: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
