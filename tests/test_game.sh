#!/bin/sh
# test_game.sh - the example game (examples/game.c) in a real window under
# Xvfb, as a game runs it: its own background drawn first, the library's
# shadows composited over it, its own HUD after. The frame it saves must
# show the game's background and HUD untouched where no sprite is, and
# shading on the sprites.
exe=${1:-build/game}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
pass=0
fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*" >&2; }
# pixel X Y [FILE]: "R G B" of a 640x360 PPM (a 15-byte header)
pixel() { od -An -tu1 -j $((15 + 3 * ($2 * 640 + $1))) -N3 "${3:-$dir/frame.ppm}" | tr -s ' ' | sed 's/^ //'; }
if xvfb-run -a -s "-screen 0 800x600x24" "$exe" --frames 30 --screenshot "$dir/frame.ppm" >"$dir/log" 2>&1 &&
   [ "$(head -c 15 "$dir/frame.ppm" | tr '\n' ' ')" = "P6 640 360 255 " ]; then ok; else bad "the game did not run: $(cat "$dir/log")"; fi
# top-left: the sky's top band, 0.80 0.85 0.95 (GL's unorm conversion)
if [ "$(pixel 0 0)" = "204 217 242" ]; then ok; else bad "background at (0,0): $(pixel 0 0)"; fi
# the HUD bar drawn after the library
if [ "$(pixel 20 15)" = "255 217 51" ]; then ok; else bad "HUD at (20,15): $(pixel 20 15)"; fi
# shadows: the same frame at strength 0.01 is the unshaded picture; at 1 the
# sprites are darker in places, the sky nowhere
xvfb-run -a -s "-screen 0 800x600x24" "$exe" --frames 30 --strength 0.01 --screenshot "$dir/flat.ppm" >>"$dir/log" 2>&1
counts=$( (od -An -tu1 -v -j 15 "$dir/frame.ppm"; echo SPLIT; od -An -tu1 -v -j 15 "$dir/flat.ppm") | awk '
    $1 == "SPLIT" { second = 1; i = 0; next }
    { for (k = 1; k <= NF; ++k) { if (!second) a[i++] = $k; else { if ($k + 8 < a[i]) lighter++; if (a[i] + 8 < $k) darker++; i++ } } }
    END { print darker + 0, lighter + 0 }')
set -- $counts
if [ "$1" -gt 500 ] && [ "$2" -eq 0 ]; then ok; else bad "shading: $1 bytes darker, $2 lighter than unshaded"; fi
if [ "$(pixel 0 0 "$dir/flat.ppm")" = "204 217 242" ]; then ok; else bad "background changed with strength"; fi
# a quality level (ULTRA: interleaved subsets) shades the same sprites and leaves the sky
xvfb-run -a -s "-screen 0 800x600x24" "$exe" --frames 30 --quality 4 --screenshot "$dir/ultra.ppm" >>"$dir/log" 2>&1
if [ "$(pixel 0 0 "$dir/ultra.ppm")" = "204 217 242" ] && ! cmp -s "$dir/ultra.ppm" "$dir/flat.ppm"; then ok; else bad "--quality 4"; fi
echo "test_game: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
