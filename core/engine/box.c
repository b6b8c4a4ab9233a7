/* box.c — Lees–Edwards minimum image and wrapping.
 *
 * With r_ij = r_i - r_j, the image of j that is n boxes up sits at
 * r_j + n (offset, L) + m (L, 0); n = round(dy / L) first, then
 * m = round((dx - n offset) / L). */
#include "box.h"

#include <math.h>

void bg_box_reduce(bg_box *box)
{
    box->offset -= box->L * floor(box->offset / box->L + 0.5);
    if (box->offset >= 0.5 * box->L)  /* floor rounding at the edge */
        box->offset -= box->L;
}

int bg_box_min_image(const bg_box *box, double *dx, double *dy)
{
    const double L = box->L;
    double n = nearbyint(*dy / L);
    *dy -= n * L;
    *dx -= n * box->offset;
    *dx -= L * nearbyint(*dx / L);
    return (int)n;
}

/* Folds u into [-L/2, L/2) and returns how many boxes it was moved down. */
static double fold(double *u, double L)
{
    double n = floor(*u / L + 0.5);
    *u -= n * L;
    if (*u >= 0.5 * L) {  /* rounding can land exactly on the top edge */
        *u -= L;
        n += 1.0;
    } else if (*u < -0.5 * L) {
        *u += L;
        n -= 1.0;
    }
    return n;
}

void bg_box_wrap(const bg_box *box, double rate, double *x, double *y, double *vx)
{
    double n = fold(y, box->L);
    *x -= n * box->offset;
    *vx -= n * rate * box->L;
    fold(x, box->L);
}
