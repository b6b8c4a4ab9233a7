/* cadence.h — when a long measurement writes a checkpoint: once so many
 * seconds of wall time or so much strain have passed since the last one,
 * whichever comes first. A policy of its own, apart from what a checkpoint
 * writes (store.h) and from whoever asks (the Lua bridge's measure). */
#ifndef BG_CADENCE_H
#define BG_CADENCE_H

#include <math.h>

typedef struct bg_cadence {
    double wall_every, strain_every;  /* INFINITY: never on that count */
    double last_wall, last_strain;    /* at the last checkpoint (or the start) */
} bg_cadence;

/* A cadence starting now, at wall-clock second `wall` and strain `strain`. */
static inline bg_cadence bg_cadence_start(double wall_every, double strain_every, double wall,
                                          double strain)
{
    return (bg_cadence){wall_every, strain_every, wall, strain};
}

/* Whether a checkpoint is due at (wall, strain). */
static inline int bg_cadence_due(const bg_cadence *c, double wall, double strain)
{
    return wall - c->last_wall >= c->wall_every
           || fabs(strain - c->last_strain) >= c->strain_every;
}

/* A checkpoint was written at (wall, strain). */
static inline void bg_cadence_mark(bg_cadence *c, double wall, double strain)
{
    c->last_wall = wall;
    c->last_strain = strain;
}

#endif
