/* events.h — contact events: starts, ends, angles and durations (Sec. III D).
 *
 * theta is the angle that rotates v_ij = v_i - v_j onto r_ij = r_i - r_j,
 * theta = atan2(v_ij x r_ij, v_ij . r_ij), reported in [-90, 270) degrees:
 * a start has 90 < theta < 270 (disks approach), an end -90 < theta < 90.
 * The duration of a contact runs from the step its overlap first appears to
 * the step it is gone. The collision rate is starts per unit time per disk.
 * Counters only grow; a measurement takes differences (bg_events_snapshot).
 *
 * The accumulator is the engine's, not the measurement's, although only a
 * measurement reads it: the force loop writes it (forces.c, in pair order
 * at any thread count), and a system's state carries it (system_impl.h),
 * so that a continued run counts on bit for bit. The measurement reads it
 * from below, as the layers allow (doc/ARCHITECTURE.md). */
#ifndef BG_EVENTS_H
#define BG_EVENTS_H

#include <stdint.h>
#include <bagnold/angles.h>

typedef struct bg_events {
    int tracking;                 /* 0: the force loop ignores contacts' history */
    int64_t starts, ends;         /* events counted */
    int64_t durations;            /* ended contacts whose start was seen */
    double duration_sum;          /* sum of those durations */
    int64_t hist[BG_THETA_BINS];  /* starts and ends together */
} bg_events;

/* theta in degrees, in [-90, 270), of r rotated from v. */
double bg_events_angle(double rx, double ry, double vx, double vy);

/* Records a contact start or end (called from the force loop). */
void bg_events_start(bg_events *ev, double rx, double ry, double vx, double vy);
void bg_events_end(bg_events *ev, double rx, double ry, double vx, double vy,
                   double duration);

#endif
