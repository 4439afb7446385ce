#!/bin/sh
# test_docs_current.sh - the committed docs/ are what the sources build:
#   glsl: docs/glsl/*.vert|frag against build/dump_glsl's output now;
#   web:  docs/web/index.{html,js,wasm} against what `make web` built.
# One test a file; a difference says to run `make docs` (or `make glsl`).
# usage: tests/test_docs_current.sh glsl|web [BUILD_DIR]
what=$1
b=${2:-build}
pass=0
fail=0
same() { # same COMMITTED BUILT
    if cmp -s "$1" "$2"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: $1 is not what the sources build ($2); run make $fix" >&2; fi
}
case $what in
glsl)
    fix=glsl
    dir=$(mktemp -d)
    trap 'rm -rf "$dir"' EXIT
    "$b/dump_glsl" "$dir" >/dev/null || { echo "test_docs_glsl: 0 passed, 1 failed"; exit 1; }
    for f in "$dir"/*; do same "docs/glsl/$(basename "$f")" "$f"; done
    for f in docs/glsl/*.vert docs/glsl/*.frag; do # none the header no longer has
        [ -e "$dir/$(basename "$f")" ] || { fail=$((fail + 1)); echo "FAIL: $f: no such shader now; run make glsl" >&2; }
    done ;;
web)
    fix=docs
    for f in index.html index.js index.wasm; do same "docs/web/$f" "$b/web/$f"; done ;;
*)
    echo "usage: test_docs_current.sh glsl|web [BUILD_DIR]" >&2
    exit 2 ;;
esac
echo "test_docs_$what: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
