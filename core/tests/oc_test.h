/* A minimal check macro for the C unit tests: counts failures, prints each with its location. */
#ifndef OC_TEST_H
#define OC_TEST_H
#include <math.h>
#include <stdio.h>

static int oc_test_failures = 0;

#define OC_CHECK_NEAR(actual, expected, tol)                                                                           \
    do {                                                                                                               \
        double a_ = (double)(actual), e_ = (double)(expected);                                                         \
        if (!(fabs(a_ - e_) <= (tol))) {                                                                               \
            fprintf(stderr, "%s:%d: %s = %.17g, expected %.17g (tol %g)\n", __FILE__, __LINE__, #actual, a_, e_,       \
                    (double)(tol));                                                                                    \
            ++oc_test_failures;                                                                                        \
        }                                                                                                              \
    } while (0)

#define OC_CHECK(condition)                                                                                            \
    do {                                                                                                               \
        if (!(condition)) {                                                                                            \
            fprintf(stderr, "%s:%d: %s does not hold\n", __FILE__, __LINE__, #condition);                              \
            ++oc_test_failures;                                                                                        \
        }                                                                                                              \
    } while (0)

#define OC_TEST_RESULT() (oc_test_failures ? (fprintf(stderr, "%d check(s) failed\n", oc_test_failures), 1) : 0)

#endif
