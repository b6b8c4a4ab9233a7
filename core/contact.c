/* contact.c — the table of dissipation laws (contact.h). */
#include "contact.h"

#include "params.h"

static double none(double Q)
{
    (void)Q;
    return 0.0;
}

static double inverse_Q(double Q)
{
    return isinf(Q) ? 0.0 : 1.0 / Q;
}

const bg_dissipation_type bg_dissipation_laws[] = {
    [BG_CDN] = {"CD_n", "normal dashpot between disks in contact, k_d = 1/Q", inverse_Q, none,
                none},
    [BG_CDT] = {"CD_t", "dashpot on the full relative velocity of disks in contact, k_d = 1/Q",
                inverse_Q, inverse_Q, none},
    [BG_RD0] = {"RD_0", "drag of each disk against the affine flow, k_d = 1/Q", none, none,
                inverse_Q},
};
