#!/bin/sh
# run_all.sh - runs test suites in parallel and closes with
# "N passed, N failed, N skipped".
#
# Each argument is one suite, "NAME|PROBES|COMMAND". PROBES (space separated,
# see tests/have.sh) name the tools the suite needs; when one is missing the
# suite is reported SKIPPED with the Debian package that brings it, and with
# AMBSHADOW_REQUIRE_ALL=1 (CI) a skip counts as a failure, unless what is
# missing is the machine itself (have.sh says "(no package: ...)": a CPU
# feature no install brings), which stays a skip, named. COMMAND prints its
# own "N passed, N failed" line; a suite that prints none, or exits non-zero
# with 0 failures, counts one failure. Suites run AMBSHADOW_TEST_JOBS at a
# time (default: the number of CPUs); each one's output is printed whole,
# in the order given, once all have finished.
jobs=${AMBSHADOW_TEST_JOBS:-$(getconf _NPROCESSORS_ONLN 2>/dev/null || echo 2)}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
now() { date +%s.%N 2>/dev/null | cut -c1-14; }
start=$(now)

n=0
for spec in "$@"; do
    n=$((n + 1))
    name=${spec%%|*}
    rest=${spec#*|}
    probes=${rest%%|*}
    cmd=${rest#*|}
    echo "$name" >"$tmp/$n.name"
    need=""
    for p in $probes; do
        # each probe runs once per call
        if [ ! -f "$tmp/probe_$p" ]; then
            if sh tests/have.sh "$p" >"$tmp/probe_$p.pkg" 2>/dev/null; then : >"$tmp/probe_$p"
            else echo "missing $(cat "$tmp/probe_$p.pkg")" >"$tmp/probe_$p"; fi
        fi
        [ -s "$tmp/probe_$p" ] && need="$need $p ($(cat "$tmp/probe_$p.pkg"))" &&
            case $(cat "$tmp/probe_$p.pkg") in "(no package:"*) ;; *) : >"$tmp/$n.tool" ;; esac
    done
    if [ -n "$need" ]; then echo "$need" >"$tmp/$n.skip"; else printf '%s\n' "$cmd" >"$tmp/$n.cmd"; fi
done

# Run every command; a line as each one ends, so a long run shows progress.
ls "$tmp"/*.cmd 2>/dev/null | xargs -n 1 -P "$jobs" sh -c '
    [ -n "$1" ] || exit 0
    base=${1%.cmd}; t0=$(date +%s.%N | cut -c1-14)
    sh "$1" >"$base.out" 2>&1; echo $? >"$base.rc"
    t1=$(date +%s.%N | cut -c1-14)
    awk -v a="$t0" -v b="$t1" "BEGIN { printf \"%.1f\", b - a }" >"$base.time"
    echo "  ... $(cat "$base.name") done ($(cat "$base.time") s)"' sh

total_pass=0
total_fail=0
total_skip=0
status=0
i=0
while [ "$i" -lt "$n" ]; do
    i=$((i + 1))
    name=$(cat "$tmp/$i.name")
    if [ -f "$tmp/$i.skip" ]; then
        total_skip=$((total_skip + 1))
        if [ "${AMBSHADOW_REQUIRE_ALL:-0}" = 1 ] && [ -f "$tmp/$i.tool" ]; then
            echo "$name: FAILED: skipping is not allowed here (AMBSHADOW_REQUIRE_ALL=1); missing:$(cat "$tmp/$i.skip")"
            total_fail=$((total_fail + 1))
            status=1
        else
            echo "$name: SKIPPED, missing:$(cat "$tmp/$i.skip")"
        fi
        continue
    fi
    out=$(cat "$tmp/$i.out")
    rc=$(cat "$tmp/$i.rc")
    printf '%s\n' "$out"
    line=$(printf '%s\n' "$out" | grep -E '[0-9]+ passed, [0-9]+ failed' | tail -n 1)
    if [ -z "$line" ]; then
        echo "run_all: $name printed no result line (exit $rc)"
        total_fail=$((total_fail + 1))
        status=1
        continue
    fi
    p=$(printf '%s' "$line" | grep -oE '[0-9]+ passed' | grep -oE '[0-9]+')
    f=$(printf '%s' "$line" | grep -oE '[0-9]+ failed' | grep -oE '[0-9]+')
    total_pass=$((total_pass + p))
    total_fail=$((total_fail + f))
    if [ "$rc" -ne 0 ]; then
        status=1
        if [ "$f" -eq 0 ]; then echo "run_all: $name exited $rc"; total_fail=$((total_fail + 1)); fi
    fi
done
[ "$total_fail" -eq 0 ] || status=1
[ "$total_skip" -eq 0 ] || [ "${AMBSHADOW_REQUIRE_ALL:-0}" = 1 ] ||
    echo "Skipped suites need the packages (or the CPU) named above; docs/testing.md has the line that brings them all."
echo "$total_pass passed, $total_fail failed, $total_skip skipped ($(awk -v a="$start" -v b="$(now)" 'BEGIN { printf "%.0f", b - a }') s)"
exit $status
