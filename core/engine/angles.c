/* angles.c — the bins of the histogram of contact angles (angles.h): 72
 * bins of 5 degrees over [-90, 270), bin b from -90 + 5 b degrees. */
#include <bagnold/angles.h>

double bg_events_bin_edge(int b)
{
    return -90.0 + b * BG_THETA_BIN_WIDTH;
}
