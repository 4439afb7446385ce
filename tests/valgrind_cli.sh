#!/bin/sh
# valgrind_cli.sh - ambshadow_cli under valgrind memcheck, for test_cli.sh:
# any memory error or leak makes it exit 99 (and print), failing the case.
exec valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect,possible \
    "$(dirname "$0")/../build/vg/ambshadow_cli" "$@"
