/* picture.c — drawing a configuration with cairo (picture.h).
 *
 * The box [-L/2, L/2)^2 is drawn with y up, the image one box up shifted
 * right by the Lees–Edwards offset. A contact's line width is proportional
 * to its elastic force magnitude, scaled so that the largest is a third of
 * a small disk's diameter. */
#include "picture.h"
#include "system_impl.h"
#include "walls.h"

#include <cairo-svg.h>
#include <cairo.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define STRIP 64  /* pixels under the box: caption, legend and force scale */
#define LINE 24   /* a third line of it, for the force scale where it does not fit beside */

/* Species colours: small, big. */
static void species_colour(cairo_t *cr, int big, double alpha)
{
    cairo_set_source_rgba(cr, big ? 0.25 : 0.85, big ? 0.45 : 0.55, big ? 0.75 : 0.25, alpha);
}

static int ends_with(const char *s, const char *tail)
{
    size_t n = strlen(s), m = strlen(tail);
    return n >= m && !strcmp(s + n - m, tail);
}

/* Disks (and, with forces, contacts) of one image (m, n) of the box. */
/* The elastic force of listed pair k of disk i (slot order), from the
 * wrapped positions by original index; NaN where the pair does not touch.
 * (dx, dy) is the separation of i from its partner's nearest image. */
static double elastic_force(const bg_system *s, const double *x, const double *y,
                            const double *d, int i, int32_t k, double *dx, double *dy)
{
    const int a = s->id[i], b = s->id[s->nb.j[k]];
    *dx = x[a] - x[b];
    *dy = y[a] - y[b];
    bg_box_min_image(&s->box, dx, dy);
    const double r2 = *dx * *dx + *dy * *dy, dij = 0.5 * (d[a] + d[b]);
    if (!bg_touching(r2, dij * dij))
        return NAN;
    const double alpha = s->params.alpha;
    return bg_elastic_force(alpha, 1.0 - sqrt(r2) / dij, dij, 1.0 / dij, alpha == 2.0);
}

static void draw_image(cairo_t *cr, const bg_system *s, const double *x, const double *y,
                       const double *d, int m, int n, double alpha, double off, int forces,
                       double fbig)
{
    const double L = s->box.L, sx = m * L + n * off, sy = n * L;
    double dmin = d[0];
    for (int i = 0; i < s->N; i++)
        dmin = fmin(dmin, d[i]);
    for (int i = 0; i < s->N; i++) {
        species_colour(cr, d[i] > dmin, alpha);
        cairo_arc(cr, x[i] + sx, y[i] + sy, 0.5 * d[i], 0, 2 * BG_PI);
        cairo_fill_preserve(cr);
        cairo_set_source_rgba(cr, 0, 0, 0, 0.5 * alpha);
        cairo_set_line_width(cr, 0.02);
        cairo_stroke(cr);
    }
    if (!forces || !(fbig > 0))
        return;
    cairo_set_source_rgba(cr, 0.7, 0.05, 0.05, alpha);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    for (int i = 0; i < s->N; i++)
        for (int32_t k = s->nb.start[i]; k < s->nb.start[i + 1]; k++) {
            const int a = s->id[i];
            double dx, dy;
            const double f = elastic_force(s, x, y, d, i, k, &dx, &dy);
            if (!(f >= 0))
                continue;
            cairo_set_line_width(cr, f / fbig / 3.0);
            cairo_move_to(cr, x[a] + sx, y[a] + sy);
            cairo_line_to(cr, x[a] - dx + sx, y[a] - dy + sy);
            cairo_stroke(cr);
        }
}

/* The largest elastic contact force, for the line widths. */
static double largest_force(const bg_system *s, const double *x, const double *y,
                            const double *d)
{
    double largest = 0.0;
    for (int i = 0; i < s->N; i++)
        for (int32_t k = s->nb.start[i]; k < s->nb.start[i + 1]; k++) {
            double dx, dy;
            largest = fmax(largest, elastic_force(s, x, y, d, i, k, &dx, &dy));
        }
    return largest;
}

/* Shows text at the current point in font size `font`, or smaller (down to
 * 6) where it would run past `room` pixels: within the picture, never cut. */
static void show_within(cairo_t *cr, const char *text, double font, double room)
{
    cairo_set_font_size(cr, font);
    cairo_text_extents_t e;
    cairo_text_extents(cr, text, &e);
    if (e.x_advance > room)
        cairo_set_font_size(cr, fmax(6.0, font * fmax(room, 0.0) / e.x_advance));
    cairo_show_text(cr, text);
    cairo_set_font_size(cr, font);
}

/* The strip under the box, in pixels from its top left corner: its text
 * at 15 points in an 800-pixel picture and in proportion in a smaller one
 * (the disks of the legend scale with the picture), each line kept inside;
 * the force scale beside the species' legend, or with `below` on a line of
 * its own. Returns the room the force text has beside the legend, less its
 * width (negative: it does not fit there). */
static double draw_strip(cairo_t *cr, const bg_system *s, const bg_picture_opts *o, int size,
                         double scale, double fbig, int below)
{
    double spare = 0.0;
    char text[256];
    const double font = 15.0 * fmin(1.0, size / 800.0);
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, font);
    cairo_set_source_rgb(cr, 0, 0, 0);
    if (o->caption)
        snprintf(text, sizeof text, "%s", o->caption);
    else if (s->params.walls != BG_WALLS_NONE)  /* the flow the walls drive, and its time */
        snprintf(text, sizeof text, "N = %d, phi = %.4g, Q = %.4g, %s walls, top wall at v_x = %.3g, "
                 "gravity %.3g at %.3g deg, time %.4g", s->N, s->params.phi, s->params.Q,
                 s->params.walls == BG_WALLS_ROUGH ? "rough" : "flat", s->wall_u,
                 s->params.gravity_g, s->params.gravity_angle, s->time);
    else if (s->params.friction_mu > 0)  /* the model drawn, friction's coefficient with it */
        snprintf(text, sizeof text, "N = %d, phi = %.4g, Q = %.4g, mu_s = %.3g, strain rate = "
                 "%.3g, strain %.3g", s->N, s->params.phi, s->params.Q, s->params.friction_mu,
                 s->params.rate, s->strain);
    else
        snprintf(text, sizeof text, "N = %d, phi = %.4g, Q = %.4g, strain rate = %.3g, strain %.3g",
                 s->N, s->params.phi, s->params.Q, s->params.rate, s->strain);
    cairo_move_to(cr, 12, size + 22);
    show_within(cr, text, font, size - 24);
    /* legend: a small and a big disk, to scale (a mixture's smallest and largest) */
    const int mixed = s->params.mixture.rule != BG_SIZES_RATIO;
    double d_small = 1.0, d_big = s->params.ratio;
    if (mixed) {
        d_small = INFINITY;
        d_big = 0.0;
        for (int i = 0; i < s->N; i++) {
            d_small = fmin(d_small, 2.0 * s->rad[i]);
            d_big = fmax(d_big, 2.0 * s->rad[i]);
        }
    }
    const double r_small = 0.5 * d_small * scale, r_big = 0.5 * d_big * scale;
    double y = size + 46;
    double x = 12 + r_big;
    for (int big = 0; big <= 1; big++) {
        double r = big ? r_big : r_small;
        species_colour(cr, big, 1.0);
        cairo_arc(cr, x, y, r, 0, 2 * BG_PI);
        cairo_fill(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_move_to(cr, x + r + 6, y + 5);
        if (mixed)
            snprintf(text, sizeof text, big ? "largest, d = %.3g" : "smallest, d = %.3g",
                     big ? d_big : d_small);
        else
            snprintf(text, sizeof text, big ? "big, d = %.3g" : "small, d = 1", s->params.ratio);
        cairo_show_text(cr, text);
        cairo_text_extents_t e;
        cairo_text_extents(cr, text, &e);
        x += r + 6 + e.x_advance + 24 + r_big;
    }
    if (o->forces && fbig > 0) {  /* the widest line, and the force it stands for */
        snprintf(text, sizeof text, "largest force %.3g k_e/d_s (widths \xe2\x88\x9d force)", fbig);
        cairo_text_extents_t e;
        cairo_text_extents(cr, text, &e);
        spare = size - 12 - (x + 48) - e.x_advance;
        if (below) {
            x = 12;
            y += LINE;
        }
        cairo_set_source_rgb(cr, 0.7, 0.05, 0.05);
        cairo_set_line_width(cr, fmax(1.0, scale / 3.0));
        cairo_move_to(cr, x, y);
        cairo_line_to(cr, x + 40, y);
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_move_to(cr, x + 48, y + 5);
        show_within(cr, text, font, size - 12 - (x + 48));
    }
    return spare;
}

/* The walls (walls.h) across the width w drawn: a rough wall's glued disks
 * in grey, a flat wall's plane as a grey line, the lid above a free
 * surface dashed. */
static void draw_walls(cairo_t *cr, const bg_system *s, double w, double scale)
{
    const int rough = s->params.walls == BG_WALLS_ROUGH, top = s->params.walls_top == BG_TOP_WALL;
    const double heights[2] = {s->wall_floor, s->wall_y}, shifts[2] = {0.0, s->wall_x};
    cairo_save(cr);
    cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
    for (int k = 0; k < 2; k++) {
        if (rough && (k == 0 || top)) {
            const double a = bg_walls_spacing(s), r = 0.5 * s->params.walls_diameter;
            for (double gx = shifts[k] - a * ceil((0.5 * w + shifts[k]) / a); gx <= 0.5 * w; gx += a) {
                cairo_new_sub_path(cr);
                cairo_arc(cr, gx, heights[k], r, 0.0, 2.0 * BG_PI);
            }
            cairo_fill(cr);
        } else {
            cairo_set_line_width(cr, 3.0 / scale);
            if (k == 1 && !top)
                cairo_set_dash(cr, (const double[]){8.0 / scale, 6.0 / scale}, 2, 0.0);
            cairo_move_to(cr, -0.5 * w, heights[k]);
            cairo_line_to(cr, 0.5 * w, heights[k]);
            cairo_stroke(cr);
            cairo_set_dash(cr, NULL, 0, 0.0);
        }
    }
    cairo_restore(cr);
}

bg_status bg_picture_write(const bg_system *s, const char *path, const bg_picture_opts *o,
                           char *msg, size_t len)
{
    const int N = s->N, size = o->size > 0 ? o->size : 800;
    const double L = s->box.L, margin = o->images ? 0.25 : 0.02;  /* of L, around the box */
    double *buf = malloc(3 * (size_t)N * sizeof *buf);
    if (!buf) {
        snprintf(msg, len, "%s: out of memory", path);
        return BG_ENOMEM;
    }
    double *x = buf, *y = buf + N, *d = buf + 2 * N;
    bg_system_state(s, x, y, NULL, NULL);
    bg_system_diameters(s, d);
    bg_box box = s->box;
    bg_box_reduce(&box);
    const double span = L * (1 + 2 * margin), scale = size / span;
    const int svg = ends_with(path, ".svg");
    const double fbig = o->forces ? largest_force(s, x, y, d) : 0.0;
    /* the strip laid out once on a scratch surface: does the force scale fit beside? */
    cairo_surface_t *scratch = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
    cairo_t *measure = cairo_create(scratch);
    const int below = draw_strip(measure, s, o, size, scale, fbig, 0) < 0.0;
    cairo_destroy(measure);
    cairo_surface_destroy(scratch);
    const int strip = STRIP + (below ? LINE : 0);
    cairo_surface_t *surf = svg ? cairo_svg_surface_create(path, size, size + strip)
                                : cairo_image_surface_create(CAIRO_FORMAT_ARGB32, size,
                                                             size + strip);
    cairo_t *cr = cairo_create(surf);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    draw_strip(cr, s, o, size, scale, fbig, below);
    /* box coordinates, y up, the box centred */
    cairo_translate(cr, 0.5 * size, 0.5 * size);
    cairo_scale(cr, scale, -scale);
    const int walls = s->params.walls != BG_WALLS_NONE;
    if (o->images) {  /* with walls the box repeats along x alone */
        cairo_save(cr);
        cairo_rectangle(cr, -0.5 * span, -0.5 * span, span, span);
        cairo_clip(cr);
        for (int n = walls ? 0 : -1; n <= (walls ? 0 : 1); n++)
            for (int m = -2; m <= 2; m++)
                if (m || n)
                    draw_image(cr, s, x, y, d, m, n, 0.25, box.offset, o->forces, fbig);
        cairo_restore(cr);
    }
    if (walls)
        draw_walls(cr, s, o->images ? span : L, scale);
    draw_image(cr, s, x, y, d, 0, 0, 1.0, box.offset, o->forces, fbig);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1.5 / scale);
    cairo_rectangle(cr, -0.5 * L, -0.5 * L, L, L);
    cairo_stroke(cr);
    cairo_destroy(cr);
    cairo_status_t cs = svg ? CAIRO_STATUS_SUCCESS : cairo_surface_write_to_png(surf, path);
    cairo_surface_finish(surf);
    if (cs == CAIRO_STATUS_SUCCESS)
        cs = cairo_surface_status(surf);
    cairo_surface_destroy(surf);
    free(buf);
    if (cs != CAIRO_STATUS_SUCCESS) {
        snprintf(msg, len, "%s: cannot write the picture (%s)", path, cairo_status_to_string(cs));
        return BG_EIO;
    }
    return BG_OK;
}
