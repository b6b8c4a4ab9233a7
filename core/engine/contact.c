/* contact.c — the table of dissipation laws (contact.h). */
#include "contact.h"

static double none(double Q)
{
    (void)Q;
    return 0.0;
}

static double inverse_Q(double Q)
{
    return isinf(Q) ? 0.0 : 1.0 / Q;
}

const bg_dissipation_type bg_dissipation_laws[BG_LAW_COUNT] = {
    [BG_CDN] = {"CD_n", "CDn", "normal dashpot between disks in contact, k_d = 1/Q",
                inverse_Q, none, none, .drag = 0, .damped_mass = 1.0, .accurate_dt = 1},
    [BG_CDT] = {"CD_t", "CDt",
                "dashpot on the full relative velocity of disks in contact, k_d = 1/Q",
                inverse_Q, inverse_Q, none, .drag = 0, .damped_mass = 1.0, .accurate_dt = 0},
    [BG_RD0] = {"RD_0", "RD0", "drag of each disk against the affine flow, k_d = 1/Q", none,
                none, inverse_Q, .drag = 1, .damped_mass = 2.0, .accurate_dt = 0},
};

const bg_tangential_type bg_tangential_laws[BG_TANGENTIAL_COUNT] = {
    [BG_TANGENTIAL_LINEAR] = {"linear", "a spring of constant stiffness (Cundall and Strack)", 0},
    [BG_TANGENTIAL_MINDLIN] = {"mindlin",
                               "Mindlin's: the stiffness follows the normal law's, as sqrt(xi) "
                               "for Hertz", 1},
};
