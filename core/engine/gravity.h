/* gravity.h — a body force on every disk (internal to the core).
 *
 * With params.gravity_g = g > 0 each disk of mass m feels m g, g at
 * gravity_angle a degrees from -y towards +x: (g sin a, -g cos a). On an
 * inclined plane of angle a the bottom wall is the plane and y its
 * normal; for settling, a = 0. A hook after the force loop (hooks.h): the
 * force loop, the stresses and the energies do not see it, and a constant
 * force is integrated exactly by velocity Verlet (a free disk gains g t to
 * the last bit that its sum of steps allows). */
#ifndef BG_GRAVITY_H
#define BG_GRAVITY_H

#include "hook.h"
#include "system_impl.h"

extern const bg_hook bg_gravity;

/* The power gravity delivers to the disks now, sum m g . v: its part of a
 * sample's W (stress.c), so that dE/dt = W - D with no potential energy
 * of gravity in E. */
double bg_gravity_power(const bg_system *s);

#endif
