/* events.c — the angle histogram and duration sums of contact events,
 * as the force loop records them (events.h; the bins are angles.c's). */
#include "events.h"

#include <math.h>

double bg_events_angle(double rx, double ry, double vx, double vy)
{
    double theta = atan2(vx * ry - vy * rx, vx * rx + vy * ry) * (180.0 / 3.14159265358979323846);
    return theta < -90.0 ? theta + 360.0 : theta;
}

static void count_angle(bg_events *ev, double rx, double ry, double vx, double vy)
{
    int b = (int)floor((bg_events_angle(rx, ry, vx, vy) + 90.0) / BG_THETA_BIN_WIDTH);
    if (b >= 0 && b < BG_THETA_BINS)  /* NaN and round-off at 270 fall out */
        ev->hist[b]++;
}

void bg_events_start(bg_events *ev, double rx, double ry, double vx, double vy)
{
    ev->starts++;
    count_angle(ev, rx, ry, vx, vy);
}

void bg_events_end(bg_events *ev, double rx, double ry, double vx, double vy,
                   double duration)
{
    ev->ends++;
    count_angle(ev, rx, ry, vx, vy);
    if (isfinite(duration)) {
        ev->durations++;
        ev->duration_sum += duration;
    }
}
