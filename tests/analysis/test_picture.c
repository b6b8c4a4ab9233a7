/* test_picture.c — the strip under a picture (picture.c) keeps its text
 * inside the picture: a frictional polydisperse packing drawn with its
 * forces at 800 and at 400 pixels, the caption naming mu_s and the force
 * legend the longest line, is read back (cairo) and its strip's rightmost
 * 6 pixel columns must be blank. The legend once ran off the edge, cut at
 * "(widths ∝" (and at 400 pixels the caption too, and the force scale
 * past the picture altogether): a cut text leaves ink in those columns, so
 * the check fails on it; and the same strip does hold ink (a blank picture
 * cannot pass). */
#define _DEFAULT_SOURCE
#include <cairo.h>
#include <stdint.h>
#include <stdlib.h>
#include <unistd.h>
#include <stdio.h>
#include <string.h>
#include "../unit/check.h"
#include "../unit/make_system.h"
#include <bagnold/measure.h>
#include "picture.h"

/* Whether pixel (x, y) of an RGB24/ARGB32 surface is darker than the strip's white. */
static int inked(cairo_surface_t *png, int x, int y)
{
    const unsigned char *row = cairo_image_surface_get_data(png)
                               + (size_t)y * (size_t)cairo_image_surface_get_stride(png);
    const uint32_t px = ((const uint32_t *)row)[x];
    const int r = (px >> 16) & 0xff, g = (px >> 8) & 0xff, b = px & 0xff;
    return r + g + b < 3 * 200;
}

static void strip_fits(const bg_system *s, int size)
{
    char path[] = "/tmp/bagnold_picture_XXXXXX.png", msg[256];
    const int fd = mkstemps(path, 4);
    CHECK(fd >= 0);
    close(fd);
    const bg_picture_opts o = {size, 0, 1, NULL};
    CHECK(bg_picture_write(s, path, &o, msg, sizeof msg) == BG_OK);
    cairo_surface_t *png = cairo_image_surface_create_from_png(path);
    unlink(path);
    CHECK(cairo_surface_status(png) == CAIRO_STATUS_SUCCESS);
    cairo_surface_flush(png);
    const int w = cairo_image_surface_get_width(png), h = cairo_image_surface_get_height(png);
    int edge = 0, ink = 0;
    for (int y = w; y < h; y++)  /* the strip: below the square of the box */
        for (int x = 0; x < w; x++) {
            ink += inked(png, x, y);
            edge += x >= w - 6 && inked(png, x, y);
        }
    fprintf(stderr, "picture %d px: %d x %d, strip ink %d pixels, %d in its last 6 columns\n",
            size, w, h, ink, edge);
    CHECK(ink > 500);
    CHECK(edge == 0);
    cairo_surface_destroy(png);
}

int main(void)
{
    bg_params p;
    bg_params_init(&p);
    p.N = 256;
    p.phi = 0.82;
    p.rate = 1e-3;
    p.friction_mu = 0.5;
    p.mixture.rule = BG_SIZES_FLAT;
    p.mixture.width = 0.2;
    bg_system *s = make_system_from(&p);
    int64_t steps;
    bg_steps_for_strain(s, 0.05, &steps);
    CHECK(bg_advance(s, steps, NULL, NULL) == BG_OK);
    strip_fits(s, 800);
    strip_fits(s, 400);
    bg_system_destroy(s);
    return CHECK_DONE();
}
