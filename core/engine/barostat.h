/* barostat.h — shear at constant pressure (internal to the core).
 *
 * With params.pressure = P > 0 the box side L follows the pressure: every
 * BG_BAROSTAT_EVERY steps, with p the total pressure (observe.h) then,
 * the box takes the dilation rate
 *   d ln L / dt = clamp((p - P) / P, -1, 4) / tau_p,
 * tau_p = params.pressure_time (default 10 / rate: ten strain units), and
 * keeps it until the next reading. Each step scales the box and every disk
 * in it by grow = exp(dt d ln L / dt) about the centre, in the drift
 * (verlet.c, overdamped.c), the Lees-Edwards offset with them, and each
 * velocity keeps its part against the shear flow at its new height. So
 * the box deforms smoothly, as the shear does: one step's dilation is at
 * most 4 dt / tau_p = 0.4 rate dt at the default tau_p, less than the
 * shear's strain in that step. (Scaling all at once every 20 steps gave a
 * mean pressure 8% above P at N = 256, phi 0.75: an overlap's response to
 * a sudden compression is convex.) The mean pressure then relaxes to P,
 * and phi with it, at a rate of about kappa / tau_p, kappa = -d ln p / d ln L
 * (some 50 at phi = 0.75, hundreds near jamming). That rate must stay
 * well below a contact's, 1/(4 tau_e), or the box follows the pressure's
 * fluctuations from collision to collision and pumps energy in: at
 * N = 256, phi 0.75, rate 1e-3, tau_p = 1 strain unit did (the energy
 * balance failed by 23 standard errors), 3 and 10 did not. The cap at 4
 * keeps a random start, whose pressure may be 10^6 P, from blowing the box
 * up; it leaves the mean alone while p stays below 5 P (in steady states
 * at N = 256 it stays within 1.6 P). The neighbour list follows the
 * scaling (neighbors.h).
 *
 * Below BG_BAROSTAT_PHI_MIN a barostat gives up: at a pressure too low for
 * its rate (the inertial number rate / sqrt(P) of order 1 and beyond, past
 * dense flow) the pressure of a sheared gas grows as it thins, and the box
 * would expand without end. Past BG_BAROSTAT_PHI_MAX it gives up too: the
 * pressure squeezed the soft disks into overlaps of their own size.
 *
 * The dilation does work on the disks, -p_el dA (the velocities against
 * the flow are kept, so E_kin does not change), summed in s->box_work at
 * each reading over the steps since the last by the trapezoid rule in
 * p_el, so that the energy balance of a measurement at constant pressure
 * reads d(E_el + E_kin)/dt = W - D + dW_box/dt. (p_el of the last reading
 * alone, for the steps after it, made the balance fail: the box expands
 * when p_el is high, and p_el falls as it does.) The dashpots see the
 * relative velocity without the dilation's, rate d ln L/dt times r, some
 * 10^-5 of a contact's. The readings fall on multiples of
 * BG_BAROSTAT_EVERY steps of the system's clock, and the dilation rate is
 * in the state: a resumed run repeats them bit for bit. */
#ifndef BG_BAROSTAT_H
#define BG_BAROSTAT_H

#include "system_impl.h"

#define BG_BAROSTAT_EVERY 20
#define BG_BAROSTAT_PHI_MIN 0.1
#define BG_BAROSTAT_PHI_MAX 1.0

/* A reading: the pressure now sets the dilation until the next. Fails
 * (message in s->error) when the pressure is not finite, phi fell below
 * BG_BAROSTAT_PHI_MIN, or the box shrank below its cell grid's 3 cells. */
bg_status bg_barostat(bg_system *s);

/* One step's dilation of the box by s->grow, before the drift scales the
 * disks (and the neighbour list's reference, neighbors.h) with it. */
void bg_barostat_dilate(bg_system *s);

/* Constant volume from now: the work since the last reading is booked,
 * and the box stays as it is. */
void bg_barostat_stop(bg_system *s);

/* The barostat's hooks (hooks.h): the dilation of the box at each step's
 * start (where a reading set one), and the reading every
 * BG_BAROSTAT_EVERY steps of the clock. */
extern const bg_hook bg_barostat_dilation, bg_barostat_reading;

#endif
