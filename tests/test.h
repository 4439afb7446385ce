/* test.h - the tests' minimal runner. A test is a function; it passes when
   none of its CHECKs fails. main() takes its arguments through test_args
   (a suite label, and --only NAME to run just the tests whose name holds
   NAME), calls TEST(fn) for each and returns test_summary(), which prints
   "N passed, N failed". */
#ifndef TEST_H
#define TEST_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int test__failed_checks, test__passed, test__failed;
static const char *test__only; /* --only NAME: the tests whose name holds it */

#define CHECK(cond)                                                                 \
    do {                                                                            \
        if (!(cond)) {                                                              \
            ++test__failed_checks;                                                  \
            fprintf(stderr, "  %s:%d: CHECK(%s) failed\n", __FILE__, __LINE__, #cond); \
        }                                                                           \
    } while (0)

#define CHECK_EQ_INT(a, b)                                                              \
    do {                                                                                \
        long long test__a = (long long)(a), test__b = (long long)(b);                   \
        if (test__a != test__b) {                                                       \
            ++test__failed_checks;                                                      \
            fprintf(stderr, "  %s:%d: %s == %s failed: %lld != %lld\n", __FILE__, __LINE__, \
                    #a, #b, test__a, test__b);                                          \
        }                                                                               \
    } while (0)

#define TEST(fn)                                                   \
    do {                                                           \
        int test__before = test__failed_checks;                    \
        if (test__only && !strstr(#fn, test__only)) break;         \
        fn();                                                      \
        if (test__failed_checks == test__before) ++test__passed;   \
        else {                                                     \
            ++test__failed;                                        \
            fprintf(stderr, "FAIL %s\n", #fn);                     \
        }                                                          \
    } while (0)

/* "[SUITE] [--only NAME]": returns the suite's label (default_name if none
   is given) and keeps NAME for TEST. */
static const char *test_args(int argc, char **argv, const char *default_name)
{
    const char *suite = default_name;
    int i;
    for (i = 1; i < argc; ++i) {
        if (!strcmp(argv[i], "--only")) {
            if (i + 1 == argc) { /* not a suite called "--only" */
                fprintf(stderr, "%s: --only needs a test's name (or part of one)\n", default_name);
                exit(2);
            }
            test__only = argv[++i];
        } else
            suite = argv[i];
    }
    return suite;
}

static int test_summary(const char *suite)
{
    if (test__only && !test__passed && !test__failed) {
        fprintf(stderr, "%s: no test's name holds \"%s\"\n", suite, test__only);
        ++test__failed;
    }
    printf("%s: %d passed, %d failed\n", suite, test__passed, test__failed);
    return test__failed ? 1 : 0;
}

#endif /* TEST_H */
