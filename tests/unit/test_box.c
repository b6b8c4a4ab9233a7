/* test_box.c — Lees–Edwards minimum image and wrapping at many strains. */
#include "box.h"
#include "check.h"
#include "rng.h"

/* The nearest image by brute force over n, m in -2..2. */
static double brute_min2(const bg_box *b, double dx, double dy)
{
    double best = INFINITY;
    for (int n = -2; n <= 2; n++)
        for (int m = -2; m <= 2; m++) {
            double ex = dx - m * b->L - n * b->offset, ey = dy - n * b->L;
            best = fmin(best, ex * ex + ey * ey);
        }
    return best;
}

int main(void)
{
    bg_rng rng;
    bg_rng_seed(&rng, 7);
    const double L = 10.0;
    /* strains near 0, +-1/2, +-1 and after 10^4 */
    const double strains[] = {0.0, 0.1, 0.4999999, 0.5, 0.5000001, -0.5, -0.4999999,
                              0.9999999, 1.0, 1.3, -2.7, 1e4 + 0.25, 1e4 + 0.5, -1e4 - 0.49};
    for (size_t k = 0; k < sizeof strains / sizeof *strains; k++) {
        bg_box b = {L, strains[k] * L};
        bg_box_reduce(&b);
        CHECK(b.offset >= -0.5 * L && b.offset < 0.5 * L);
        double frac = strains[k] - floor(strains[k] + 0.5);  /* strain mod 1 in [-1/2, 1/2) */
        CHECK_NEAR(b.offset, frac * L, 1e-9 * L);
        for (int t = 0; t < 2000; t++) {
            double dx = (bg_rng_uniform(&rng) - 0.5) * 2 * L, dy = (bg_rng_uniform(&rng) - 0.5) * 2 * L;
            double ex = dx, ey = dy;
            bg_box_min_image(&b, &ex, &ey);
            /* the minimum image is within a box, and it is the nearest
             * image whenever that is closer than L/2 (every interacting
             * pair; farther ones may have a nearer image across a corner) */
            CHECK(fabs(ey) <= 0.5 * L + 1e-12 && fabs(ex) <= 0.5 * L + 1e-12);
            double best = brute_min2(&b, dx, dy);
            if (best < 0.25 * L * L)
                CHECK_NEAR(ex * ex + ey * ey, best, 1e-9);
        }
    }

    /* a disk leaving through the top comes back at the bottom shifted by
     * -offset in x and slower by rate L */
    {
        bg_box b = {L, 0.3 * L};
        double rate = 1e-3, x = 1.0, y = 0.5 * L + 0.2, vx = rate * y;
        bg_box_wrap(&b, rate, &x, &y, &vx);
        CHECK_NEAR(y, -0.5 * L + 0.2, 1e-12);
        CHECK_NEAR(x, 1.0 - 0.3 * L, 1e-12);
        CHECK_NEAR(vx, rate * y, 1e-15);  /* still on the affine profile */
        /* and through the bottom, with x folded back into the box */
        x = 4.9; y = -0.5 * L - 0.1; vx = rate * y;
        bg_box_wrap(&b, rate, &x, &y, &vx);
        CHECK_NEAR(y, 0.5 * L - 0.1, 1e-12);
        CHECK_NEAR(x, 4.9 + 0.3 * L - L, 1e-12);
        CHECK_NEAR(vx, rate * y, 1e-15);
    }
    /* wrapping lands inside [-L/2, L/2) for positions many boxes away */
    for (int t = 0; t < 1000; t++) {
        bg_box b = {L, (bg_rng_uniform(&rng) - 0.5) * L};
        double x = (bg_rng_uniform(&rng) - 0.5) * 100 * L, y = (bg_rng_uniform(&rng) - 0.5) * 100 * L;
        double x1 = x, y1 = y, vx = 0.0;
        bg_box_wrap(&b, 0.0, &x1, &y1, &vx);
        CHECK(x1 >= -0.5 * L && x1 < 0.5 * L && y1 >= -0.5 * L && y1 < 0.5 * L);
        /* the wrapped point is an image of the original */
        double dx = x1 - x, dy = y1 - y;
        double ex = dx, ey = dy;
        bg_box_min_image(&b, &ex, &ey);
        CHECK_NEAR(ex * ex + ey * ey, 0.0, 1e-15 * L * L * 1e4);
    }
    return CHECK_DONE();
}
