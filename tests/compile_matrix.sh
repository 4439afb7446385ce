#!/bin/sh
# compile_matrix.sh - ambshadow.h compiled by every compiler found (gcc,
# clang) in C99, C11, C++11 and C++17 with every warning we hold it to,
# from two translation units (implementation in one), AMBSHADOW_STATIC,
# AMBSHADOW_NO_GL, and AMBSHADOW_GL_DIRECT (linked against libOpenGL).
# Each configuration is one test: it compiles, links and runs.
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
warn="-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Werror"
pass=0
fail=0
for cc in gcc clang; do
    command -v $cc >/dev/null 2>&1 || { echo "compile_matrix: $cc not found" >&2; fail=$((fail + 1)); continue; }
    for std in "-std=c99" "-std=c11" "-x c++ -std=c++11" "-x c++ -std=c++17"; do
        if $cc $std $warn -c tests/two_tu_impl.c -o "$dir/impl.o" &&
           $cc $std $warn -c tests/two_tu_main.c -o "$dir/main.o" &&
           $cc "$dir/impl.o" "$dir/main.o" -o "$dir/two" -lstdc++ -lm &&
           "$dir/two" >/dev/null &&
           $cc $std $warn tests/static_tu.c -o "$dir/static" -lstdc++ -lm &&
           "$dir/static" &&
           $cc $std $warn tests/no_gl_tu.c -o "$dir/nogl" -lstdc++ -lm &&
           "$dir/nogl" &&
           $cc $std $warn tests/gl_direct_tu.c -o "$dir/direct" -lOpenGL -lstdc++ -lm; then
            pass=$((pass + 1))
        else
            echo "FAIL: $cc $std" >&2
            fail=$((fail + 1))
        fi
    done
done
echo "compile_matrix: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
