/* params.c — defaults, range checks and derived quantities of bg_params. */
#include "params.h"

#include <math.h>
#include <stdio.h>

void bg_params_init(bg_params *p)
{
    p->N = 0;
    p->phi = 0.0;
    p->ratio = 1.4;
    p->alpha = 2.0;
    p->Q = 1.0;
    p->rate = 0.0;
    p->dt = 0.0;
    p->skin = 0.3;
    p->seed = 1;
}

double bg_params_default_dt(double Q)
{
    if (isinf(Q))
        return 0.0;
    return fmin(fmin(0.5 / Q, 0.1), 0.2 * Q);
}

double bg_params_safe_dt(const bg_params *p)
{
    const double m_red = BG_PI / 4.0;  /* two small disks: the smallest reduced mass */
    const double k = fmax(1.0, p->alpha - 1.0);  /* stiffness k_e/d^2 at d = 1, at most
                                                  * (alpha - 1) times that up to full overlap */
    const double gamma = isinf(p->Q) ? 0.0 : 1.0 / (p->Q * m_red);
    const double lambda = 0.5 * gamma + sqrt(0.25 * gamma * gamma + k / m_red);
    return 0.5 / lambda;
}

double bg_params_step(const bg_params *p)
{
    return p->dt > 0.0 ? p->dt : bg_params_default_dt(p->Q);
}

double bg_params_box_side(int N, double ratio, double phi)
{
    return sqrt(BG_PI * N * (1.0 + ratio * ratio) / (8.0 * phi));
}

#define FAIL(...) do { snprintf(msg, len, __VA_ARGS__); return BG_EINVAL; } while (0)

bg_status bg_params_check(const bg_params *p, char *msg, size_t len)
{
    if (p->N < 2 || p->N % 2 != 0 || p->N > (1 << 28))
        FAIL("N = %d: must be even, between 2 and 2^28", p->N);
    if (!(p->phi > 0.0 && p->phi <= 1.0))
        FAIL("phi = %g: the packing fraction must be in (0, 1]", p->phi);
    if (!(p->ratio >= 1.0 && p->ratio <= 10.0))
        FAIL("ratio = %g: the diameter ratio d_b/d_s must be in [1, 10]", p->ratio);
    if (!(p->alpha > 1.0 && p->alpha <= 10.0))
        FAIL("alpha = %g: the elastic exponent must be in (1, 10]", p->alpha);
    if (!(p->Q > 0.0))  /* INFINITY passes: elastic collisions */
        FAIL("Q = %g: the collision elasticity must be > 0 (inf for none)", p->Q);
    if (!(p->rate >= 0.0 && isfinite(p->rate)))
        FAIL("rate = %g: the strain rate must be finite and >= 0", p->rate);
    if (!(p->dt >= 0.0 && isfinite(p->dt)))
        FAIL("dt = %g: the time step must be finite and > 0 (0 derives it from Q)", p->dt);
    if (p->dt == 0.0 && isinf(p->Q))
        FAIL("Q = inf has no default time step: give dt explicitly (e.g. dt = 0.02)");
    if (!(p->skin > 0.0 && p->skin <= 5.0))
        FAIL("skin = %g: the neighbour-list skin must be in (0, 5]", p->skin);
    return BG_OK;
}
