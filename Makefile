# ambshadow - `make` builds and runs the scene example (PNGs into build/),
# `make test` builds and runs every test, `make docs` refreshes docs/*.png.
CC      ?= cc
CFLAGS  ?= -std=c99 -O2
WARN    := -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Werror
SAN     := -O1 -g -fsanitize=address,undefined -fno-sanitize-recover=all
B       := build
HDR     := ambshadow.h
EX_HDR  := examples/image_io.h examples/scene_build.h

.PHONY: all test docs clean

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

TEST_BINS := $(B)/test_cpu $(B)/test_cpu_san $(B)/ambshadow_cli $(B)/ambshadow_cli_san $(B)/scene

test: $(TEST_BINS)
	@sh tests/run_all.sh \
	    "$(B)/test_cpu" \
	    "$(B)/test_cpu_san | sed 's/^test_cpu/test_cpu (asan+ubsan)/'" \
	    "sh tests/compile_matrix.sh" \
	    "sh tests/test_cli.sh $(B)/ambshadow_cli_san" \
	    "sh tests/test_scene.sh $(B)/scene"

docs: $(B)/scene
	mkdir -p docs
	$(B)/scene docs

clean:
	rm -rf $(B)
