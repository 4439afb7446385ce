#!/bin/sh
# run_all.sh - runs each test command given as an argument, echoes its
# output, and closes with the sum of their "N passed, N failed" lines.
# Exits non-zero if any suite failed or printed no count.
total_pass=0
total_fail=0
status=0
for t in "$@"; do
    out=$(sh -c "$t" 2>&1)
    rc=$?
    printf '%s\n' "$out"
    line=$(printf '%s\n' "$out" | grep -E '[0-9]+ passed, [0-9]+ failed' | tail -n 1)
    if [ -z "$line" ]; then
        echo "run_all: '$t' printed no result line (exit $rc)"
        total_fail=$((total_fail + 1))
        status=1
        continue
    fi
    p=$(printf '%s' "$line" | grep -oE '[0-9]+ passed' | grep -oE '[0-9]+')
    f=$(printf '%s' "$line" | grep -oE '[0-9]+ failed' | grep -oE '[0-9]+')
    total_pass=$((total_pass + p))
    total_fail=$((total_fail + f))
    if [ "$rc" -ne 0 ]; then status=1; fi
    if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then total_fail=$((total_fail + 1)); fi
done
echo "$total_pass passed, $total_fail failed"
exit $status
