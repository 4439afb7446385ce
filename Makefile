# ambshadow - `make` builds and runs the scene example (PNGs into build/),
# `make test` builds and runs every test, `make docs` refreshes docs/*.png,
# `make fuzz` fuzzes for longer, `make bench` times the fast paths,
# `make examples` builds every example.
CC      ?= cc
CFLAGS  ?= -std=c99 -O2
WARN    := -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Werror
SAN     := -O1 -g -fsanitize=address,undefined -fno-sanitize-recover=all
B       := build
HDR     := ambshadow.h
EX_HDR  := examples/image_io.h examples/scene_build.h

.PHONY: all test docs clean examples fuzz bench

all: $(B)/scene $(B)/ambshadow_cli
	$(B)/scene $(B)

$(B):
	mkdir -p $(B)

# The examples use the header's strict warnings too, minus -Wconversion
# (their pixel arithmetic is not the library's to hold to it).
$(B)/scene: examples/scene.c $(HDR) $(EX_HDR) | $(B)
	$(CC) $(CFLAGS) -Wall -Wextra -Wpedantic -Werror $< -o $@ -lm

$(B)/ambshadow_cli: examples/ambshadow_cli.c $(HDR) $(EX_HDR) | $(B)
	$(CC) $(CFLAGS) -Wall -Wextra -Wpedantic -Werror $< -o $@ -lm

$(B)/test_cpu: tests/test_cpu.c tests/test.h $(HDR) | $(B)
	$(CC) $(CFLAGS) $(WARN) -Wno-conversion $< -o $@ -lm

$(B)/test_cpu_nosimd: tests/test_cpu.c tests/test.h $(HDR) | $(B)
	$(CC) $(CFLAGS) -DAMBSHADOW_NO_SIMD $(WARN) -Wno-conversion $< -o $@ -lm

$(B)/test_cpu_san: tests/test_cpu.c tests/test.h $(HDR) | $(B)
	$(CC) -std=c99 $(SAN) -Wall -Wextra -Werror $< -o $@ -lm

$(B)/ambshadow_cli_san: examples/ambshadow_cli.c $(HDR) $(EX_HDR) | $(B)
	$(CC) -std=c99 $(SAN) -Wall -Wextra -Werror $< -o $@ -lm

$(B)/test_image_io: tests/test_image_io.c tests/test.h examples/image_io.h | $(B)
	$(CC) -std=c99 $(SAN) -Wall -Wextra -Werror $< -o $@

$(B)/dump_glsl: tests/dump_glsl.c $(HDR) | $(B)
	$(CC) $(CFLAGS) -Wall -Wextra -Wpedantic -Werror $< -o $@ -lm

# The GL tests and examples link libEGL (Mesa's llvmpipe where there is no GPU).
$(B)/test_gl: tests/test_gl.c tests/test.h $(HDR) examples/egl_headless.h examples/scene_build.h | $(B)
	$(CC) $(CFLAGS) -Wall -Wextra -Wpedantic -Werror $< -o $@ -lEGL -lm

# Under ASan + UBSan too. Leak checking is off for this one only: Mesa's
# driver leaks a few small blocks of its own (224 bytes here) and is unloaded
# by exit, so LeakSanitizer can neither name nor suppress them; valgrind
# (tests/valgrind.supp) checks the GL tests for leaks instead.
$(B)/test_gl_san: tests/test_gl.c tests/test.h $(HDR) examples/egl_headless.h examples/scene_build.h | $(B)
	$(CC) -std=c99 $(SAN) -Wall -Wextra -Werror $< -o $@ -lEGL -lm

$(B)/test_cpu_vg: tests/test_cpu.c tests/test.h $(HDR) | $(B)
	$(CC) -std=c99 -O1 -g -Wall -Wextra -Werror $< -o $@ -lm

$(B)/test_gl_vg: tests/test_gl.c tests/test.h $(HDR) examples/egl_headless.h examples/scene_build.h | $(B)
	$(CC) -std=c99 -O1 -g -Wall -Wextra -Werror $< -o $@ -lEGL -lm

$(B)/gl_headless: examples/gl_headless.c $(HDR) $(EX_HDR) examples/egl_headless.h | $(B)
	$(CC) $(CFLAGS) -Wall -Wextra -Wpedantic -Werror $< -o $@ -lEGL -lm

# The windowed demo, where pkg-config finds GLFW.
GLFW_LIBS := $(shell pkg-config --libs glfw3 2>/dev/null)
GL_DEMO   := $(if $(GLFW_LIBS),$(B)/gl_demo)
$(B)/gl_demo: examples/gl_demo.c $(HDR) examples/scene_build.h | $(B)
	$(CC) $(CFLAGS) -Wall -Wextra -Wpedantic -Werror $(shell pkg-config --cflags glfw3) $< -o $@ $(GLFW_LIBS) -lm

examples: $(B)/scene $(B)/ambshadow_cli $(B)/gl_headless $(GL_DEMO)

TEST_BINS := $(B)/test_cpu $(B)/test_cpu_nosimd $(B)/test_image_io $(B)/test_cpu_san $(B)/ambshadow_cli $(B)/ambshadow_cli_san $(B)/scene \
             $(B)/dump_glsl $(B)/test_gl $(B)/test_gl_san $(B)/test_cpu_vg $(B)/test_gl_vg $(B)/gl_headless $(GL_DEMO)
VALGRIND := valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect,possible

test: $(TEST_BINS)
	@sh tests/run_all.sh \
	    "$(B)/test_cpu" \
	    "$(B)/test_cpu_nosimd test_cpu_no_simd" \
	    "$(B)/test_cpu_san test_cpu_asan_ubsan" \
	    "sh tests/compile_matrix.sh" \
	    "sh tests/test_cli.sh $(B)/ambshadow_cli_san" \
	    "sh tests/test_scene.sh $(B)/scene" \
	    "$(B)/test_image_io" \
	    "sh tests/test_glsl.sh $(B)/dump_glsl" \
	    "$(B)/test_gl" \
	    "ASAN_OPTIONS=detect_leaks=0 $(B)/test_gl_san test_gl_asan_ubsan" \
	    "$(VALGRIND) $(B)/test_cpu_vg test_cpu_valgrind" \
	    "sh tests/test_cli.sh tests/valgrind_cli.sh test_cli_valgrind" \
	    "$(VALGRIND) --keep-debuginfo=yes --suppressions=tests/valgrind.supp $(B)/test_gl_vg test_gl_valgrind" \
	    "sh tests/test_gl_headless.sh $(B)/gl_headless" \
	    "sh tests/test_fuzz.sh $(B) 10"

# Longer fuzzing (FUZZ_SECONDS per target); new finds stay in build/corpus_*;
# merge the interesting ones into tests/corpus/ with -merge=1.
FUZZ_SECONDS ?= 300
fuzz: | $(B)
	sh tests/test_fuzz.sh $(B) $(FUZZ_SECONDS)

# Benchmarks (not tests): the fast paths against the reference, medians.
$(B)/bench_ambient: bench/bench_ambient.c $(HDR) examples/scene_build.h | $(B)
	$(CC) $(CFLAGS) -Wall -Wextra -Wpedantic -Werror $< -o $@ -lm
$(B)/bench_ambient_scalar: bench/bench_ambient.c $(HDR) examples/scene_build.h | $(B)
	$(CC) $(CFLAGS) -DAMBSHADOW_NO_SIMD -Wall -Wextra -Wpedantic -Werror $< -o $@ -lm
bench: $(B)/bench_ambient $(B)/bench_ambient_scalar
	$(B)/bench_ambient
	$(B)/bench_ambient_scalar

docs: $(B)/scene $(B)/gl_headless
	mkdir -p docs
	$(B)/scene docs
	$(B)/gl_headless docs/gl_final.png

clean:
	rm -rf $(B)
