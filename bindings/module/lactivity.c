/*
** lactivity.c: the activity of docs/model.md section 5 bound for Lua:
** sim:activity (set up on a zone), activity_set, activity_zone,
** activity_info, activity_rates, set_active, activity_step. The kernel
** keeps the activity's invariants (tentacle/tentacle.h); this file checks
** the options and turns them into kernel calls.
*/
#include "lactivity.h"

#include "lopt.h"
#include "lsel.h"
#include "lsim.h"

#include <limits.h>
#include <math.h>

#define check_sim ltt_sim_check

/* N0+ from 'fraction' or 'n0plus' in the options at arg (def if neither) */
static double opt_n0plus(lua_State *L, int arg, int n, double def) {
  int hf = ltt_opt_has(L, arg, "fraction"), hn = ltt_opt_has(L, arg, "n0plus");
  if (hf && hn) luaL_argerror(L, arg, "give 'fraction' or 'n0plus', not both");
  if (hf) return n * ltt_opt_number(L, arg, "fraction", 0, -HUGE_VAL, HUGE_VAL);
  if (hn) return ltt_opt_number(L, arg, "n0plus", 0, -HUGE_VAL, HUGE_VAL);
  return def;
}

/* the activity's c_perp from option 'c_perp' or its deprecated alias
** 'c_on' (def if neither); *has whether one was given */
static double opt_c_perp(lua_State *L, int arg, double def, int *has) {
  const char *k = ltt_opt_alias(L, arg, "c_perp", "c_on");
  if (has) *has = k != NULL;
  return k ? ltt_opt_number(L, arg, k, def, -HUGE_VAL, HUGE_VAL) : def;
}

/*
** sim:activity{zone = sel, fraction = f | n0plus = k, c_perp = 1, mu =
** 10/N, f_switch = 0.1, local = true, initial = round(N0+) |
** initial_fraction, exclude = sel}: set up the activity of docs/model.md
** section 5 on the zone (N = its size), replacing any previous one.
** N0+/N in [0, 1]; c_perp (1/a0; c_on is its deprecated alias) is the
** c_perp of an active vertex; mu >= 0; f_switch in [0, 1] of the zone
** tried after each sweep; local = false drops n+/n (mean field). The
** initial active vertices are drawn uniformly from zone minus exclude.
*/
static int sim_activity(lua_State *L) {
  static const char *const keys[] = {"zone",    "fraction", "n0plus", "c_perp",  "c_on",
                                     "mu",      "f_switch", "local",  "initial", "initial_fraction",
                                     "exclude", NULL};
  ltt_sim *u = check_sim(L, 1);
  tt_sim *s = u->s;
  int nv = tt_sim_nv(s);
  ltt_opt_keys(L, 2, keys);
  ltt_sel *zone = ltt_opt_sel(L, 2, "zone", nv, 1);
  int n = zone->count;
  tt_activity_params p;
  if (!ltt_opt_has(L, 2, "fraction") && !ltt_opt_has(L, 2, "n0plus"))
    return luaL_argerror(L, 2, "option 'fraction' or 'n0plus' is required");
  p.n0plus = opt_n0plus(L, 2, n, 0);
  double c_perp = opt_c_perp(L, 2, 1.0, NULL);
  p.mu = ltt_opt_number(L, 2, "mu", 10.0 / n, -HUGE_VAL, HUGE_VAL);
  p.f_switch = ltt_opt_number(L, 2, "f_switch", 0.1, -HUGE_VAL, HUGE_VAL);
  p.local = ltt_opt_boolean(L, 2, "local", 1);
  ltt_sel *ex = ltt_opt_sel(L, 2, "exclude", nv, 0);
  int eligible = 0;
  for (int v = 0; v < nv; v++) eligible += zone->in[v] && !(ex && ex->in[v]);
  if (ltt_opt_has(L, 2, "initial") && ltt_opt_has(L, 2, "initial_fraction"))
    return luaL_argerror(L, 2, "give 'initial' or 'initial_fraction', not both");
  lua_Integer k0 = (lua_Integer)floor(p.n0plus + 0.5);
  if (ltt_opt_has(L, 2, "initial_fraction"))
    k0 = (lua_Integer)floor(n * ltt_opt_number(L, 2, "initial_fraction", 0, 0, 1) + 0.5);
  k0 = ltt_opt_integer(L, 2, "initial", k0, INT_MIN, INT_MAX);
  int *z = ltt_scratch_ints(L, n), *pick = ltt_scratch_ints(L, eligible);
  for (int v = 0, i = 0, j = 0; v < nv; v++) {
    if (!zone->in[v]) continue;
    z[i++] = v;
    if (!(ex && ex->in[v])) pick[j++] = v;
  }
  tt_activity *a;
  int st = tt_activity_new(s, z, n, &p, &a); /* the kernel checks the values */
  if (st != TT_OK) return ltt_kernel_error(L, "activity", s, st);
  if (k0 < 0 || k0 > eligible) { /* before the activity replaces the old one */
    tt_activity_free(a);
    return luaL_argerror(
        L, 2,
        lua_pushfstring(L,
                        "%I initial active vertices but %d zone vertices outside 'exclude' "
                        "(initial must be in [0, %d])",
                        k0, eligible, eligible));
  }
  st = tt_sim_set_activity(s, a); /* the old zone goes back to c_perp 0 */
  if (st != TT_OK) return ltt_kernel_error(L, "activity", s, st);
  for (int v = 0; v < nv; v++) tt_activity_set_c_perp(s, v, c_perp);
  st = tt_activity_activate(s, pick, eligible, (int)k0);
  if (st != TT_OK) return ltt_kernel_error(L, "activity", s, st);
  return 0;
}

/* the sim of u, which must have an activity */
static tt_sim *check_act(lua_State *L, ltt_sim *u) {
  if (!tt_activity_size(u->s)) luaL_error(L, "no activity (set one up with sim:activity)");
  return u->s;
}

/*
** sim:activity_set{fraction | n0plus, c_perp (c_on: deprecated), mu,
** f_switch, local}: change the activity's parameters (c_perp on every
** vertex; active vertices take it at once)
*/
static int sim_activity_set(lua_State *L) {
  static const char *const keys[] = {"fraction", "n0plus",   "c_perp", "c_on",
                                     "mu",       "f_switch", "local",  NULL};
  ltt_sim *u = check_sim(L, 1);
  tt_sim *s = check_act(L, u);
  ltt_opt_keys(L, 2, keys);
  tt_activity_params p;
  tt_activity_get_params(s, &p);
  int n = tt_activity_size(s);
  p.n0plus = opt_n0plus(L, 2, n, p.n0plus);
  int has_c;
  double c_perp = opt_c_perp(L, 2, 0, &has_c);
  p.mu = ltt_opt_number(L, 2, "mu", p.mu, -HUGE_VAL, HUGE_VAL);
  p.f_switch = ltt_opt_number(L, 2, "f_switch", p.f_switch, -HUGE_VAL, HUGE_VAL);
  p.local = ltt_opt_boolean(L, 2, "local", p.local);
  int st = tt_activity_set_params(s, &p);
  if (st != TT_OK) return ltt_kernel_error(L, "activity_set", s, st);
  if (has_c)
    for (int v = 0, nv = tt_sim_nv(s); v < nv; v++) tt_activity_set_c_perp(s, v, c_perp);
  return 0;
}

/*
** sim:activity_zone(sel): replace the zone (a geometric rule re-applied):
** vertices that leave become inactive, those that join start inactive.
** N0+ is kept as a count; sel must select at least one vertex.
*/
static int sim_activity_zone(lua_State *L) {
  ltt_sim *u = check_sim(L, 1);
  tt_sim *s = check_act(L, u);
  int nv = tt_sim_nv(s);
  ltt_sel *sel = ltt_sel_check(L, 2, nv);
  int *z = ltt_scratch_ints(L, sel->count);
  for (int v = 0, i = 0; v < nv; v++)
    if (sel->in[v]) z[i++] = v;
  int st = tt_activity_set_zone(s, z, sel->count);
  if (st != TT_OK) return ltt_kernel_error(L, "activity_zone", s, st);
  tt_activity_params p;
  tt_activity_get_params(s, &p);
  if (p.n0plus > tt_activity_size(s)) {
    p.n0plus = tt_activity_size(s);
    tt_activity_set_params(s, &p);
  }
  return 0;
}

/*
** sim:activity_info() -> {n, nplus, nminus, A, A0, n0plus, fraction
** (N+/N), target (N0+/N), mu, f_switch, local, tries, on, off}, or nil
** without activity
*/
static int sim_activity_info(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  if (!tt_activity_size(s)) {
    lua_pushnil(L);
    return 1;
  }
  tt_activity_params p;
  tt_activity_get_params(s, &p);
  int n = tt_activity_size(s), nplus = tt_activity_nplus(s);
  long long tries, on, off;
  tt_activity_counters(s, &tries, &on, &off);
  lua_createtable(L, 0, 14);
  lua_pushinteger(L, n);
  lua_setfield(L, -2, "n");
  lua_pushinteger(L, nplus);
  lua_setfield(L, -2, "nplus");
  lua_pushinteger(L, n - nplus);
  lua_setfield(L, -2, "nminus");
  lua_pushinteger(L, 2 * nplus - n);
  lua_setfield(L, -2, "A");
  lua_pushnumber(L, 2 * p.n0plus - n);
  lua_setfield(L, -2, "A0");
  lua_pushnumber(L, p.n0plus);
  lua_setfield(L, -2, "n0plus");
  lua_pushnumber(L, (double)nplus / n);
  lua_setfield(L, -2, "fraction");
  lua_pushnumber(L, p.n0plus / n);
  lua_setfield(L, -2, "target");
  lua_pushnumber(L, p.mu);
  lua_setfield(L, -2, "mu");
  lua_pushnumber(L, p.f_switch);
  lua_setfield(L, -2, "f_switch");
  lua_pushboolean(L, p.local);
  lua_setfield(L, -2, "local");
  lua_pushinteger(L, (lua_Integer)tries);
  lua_setfield(L, -2, "tries");
  lua_pushinteger(L, (lua_Integer)on);
  lua_setfield(L, -2, "on");
  lua_pushinteger(L, (lua_Integer)off);
  lua_setfield(L, -2, "off");
  return 1;
}

/*
** sim:activity_rates(i) -> P(-+), P(+-) of vertex i now (0, 0 outside
** the zone)
*/
static int sim_activity_rates(lua_State *L) {
  tt_sim *s = check_act(L, check_sim(L, 1));
  int v = ltt_check_vertex(L, 2, tt_sim_nv(s));
  lua_pushnumber(L, tt_activity_p_on(s, v));
  lua_pushnumber(L, tt_activity_p_off(s, v));
  return 2;
}

/*
** sim:set_active(sel, on): set the state of the selected vertices (every
** one must be in the zone)
*/
static int sim_set_active(lua_State *L) {
  tt_sim *s = check_act(L, check_sim(L, 1));
  ltt_sel *sel = ltt_sel_check(L, 2, tt_sim_nv(s));
  luaL_checktype(L, 3, LUA_TBOOLEAN);
  int on = lua_toboolean(L, 3);
  for (int v = 0; v < sel->nv; v++)
    if (sel->in[v] && !tt_activity_member(s, v))
      return luaL_argerror(L, 2,
                           lua_pushfstring(L, "vertex %d is not in the activity zone", v + 1));
  for (int v = 0; v < sel->nv; v++)
    if (sel->in[v]) tt_activity_set(s, v, on);
  return 0;
}

/*
** sim:activity_step([n = 1]): n rounds of switching without sweeps
*/
static int sim_activity_step(lua_State *L) {
  tt_sim *s = check_act(L, check_sim(L, 1));
  lua_Integer n = luaL_optinteger(L, 2, 1);
  luaL_argcheck(L, n >= 0, 2, "round count must be in [0, inf)");
  for (lua_Integer i = 0; i < n; i++) tt_activity_step(s);
  return 0;
}

const luaL_Reg ltt_activity_methods[] = {{"activity", sim_activity},
                                         {"activity_set", sim_activity_set},
                                         {"activity_zone", sim_activity_zone},
                                         {"activity_info", sim_activity_info},
                                         {"activity_rates", sim_activity_rates},
                                         {"activity_step", sim_activity_step},
                                         {"set_active", sim_set_active},
                                         {NULL, NULL}};
