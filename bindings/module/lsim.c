/*
** lsim.c: the "tentacle.Sim" type: the builders (tentacle.icosphere,
** tentacle.hydra), the lifecycle, the terms and global coefficients, the
** per-vertex parameters and the queries. Lua never holds a pointer into
** the kernel: it gets 1-based vertex indices, selections (lsel.c) and
** copies. Every options table is checked and parsed into C values before
** anything is allocated or changed.
*/
#include "lsim.h"

#include "lopt.h"
#include "lsel.h"

#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define SEED_MAX 4294967295.0


ltt_sim *ltt_sim_check(lua_State *L, int arg) {
  ltt_sim *u = luaL_checkudata(L, arg, LTT_SIM);
  if (!u->s) luaL_error(L, "attempt to use a closed sim");
  return u;
}

#define check_sim ltt_sim_check

void ltt_sim_callback(lua_State *L, ltt_sim *u, int nargs, int nresults) {
  u->busy++;
  int st = lua_pcall(L, nargs, nresults, 0);
  u->busy--;
  if (st != LUA_OK) lua_error(L);
}

void ltt_sim_unlocked(lua_State *L, const ltt_sim *u, const char *what) {
  if (u->running) luaL_error(L, "%s: not allowed while the sim runs a stage", what);
  if (u->busy)
    luaL_error(L,
               "%s: not allowed inside a callback of this sim's where or "
               "set_directors",
               what);
}

/* push a closed Sim with an empty info table as its user value */
static ltt_sim *push_sim(lua_State *L) {
  ltt_sim *u = lua_newuserdatauv(L, sizeof *u, 1);
  u->s = NULL;
  u->running = 0;
  u->busy = 0;
  luaL_setmetatable(L, LTT_SIM);
  lua_newtable(L);
  lua_setiuservalue(L, -2, 1);
  return u;
}

/* info[k] = number (the Sim is on top) */
static void info_number(lua_State *L, const char *k, double x) {
  lua_getiuservalue(L, -1, 1);
  lua_pushnumber(L, x);
  lua_setfield(L, -2, k);
  lua_pop(L, 1);
}

static void info_integer(lua_State *L, const char *k, lua_Integer x) {
  lua_getiuservalue(L, -1, 1);
  lua_pushinteger(L, x);
  lua_setfield(L, -2, k);
  lua_pop(L, 1);
}

static void info_string(lua_State *L, const char *k, const char *x) {
  lua_getiuservalue(L, -1, 1);
  lua_pushstring(L, x);
  lua_setfield(L, -2, k);
  lua_pop(L, 1);
}

/*
** tentacle.icosphere{nu = 4, seed = 1} -> Sim. A geodesic icosphere of
** frequency nu (N = 10 nu^2 + 2 vertices), shortest edge 1.02 a0,
** kappa = 10 everywhere, no other term.
*/
static int l_icosphere(lua_State *L) {
  static const char *const keys[] = {"nu", "seed", NULL};
  if (lua_isnoneornil(L, 1)) lua_settop(L, 0), lua_newtable(L);
  ltt_opt_keys(L, 1, keys);
  int nu = (int)ltt_opt_integer(L, 1, "nu", 4, 1, TT_ICO_NU_MAX);
  unsigned long seed = (unsigned long)ltt_opt_integer(L, 1, "seed", 1, 0, (lua_Integer)SEED_MAX);
  ltt_sim *u = push_sim(L);
  tt_mesh *m;
  double radius;
  int st = tt_build_icosphere(nu, &m, &radius);
  if (st == TT_OK) st = tt_sim_new(m, seed, &u->s);
  if (st != TT_OK) return ltt_kernel_error(L, "icosphere", NULL, st);
  info_string(L, "builder", "icosphere");
  info_integer(L, "nu", nu);
  info_number(L, "radius", radius);
  info_integer(L, "seed", (lua_Integer)seed);
  return 1;
}

/*
** tentacle.hydra{n = 2500, length_ratio = 1.5, seed = 1} -> Sim. The body
** plan of docs/model.md section 6 (tags apex, cap, cylinder, foot); its
** geometry is in sim:info() (radius, length, z_cap, z_foot, corner,
** apex as a 1-based index).
*/
static int l_hydra(lua_State *L) {
  static const char *const keys[] = {"n", "length_ratio", "seed", NULL};
  if (lua_isnoneornil(L, 1)) lua_settop(L, 0), lua_newtable(L);
  ltt_opt_keys(L, 1, keys);
  tt_hydra_opts o;
  tt_hydra_defaults(&o);
  o.n = (int)ltt_opt_integer(L, 1, "n", o.n > 0 ? o.n : 2500, TT_HYDRA_N_MIN, TT_HYDRA_N_MAX);
  o.length_ratio =
      ltt_opt_number(L, 1, "length_ratio", o.length_ratio, TT_HYDRA_RATIO_MIN, TT_HYDRA_RATIO_MAX);
  unsigned long seed = (unsigned long)ltt_opt_integer(L, 1, "seed", 1, 0, (lua_Integer)SEED_MAX);
  ltt_sim *u = push_sim(L);
  tt_mesh *m;
  int st = tt_build_hydra(&o, &m);
  if (st == TT_OK) st = tt_sim_new(m, seed, &u->s);
  if (st != TT_OK) return ltt_kernel_error(L, "hydra", NULL, st);
  info_string(L, "builder", "hydra");
  info_integer(L, "n", o.n);
  info_number(L, "length_ratio", o.length_ratio);
  info_number(L, "radius", o.radius);
  info_number(L, "length", o.length);
  info_number(L, "z_cap", o.z_cap);
  info_number(L, "z_foot", o.z_foot);
  info_number(L, "corner", o.corner);
  info_integer(L, "apex", o.apex + 1);
  info_integer(L, "seed", (lua_Integer)seed);
  return 1;
}

/*
** sim:close() (also __gc and __close): free the simulation; safe twice.
*/
static int sim_close(lua_State *L) {
  ltt_sim *u = luaL_checkudata(L, 1, LTT_SIM);
  if (u->running) return luaL_error(L, "cannot close a sim while it runs a stage");
  if (u->busy)
    return luaL_error(L,
                      "cannot close a sim inside a callback of its where or "
                      "set_directors");
  tt_sim_free(u->s);
  u->s = NULL;
  return 0;
}

static int sim_tostring(lua_State *L) {
  ltt_sim *u = luaL_checkudata(L, 1, LTT_SIM);
  if (!u->s) lua_pushliteral(L, "tentacle.Sim (closed)");
  else
    lua_pushfstring(L, "tentacle.Sim (%d vertices, %I sweeps, E = %f)", tt_sim_nv(u->s),
                    (lua_Integer)tt_sim_sweep_count(u->s), (lua_Number)tt_sim_energy(u->s));
  return 1;
}

/*
** sim:info() -> a copy of the build record (builder, seed and the
** builder's geometry outputs)
*/
static int sim_info(lua_State *L) {
  check_sim(L, 1);
  lua_newtable(L);
  lua_getiuservalue(L, 1, 1);
  lua_pushnil(L);
  while (lua_next(L, -2)) {
    lua_pushvalue(L, -2);
    lua_insert(L, -2);
    lua_settable(L, -5);
  }
  lua_pop(L, 1);
  return 1;
}

/*
** sim:size() -> vertices, edges, faces
*/
static int sim_size(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  lua_pushinteger(L, tt_sim_nv(s));
  lua_pushinteger(L, tt_sim_ne(s));
  lua_pushinteger(L, tt_sim_nf(s));
  return 3;
}

/* ====================================================================== */
/* terms and global parameters                                             */

/*
** sim:set_terms{aniso = true, ll = true, volume = false, pressure = false}:
** exactly the terms given true are on (isotropic bending always is).
** Turning a nematic term on creates random tangent directors and zero
** anisotropic coefficients; turning both off discards them. Turning
** volume on with v0 unset takes v0 = the current volume.
*/
static int sim_set_terms(lua_State *L) {
  ltt_sim *u = check_sim(L, 1);
  int nt;
  const tt_term *t = tt_energy_terms(&nt);
  const char *keys[16];
  for (int i = 0; i < nt && i < 15; i++) keys[i] = t[i].name;
  keys[nt < 15 ? nt : 15] = NULL;
  ltt_opt_keys(L, 2, keys);
  if (u->busy) ltt_sim_unlocked(L, u, "set_terms"); /* set_directors holds the directors */
  unsigned terms = 0;
  for (int i = 0; i < nt; i++)
    if (ltt_opt_boolean(L, 2, t[i].name, 0)) terms |= t[i].bit;
  int st = tt_sim_set_terms(u->s, terms); /* v0 unset: the volume now */
  if (st != TT_OK) return ltt_kernel_error(L, "set_terms", u->s, st);
  return 0;
}

/*
** sim:terms() -> {aniso = bool, ll = bool, volume = bool, pressure = bool}
*/
static int sim_terms(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  int nt;
  const tt_term *t = tt_energy_terms(&nt);
  lua_createtable(L, 0, nt);
  for (int i = 0; i < nt; i++) {
    lua_pushboolean(L, (tt_sim_terms(s) & t[i].bit) != 0);
    lua_setfield(L, -2, t[i].name);
  }
  return 1;
}


/*
** sim:set{eps_ll, beta | temperature, kv, v0, dp, sigma, sigma_phi,
** moves = {shift, rotate, flip}, threads}: global coefficients (k_B T
** units), the shift half width sigma (a0) in (0, 1], the rotation half
** width sigma_phi (rad) in (0, pi], the default move weights (attempts
** per N for shift and rotate, per edge for flip), threads 1 (serial
** sweeps) or 2 (split sweeps: each sweep in two halves at once).
** Recomputes the energy.
*/
static int sim_set(lua_State *L) {
  static const char *const keys[] = {"eps_ll", "beta",      "temperature", "kv",      "v0", "dp",
                                     "sigma",  "sigma_phi", "moves",       "threads", NULL};
  tt_sim *s = check_sim(L, 1)->s;
  ltt_opt_keys(L, 2, keys);
  if (ltt_opt_has(L, 2, "beta") && ltt_opt_has(L, 2, "temperature"))
    return luaL_argerror(L, 2, "give 'beta' or 'temperature', not both");
  tt_sim_globals g;
  tt_sim_get_globals(s, &g);
  g.eps_ll = ltt_opt_number(L, 2, "eps_ll", g.eps_ll, -HUGE_VAL, HUGE_VAL);
  /* the kernel checks every value (tt_sim_errmsg names the one refused) */
  g.beta = ltt_opt_number(L, 2, "beta", g.beta, -HUGE_VAL, HUGE_VAL);
  if (ltt_opt_has(L, 2, "temperature"))
    g.beta = 1.0 / ltt_opt_number(L, 2, "temperature", 1.0, -HUGE_VAL, HUGE_VAL);
  g.kv = ltt_opt_number(L, 2, "kv", g.kv, -HUGE_VAL, HUGE_VAL);
  g.v0 = ltt_opt_number(L, 2, "v0", g.v0, -HUGE_VAL, HUGE_VAL);
  g.dp = ltt_opt_number(L, 2, "dp", g.dp, -HUGE_VAL, HUGE_VAL);
  g.sigma = ltt_opt_number(L, 2, "sigma", g.sigma, -HUGE_VAL, HUGE_VAL);
  g.sigma_phi = ltt_opt_number(L, 2, "sigma_phi", g.sigma_phi, -HUGE_VAL, HUGE_VAL);
  double w[TT_NMOVE];
  tt_sim_get_weights(s, w);
  ltt_opt_moves(L, 2, w);
  int threads = (int)ltt_opt_integer(L, 2, "threads", tt_sim_threads(s), INT_MIN, INT_MAX);
  int st = tt_sim_set_threads(s, threads);
  if (st == TT_OK) st = tt_sim_set_weights(s, w);
  if (st == TT_OK) st = tt_sim_set_globals(s, &g); /* recomputes the energy */
  if (st != TT_OK) return ltt_kernel_error(L, "sim:set", s, st);
  return 0;
}

/*
** sim:get() -> {eps_ll, beta, temperature, kv, v0, dp, sigma, sigma_phi,
** moves = {shift, rotate, flip}, threads}
*/
static int sim_get(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  tt_sim_globals g;
  tt_sim_get_globals(s, &g);
  double w[TT_NMOVE];
  tt_sim_get_weights(s, w);
  lua_createtable(L, 0, 10);
  lua_pushinteger(L, tt_sim_threads(s));
  lua_setfield(L, -2, "threads");
  lua_pushnumber(L, g.eps_ll);
  lua_setfield(L, -2, "eps_ll");
  lua_pushnumber(L, g.beta);
  lua_setfield(L, -2, "beta");
  lua_pushnumber(L, 1.0 / g.beta);
  lua_setfield(L, -2, "temperature");
  lua_pushnumber(L, g.kv);
  lua_setfield(L, -2, "kv");
  lua_pushnumber(L, g.v0);
  lua_setfield(L, -2, "v0");
  lua_pushnumber(L, g.dp);
  lua_setfield(L, -2, "dp");
  lua_pushnumber(L, g.sigma);
  lua_setfield(L, -2, "sigma");
  lua_pushnumber(L, g.sigma_phi);
  lua_setfield(L, -2, "sigma_phi");
  lua_createtable(L, 0, TT_NMOVE);
  for (int i = 0; i < TT_NMOVE; i++) {
    lua_pushnumber(L, w[i]);
    lua_setfield(L, -2, ltt_move_names[i]);
  }
  lua_setfield(L, -2, "moves");
  return 1;
}

/* ====================================================================== */
/* per-vertex parameters                                                   */

/*
** The per-vertex values by name: c_par, c_perp (the vertex's current
** spontaneous curvatures) and c_perp_on (the activity's c_perp of an
** active vertex); cpar, cperp and c_on are their older names, accepted
** everywhere for now (docs/lua-api.md).
*/
static const char *const vertex_keys[] = {"kappa",  "kpar",      "kperp", "c_par",
                                          "c_perp", "c_perp_on", "label", NULL};
static const char *const vertex_alias[] = {NULL, NULL, NULL, "cpar", "cperp", "c_on", NULL};

/*
** sim:set_vertex(sel, {kappa, kpar, kperp, c_par, c_perp, c_perp_on,
** label}): per-vertex values on every selected vertex. kappa, kpar, kperp
** >= 0 (k_B T); c_par, c_perp, c_perp_on in 1/a0; label an integer zone
** label that travels with the vertex. kpar..c_perp need the 'aniso' term;
** c_perp of an activity-zone vertex belongs to the activity (set
** c_perp_on instead); c_perp_on needs an activity. Recomputes the energy.
*/
static int sim_set_vertex(lua_State *L) {
  static const char *const keys[] = {"kappa", "kpar", "kperp", "c_par", "c_perp", "c_perp_on",
                                     "label", "cpar", "cperp", "c_on",  NULL};
  ltt_sim *u = check_sim(L, 1);
  tt_sim *s = u->s;
  int nv = tt_sim_nv(s);
  ltt_sel *sel = ltt_sel_check(L, 2, nv);
  ltt_opt_keys(L, 3, keys);
  const char *given[6];
  for (int i = 0; i < 6; i++) given[i] = ltt_opt_alias(L, 3, vertex_keys[i], vertex_alias[i]);
  tt_vertex_values p;
  memset(&p, 0, sizeof p);
  for (int i = 0; i < 6; i++) { /* the kernel checks the values */
    if (!given[i]) continue;
    double x = ltt_opt_number(L, 3, given[i], 0, -HUGE_VAL, HUGE_VAL);
    if (i < TT_NPARAM) {
      p.has |= TT_SET_PARAM(i);
      p.value[i] = x;
    } else {
      p.has |= TT_SET_C_PERP_ON;
      p.c_perp_on = x;
    }
  }
  if (ltt_opt_has(L, 3, "label")) p.has |= TT_SET_LABEL;
  p.label = (int)ltt_opt_integer(L, 3, "label", 0, -2147483647, 2147483647);
  int st = tt_sim_set_vertices(s, sel->in, &p);
  if (st != TT_OK) return ltt_kernel_error(L, "set_vertex", s, st);
  return 0;
}

static const char *const value_names[] = {
    "kappa",  "kpar",   "kperp",  "c_par",  "c_perp", "c_perp_on", "label", "tag",
    "pinned", "active", "member", "degree", "cpar",   "cperp",     "c_on",  NULL};
const char *const ltt_tag_names[] = {"none", "apex", "cap", "cylinder", "foot", NULL};

const char *ltt_tag_name(const tt_sim *s, int v) {
  int t = tt_sim_tag(s, v);
  return ltt_tag_names[t >= 0 && t < TT_NTAG ? t : 0];
}

/*
** sim:values(name) -> a new table of one per-vertex value for vertices
** 1..N; name is one of kappa, kpar, kperp, c_par, c_perp, c_perp_on,
** label, tag (tag names), pinned, active, member (booleans), degree (or
** the older cpar, cperp, c_on)
*/
static int sim_values(lua_State *L) {
  ltt_sim *u = check_sim(L, 1);
  tt_sim *s = u->s;
  int a = tt_activity_size(s) > 0;
  int which = luaL_checkoption(L, 2, NULL, value_names);
  const char *name = value_names[which];
  if (which >= 12) which -= 9; /* cpar, cperp, c_on: c_par, c_perp, c_perp_on */
  if (which == 5 && !a)
    return luaL_argerror(L, 2, lua_pushfstring(L, "'%s' needs an activity (sim:activity)", name));
  if (which >= 1 && which <= 4 && !tt_sim_has_param(s, which))
    return luaL_argerror(L, 2, lua_pushfstring(L, "'%s' needs the 'aniso' term", name));
  int nv = tt_sim_nv(s);
  lua_createtable(L, nv, 0);
  for (int v = 0; v < nv; v++) {
    switch (which) {
      case 5: lua_pushnumber(L, tt_activity_c_perp(s, v)); break;
      case 6: lua_pushinteger(L, tt_sim_label(s, v)); break;
      case 7: lua_pushstring(L, ltt_tag_name(s, v)); break;
      case 8: lua_pushboolean(L, tt_sim_pinned(s, v)); break;
      case 9: lua_pushboolean(L, tt_activity_active(s, v)); break;
      case 10: lua_pushboolean(L, tt_activity_member(s, v)); break;
      case 11: lua_pushinteger(L, tt_sim_degree(s, v)); break;
      default: lua_pushnumber(L, tt_sim_param(s, which, v)); break;
    }
    lua_rawseti(L, -2, v + 1);
  }
  return 1;
}

/*
** sim:vertex(i) -> a table describing vertex i: x, y, z, normal, area,
** H (mean curvature, 1/a0), tag, label, degree, pinned, kappa, and with
** directors kpar, kperp, c_par, c_perp, director, frozen; with an
** activity member, active, c_perp_on (and the older names cpar, cperp,
** c_on with the same values)
*/
static int sim_vertex(lua_State *L) {
  ltt_sim *u = check_sim(L, 1);
  tt_sim *s = u->s;
  int v = ltt_check_vertex(L, 2, tt_sim_nv(s));
  const double *x = tt_sim_positions(s) + 3 * v;
  double n[3], area = tt_sim_normal(s, v, n);
  lua_createtable(L, 0, 20);
  lua_pushnumber(L, x[0]);
  lua_setfield(L, -2, "x");
  lua_pushnumber(L, x[1]);
  lua_setfield(L, -2, "y");
  lua_pushnumber(L, x[2]);
  lua_setfield(L, -2, "z");
  ltt_set_vec(L, "normal", n);
  lua_pushnumber(L, area);
  lua_setfield(L, -2, "area");
  lua_pushnumber(L, tt_sim_mean_curvature(s, v));
  lua_setfield(L, -2, "H");
  lua_pushstring(L, ltt_tag_name(s, v));
  lua_setfield(L, -2, "tag");
  lua_pushinteger(L, tt_sim_label(s, v));
  lua_setfield(L, -2, "label");
  lua_pushinteger(L, tt_sim_degree(s, v));
  lua_setfield(L, -2, "degree");
  lua_pushboolean(L, tt_sim_pinned(s, v));
  lua_setfield(L, -2, "pinned");
  lua_pushnumber(L, tt_sim_param(s, TT_PARAM_KAPPA, v));
  lua_setfield(L, -2, "kappa");
  if (tt_sim_has_param(s, TT_PARAM_KPAR)) {
    for (int p = TT_PARAM_KPAR; p <= TT_PARAM_CPERP; p++) {
      lua_pushnumber(L, tt_sim_param(s, p, v));
      lua_setfield(L, -2, vertex_keys[p]);
      if (vertex_alias[p]) {
        lua_pushnumber(L, tt_sim_param(s, p, v));
        lua_setfield(L, -2, vertex_alias[p]);
      }
    }
  }
  if (tt_sim_directors(s)) {
    ltt_set_vec(L, "director", tt_sim_directors(s) + 3 * v);
    ltt_set_vec(L, "frozen", tt_sim_frozen(s) + 3 * v);
  }
  if (tt_activity_size(s)) {
    lua_pushboolean(L, tt_activity_member(s, v));
    lua_setfield(L, -2, "member");
    lua_pushboolean(L, tt_activity_active(s, v));
    lua_setfield(L, -2, "active");
    lua_pushnumber(L, tt_activity_c_perp(s, v));
    lua_setfield(L, -2, "c_perp_on");
    lua_pushnumber(L, tt_activity_c_perp(s, v));
    lua_setfield(L, -2, "c_on");
  }
  return 1;
}

/*
** sim:neighbours(i) -> the neighbours of vertex i, counter-clockwise seen
** from outside
*/
static int sim_neighbours(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  int v = ltt_check_vertex(L, 2, tt_sim_nv(s));
  int nb[TT_DEG_MAX], d = tt_sim_neighbours(s, v, nb);
  lua_createtable(L, d, 0);
  for (int k = 0; k < d; k++) {
    lua_pushinteger(L, nb[k] + 1);
    lua_rawseti(L, -2, k + 1);
  }
  return 1;
}

/* ====================================================================== */
/* queries                                                                 */

static const char *const energy_names[TT_NENERGY] = {"bend", "par",    "perp",
                                                     "ll",   "volume", "pressure"};

static void push_energy(lua_State *L, const double *e) {
  lua_createtable(L, 0, TT_NENERGY + 1);
  double t = 0;
  for (int k = 0; k < TT_NENERGY; k++) {
    lua_pushnumber(L, e[k]);
    lua_setfield(L, -2, energy_names[k]);
    t += e[k];
  }
  lua_pushnumber(L, t);
  lua_setfield(L, -2, "total");
}

/*
** sim:energy() -> {bend, par, perp, ll, volume, pressure, total} (k_B T,
** running totals); sim:energy_full() -> the same recomputed from scratch
*/
static int sim_energy(lua_State *L) {
  double e[TT_NENERGY];
  tt_sim_energies(check_sim(L, 1)->s, e);
  push_energy(L, e);
  return 1;
}

static int sim_energy_full(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  double e[TT_NENERGY];
  int st = tt_energy_full(s, e);
  if (st != TT_OK) return ltt_kernel_error(L, "energy_full", NULL, st);
  push_energy(L, e);
  return 1;
}

/*
** sim:area() (a0^2), sim:volume() (a0^3), sim:sweeps() (sweeps done).
** Area and volume are summed from the current geometry (the running
** totals are kept only by the terms that need them).
*/
static int sim_area(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  lua_pushnumber(L, tt_sim_area_now(s));
  return 1;
}

static int sim_volume(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  lua_pushnumber(L, tt_sim_volume_now(s));
  return 1;
}

static int sim_sweeps(lua_State *L) {
  lua_pushinteger(L, (lua_Integer)tt_sim_sweep_count(check_sim(L, 1)->s));
  return 1;
}

/*
** sim:acceptance() -> {shift, rotate, flip} acceptance ratios (0 where
** nothing was tried) with .attempts and .accepted tables of counts
*/
static int sim_acceptance(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  long long att[TT_NMOVE], acc[TT_NMOVE];
  tt_sim_counters(s, att, acc);
  lua_createtable(L, 0, TT_NMOVE + 2);
  for (int k = 0; k < TT_NMOVE; k++) {
    lua_pushnumber(L, att[k] ? (double)acc[k] / (double)att[k] : 0.0);
    lua_setfield(L, -2, ltt_move_names[k]);
  }
  for (int w = 0; w < 2; w++) {
    lua_createtable(L, 0, TT_NMOVE);
    for (int k = 0; k < TT_NMOVE; k++) {
      lua_pushinteger(L, (lua_Integer)(w ? acc[k] : att[k]));
      lua_setfield(L, -2, ltt_move_names[k]);
    }
    lua_setfield(L, -2, w ? "accepted" : "attempts");
  }
  return 1;
}

/*
** sim:reset_counters(): zero the move and activity counters
*/
static int sim_reset_counters(lua_State *L) {
  ltt_sim *u = check_sim(L, 1);
  tt_sim_reset_counters(u->s);
  tt_activity_reset_counters(u->s);
  return 0;
}

/*
** sim:reseed(seed): seed the random generator afresh (an integer in [0,
** 2^32 - 1]); the state stays, the random numbers from here on are
** seed's (a run branched from another's checkpoint)
*/
static int sim_reseed(lua_State *L) {
  ltt_sim *u = check_sim(L, 1);
  lua_Integer seed = luaL_checkinteger(L, 2);
  luaL_argcheck(L, seed >= 0 && seed <= (lua_Integer)SEED_MAX, 2,
                "seed must be in [0, 4294967295]");
  tt_sim_reseed(u->s, (unsigned long)seed);
  return 0;
}

static void push_flat(lua_State *L, const double *x, int n) {
  lua_createtable(L, n, 0);
  for (int i = 0; i < n; i++) {
    lua_pushnumber(L, x[i]);
    lua_rawseti(L, -2, i + 1);
  }
}

/*
** sim:positions() -> {x1, y1, z1, x2, ...} (a copy, 3 N numbers, a0)
*/
static int sim_positions(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  push_flat(L, tt_sim_positions(s), 3 * tt_sim_nv(s));
  return 1;
}

static const char *const dir_which[] = {"current", "frozen", NULL};

/*
** sim:directors([which = 'current']) -> flat copy of the directors, or of
** the frozen directions of pinned vertices ('frozen'); nil without
** directors
*/
static int sim_directors(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  int w = luaL_checkoption(L, 2, "current", dir_which);
  if (!tt_sim_directors(s)) {
    lua_pushnil(L);
    return 1;
  }
  push_flat(L, w ? tt_sim_frozen(s) : tt_sim_directors(s), 3 * tt_sim_nv(s));
  return 1;
}

/*
** sim:normals() -> flat copy of the unit vertex normals
*/
static int sim_normals(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  int nv = tt_sim_nv(s);
  lua_createtable(L, 3 * nv, 0);
  for (int v = 0; v < nv; v++) {
    double n[3];
    tt_sim_normal(s, v, n);
    for (int k = 0; k < 3; k++) {
      lua_pushnumber(L, n[k]);
      lua_rawseti(L, -2, 3 * v + k + 1);
    }
  }
  return 1;
}

/*
** sim:position(i) -> x, y, z; sim:director(i) -> dx, dy, dz (nil without
** directors)
*/
static int sim_position(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  int v = ltt_check_vertex(L, 2, tt_sim_nv(s));
  for (int k = 0; k < 3; k++) lua_pushnumber(L, tt_sim_positions(s)[3 * v + k]);
  return 3;
}

static int sim_director(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  int v = ltt_check_vertex(L, 2, tt_sim_nv(s));
  const double *d = tt_sim_directors(s);
  if (!d) {
    lua_pushnil(L);
    return 1;
  }
  for (int k = 0; k < 3; k++) lua_pushnumber(L, d[3 * v + k]);
  return 3;
}

/*
** sim:faces() -> {a1, b1, c1, a2, ...}: 1-based vertex indices, counter-
** clockwise seen from outside
*/
static int sim_faces(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  int nf = tt_sim_nf(s);
  int *f = ltt_scratch_ints(L, 3 * nf);
  tt_sim_faces(s, f);
  lua_createtable(L, 3 * nf, 0);
  for (int i = 0; i < 3 * nf; i++) {
    lua_pushinteger(L, f[i] + 1);
    lua_rawseti(L, -2, i + 1);
  }
  return 1;
}

/*
** sim:check() -> true, or nil and the first failing mesh invariant
*/
static int sim_check(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  char msg[256];
  int st = tt_sim_check(s, msg, sizeof msg);
  if (st == TT_OK) {
    lua_pushboolean(L, 1);
    return 1;
  }
  lua_pushnil(L);
  lua_pushfstring(L, "%s: %s", tt_strerror(st), msg);
  return 2;
}


/*
** tentacle.logistic(x) -> 1 / (1 + e^x), exact 0 and 1 in the limits
*/
static int l_logistic(lua_State *L) {
  lua_pushnumber(L, tt_activity_logistic(luaL_checknumber(L, 1)));
  return 1;
}

/*
** tentacle.terms() -> list of {name, nematic, what} for sim:set_terms
*/
static int l_terms(lua_State *L) {
  int nt;
  const tt_term *t = tt_energy_terms(&nt);
  lua_createtable(L, nt, 0);
  for (int i = 0; i < nt; i++) {
    lua_createtable(L, 0, 3);
    lua_pushstring(L, t[i].name);
    lua_setfield(L, -2, "name");
    lua_pushboolean(L, t[i].nematic);
    lua_setfield(L, -2, "nematic");
    lua_pushstring(L, t[i].what);
    lua_setfield(L, -2, "what");
    lua_rawseti(L, -2, i + 1);
  }
  return 1;
}


/* ====================================================================== */
/* registration                                                            */

const luaL_Reg ltt_sim_methods[] = {{"close", sim_close},
                                    {"info", sim_info},
                                    {"size", sim_size},
                                    {"set_terms", sim_set_terms},
                                    {"terms", sim_terms},
                                    {"set", sim_set},
                                    {"get", sim_get},
                                    {"set_vertex", sim_set_vertex},
                                    {"values", sim_values},
                                    {"vertex", sim_vertex},
                                    {"neighbours", sim_neighbours},
                                    {"energy", sim_energy},
                                    {"energy_full", sim_energy_full},
                                    {"area", sim_area},
                                    {"volume", sim_volume},
                                    {"sweeps", sim_sweeps},
                                    {"acceptance", sim_acceptance},
                                    {"reset_counters", sim_reset_counters},
                                    {"reseed", sim_reseed},
                                    {"positions", sim_positions},
                                    {"directors", sim_directors},
                                    {"normals", sim_normals},
                                    {"position", sim_position},
                                    {"director", sim_director},
                                    {"faces", sim_faces},
                                    {"check", sim_check},
                                    {NULL, NULL}};

const luaL_Reg ltt_sim_funcs[] = {{"icosphere", l_icosphere},
                                  {"hydra", l_hydra},
                                  {"logistic", l_logistic},
                                  {"terms", l_terms},
                                  {NULL, NULL}};

static const luaL_Reg sim_meta[] = {
    {"__gc", sim_close}, {"__close", sim_close}, {"__tostring", sim_tostring}, {NULL, NULL}};

void ltt_sim_open(lua_State *L, const luaL_Reg *const tables[]) {
  luaL_newmetatable(L, LTT_SIM);
  luaL_setfuncs(L, sim_meta, 0);
  lua_newtable(L);
  for (int i = 0; tables[i]; i++) luaL_setfuncs(L, tables[i], 0);
  lua_setfield(L, -2, "__index");
  lua_pop(L, 1);
}
