#!/bin/sh
# have.sh PROBE - exits 0 when this machine has what PROBE names; otherwise
# prints the Debian package(s) that bring it and exits 1. run_all.sh uses
# it to report a test as skipped (never passed) when its tool is missing.
# Probes build into ${B:-build}/probe/.
b=${B:-build}/probe
mkdir -p "$b"
cc=${CC:-cc}
missing() { echo "$1"; exit 1; }
has() { command -v "$1" >/dev/null 2>&1; }
case $1 in
    egl)  # a GL 3.3 core context through EGL (a GPU's driver or Mesa's llvmpipe)
        pkgs="libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri"
        $cc tests/probe_egl.c -o "$b/egl" -lEGL >/dev/null 2>&1 && "$b/egl" >/dev/null 2>&1 || missing "$pkgs" ;;
    opengl)  # libOpenGL to link AMBSHADOW_GL_DIRECT against
        printf 'int main(void){return 0;}\n' >"$b/ogl.c"
        $cc "$b/ogl.c" -o "$b/ogl" -lOpenGL >/dev/null 2>&1 || missing libopengl-dev ;;
    glslang) has glslangValidator || missing glslang-tools ;;
    x86_64) [ "$(uname -m)" = x86_64 ] || missing "(no package: an x86-64 CPU)" ;;
    avx2)  # an x86-64 CPU with AVX2, and a compiler that targets it
        printf 'int main(void){return !__builtin_cpu_supports("avx2");}\n' >"$b/avx2.c"
        [ "$(uname -m)" = x86_64 ] && $cc -mavx2 "$b/avx2.c" -o "$b/avx2" >/dev/null 2>&1 && "$b/avx2" ||
            missing "(no package: an x86-64 CPU with AVX2)" ;;
    avx512)  # an x86-64 CPU with AVX-512 F and BW, and a compiler that targets them
        printf 'int main(void){return !(__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw"));}\n' >"$b/avx512.c"
        [ "$(uname -m)" = x86_64 ] && $cc -mavx512bw "$b/avx512.c" -o "$b/avx512" >/dev/null 2>&1 && "$b/avx512" ||
            missing "(no package: an x86-64 CPU with AVX-512BW)" ;;
    valgrind) has valgrind || missing valgrind ;;
    sanitizers)  # ASan + UBSan with the default compiler
        printf 'int main(void){return 0;}\n' >"$b/san.c"
        $cc -fsanitize=address,undefined "$b/san.c" -o "$b/san" >/dev/null 2>&1 && "$b/san" || missing "libasan8 libubsan1" ;;
    libfuzzer)
        printf 'int LLVMFuzzerTestOneInput(const unsigned char *d, unsigned long n){(void)d;(void)n;return 0;}\n' >"$b/fz.c"
        has clang && clang -fsanitize=fuzzer "$b/fz.c" -o "$b/fz" >/dev/null 2>&1 || missing "clang libclang-rt-14-dev" ;;
    compilers)  # the compile matrix: gcc and clang, C and C++
        has gcc && has g++ && has clang || missing "gcc g++ clang" ;;
    glfw) pkg-config --exists glfw3 2>/dev/null || missing "libglfw3-dev pkg-config" ;;
    sdl2) pkg-config --exists sdl2 2>/dev/null || missing "libsdl2-dev pkg-config" ;;
    xvfb) has xvfb-run && has Xvfb && has xauth || missing "xvfb xauth" ;;
    aarch64)  # AArch64 cross build run under qemu-user
        printf 'int main(void){return 0;}\n' >"$b/a64.c"
        has qemu-aarch64 && aarch64-linux-gnu-gcc "$b/a64.c" -o "$b/a64" >/dev/null 2>&1 &&
            qemu-aarch64 -L /usr/aarch64-linux-gnu "$b/a64" ||
            missing "gcc-aarch64-linux-gnu libc6-dev-arm64-cross qemu-user" ;;
    armv7)  # 32-bit ARM (NEON without AArch64's float division) cross build run under qemu-user
        printf 'int main(void){return 0;}\n' >"$b/a32.c"
        has qemu-arm && arm-linux-gnueabihf-gcc "$b/a32.c" -o "$b/a32" >/dev/null 2>&1 &&
            qemu-arm -L /usr/arm-linux-gnueabihf "$b/a32" ||
            missing "gcc-arm-linux-gnueabihf libc6-dev-armhf-cross qemu-user" ;;
    emscripten)  # emcc, and node to run what it builds
        printf 'int main(void){return 0;}\n' >"$b/em.c"
        has node && NODE_PATH=/usr/share/nodejs emcc "$b/em.c" -o "$b/em.js" >/dev/null 2>&1 || missing "emscripten nodejs" ;;
    chromium)  # headless Chromium driven by puppeteer-core (no browser download)
        has chromium && has node && [ -d tests/web/node_modules/puppeteer-core ] ||
            missing "chromium nodejs, then: npm ci --prefix tests/web" ;;
    *) echo "have.sh: unknown probe '$1'" >&2; exit 2 ;;
esac
exit 0
