#!/bin/sh
# test_fuzz.sh - the fuzz targets (pnm: the image reader; params: every
# parameter; plans: caller-edited plans) in make check: the regression corpus
# (tests/corpus/) replayed under AddressSanitizer + UBSan with the plain
# driver, then a short bounded libFuzzer run of each target (clang with
# libclang-rt: .ci/run installs it). `make fuzz` runs them for longer.
# usage: test_fuzz.sh BUILD_DIR [SECONDS]
b=${1:-build}
secs=${2:-10}
pass=0
fail=0
san="-g -O1 -fsanitize=address,undefined -fno-sanitize-recover=all"
for t in pnm params plans; do
    # the corpus in each build the library has on this machine: the default
    # (vector kernels, dispatched), without AVX-512, and scalar
    for build in "" "-DAMBSHADOW_NO_AVX512" "-DAMBSHADOW_NO_SIMD"; do
        [ "$t" = pnm ] && [ -n "$build" ] && continue # the reader has no kernels
        if ${CC:-cc} -std=c99 $san $build tests/fuzz/fuzz_$t.c tests/fuzz/fuzz_main.c -o "$b/replay_$t" -lm &&
           "$b/replay_$t" "tests/corpus/$t" >/dev/null; then
            pass=$((pass + 1))
        else
            fail=$((fail + 1)); echo "FAIL: corpus replay of fuzz_$t ${build:-(default build)}" >&2
        fi
    done
    if ! clang $san -fsanitize=fuzzer tests/fuzz/fuzz_$t.c -o "$b/fuzz_$t" -lm 2>"$b/fuzz_$t.log"; then
        fail=$((fail + 1)); echo "FAIL: cannot build fuzz_$t with libFuzzer (clang, libclang-rt-14-dev): $(head -n 3 "$b/fuzz_$t.log")" >&2
        continue
    fi
    mkdir -p "$b/corpus_$t"
    if "$b/fuzz_$t" -max_total_time="$secs" -timeout=10 "$b/corpus_$t" "tests/corpus/$t" >"$b/fuzz_$t.log" 2>&1; then
        pass=$((pass + 1))
        echo "fuzz_$t: $(grep -E '^Done' "$b/fuzz_$t.log")"
    else
        fail=$((fail + 1)); echo "FAIL: fuzz_$t found a crash:" >&2; tail -n 30 "$b/fuzz_$t.log" >&2
    fi
done
echo "test_fuzz: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
