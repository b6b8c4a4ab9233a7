/* contact.c — the table of dissipation laws (contact.h). */
#include "contact.h"

#include <stddef.h>

static double cdn_pair_damping(double Q)
{
    return isinf(Q) ? 0.0 : 1.0 / Q;
}

const bg_dissipation_type bg_dissipation_laws[] = {
    {"CD_n", "normal dashpot between disks in contact, k_d = 1/Q", cdn_pair_damping},
    {NULL, NULL, NULL},
};
