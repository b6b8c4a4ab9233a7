/* picture.h — a picture of a configuration (picture.c, cairo): disks
 * coloured by species, contacts as lines whose width is the normal force,
 * and the Lees–Edwards images around the box drawn faintly, so that shear
 * bands and force chains show. PNG or SVG, by the file name's ending.
 * Under the box a strip holds the caption, the species' legend and the
 * force scale (the line width of the largest contact force). */
#ifndef BG_PICTURE_H
#define BG_PICTURE_H

#include <stddef.h>
#include <bagnold/system.h>

typedef struct bg_picture_opts {
    int size;        /* pixels across the box (PNG), default 800 */
    int images;      /* draw the 8 neighbouring images faintly */
    int forces;      /* draw contact forces */
    const char *caption;  /* a line under the picture (NULL: phi, Q and rate) */
} bg_picture_opts;

/* Writes the picture of s to path (".svg": SVG, else PNG). */
bg_status bg_picture_write(const bg_system *s, const char *path, const bg_picture_opts *o,
                           char *msg, size_t len);

#endif
