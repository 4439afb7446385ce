#!/bin/sh
# test_readme.sh - the README's C snippets compile (and the CPU ones run),
# so that what a user copies works. Each ```c block follows a comment
#   <!-- snippet: MODE ... -->
# main: a program of its own (its # lines at the top, the rest in main(),
#       after a prelude declaring the buffers it names), built and run;
# more: the same program, continued (appended to the last main);
# glfw, sdl: compiled only, with that library's header (`windowed`).
# cpu also holds README.md to 15000 bytes.
# usage: tests/test_readme.sh cpu|windowed
what=${1:-cpu}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
pass=0
fail=0
# split the README into $dir/N.MODE, one file a snippet
awk -v dir="$dir" '
    /^<!-- snippet: / { mode = $3; next }
    /^```c/ && mode != "" { ++n; file = sprintf("%s/%02d.%s", dir, n, mode); inblock = 1; next }
    /^```/ && inblock { inblock = 0; mode = ""; next }
    inblock { print > file }' README.md
prelude='enum { W = 96, H = 64 };
static unsigned char depth[W * H], colour[W * H * 4], final_rgba[W * H * 4], raw[W * H], tmp[W * H], blurred[W * H];
static ambs_sprite sprites[1];
static int nsprites;'
flags="-std=c99 -Wall -Wextra -Werror -Wno-unused-variable -Wno-unused-but-set-variable -Wno-unused-function -I."
# program FILES...: one program from snippets (main, then its mores)
program() {
    out=$dir/prog$1
    shift
    {
        echo '#include <stdio.h>'
        echo '#include <stdlib.h>'
        echo '#include <string.h>'
        cat "$@" | grep '^#'
        cat "$@" | grep -q AMBSHADOW_IMPLEMENTATION || printf '#define AMBSHADOW_IMPLEMENTATION\n#include "ambshadow.h"\n'
        echo "$prelude"
        echo 'int main(void)'
        echo '{'
        cat "$@" | grep -v '^#'
        echo '    return 0;'
        echo '}'
    } >"$out.c"
    # it runs, and says nothing on stderr (a snippet's error message means its call failed)
    if ${CC:-cc} $flags "$out.c" -o "$out" -lm 2>"$out.log" && "$out" >/dev/null 2>>"$out.log" && [ ! -s "$out.log" ]; then pass=$((pass + 1))
    else fail=$((fail + 1)); echo "FAIL: README snippet $(basename "$1"): $(head -c 600 "$out.log")" >&2; fi
}
# windowed FILE MODE: compiled only, with its library's header
windowed() {
    out=$dir/win_$(basename "$1")
    case $2 in
        glfw) header='#include <GLFW/glfw3.h>'; pkg=glfw3
              body="static GLFWwindow *win;
static void draw_my_background(void) {}
static void draw_my_hud(void) {}
$prelude
int main(void)
{
$(cat "$1")
    return 0;
}" ;;
        sdl) header='#include <SDL.h>'; pkg=sdl2
             body="static ambs_gl_desc desc;
$(cat "$1")
int main(void) { desc.get_proc_address = sdl_proc; return 0; }" ;;
    esac
    printf '#include <stdio.h>\n#include <stdlib.h>\n#include <string.h>\n%s\n#define AMBSHADOW_IMPLEMENTATION\n#include "ambshadow.h"\n%s\n' \
        "$header" "$body" >"$out.c"
    if ${CC:-cc} $flags $(pkg-config --cflags $pkg) -fsyntax-only "$out.c" 2>"$out.log"; then pass=$((pass + 1))
    else fail=$((fail + 1)); echo "FAIL: README snippet $(basename "$1"): $(head -c 600 "$out.log")" >&2; fi
}
group=""
k=0
flush() { [ -n "$group" ] && program $k $group; group=""; }
for f in "$dir"/*.*; do
    case $f in
        *.main) [ "$what" = cpu ] && { flush; k=$((k + 1)); group=$f; } ;;
        *.more) [ "$what" = cpu ] && group="$group $f" ;;
        *.glfw) [ "$what" = windowed ] && windowed "$f" glfw ;;
        *.sdl) [ "$what" = windowed ] && windowed "$f" sdl ;;
    esac
done
[ "$what" = cpu ] && flush
# a README for users: its first screen what they need, the rest in docs/
if [ "$what" = cpu ]; then
    size=$(wc -c <README.md)
    if [ "$size" -le 15000 ]; then pass=$((pass + 1))
    else fail=$((fail + 1)); echo "FAIL: README.md is $size bytes, above 15000 (move detail to docs/)" >&2; fi
fi
echo "test_readme_$what: $pass passed, $fail failed"
[ "$fail" -eq 0 ] && [ "$pass" -gt 0 ]
