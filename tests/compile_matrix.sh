#!/bin/sh
# compile_matrix.sh - ambshadow.h compiled by gcc, g++, clang and clang++
# (C99, C11, C++11, C++17) with every warning we hold it to, -Werror:
#   - at -O0, the whole set: two translation units (implementation in one),
#     AMBSHADOW_STATIC, AMBSHADOW_NO_GL and AMBSHADOW_GL_DIRECT (linked
#     against libOpenGL), each linked and run;
#   - at -O2 and -O3, the implementation's translation unit, as a game's
#     optimised build sees it (inlining is where -Wmaybe-uninitialized and
#     friends speak; they are silent at -O0).
# Each configuration is one test.
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
warn="-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wredundant-decls -Werror"
pass=0
fail=0
one() { # one NAME COMMAND...: a test
    name=$1
    shift
    if "$@"; then pass=$((pass + 1)); else echo "FAIL: $name" >&2; fail=$((fail + 1)); fi
}
whole_set() { # whole_set CC STD...
    cc=$1
    shift
    $cc "$@" $warn -c tests/two_tu_impl.c -o "$dir/impl.o" &&
    $cc "$@" $warn -c tests/two_tu_main.c -o "$dir/main.o" &&
    $cc "$dir/impl.o" "$dir/main.o" -o "$dir/two" -lm && "$dir/two" >/dev/null &&
    $cc "$@" $warn tests/static_tu.c -o "$dir/static" -lm && "$dir/static" &&
    $cc "$@" $warn tests/no_gl_tu.c -o "$dir/nogl" -lm && "$dir/nogl" &&
    $cc "$@" $warn tests/gl_direct_tu.c -o "$dir/direct" -lOpenGL -lm
}
for cc in gcc g++ clang clang++; do
    command -v $cc >/dev/null 2>&1 || { echo "compile_matrix: $cc not found" >&2; fail=$((fail + 1)); continue; }
    case $cc in
        *++) stds="c++11 c++17"; lang="-x c++" ;;
        *) stds="c99 c11"; lang="" ;;
    esac
    for std in $stds; do
        one "$cc -std=$std -O0" whole_set $cc $lang -std=$std -O0
    done
    for opt in -O2 -O3; do
        one "$cc -std=$std $opt" $cc $lang -std=$std $opt $warn -c tests/two_tu_impl.c -o "$dir/impl.o"
    done
done
# The implementation includes itself once per vector target: renamed, it
# finds itself through AMBSHADOW_HEADER_FILE, and its kernels are there.
renamed() {
    cp ambshadow.h "$dir/my_shadow.h" &&
    printf '%s\n' '#define AMBSHADOW_IMPLEMENTATION' '#define AMBSHADOW_HEADER_FILE "my_shadow.h"' \
        '#include "my_shadow.h"' '#include <stdio.h>' '#include <string.h>' \
        'int main(void) { const char *p = ambs_cpu_path(); printf("%s\n", p); return strcmp(p, "scalar") == 0; }' \
        >"$dir/renamed.c" &&
    gcc -std=c99 -O2 $warn "$dir/renamed.c" -o "$dir/renamed" -lm && "$dir/renamed" >/dev/null
}
case $(uname -m) in
    x86_64 | aarch64) one "renamed header (AMBSHADOW_HEADER_FILE)" renamed ;;
esac
echo "compile_matrix: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
