#!/bin/sh
# The sample sets in ambshadow.h are exactly what tools/gen_samples.c prints.
# usage: test_samples.sh BUILD_DIR
B=${1:-build}
name=test_samples
mkdir -p "$B"
${CC:-cc} -std=c99 -O2 tools/gen_samples.c -o "$B/gen_samples" -lm || { echo "$name: 0 passed, 1 failed"; exit 1; }
"$B/gen_samples" > "$B/samples_generated.txt"
# the header's copy: from the first set's line to the end of the seventh
awk '/^static const float ambs__set4\[/ { on = 1 } on { print } on && /^};$/ && ++sets == 7 { exit }' \
    ambshadow.h > "$B/samples_in_header.txt"
if [ -s "$B/samples_generated.txt" ] && cmp -s "$B/samples_generated.txt" "$B/samples_in_header.txt"; then
    echo "$name: 1 passed, 0 failed"
else
    diff "$B/samples_generated.txt" "$B/samples_in_header.txt" | head -20
    echo "$name: 0 passed, 1 failed"
    exit 1
fi
