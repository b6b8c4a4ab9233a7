/* angles.h — the histogram of contact angles P(theta) (Sec. III D): theta
 * rotates v_ij = v_i - v_j onto r_ij = r_i - r_j, in [-90, 270) degrees; a
 * contact's start has 90 < theta < 270, its end -90 < theta < 90. */
#ifndef BG_ANGLES_H
#define BG_ANGLES_H

#define BG_THETA_BINS 72 /* 5-degree bins over [-90, 270) */
#define BG_THETA_BIN_WIDTH (360.0 / BG_THETA_BINS)  /* in degrees */

/* Lower edge of histogram bin b, in degrees (b = BG_THETA_BINS: 270). */
double bg_events_bin_edge(int b);

#endif
