# ambshadow
#   make            builds and runs the scene example (PNGs into build/)
#   make test       the tests that prove the library, in about a minute; a
#                   suite whose tool is missing is reported as skipped
#   make check      everything: + sanitizers, valgrind, compile matrix, fuzz
#                   replay and a short fuzz run, the AArch64 build under qemu
#                   and under emscripten (node, and WebGL2 in headless Chromium)
#   make web        the WebGL2 demo page into build/web/ (emscripten)
#   make examples   every example;  make docs  refreshes docs/ (pictures, web page)
#   make bench      times the CPU and GL paths and every quality level's speed against
#                   its error into docs/bench.md and docs/speed_vs_error.svg;  make fuzz  fuzzes longer
CC      ?= cc
CFLAGS  ?= -std=c99 -O2
# The header itself is held to -Wshadow -Wconversion as well (the compile
# matrix); tests and examples leave out -Wconversion, their pixel arithmetic
# is not the library's to hold to it.
WARN    := -Wall -Wextra -Wpedantic -Wshadow -Werror
SAN     := -std=c99 -O1 -g -fsanitize=address,undefined -fno-sanitize-recover=all
VGFLAGS := -std=c99 -O1 -g
B       := build
DEPS    := ambshadow.h $(wildcard examples/*.h) tests/test.h $(wildcard tests/cpu/*.c)
LIBS     = -lm
EGL_PROGRAMS := test_gl gl_headless
$(foreach v,/ /san/ /vg/,$(foreach p,$(EGL_PROGRAMS),$(B)$(v)$(p))): LIBS = -lEGL -lm
$(foreach v,/ /san/ /vg/ /nosimd/,$(B)$(v)soft_game): LIBS = -lpthread -lm
$(B)/test_stack: LIBS = -lpthread -lm

.PHONY: all test check docs clean examples fuzz bench web glsl

all: $(B)/scene $(B)/ambshadow_cli
	$(B)/scene $(B)

# Every test and example program, from tests/NAME.c or examples/NAME.c, in
# these builds: build/NAME (CFLAGS; on x86-64 SSE2 with AVX2 picked at run
# time, and AVX-512BW where the CPU has it), build/nosimd/NAME (scalar),
# build/sse2/NAME (no run-time dispatch), build/avx2/NAME (-mavx2, no
# AVX-512), build/avx512/NAME (-mavx512bw), build/san/NAME (ASan + UBSan),
# build/vg/NAME (for valgrind). The test_cpu builds check which kernels they ran.
define program_rules
$(B)/$(1)%: $(2)/%.c $(DEPS)
	@mkdir -p $$(@D)
	$$(CC) $(3) $$(WARN) $$< -o $$@ $$(LIBS)
endef
$(foreach d,tests examples,$(eval $(call program_rules,,$(d),$$(CFLAGS))))
$(foreach d,tests examples,$(eval $(call program_rules,nosimd/,$(d),$$(CFLAGS) -DAMBSHADOW_NO_SIMD -DAMBS_TEST_EXPECT_PATH='"scalar"')))
$(foreach d,tests examples,$(eval $(call program_rules,sse2/,$(d),$$(CFLAGS) -DAMBSHADOW_NO_RUNTIME_DISPATCH -DAMBS_TEST_EXPECT_PATH='"sse2"')))
$(foreach d,tests examples,$(eval $(call program_rules,avx2/,$(d),$$(CFLAGS) -mavx2 -DAMBSHADOW_NO_AVX512 -DAMBS_TEST_EXPECT_PATH='"avx2"')))
$(foreach d,tests examples,$(eval $(call program_rules,avx512/,$(d),$$(CFLAGS) -mavx512bw -DAMBS_TEST_EXPECT_PATH='"avx512bw"')))
$(foreach d,tests examples,$(eval $(call program_rules,san/,$(d),$$(SAN))))
$(foreach d,tests examples,$(eval $(call program_rules,vg/,$(d),$$(VGFLAGS))))

# The same CPU tests cross-compiled for AArch64, run under qemu-user.
$(B)/aarch64/test_cpu: tests/test_cpu.c $(DEPS)
	@mkdir -p $(@D)
	aarch64-linux-gnu-gcc $(CFLAGS) -DAMBS_TEST_EXPECT_PATH='"neon"' $(WARN) $< -o $@ -lm
$(B)/armv7/test_cpu: tests/test_cpu.c $(DEPS)
	@mkdir -p $(@D)
	arm-linux-gnueabihf-gcc $(CFLAGS) -mfpu=neon -DAMBS_TEST_EXPECT_PATH='"neon"' $(WARN) $< -o $@ -lm

# emscripten: the CPU tests as wasm for node (plain, and with SIMD128), the
# GL tests and the demo page for a browser's WebGL2. NODE_PATH lets Debian's
# emcc find its own acorn at -O2.
EMCC    := NODE_PATH=/usr/share/nodejs emcc
EMFLAGS := -std=c99 -O2 -sALLOW_MEMORY_GROWTH=1 -lm
WEBGL   := -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2 -sMINIFY_HTML=0
$(B)/wasm/test_cpu.js: WASM_TARGET = -DAMBS_TEST_EXPECT_PATH='"scalar"'
$(B)/wasm/test_cpu_simd128.js: WASM_TARGET = -msimd128 -DAMBS_TEST_EXPECT_PATH='"wasm-simd128"'
$(B)/wasm/test_cpu.js $(B)/wasm/test_cpu_simd128.js: tests/test_cpu.c $(DEPS)
	@mkdir -p $(@D)
	$(EMCC) $(WASM_TARGET) $(WARN) $< -o $@ $(EMFLAGS) -sEXIT_RUNTIME=1 -sWASM_ASYNC_COMPILATION=0 -sENVIRONMENT=node
# The wasm CPU path timed in node (make bench), plain and SIMD128.
$(B)/wasm/bench_wasm_simd128.js: WASM_TARGET = -msimd128
$(B)/wasm/bench_wasm.js $(B)/wasm/bench_wasm_simd128.js: bench/bench_wasm.c bench/bench_common.h $(DEPS)
	@mkdir -p $(@D)
	$(EMCC) $(WASM_TARGET) $(WARN) $< -o $@ $(EMFLAGS) -sEXIT_RUNTIME=1 -sWASM_ASYNC_COMPILATION=0 -sENVIRONMENT=node
$(B)/web/test_gl.html: tests/test_gl.c $(DEPS)
	@mkdir -p $(@D)
	$(EMCC) $(WARN) -Wno-pedantic $< -o $@ $(EMFLAGS) $(WEBGL)
# The demo: SIMD128 for its CPU path; gnu99 for EM_ASM (its blit into the 2D canvas).
$(B)/web/index.html: examples/web/web_demo.c examples/web/shell.html $(DEPS)
	@mkdir -p $(@D)
	$(EMCC) -msimd128 $(WARN) -Wno-pedantic $< -o $@ $(EMFLAGS) -std=gnu99 $(WEBGL) --shell-file examples/web/shell.html \
	    -sEXPORTED_RUNTIME_METHODS=UTF8ToString
# The shortest WebGL2 program on the helpers, on emscripten's own page.
$(B)/web/minimal.html: examples/web/minimal.c $(DEPS)
	@mkdir -p $(@D)
	$(EMCC) $(WARN) -Wno-pedantic $< -o $@ $(EMFLAGS) $(WEBGL)
web: $(B)/web/index.html $(B)/web/test_gl.html $(B)/web/minimal.html

# The windowed demo and the game a user can copy, where pkg-config finds
# GLFW (the game's own drawing links libGL).
GLFW_PROGRAMS := $(B)/gl_demo $(B)/game
$(GLFW_PROGRAMS): $(B)/%: examples/%.c $(DEPS)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(WARN) $$(pkg-config --cflags glfw3) $< -o $@ $$(pkg-config --libs glfw3) -lGL -lm

# The software-rendered game in a window, where pkg-config finds SDL2.
$(B)/soft_game_sdl: examples/soft_game.c $(DEPS)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(WARN) -DSOFT_GAME_SDL $$(pkg-config --cflags sdl2) $< -o $@ $$(pkg-config --libs sdl2) -lpthread -lm

examples: $(B)/scene $(B)/ambshadow_cli $(B)/gl_headless $(B)/soft_game $(if $(shell pkg-config --libs glfw3 2>/dev/null),$(GLFW_PROGRAMS)) \
          $(if $(shell pkg-config --libs sdl2 2>/dev/null),$(B)/soft_game_sdl)

# Suites: "NAME|PROBES|COMMAND" (tests/run_all.sh). A suite needing an
# optional tool builds its program itself, so `make test` never fails for
# want of a library; tests/have.sh names the package that brings it.
SUB      := $(MAKE) -s --no-print-directory MAKEFLAGS=
VALGRIND := valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect,possible
CORE     := $(B)/test_cpu $(B)/nosimd/test_cpu $(B)/test_image_io $(B)/ambshadow_cli $(B)/scene $(B)/dump_glsl
TEST_SUITES := \
    "test_cpu||$(B)/test_cpu" \
    "test_cpu_no_simd||$(B)/nosimd/test_cpu test_cpu_no_simd" \
    "test_cpu_sse2|x86_64|$(SUB) $(B)/sse2/test_cpu && $(B)/sse2/test_cpu test_cpu_sse2" \
    "test_cpu_avx2|avx2|$(SUB) $(B)/avx2/test_cpu && $(B)/avx2/test_cpu test_cpu_avx2" \
    "test_cpu_avx512|avx512|$(SUB) $(B)/avx512/test_cpu && $(B)/avx512/test_cpu test_cpu_avx512" \
    "test_samples||sh tests/test_samples.sh $(B)" \
    "test_cli||sh tests/test_cli.sh $(B)/ambshadow_cli" \
    "test_scene||sh tests/test_scene.sh $(B)/scene" \
    "test_image_io||$(B)/test_image_io" \
    "test_glsl|glslang|sh tests/test_glsl.sh $(B)/dump_glsl" \
    "test_docs_glsl||sh tests/test_docs_current.sh glsl $(B)" \
    "test_gl|egl|$(SUB) $(B)/test_gl && $(B)/test_gl" \
    "test_gl_headless|egl|$(SUB) $(B)/gl_headless && sh tests/test_gl_headless.sh $(B)/gl_headless" \
    "test_soft_game||$(SUB) $(B)/soft_game && sh tests/test_soft_game.sh $(B)/soft_game" \
    "test_stack||$(SUB) $(B)/test_stack && $(B)/test_stack" \
    "test_readme||sh tests/test_readme.sh cpu" \
    "test_header_names||sh tests/test_header_names.sh"
CHECK_SUITES := \
    "compile_matrix|compilers opengl|sh tests/compile_matrix.sh" \
    "test_cpu_clang_fma|compilers avx2|mkdir -p $(B)/clang && clang $(CFLAGS) -mavx2 -mfma $(WARN) tests/test_cpu.c -o $(B)/clang/test_cpu -lm && $(B)/clang/test_cpu test_cpu_clang_fma" \
    "test_cpu_asan_ubsan|sanitizers|$(SUB) $(B)/san/test_cpu && $(B)/san/test_cpu test_cpu_asan_ubsan" \
    "test_image_io_asan_ubsan|sanitizers|$(SUB) $(B)/san/test_image_io && $(B)/san/test_image_io test_image_io_asan_ubsan" \
    "test_cli_asan_ubsan|sanitizers|$(SUB) $(B)/san/ambshadow_cli && sh tests/test_cli.sh $(B)/san/ambshadow_cli test_cli_asan_ubsan" \
    "test_gl_asan_ubsan|egl sanitizers|$(SUB) $(B)/san/test_gl && ASAN_OPTIONS=detect_leaks=0 $(B)/san/test_gl test_gl_asan_ubsan" \
    "test_cpu_valgrind|valgrind|$(SUB) $(B)/vg/test_cpu && $(VALGRIND) $(B)/vg/test_cpu test_cpu_valgrind" \
    "test_cli_valgrind|valgrind|$(SUB) $(B)/vg/ambshadow_cli && CLI_WRAP='$(VALGRIND)' sh tests/test_cli.sh $(B)/vg/ambshadow_cli test_cli_valgrind" \
    "test_gl_valgrind|egl valgrind|$(SUB) $(B)/vg/test_gl && AMBS_TEST_QUICK=1 MESA_SHADER_CACHE_DISABLE=true $(VALGRIND) --keep-debuginfo=yes --suppressions=tests/valgrind.supp $(B)/vg/test_gl test_gl_valgrind" \
    "test_fuzz|libfuzzer sanitizers|sh tests/test_fuzz.sh $(B) 10" \
    "test_cpu_aarch64|aarch64|$(SUB) $(B)/aarch64/test_cpu && qemu-aarch64 -L /usr/aarch64-linux-gnu $(B)/aarch64/test_cpu test_cpu_aarch64" \
    "test_cpu_armv7|armv7|$(SUB) $(B)/armv7/test_cpu && qemu-arm -L /usr/arm-linux-gnueabihf $(B)/armv7/test_cpu test_cpu_armv7" \
    "gl_demo_builds|glfw|$(SUB) $(B)/gl_demo && echo 'gl_demo_builds: 1 passed, 0 failed'" \
    "test_game|glfw xvfb|$(SUB) $(B)/game && sh tests/test_game.sh $(B)/game" \
    "test_readme_windowed|glfw sdl2|sh tests/test_readme.sh windowed" \
    "test_soft_game_sdl|sdl2|$(SUB) $(B)/soft_game $(B)/soft_game_sdl && sh tests/test_soft_game.sh $(B)/soft_game $(B)/soft_game_sdl" \
    "test_cpu_wasm|emscripten|$(SUB) $(B)/wasm/test_cpu.js && node $(B)/wasm/test_cpu.js test_cpu_wasm" \
    "test_cpu_wasm_simd128|emscripten|$(SUB) $(B)/wasm/test_cpu_simd128.js && node $(B)/wasm/test_cpu_simd128.js test_cpu_wasm_simd128" \
    "webgl2|emscripten chromium|$(SUB) web && node tests/web/browser_test.mjs $(B)/web" \
    "test_docs_web|emscripten|$(SUB) web && sh tests/test_docs_current.sh web $(B)"

test: $(CORE)
	@B=$(B) sh tests/run_all.sh $(TEST_SUITES)

check: $(CORE)
	@B=$(B) sh tests/run_all.sh $(TEST_SUITES) $(CHECK_SUITES)

# Longer fuzzing (FUZZ_SECONDS per target); new finds stay in build/corpus_*;
# merge the interesting ones into tests/corpus/ with -merge=1.
FUZZ_SECONDS ?= 300
fuzz:
	@mkdir -p $(B)
	sh tests/test_fuzz.sh $(B) $(FUZZ_SECONDS)

# Benchmarks (not tests): the CPU path against the naive transliteration
# of the seed's shader, medians, one and two threads; four builds (run-time
# dispatch: AVX-512BW or AVX2 as the CPU has them; AVX2 without AVX-512;
# SSE2 only; scalar). The bench writes docs/bench.md itself.
BENCH_LIBS := -lpthread -lm
BENCH_CPU := $(B)/bench_cpu $(B)/noavx512/bench_cpu $(B)/sse2/bench_cpu $(B)/nosimd/bench_cpu
$(B)/noavx512/bench_cpu: BENCH_BUILD = -DAMBSHADOW_NO_AVX512
$(B)/sse2/bench_cpu: BENCH_BUILD = -DAMBSHADOW_NO_RUNTIME_DISPATCH
$(B)/nosimd/bench_cpu: BENCH_BUILD = -DAMBSHADOW_NO_SIMD
$(BENCH_CPU): bench/bench_cpu.c bench/bench_common.h bench/bench_worker.h $(DEPS)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(BENCH_BUILD) -DBENCH_FLAGS='"$(strip $(CFLAGS) $(BENCH_BUILD))"' $(WARN) $< -o $@ $(BENCH_LIBS)
# The GL passes against the seed's shader, where a headless EGL context opens.
$(B)/bench_gl: bench/bench_gl.c bench/bench_common.h $(DEPS)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(WARN) $< -o $@ -lEGL -lm
# Speed against error: every quality variant, three maps, three sizes; it
# draws docs/speed_vs_error.svg too.
$(B)/bench_quality: bench/bench_quality.c bench/bench_common.h bench/bench_worker.h $(DEPS)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(WARN) $< -o $@ $(BENCH_LIBS)
bench: $(BENCH_CPU) $(B)/bench_quality
	@mkdir -p docs
	{ $(B)/bench_cpu --header && $(B)/noavx512/bench_cpu && $(B)/sse2/bench_cpu && $(B)/nosimd/bench_cpu && $(B)/bench_quality 7 docs/speed_vs_error.svg && \
	  if B=$(B) sh tests/have.sh egl >/dev/null; then $(SUB) $(B)/bench_gl && $(B)/bench_gl; \
	  else echo; echo "GL passes: not measured (no EGL context: $$(B=$(B) sh tests/have.sh egl))"; fi; \
	  if B=$(B) sh tests/have.sh emscripten >/dev/null; then $(SUB) $(B)/wasm/bench_wasm.js $(B)/wasm/bench_wasm_simd128.js && \
	    node $(B)/wasm/bench_wasm_simd128.js --header && node $(B)/wasm/bench_wasm.js; \
	  else echo; echo "WebAssembly: not measured (needs $$(B=$(B) sh tests/have.sh emscripten))"; fi; } | tee docs/bench.md

# The pictures, and a servable copy of the web page with its screenshot
# (taken by the browser test).
# docs/glsl/: every shader's text for GLSL 3.30 and ES 3.00, from the
# header's own strings (test_docs_glsl holds the copy to them).
glsl: $(B)/dump_glsl
	mkdir -p docs/glsl
	rm -f docs/glsl/*.vert docs/glsl/*.frag
	$(B)/dump_glsl docs/glsl >/dev/null

docs: $(B)/scene $(B)/gl_headless web glsl
	mkdir -p docs/web
	$(B)/scene docs
	$(B)/gl_headless docs/gl_final.png
	node tests/web/browser_test.mjs $(B)/web
	cp $(B)/web/index.html $(B)/web/index.js $(B)/web/index.wasm docs/web/
	cp $(B)/web/screenshot.png docs/web_demo.png

clean:
	rm -rf $(B)
