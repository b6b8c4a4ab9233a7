/* lfit.c — bagnold.fit{model, x, y, err, start, fixed}: the weighted fits
 * of analysis/fit.h from Lua. Returns {p = {name = value}, err = {name =
 * error}, chi2_dof, dof, model, formula}; a parameter named in `fixed`
 * (name = value) is held there. bagnold.fit_models lists the models. */
#include "lfit.h"

#include <lauxlib.h>
#include <string.h>
#include "fit.h"
#include "options.h"

static const char *const fit_keys[] = {"model", "x", "y", "err", "start", "fixed", NULL};

/* Field `key` of the options as an array of n numbers (n = 0: any length). */
static double *numbers(lua_State *L, const char *key, size_t *n)
{
    lua_getfield(L, 1, key);
    if (!lua_istable(L, -1))
        bg_lua_error(L, "fit: '%s' must be a list of numbers", key);
    size_t len = (size_t)luaL_len(L, -1);
    if (*n && len != *n)
        bg_lua_error(L, "fit: '%s' has %d values, 'x' has %d", key, (int)len, (int)*n);
    double *v = lua_newuserdatauv(L, (len ? len : 1) * sizeof *v, 0);  /* GC frees */
    for (size_t i = 0; i < len; i++) {
        lua_geti(L, -2, (lua_Integer)i + 1);
        if (!lua_isnumber(L, -1))
            bg_lua_error(L, "fit: %s[%d] is not a number", key, (int)i + 1);
        v[i] = lua_tonumber(L, -1);
        lua_pop(L, 1);
    }
    lua_remove(L, -2);  /* the table; the buffer stays on the stack */
    *n = len;
    return v;
}

/* Long by design: the options table read field by field, then one call. */
static int l_fit(lua_State *L)
{
    bg_options_check(L, 1, "fit", fit_keys);
    const char *name = bg_options_string(L, 1, "fit", "model", NULL);
    if (!name)
        return bg_lua_error(L, "fit: option 'model' is required");
    const bg_fit_model *m = bg_fit_find(name);
    if (!m)
        return bg_lua_error(L, "fit: unknown model '%s' (crossover, qstar, power, phi_of_I, "
                            "mu_of_I)", name);
    size_t n = 0;
    const double *x = numbers(L, "x", &n);
    const double *y = numbers(L, "y", &n);
    const double *e = numbers(L, "err", &n);
    bg_fit_result r = {{0}, {0}, 0, 0, 0};
    int fixed[BG_FIT_MAX_PARAMS] = {0};
    lua_getfield(L, 1, "start");
    int start = lua_gettop(L);
    lua_getfield(L, 1, "fixed");
    int fix = lua_gettop(L);
    if (!lua_isnil(L, fix))
        luaL_checktype(L, fix, LUA_TTABLE);
    for (int k = 0; k < m->nparams; k++) {
        int given = 0;
        if (!lua_isnil(L, fix)) {
            lua_getfield(L, fix, m->params[k]);
            if (!lua_isnil(L, -1)) {
                r.p[k] = luaL_checknumber(L, -1);
                fixed[k] = given = 1;
            }
            lua_pop(L, 1);
        }
        if (!given) {
            if (!lua_istable(L, start))
                return bg_lua_error(L, "fit: 'start' must give a value for each of the free "
                                    "parameters of %s", m->formula);
            lua_getfield(L, start, m->params[k]);
            if (!lua_isnumber(L, -1))
                return bg_lua_error(L, "fit: start.%s is missing (%s)", m->params[k], m->formula);
            r.p[k] = lua_tonumber(L, -1);
            lua_pop(L, 1);
        }
    }
    char msg[256];
    if (bg_fit(m, x, y, e, n, fixed, &r, msg, sizeof msg) != BG_OK)
        return bg_lua_error(L, "fit: %s", msg);
    lua_createtable(L, 0, 6);
    lua_createtable(L, 0, m->nparams);
    for (int k = 0; k < m->nparams; k++) {
        lua_pushnumber(L, r.p[k]);
        lua_setfield(L, -2, m->params[k]);
    }
    lua_setfield(L, -2, "p");
    lua_createtable(L, 0, m->nparams);
    for (int k = 0; k < m->nparams; k++) {
        lua_pushnumber(L, r.err[k]);
        lua_setfield(L, -2, m->params[k]);
    }
    lua_setfield(L, -2, "err");
    lua_pushnumber(L, r.chi2_dof);
    lua_setfield(L, -2, "chi2_dof");
    lua_pushinteger(L, r.dof);
    lua_setfield(L, -2, "dof");
    lua_pushstring(L, m->name);
    lua_setfield(L, -2, "model");
    lua_pushstring(L, m->formula);
    lua_setfield(L, -2, "formula");
    return 1;
}

/* bagnold.fit_eval(model, p, x): the model's value, for drawing fits. */
static int l_eval(lua_State *L)
{
    const bg_fit_model *m = bg_fit_find(luaL_checkstring(L, 1));
    if (!m)
        return bg_lua_error(L, "fit_eval: unknown model '%s'", lua_tostring(L, 1));
    luaL_checktype(L, 2, LUA_TTABLE);
    double p[BG_FIT_MAX_PARAMS];
    for (int k = 0; k < m->nparams; k++) {
        lua_getfield(L, 2, m->params[k]);
        p[k] = luaL_checknumber(L, -1);
        lua_pop(L, 1);
    }
    lua_pushnumber(L, m->f(luaL_checknumber(L, 3), p));
    return 1;
}

void bg_lua_open_fit(lua_State *L)
{
    lua_pushcfunction(L, l_fit);
    lua_setfield(L, -2, "fit");
    lua_pushcfunction(L, l_eval);
    lua_setfield(L, -2, "fit_eval");
}
