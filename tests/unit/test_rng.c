/* test_rng.c — xoshiro256**: the reference output and uniformity. */
#include "check.h"
#include "rng.h"

int main(void)
{
    /* reference: state {1, 2, 3, 4} gives 11520, 0, 1509978240, 1215971899390074240 */
    bg_rng r = {{1, 2, 3, 4}};
    CHECK(bg_rng_next(&r) == UINT64_C(11520));
    CHECK(bg_rng_next(&r) == UINT64_C(0));
    CHECK(bg_rng_next(&r) == UINT64_C(1509978240));
    CHECK(bg_rng_next(&r) == UINT64_C(1215971899390074240));

    /* same seed, same stream; another seed, another stream */
    bg_rng a, b;
    bg_rng_seed(&a, 42);
    bg_rng_seed(&b, 42);
    for (int k = 0; k < 100; k++)
        CHECK(bg_rng_next(&a) == bg_rng_next(&b));
    bg_rng_seed(&b, 43);
    CHECK(bg_rng_next(&a) != bg_rng_next(&b));

    /* uniform in [0, 1): mean 1/2 and variance 1/12 within 5 sigma */
    const int n = 1000000;
    double sum = 0, sum2 = 0;
    for (int k = 0; k < n; k++) {
        double u = bg_rng_uniform(&a);
        CHECK(u >= 0.0 && u < 1.0);
        sum += u;
        sum2 += u * u;
    }
    CHECK_NEAR(sum / n, 0.5, 5 * sqrt(1.0 / 12 / n));
    CHECK_NEAR(sum2 / n - (sum / n) * (sum / n), 1.0 / 12, 5 * sqrt(1.0 / 180 / n));
    return CHECK_DONE();
}
