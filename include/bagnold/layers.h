/* layers.h — a configuration's profile across y: its disks, their motion
 * and their stress, layer by layer (the flows between walls, walls.h, and
 * shear bands in the Lees-Edwards box).
 *
 * The band y0 <= y < y1 is cut into n layers of height dy = (y1 - y0)/n.
 * A disk belongs to the layer of its centre (y wrapped into the box), but
 * its area to each layer it crosses, by the slice in it (so that phi has
 * no layering of centres in it). Each layer sums, over its disks, the
 * count, the mass, the momentum
 * and m v (x) v (lab frame), and over their contacts each disk's share of
 * the pair's r (x) f, half (the pressure tensors' convention, observe.h:
 * its xy is r_y f_x), elastic and dissipative apart, friction's springs a
 * part of their own; a contact with a wall gives its disk its half
 * (walls.h). So the layer's pressure tensor is these over its area L dy,
 * its kinetic part m v (x) v less the layer's mean flow, and over all
 * layers of the box they sum to bg_observe's tensors (less the kinetic
 * part's affine share within a layer). Raw sums: the quotients are the
 * caller's (bagnold.profile in Lua). */
#ifndef BG_LAYERS_H
#define BG_LAYERS_H

#include <bagnold/observe.h>

typedef struct bg_layer {
    double disks, area, mass, px, py;  /* area: the slices of disks in it */
    bg_tensor mvv;          /* sum m v (x) v, lab frame */
    bg_tensor el, dis, tan; /* the contacts' shares of r (x) f */
} bg_layer;

/* The n layers of [y0, y1) of s now, into out (n entries, zeroed here).
 * BG_EINVAL for n < 1 or y1 <= y0. */
bg_status bg_observe_layers(const bg_system *s, int n, double y0, double y1, bg_layer *out);

/* The band the walls bound (bottom and top wall; the lid above a free
 * surface, walls.h), or the box's [-L/2, L/2) without walls. */
void bg_layers_band(const bg_system *s, double *y0, double *y1);

#endif
