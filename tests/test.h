/* test.h - the tests' minimal runner. A test is a function; it passes when
   none of its CHECKs fails. main() calls TEST(fn) for each and returns
   test_summary(), which prints "N passed, N failed". */
#ifndef TEST_H
#define TEST_H

#include <stdio.h>

static int test__failed_checks, test__passed, test__failed;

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
        fn();                                                      \
        if (test__failed_checks == test__before) ++test__passed;   \
        else {                                                     \
            ++test__failed;                                        \
            fprintf(stderr, "FAIL %s\n", #fn);                     \
        }                                                          \
    } while (0)

static int test_summary(const char *suite)
{
    printf("%s: %d passed, %d failed\n", suite, test__passed, test__failed);
    return test__failed ? 1 : 0;
}

#endif /* TEST_H */
