/* box.h — the square periodic box with Lees–Edwards images.
 *
 * Coordinates lie in [-L/2, L/2). At strain gamma a disk at (x, y) has
 * images at (x + m L + n gamma L, y + n L), m, n integers; an image one box
 * up moves faster by rate * L in x. The offset gamma L is kept reduced into
 * [-L/2, L/2) (bg_box_reduce), so images stay exact after any strain.
 *
 * Between neighbour-list rebuilds the engine lets disks leave the box and
 * lets the offset grow past L/2; every function here works for such
 * unwrapped coordinates as long as offset and positions stay consistent. */
#ifndef BG_BOX_H
#define BG_BOX_H

typedef struct bg_box {
    double L;       /* side */
    double offset;  /* image offset gamma L, reduced modulo L at wraps */
} bg_box;

/* Reduces the offset into [-L/2, L/2). */
void bg_box_reduce(bg_box *box);

/* Advances the offset by a strain increment dgamma. */
static inline void bg_box_shear(bg_box *box, double dgamma)
{
    box->offset += dgamma * box->L;
}

/* Minimum image of the separation (dx, dy) = r_i - r_j: on return the
 * shortest vector from an image of j to i. Also returns n, the number of
 * boxes the image of j was moved up (its velocity differs by n rate L). */
int bg_box_min_image(const bg_box *box, double *dx, double *dy);

/* Brings a disk back into the box: crossing the top (bottom) moves it by
 * -L (+L) in y, by -offset (+offset) in x and changes vx by -rate L
 * (+rate L); then x is folded into [-L/2, L/2). */
void bg_box_wrap(const bg_box *box, double rate, double *x, double *y, double *vx);

#endif
