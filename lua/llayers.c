/* llayers.c — sys:layers{bins = n, from, to}: the profile across y now
 * (layers.h), as arrays by layer, bottom first: y (the layer's middle),
 * disks, phi, vx, vy, Tg and the pressure tensor's parts per area L dy,
 * each part's xx, xy and yy (el_xx ... total_yy) and p, sigma = -xy and
 * their parts (p_el, sigma_el, ...): a profile's instant, which
 * bagnold.profile averages. The kinetic part is m v (x) v less the
 * layer's mean flow; a layer with no disk's centre has no velocity (vx,
 * vy and Tg NaN) and no kinetic stress. */
#include "llayers.h"

#include <lauxlib.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "lsystem.h"
#include "options.h"
#include <bagnold/layers.h>

#define MAX_BINS 100000

/* t[name][k] = v, t[name] created at k = 1 */
static void set_at(lua_State *L, int t, const char *name, int k, double v)
{
    if (k == 1) {
        lua_newtable(L);
        lua_setfield(L, t, name);
    }
    lua_getfield(L, t, name);
    lua_pushnumber(L, v);
    lua_rawseti(L, -2, k);
    lua_pop(L, 1);
}

/* a part's xx, xy, yy, p and sigma, per area */
static void set_part(lua_State *L, int t, const char *part, int k, bg_tensor s, double area)
{
    static const char *const fields[] = {"xx", "xy", "yy", "p", "sigma"};
    const double v[] = {s.xx / area, s.xy / area, s.yy / area, bg_tensor_pressure(s) / area,
                        bg_tensor_shear(s) / area};
    char name[32];
    for (int f = 0; f < 5; f++) {
        if (f < 3)
            snprintf(name, sizeof name, "%s_%s", part, fields[f]);
        else if (!strcmp(part, "total"))
            snprintf(name, sizeof name, "%s", fields[f]);
        else
            snprintf(name, sizeof name, "%s_%s", fields[f], part);
        set_at(L, t, name, k, v[f]);
    }
}

static int l_layers(lua_State *L)
{
    bg_system *s = bg_lua_check_system(L, 1);
    static const char *const keys[] = {"bins", "from", "to", NULL};
    if (!lua_isnoneornil(L, 2))
        bg_options_check(L, 2, "layers", keys);
    const int top = lua_isnoneornil(L, 2) ? 0 : 2;
    double y0, y1;
    bg_layers_band(s, &y0, &y1);
    const double bins = top ? bg_options_number(L, top, "layers", "bins", 10) : 10;
    if (top) {
        y0 = bg_options_number(L, top, "layers", "from", y0);
        y1 = bg_options_number(L, top, "layers", "to", y1);
    }
    if (!(bins >= 1 && bins <= MAX_BINS && bins == floor(bins)))
        return bg_lua_error(L, "layers: bins = %g must be a whole number from 1 to %d", bins,
                          MAX_BINS);
    const double half = 0.5 * bg_system_L(s) * (1.0 + 1e-12);
    if (!(y1 > y0) || !(y0 >= -half) || !(y1 <= half))
        return bg_lua_error(L, "layers: from = %g, to = %g: need from < to, both within the "
                            "box's [-L/2, L/2] = [%g, %g]", y0, y1, -0.5 * bg_system_L(s),
                            0.5 * bg_system_L(s));
    const int n = (int)bins;
    bg_layer *out = malloc((size_t)n * sizeof *out);
    if (!out)
        return bg_lua_error(L, "layers: out of memory for %d layers", n);
    if (bg_observe_layers(s, n, y0, y1, out) != BG_OK) {
        free(out);
        return bg_lua_error(L, "layers: %d layers of [%g, %g) are none", n, y0, y1);
    }
    const double dy = (y1 - y0) / n, area = bg_system_L(s) * dy;
    lua_createtable(L, 0, 40);
    const int t = lua_gettop(L);
    for (int k = 1; k <= n; k++) {
        const bg_layer *l = &out[k - 1];
        const double vx = l->px / l->mass, vy = l->py / l->mass;  /* NaN for none */
        const bg_tensor kin = l->mass > 0.0 ? (bg_tensor){l->mvv.xx - l->px * vx,
                                                          l->mvv.xy - l->px * vy,
                                                          l->mvv.yy - l->py * vy}
                                            : (bg_tensor){0.0, 0.0, 0.0};  /* no disks */
        const bg_tensor total = {l->el.xx + l->dis.xx + l->tan.xx + kin.xx,
                                 l->el.xy + l->dis.xy + l->tan.xy + kin.xy,
                                 l->el.yy + l->dis.yy + l->tan.yy + kin.yy};
        set_at(L, t, "y", k, y0 + (k - 0.5) * dy);
        set_at(L, t, "disks", k, l->disks);
        set_at(L, t, "phi", k, l->area / area);
        set_at(L, t, "vx", k, vx);
        set_at(L, t, "vy", k, vy);
        set_at(L, t, "Tg", k, 0.5 * (kin.xx + kin.yy) / l->disks);
        set_part(L, t, "el", k, l->el, area);
        set_part(L, t, "dis", k, l->dis, area);
        set_part(L, t, "tan", k, l->tan, area);
        set_part(L, t, "kin", k, kin, area);
        set_part(L, t, "total", k, total, area);
    }
    free(out);
    lua_pushnumber(L, dy);
    lua_setfield(L, t, "dy");
    return 1;
}

static const luaL_Reg methods[] = {
    {"layers", l_layers},
    {NULL, NULL},
};

void bg_lua_open_layers(lua_State *L)
{
    bg_lua_add_methods(L, BG_SYSTEM_META, methods);
}
