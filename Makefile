# ambshadow - `make` builds and runs the scene example (PNGs into build/),
# `make test` builds and runs every test, `make docs` refreshes docs/*.png.
CC      ?= cc
CFLAGS  ?= -std=c99 -O2
WARN    := -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Werror
SAN     := -O1 -g -fsanitize=address,undefined -fno-sanitize-recover=all
B       := build
HDR     := ambshadow.h
EX_HDR  := examples/image_io.h examples/scene_build.h

.PHONY: all test docs clean examples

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

$(B)/test_cpu_san: tests/test_cpu.c tests/test.h $(HDR) | $(B)
	$(CC) -std=c99 $(SAN) -Wall -Wextra -Werror $< -o $@ -lm

$(B)/ambshadow_cli_san: examples/ambshadow_cli.c $(HDR) $(EX_HDR) | $(B)
	$(CC) -std=c99 $(SAN) -Wall -Wextra -Werror $< -o $@ -lm

$(B)/dump_glsl: tests/dump_glsl.c $(HDR) | $(B)
	$(CC) $(CFLAGS) -Wall -Wextra -Wpedantic -Werror $< -o $@ -lm

# The GL tests and examples link libEGL (Mesa's llvmpipe where there is no GPU).
$(B)/test_gl: tests/test_gl.c tests/test.h $(HDR) examples/egl_headless.h examples/scene_build.h | $(B)
	$(CC) $(CFLAGS) -Wall -Wextra -Wpedantic -Werror $< -o $@ -lEGL -lm

$(B)/gl_headless: examples/gl_headless.c $(HDR) $(EX_HDR) examples/egl_headless.h | $(B)
	$(CC) $(CFLAGS) -Wall -Wextra -Wpedantic -Werror $< -o $@ -lEGL -lm

# The windowed demo, where pkg-config finds GLFW.
GLFW_LIBS := $(shell pkg-config --libs glfw3 2>/dev/null)
GL_DEMO   := $(if $(GLFW_LIBS),$(B)/gl_demo)
$(B)/gl_demo: examples/gl_demo.c $(HDR) examples/scene_build.h | $(B)
	$(CC) $(CFLAGS) -Wall -Wextra -Wpedantic -Werror $(shell pkg-config --cflags glfw3) $< -o $@ $(GLFW_LIBS) -lm

examples: $(B)/scene $(B)/ambshadow_cli $(B)/gl_headless $(GL_DEMO)

TEST_BINS := $(B)/test_cpu $(B)/test_cpu_san $(B)/ambshadow_cli $(B)/ambshadow_cli_san $(B)/scene \
             $(B)/dump_glsl $(B)/test_gl $(B)/gl_headless $(GL_DEMO)

test: $(TEST_BINS)
	@sh tests/run_all.sh \
	    "$(B)/test_cpu" \
	    "$(B)/test_cpu_san | sed 's/^test_cpu/test_cpu (asan+ubsan)/'" \
	    "sh tests/compile_matrix.sh" \
	    "sh tests/test_cli.sh $(B)/ambshadow_cli_san" \
	    "sh tests/test_scene.sh $(B)/scene" \
	    "sh tests/test_glsl.sh $(B)/dump_glsl" \
	    "$(B)/test_gl" \
	    "sh tests/test_gl_headless.sh $(B)/gl_headless"

docs: $(B)/scene
	mkdir -p docs
	$(B)/scene docs

clean:
	rm -rf $(B)
