/* check.h — the tests' assertions: they work under NDEBUG, print both
 * sides on failure, and count failures so one run reports them all. */
#ifndef BG_CHECK_H
#define BG_CHECK_H

#include <math.h>
#include <stdio.h>

static int check_failures = 0;

#define CHECK(cond)                                                             \
    do {                                                                        \
        if (!(cond)) {                                                          \
            fprintf(stderr, "%s:%d: CHECK(%s) failed\n", __FILE__, __LINE__, #cond); \
            check_failures++;                                                   \
        }                                                                       \
    } while (0)

#define CHECK_NEAR(a, b, tol)                                                   \
    do {                                                                        \
        double check_a_ = (a), check_b_ = (b), check_t_ = (tol);                \
        if (!(fabs(check_a_ - check_b_) <= check_t_)) {                         \
            fprintf(stderr, "%s:%d: CHECK_NEAR(%s, %s, %s) failed: %.17g vs %.17g "  \
                    "(diff %.3g > %.3g)\n", __FILE__, __LINE__, #a, #b, #tol,   \
                    check_a_, check_b_, fabs(check_a_ - check_b_), check_t_);   \
            check_failures++;                                                   \
        }                                                                       \
    } while (0)

#define CHECK_EQ_INT(a, b)                                                      \
    do {                                                                        \
        long long check_a_ = (long long)(a), check_b_ = (long long)(b);         \
        if (check_a_ != check_b_) {                                             \
            fprintf(stderr, "%s:%d: CHECK_EQ_INT(%s, %s) failed: %lld vs %lld\n", \
                    __FILE__, __LINE__, #a, #b, check_a_, check_b_);            \
            check_failures++;                                                   \
        }                                                                       \
    } while (0)

/* The exit status of a test program. */
#define CHECK_DONE()                                                            \
    (check_failures ? (fprintf(stderr, "%d check(s) failed\n", check_failures), 1) : 0)

#endif
