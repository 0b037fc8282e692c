/*
** ltentacle.c: the Lua module `tentacle` and its "tentacle.Sim" type.
** A Sim owns one kernel simulation (tt_sim) and at most one activity
** (tt_activity). Lua never holds a pointer into either: it gets 1-based
** vertex indices, selections (lsel.c) and copies. Every options table is
** checked and parsed into C values before anything is allocated or
** changed; unknown keys are rejected by name. Stages (sim:run) call Lua
** back only between sweeps, each time through one protected call with a
** traceback, and stop between sweeps on SIGINT / SIGTERM.
*/
#define _POSIX_C_SOURCE 200809L

#include "ltt.h"

#include "activity.h"
#include "build.h"
#include "energy.h"
#include "geometry.h"
#include "mesh.h"
#include "moves.h"
#include "sim.h"
#include "status.h"

#include <gsl/gsl_randist.h>
#include <math.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define LTT_PI 3.14159265358979323846
#define SEED_MAX 4294967295.0

volatile int ltt_interrupt = 0;

/* ====================================================================== */
/* options tables                                                          */

void ltt_opt_keys(lua_State *L, int arg, const char *const names[]) {
  luaL_checktype(L, arg, LUA_TTABLE);
  lua_pushnil(L);
  while (lua_next(L, arg)) {
    lua_pop(L, 1);
    if (lua_type(L, -1) != LUA_TSTRING)
      luaL_argerror(L, arg, lua_pushfstring(L, "option names must be strings, got %s",
                                            luaL_typename(L, -1)));
    const char *k = lua_tostring(L, -1);
    int ok = 0;
    for (int i = 0; names[i]; i++) ok |= strcmp(k, names[i]) == 0;
    if (!ok) luaL_argerror(L, arg, lua_pushfstring(L, "unknown option '%s'", k));
  }
}

int ltt_opt_has(lua_State *L, int arg, const char *k) {
  int t = lua_getfield(L, arg, k);
  lua_pop(L, 1);
  return t != LUA_TNIL;
}

const char *ltt_push_num(lua_State *L, double x) {
  if (isinf(x)) return lua_pushstring(L, x > 0 ? "inf" : "-inf");
  if (x == floor(x) && fabs(x) < 9007199254740992.0)
    return lua_pushfstring(L, "%I", (lua_Integer)x);
  return lua_pushfstring(L, "%f", (lua_Number)x);
}

/* the range as text, "[lo, hi]" or "(lo, hi]" */
static const char *range_text(lua_State *L, double lo, double hi, int lo_open) {
  const char *a = ltt_push_num(L, lo), *b = ltt_push_num(L, hi);
  return lua_pushfstring(L, "%s%s, %s]", lo_open ? "(" : "[", a, b);
}

static double opt_num(lua_State *L, int arg, const char *k, double def,
                      double lo, double hi, int lo_open) {
  int t = lua_getfield(L, arg, k);
  if (t == LUA_TNIL) { lua_pop(L, 1); return def; }
  if (t != LUA_TNUMBER)
    luaL_argerror(L, arg, lua_pushfstring(L, "option '%s': number expected, got %s",
                                          k, luaL_typename(L, -1)));
  double x = lua_tonumber(L, -1);
  lua_pop(L, 1);
  if (!(lo_open ? x > lo : x >= lo) || !(x <= hi) || !isfinite(x))
    luaL_argerror(L, arg, lua_pushfstring(L, "option '%s' must be in %s, got %s",
                                          k, range_text(L, lo, hi, lo_open), ltt_push_num(L, x)));
  return x;
}

double ltt_opt_number(lua_State *L, int arg, const char *k, double def,
                      double lo, double hi) {
  return opt_num(L, arg, k, def, lo, hi, 0);
}

/* positive option: in (0, hi] */
static double opt_pos(lua_State *L, int arg, const char *k, double def, double hi) {
  return opt_num(L, arg, k, def, 0, hi, 1);
}

lua_Integer ltt_opt_integer(lua_State *L, int arg, const char *k, lua_Integer def,
                            lua_Integer lo, lua_Integer hi) {
  int t = lua_getfield(L, arg, k);
  if (t == LUA_TNIL) { lua_pop(L, 1); return def; }
  int isint;
  lua_Integer x = lua_tointegerx(L, -1, &isint);
  if (t != LUA_TNUMBER || !isint)
    luaL_argerror(L, arg, lua_pushfstring(L, "option '%s': integer expected, got %s",
                                          k, t == LUA_TNUMBER ? "non-integer number"
                                                              : luaL_typename(L, -1)));
  lua_pop(L, 1);
  if (x < lo || x > hi)
    luaL_argerror(L, arg, lua_pushfstring(L, "option '%s' must be in [%I, %I], got %I",
                                          k, lo, hi, x));
  return x;
}

int ltt_opt_boolean(lua_State *L, int arg, const char *k, int def) {
  int t = lua_getfield(L, arg, k);
  if (t == LUA_TNIL) { lua_pop(L, 1); return def; }
  if (t != LUA_TBOOLEAN)
    luaL_argerror(L, arg, lua_pushfstring(L, "option '%s': boolean expected, got %s",
                                          k, luaL_typename(L, -1)));
  int b = lua_toboolean(L, -1);
  lua_pop(L, 1);
  return b;
}

/* field k of the table at arg must be a selection of nv vertices (or nil
** when optional); returns NULL when absent */
static ltt_sel *opt_sel(lua_State *L, int arg, const char *k, int nv, int required) {
  int t = lua_getfield(L, arg, k);
  if (t == LUA_TNIL) {
    lua_pop(L, 1);
    if (required)
      luaL_argerror(L, arg, lua_pushfstring(L, "option '%s' (a selection) is required", k));
    return NULL;
  }
  ltt_sel *sel = luaL_testudata(L, -1, LTT_SEL);
  if (!sel)
    luaL_argerror(L, arg, lua_pushfstring(L, "option '%s': selection expected, got %s",
                                          k, luaL_typename(L, -1)));
  if (sel->nv != nv)
    luaL_argerror(L, arg, lua_pushfstring(L,
        "option '%s': selection of a %d-vertex mesh used with a %d-vertex mesh",
        k, sel->nv, nv));
  lua_pop(L, 1);  /* the options table keeps it alive */
  return sel;
}

/* argument arg: a table of 3 numbers */
static void check_vec3(lua_State *L, int arg, double v[3]) {
  luaL_checktype(L, arg, LUA_TTABLE);
  for (int k = 0; k < 3; k++) {
    int t = lua_rawgeti(L, arg, k + 1);
    if (t != LUA_TNUMBER)
      luaL_argerror(L, arg, "table of 3 numbers expected");
    v[k] = lua_tonumber(L, -1);
    lua_pop(L, 1);
    if (!isfinite(v[k])) luaL_argerror(L, arg, "coordinates must be finite");
  }
}

/* ====================================================================== */
/* the Sim type                                                            */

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
  if (u->busy) luaL_error(L, "%s: not allowed inside a callback of this sim's where or "
                             "set_directors", what);
}

/* argument arg: a vertex index in [1, nv]; returns it 0-based */
static int check_vertex(lua_State *L, int arg, const tt_sim *s) {
  lua_Integer i = luaL_checkinteger(L, arg);
  luaL_argcheck(L, i >= 1 && i <= s->m->nv, arg,
                lua_pushfstring(L, "vertex index must be in [1, %d], got %I", s->m->nv, i));
  return (int)(i - 1);
}

/* raise with the kernel's status message */
static int kernel_error(lua_State *L, const char *what, int st) {
  return luaL_error(L, "%s: %s", what, tt_strerror(st));
}

/* push a closed Sim with an empty info table as its user value */
static ltt_sim *push_sim(lua_State *L) {
  ltt_sim *u = lua_newuserdatauv(L, sizeof *u, 1);
  u->s = NULL;
  u->act = NULL;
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
  int nu = (int)ltt_opt_integer(L, 1, "nu", 4, 1, 200);
  unsigned long seed = (unsigned long)ltt_opt_integer(L, 1, "seed", 1, 0, (lua_Integer)SEED_MAX);
  ltt_sim *u = push_sim(L);
  tt_mesh *m;
  double radius;
  int st = tt_build_icosphere(nu, &m, &radius);
  if (st == TT_OK) st = tt_sim_new(m, seed, &u->s);
  if (st != TT_OK) return kernel_error(L, "icosphere", st);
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
  o.length_ratio = ltt_opt_number(L, 1, "length_ratio", o.length_ratio, TT_HYDRA_RATIO_MIN,
                                  TT_HYDRA_RATIO_MAX);
  unsigned long seed = (unsigned long)ltt_opt_integer(L, 1, "seed", 1, 0, (lua_Integer)SEED_MAX);
  ltt_sim *u = push_sim(L);
  tt_mesh *m;
  int st = tt_build_hydra(&o, &m);
  if (st == TT_OK) st = tt_sim_new(m, seed, &u->s);
  if (st != TT_OK) return kernel_error(L, "hydra", st);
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
  if (u->busy) return luaL_error(L, "cannot close a sim inside a callback of its where or "
                                    "set_directors");
  tt_activity_free(u->act);
  u->act = NULL;
  tt_sim_free(u->s);
  u->s = NULL;
  return 0;
}

static int sim_tostring(lua_State *L) {
  ltt_sim *u = luaL_checkudata(L, 1, LTT_SIM);
  if (!u->s) lua_pushliteral(L, "tentacle.Sim (closed)");
  else
    lua_pushfstring(L, "tentacle.Sim (%d vertices, %I sweeps, E = %f)", u->s->m->nv,
                    (lua_Integer)u->s->sweeps, (lua_Number)tt_sim_energy(u->s));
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
  lua_pushinteger(L, s->m->nv);
  lua_pushinteger(L, s->m->ne);
  lua_pushinteger(L, s->m->nf);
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
  if (u->busy) ltt_sim_unlocked(L, u, "set_terms");  /* set_directors holds the directors */
  unsigned terms = 0;
  for (int i = 0; i < nt; i++)
    if (ltt_opt_boolean(L, 2, t[i].name, 0)) terms |= t[i].bit;
  if (u->act && !(terms & TT_TERM_ANISO))
    return luaL_argerror(L, 2, "the activity needs the 'aniso' term");
  int st = tt_sim_set_terms(u->s, terms);
  if (st != TT_OK) return kernel_error(L, "set_terms", st);
  if ((terms & TT_TERM_VOLUME) && !(u->s->v0 > 0)) {
    u->s->v0 = u->s->volume;
    tt_sim_refresh(u->s);
  }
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
    lua_pushboolean(L, (s->terms & t[i].bit) != 0);
    lua_setfield(L, -2, t[i].name);
  }
  return 1;
}

static const char *const move_names[] = {"shift", "rotate", "flip", NULL};

/* field "moves" of the options table at arg into w (kept where absent):
** each kind a weight in [0, 100] or a boolean (false = off, true = on
** with weight 1 unless it already has one) */
static void parse_moves(lua_State *L, int arg, double w[TT_NMOVE]) {
  if (lua_getfield(L, arg, "moves") == LUA_TNIL) { lua_pop(L, 1); return; }
  int t = lua_gettop(L);
  if (!lua_istable(L, t))
    luaL_argerror(L, arg, lua_pushfstring(L, "option 'moves': table expected, got %s",
                                          luaL_typename(L, t)));
  lua_pushnil(L);
  while (lua_next(L, t)) {
    lua_pop(L, 1);
    const char *k = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : NULL;
    int ok = 0;
    for (int i = 0; k && move_names[i]; i++) ok |= strcmp(k, move_names[i]) == 0;
    if (!ok)
      luaL_argerror(L, arg, lua_pushfstring(L, "invalid move '%s' (moves are shift, rotate, flip)",
                                            k ? k : luaL_typename(L, -1)));
  }
  for (int i = 0; i < TT_NMOVE; i++) {
    int ty = lua_getfield(L, t, move_names[i]);
    if (ty == LUA_TBOOLEAN) {
      if (!lua_toboolean(L, -1)) w[i] = 0;
      else if (!(w[i] > 0)) w[i] = 1;
    } else if (ty == LUA_TNUMBER) {
      double x = lua_tonumber(L, -1);
      if (!(x >= 0 && x <= 100))
        luaL_argerror(L, arg, lua_pushfstring(L, "move weight '%s' must be in [0, 100], got %f",
                                              move_names[i], (lua_Number)x));
      w[i] = x;
    } else if (ty != LUA_TNIL) {
      luaL_argerror(L, arg, lua_pushfstring(L, "move '%s': number or boolean expected, got %s",
                                            move_names[i], luaL_typename(L, -1)));
    }
    lua_pop(L, 1);
  }
  lua_pop(L, 1);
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
  static const char *const keys[] = {"eps_ll", "beta", "temperature", "kv", "v0", "dp",
                                     "sigma", "sigma_phi", "moves", "threads", NULL};
  tt_sim *s = check_sim(L, 1)->s;
  ltt_opt_keys(L, 2, keys);
  if (ltt_opt_has(L, 2, "beta") && ltt_opt_has(L, 2, "temperature"))
    return luaL_argerror(L, 2, "give 'beta' or 'temperature', not both");
  double eps = ltt_opt_number(L, 2, "eps_ll", s->eps_ll, -HUGE_VAL, HUGE_VAL);
  double beta = opt_pos(L, 2, "beta", s->beta, HUGE_VAL);
  if (ltt_opt_has(L, 2, "temperature"))
    beta = 1.0 / opt_pos(L, 2, "temperature", 1.0, HUGE_VAL);
  double kv = ltt_opt_number(L, 2, "kv", s->kv, 0, HUGE_VAL);
  double v0 = ltt_opt_has(L, 2, "v0") ? opt_pos(L, 2, "v0", 1, HUGE_VAL) : s->v0;
  double dp = ltt_opt_number(L, 2, "dp", s->dp, -HUGE_VAL, HUGE_VAL);
  double sigma = opt_pos(L, 2, "sigma", s->sigma, 1.0);
  double sigma_phi = opt_pos(L, 2, "sigma_phi", s->sigma_phi, LTT_PI);
  double w[TT_NMOVE];
  memcpy(w, s->weight, sizeof w);
  parse_moves(L, 2, w);
  int threads = (int)ltt_opt_integer(L, 2, "threads", tt_sim_threads(s), 1, 2);
  int st = tt_sim_set_threads(s, threads);
  if (st != TT_OK) return kernel_error(L, "sim:set{threads}", st);
  s->eps_ll = eps; s->beta = beta; s->kv = kv; s->v0 = v0; s->dp = dp;
  s->sigma = sigma; s->sigma_phi = sigma_phi;
  memcpy(s->weight, w, sizeof w);
  tt_sim_refresh(s);
  return 0;
}

/*
** sim:get() -> {eps_ll, beta, temperature, kv, v0, dp, sigma, sigma_phi,
** moves = {shift, rotate, flip}, threads}
*/
static int sim_get(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  lua_createtable(L, 0, 10);
  lua_pushinteger(L, tt_sim_threads(s)); lua_setfield(L, -2, "threads");
  lua_pushnumber(L, s->eps_ll); lua_setfield(L, -2, "eps_ll");
  lua_pushnumber(L, s->beta); lua_setfield(L, -2, "beta");
  lua_pushnumber(L, 1.0 / s->beta); lua_setfield(L, -2, "temperature");
  lua_pushnumber(L, s->kv); lua_setfield(L, -2, "kv");
  lua_pushnumber(L, s->v0); lua_setfield(L, -2, "v0");
  lua_pushnumber(L, s->dp); lua_setfield(L, -2, "dp");
  lua_pushnumber(L, s->sigma); lua_setfield(L, -2, "sigma");
  lua_pushnumber(L, s->sigma_phi); lua_setfield(L, -2, "sigma_phi");
  lua_createtable(L, 0, TT_NMOVE);
  for (int i = 0; i < TT_NMOVE; i++) {
    lua_pushnumber(L, s->weight[i]);
    lua_setfield(L, -2, move_names[i]);
  }
  lua_setfield(L, -2, "moves");
  return 1;
}

/* ====================================================================== */
/* per-vertex parameters                                                   */

/*
** sim:set_vertex(sel, {kappa, kpar, kperp, cpar, cperp, c_on, label}):
** per-vertex values on every selected vertex. kappa, kpar, kperp >= 0
** (k_B T); cpar, cperp, c_on in 1/a0; label an integer zone label that
** travels with the vertex. kpar..cperp need the 'aniso' term; cperp of an
** activity-zone vertex belongs to the activity (set c_on instead); c_on
** needs an activity. Recomputes the energy.
*/
static int sim_set_vertex(lua_State *L) {
  static const char *const keys[] = {"kappa", "kpar", "kperp", "cpar", "cperp", "c_on",
                                     "label", NULL};
  static const char *const aniso[] = {"kpar", "kperp", "cpar", "cperp"};
  ltt_sim *u = check_sim(L, 1);
  tt_sim *s = u->s;
  int nv = s->m->nv;
  ltt_sel *sel = ltt_sel_check(L, 2, nv);
  ltt_opt_keys(L, 3, keys);
  for (int i = 0; i < 4; i++)
    if (!s->kpar && ltt_opt_has(L, 3, aniso[i]))
      return luaL_argerror(L, 3, lua_pushfstring(L,
          "option '%s' needs the 'aniso' term (sim:set_terms)", aniso[i]));
  int has[6];
  double val[6];
  const double lo[6] = {0, 0, 0, -HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (int i = 0; i < 6; i++) {
    has[i] = ltt_opt_has(L, 3, keys[i]);
    val[i] = ltt_opt_number(L, 3, keys[i], 0, lo[i], HUGE_VAL);
  }
  int has_label = ltt_opt_has(L, 3, "label");
  int label = (int)ltt_opt_integer(L, 3, "label", 0, -2147483647, 2147483647);
  if (has[5] && !u->act)
    return luaL_argerror(L, 3, "option 'c_on' needs an activity (sim:activity)");
  if (has[4] && u->act)
    for (int v = 0; v < nv; v++)
      if (sel->in[v] && u->act->member[v])
        return luaL_argerror(L, 3, lua_pushfstring(L,
            "option 'cperp': vertex %d is in the activity zone (set c_on instead)", v + 1));
  double *arr[5] = {s->kappa, s->kpar, s->kperp, s->c_par, s->c_perp};
  for (int v = 0; v < nv; v++) {
    if (!sel->in[v]) continue;
    for (int i = 0; i < 5; i++)
      if (has[i]) arr[i][v] = val[i];
    if (has_label) s->label[v] = label;
    if (has[5]) {
      u->act->c_perp[v] = val[5];
      if (u->act->state[v]) tt_activity_set(u->act, s, v, 1);
    }
  }
  tt_sim_refresh(s);
  return 0;
}

static const char *const value_names[] = {"kappa", "kpar", "kperp", "cpar", "cperp", "c_on",
                                          "label", "tag", "pinned", "active", "member",
                                          "degree", NULL};
static const char *const tag_names[] = {"none", "apex", "cap", "cylinder", "foot", NULL};

/*
** sim:values(name) -> a new table of one per-vertex value for vertices
** 1..N; name is one of kappa, kpar, kperp, cpar, cperp, c_on, label, tag
** (tag names), pinned, active, member (booleans), degree
*/
static int sim_values(lua_State *L) {
  ltt_sim *u = check_sim(L, 1);
  tt_sim *s = u->s;
  int which = luaL_checkoption(L, 2, NULL, value_names);
  const double *arr = NULL;
  switch (which) {
    case 0: arr = s->kappa; break;
    case 1: arr = s->kpar; break;
    case 2: arr = s->kperp; break;
    case 3: arr = s->c_par; break;
    case 4: arr = s->c_perp; break;
    case 5:
      if (!u->act) return luaL_argerror(L, 2, "'c_on' needs an activity (sim:activity)");
      arr = u->act->c_perp;
      break;
    default: break;
  }
  if (which >= 1 && which <= 4 && !arr)
    return luaL_argerror(L, 2, lua_pushfstring(L, "'%s' needs the 'aniso' term",
                                               value_names[which]));
  int nv = s->m->nv;
  lua_createtable(L, nv, 0);
  for (int v = 0; v < nv; v++) {
    switch (which) {
      case 6: lua_pushinteger(L, s->label[v]); break;
      case 7: lua_pushstring(L, tag_names[s->m->tag[v] < TT_NTAG ? s->m->tag[v] : 0]); break;
      case 8: lua_pushboolean(L, s->pinned[v]); break;
      case 9: lua_pushboolean(L, u->act && u->act->state[v]); break;
      case 10: lua_pushboolean(L, u->act && u->act->member[v]); break;
      case 11: lua_pushinteger(L, s->m->deg[v]); break;
      default: lua_pushnumber(L, arr[v]); break;
    }
    lua_rawseti(L, -2, v + 1);
  }
  return 1;
}

/* t[k] = {x[1], x[2], x[3]} for the table on top of the stack */
void ltt_set_vec(lua_State *L, const char *k, const double *x) {
  lua_createtable(L, 3, 0);
  for (int i = 0; i < 3; i++) {
    lua_pushnumber(L, x[i]);
    lua_rawseti(L, -2, i + 1);
  }
  lua_setfield(L, -2, k);
}

/*
** sim:vertex(i) -> a table describing vertex i: x, y, z, normal, area,
** H (mean curvature, 1/a0), tag, label, degree, pinned, kappa, and with
** directors kpar, kperp, cpar, cperp, director, frozen; with an activity
** member, active, c_on
*/
static int sim_vertex(lua_State *L) {
  ltt_sim *u = check_sim(L, 1);
  tt_sim *s = u->s;
  int v = check_vertex(L, 2, s);
  const double *x = s->m->x + 3 * v, *n = s->g.vn + TT_VN * v;
  lua_createtable(L, 0, 20);
  lua_pushnumber(L, x[0]); lua_setfield(L, -2, "x");
  lua_pushnumber(L, x[1]); lua_setfield(L, -2, "y");
  lua_pushnumber(L, x[2]); lua_setfield(L, -2, "z");
  ltt_set_vec(L, "normal", n);
  lua_pushnumber(L, n[3]); lua_setfield(L, -2, "area");
  lua_pushnumber(L, 0.5 * tt_geom_2h(&s->g, s->m, v)); lua_setfield(L, -2, "H");
  lua_pushstring(L, tag_names[s->m->tag[v] < TT_NTAG ? s->m->tag[v] : 0]);
  lua_setfield(L, -2, "tag");
  lua_pushinteger(L, s->label[v]); lua_setfield(L, -2, "label");
  lua_pushinteger(L, s->m->deg[v]); lua_setfield(L, -2, "degree");
  lua_pushboolean(L, s->pinned[v]); lua_setfield(L, -2, "pinned");
  lua_pushnumber(L, s->kappa[v]); lua_setfield(L, -2, "kappa");
  if (s->kpar) {
    lua_pushnumber(L, s->kpar[v]); lua_setfield(L, -2, "kpar");
    lua_pushnumber(L, s->kperp[v]); lua_setfield(L, -2, "kperp");
    lua_pushnumber(L, s->c_par[v]); lua_setfield(L, -2, "cpar");
    lua_pushnumber(L, s->c_perp[v]); lua_setfield(L, -2, "cperp");
  }
  if (s->dir) {
    ltt_set_vec(L, "director", s->dir + 3 * v);
    ltt_set_vec(L, "frozen", s->pin_dir + 3 * v);
  }
  if (u->act) {
    lua_pushboolean(L, u->act->member[v]); lua_setfield(L, -2, "member");
    lua_pushboolean(L, u->act->state[v]); lua_setfield(L, -2, "active");
    lua_pushnumber(L, u->act->c_perp[v]); lua_setfield(L, -2, "c_on");
  }
  return 1;
}

/*
** sim:neighbours(i) -> the neighbours of vertex i, counter-clockwise seen
** from outside
*/
static int sim_neighbours(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  int v = check_vertex(L, 2, s);
  int nb[TT_DEG_MAX], d = tt_mesh_ring(s->m, v, nb);
  lua_createtable(L, d, 0);
  for (int k = 0; k < d; k++) {
    lua_pushinteger(L, nb[k] + 1);
    lua_rawseti(L, -2, k + 1);
  }
  return 1;
}

/* ====================================================================== */
/* selections                                                              */

/*
** sim:all(), sim:none() -> every vertex, no vertex
*/
static int sim_all(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  ltt_sel *sel = ltt_sel_push(L, s->m->nv);
  memset(sel->in, 1, (size_t)sel->nv);
  sel->count = sel->nv;
  return 1;
}

static int sim_none(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  ltt_sel_push(L, s->m->nv);
  return 1;
}

/*
** sim:tag(name, ...) -> the vertices built with any of the given tags
** ('apex', 'cap', 'cylinder', 'foot', 'none')
*/
static int sim_tag(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  int n = lua_gettop(L);
  unsigned want = 0;
  luaL_checkoption(L, 2, NULL, tag_names);
  for (int i = 2; i <= n; i++) want |= 1u << luaL_checkoption(L, i, NULL, tag_names);
  ltt_sel *sel = ltt_sel_push(L, s->m->nv);
  for (int v = 0; v < sel->nv; v++) sel->in[v] = (want >> s->m->tag[v]) & 1u;
  ltt_sel_recount(sel);
  return 1;
}

/*
** sim:label(k, ...) -> the vertices whose zone label is any of the given
** integers
*/
static int sim_label(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  int n = lua_gettop(L);
  luaL_checkinteger(L, 2);
  for (int i = 3; i <= n; i++) luaL_checkinteger(L, i);
  ltt_sel *sel = ltt_sel_push(L, s->m->nv);
  for (int v = 0; v < sel->nv; v++)
    for (int i = 2; i <= n; i++)
      if (s->label[v] == lua_tointeger(L, i)) { sel->in[v] = 1; break; }
  ltt_sel_recount(sel);
  return 1;
}

/*
** sim:halfspace({nx, ny, nz}, c) -> the vertices with x . n / |n| >= c
** (c in a0; default 0)
*/
static int sim_halfspace(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  double n[3];
  check_vec3(L, 2, n);
  double c = luaL_optnumber(L, 3, 0);
  double l = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  luaL_argcheck(L, l > 0, 2, "normal must be nonzero");
  ltt_sel *sel = ltt_sel_push(L, s->m->nv);
  for (int v = 0; v < sel->nv; v++) {
    const double *x = s->m->x + 3 * v;
    sel->in[v] = (x[0] * n[0] + x[1] * n[1] + x[2] * n[2]) / l >= c;
  }
  ltt_sel_recount(sel);
  return 1;
}

/*
** sim:ball(centre, r) -> the vertices within distance r (a0, >= 0) of
** centre, a table {x, y, z} or a vertex index
*/
static int sim_ball(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  double c[3];
  if (lua_type(L, 2) == LUA_TNUMBER) {
    int w = check_vertex(L, 2, s);
    memcpy(c, s->m->x + 3 * w, sizeof c);
  } else {
    check_vec3(L, 2, c);
  }
  double r = luaL_checknumber(L, 3);
  luaL_argcheck(L, r >= 0 && isfinite(r), 3, "radius must be in [0, inf)");
  ltt_sel *sel = ltt_sel_push(L, s->m->nv);
  for (int v = 0; v < sel->nv; v++) {
    const double *x = s->m->x + 3 * v;
    double d0 = x[0] - c[0], d1 = x[1] - c[1], d2 = x[2] - c[2];
    sel->in[v] = d0 * d0 + d1 * d1 + d2 * d2 <= r * r;
  }
  ltt_sel_recount(sel);
  return 1;
}

/* graph distances from v up to k into dist (nv ints, -1 beyond) using
** queue (nv ints); returns how many vertices were reached */
static int bfs(const tt_mesh *m, int v, int k, int *dist, int *queue) {
  for (int w = 0; w < m->nv; w++) dist[w] = -1;
  int head = 0, tail = 0;
  dist[v] = 0;
  queue[tail++] = v;
  while (head < tail) {
    int w = queue[head++];
    if (dist[w] >= k) continue;
    const int *r = TT_RING(m, w);
    for (int j = 0; j < m->deg[w]; j++) {
      int x = m->he_to[r[j]];
      if (dist[x] < 0) { dist[x] = dist[w] + 1; queue[tail++] = x; }
    }
  }
  return tail;
}

/* scratch ints owned by the collector (pushed on the stack) */
static int *scratch_ints(lua_State *L, int n) {
  return lua_newuserdatauv(L, sizeof(int) * (size_t)(n > 0 ? n : 1), 0);
}

/*
** sim:rings(i, k) -> vertex i and every vertex within k (>= 0) links of it
*/
static int sim_rings(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  int v = check_vertex(L, 2, s);
  lua_Integer k = luaL_checkinteger(L, 3);
  luaL_argcheck(L, k >= 0, 3, "ring count must be in [0, inf)");
  int nv = s->m->nv;
  int *dist = scratch_ints(L, nv), *queue = scratch_ints(L, nv);
  bfs(s->m, v, k > nv ? nv : (int)k, dist, queue);
  ltt_sel *sel = ltt_sel_push(L, nv);
  for (int w = 0; w < nv; w++) sel->in[w] = dist[w] >= 0;
  ltt_sel_recount(sel);
  return 1;
}

/*
** sim:select(list) -> the vertices whose 1-based indices are in list
*/
static int sim_select(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  luaL_checktype(L, 2, LUA_TTABLE);
  int nv = s->m->nv;
  ltt_sel *sel = ltt_sel_push(L, nv);
  lua_Integer n = (lua_Integer)lua_rawlen(L, 2);
  for (lua_Integer i = 1; i <= n; i++) {
    lua_rawgeti(L, 2, i);
    int isint;
    lua_Integer x = lua_tointegerx(L, -1, &isint);
    if (!isint || x < 1 || x > nv)
      return luaL_argerror(L, 2, lua_pushfstring(L,
          "entry %I must be a vertex index in [1, %d]", i, nv));
    sel->in[x - 1] = 1;
    lua_pop(L, 1);
  }
  ltt_sel_recount(sel);
  return 1;
}

/*
** sim:where(fn) -> the vertices for which fn(i, x, y, z, tag, label) is
** true; fn is called once per vertex, in index order
*/
static int sim_where(lua_State *L) {
  ltt_sim *u = check_sim(L, 1);
  tt_sim *s = u->s;
  luaL_checktype(L, 2, LUA_TFUNCTION);
  int nv = s->m->nv;
  ltt_sel *sel = ltt_sel_push(L, nv);
  for (int v = 0; v < nv; v++) {
    const double *x = s->m->x + 3 * v;
    lua_pushvalue(L, 2);
    lua_pushinteger(L, v + 1);
    lua_pushnumber(L, x[0]);
    lua_pushnumber(L, x[1]);
    lua_pushnumber(L, x[2]);
    lua_pushstring(L, tag_names[s->m->tag[v] < TT_NTAG ? s->m->tag[v] : 0]);
    lua_pushinteger(L, s->label[v]);
    ltt_sim_callback(L, u, 6, 1);
    sel->in[v] = lua_toboolean(L, -1);
    lua_pop(L, 1);
  }
  ltt_sel_recount(sel);
  return 1;
}

/*
** sim:pinned() -> the pinned vertices; sim:active() -> the active ones
*/
static int sim_pinned(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  ltt_sel *sel = ltt_sel_push(L, s->m->nv);
  for (int v = 0; v < sel->nv; v++) sel->in[v] = s->pinned[v];
  ltt_sel_recount(sel);
  return 1;
}

static int sim_active(lua_State *L) {
  ltt_sim *u = check_sim(L, 1);
  ltt_sel *sel = ltt_sel_push(L, u->s->m->nv);
  if (u->act)
    for (int v = 0; v < sel->nv; v++) sel->in[v] = u->act->state[v];
  ltt_sel_recount(sel);
  return 1;
}

/* ====================================================================== */
/* pins and directors                                                      */

/*
** sim:pin(sel [, on = true]): pin (or free) the selected vertices. A
** pinned vertex takes no shift, no rotation and no flip of an edge
** touching it; its current director becomes its frozen direction.
*/
static int sim_pin(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  ltt_sel *sel = ltt_sel_check(L, 2, s->m->nv);
  int on = lua_isnoneornil(L, 3) ? 1 : (luaL_checktype(L, 3, LUA_TBOOLEAN), lua_toboolean(L, 3));
  for (int v = 0; v < sel->nv; v++)
    if (sel->in[v]) tt_sim_pin(s, v, on);
  return 0;
}

/* tangent projection of d at v, normalized into out; 0 if d is (nearly)
** along the normal */
static int tangent(const tt_sim *s, int v, const double d[3], double out[3]) {
  const double *n = s->g.vn + TT_VN * v;
  double p = d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
  double r[3] = {d[0] - p * n[0], d[1] - p * n[1], d[2] - p * n[2]};
  double l = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  double dl = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (!(l > 1e-6 * dl) || !(l > 1e-12)) return 0;
  for (int k = 0; k < 3; k++) out[k] = r[k] / l;
  return 1;
}

static void random_tangent(tt_sim *s, int v, double d[3]) {
  for (;;) {
    double r[3];
    gsl_ran_dir_3d(s->rng, &r[0], &r[1], &r[2]);
    if (tangent(s, v, r, d)) return;
  }
}

static const char *const dir_modes[] = {"random", NULL};

/*
** sim:set_directors(sel, value): set the directors of the selected
** vertices to the tangent projection of value: a direction {dx, dy, dz},
** a function(i, x, y, z, nx, ny, nz) returning dx, dy, dz (called once
** per selected vertex), or 'random' (uniform tangent directions). Raises,
** changing nothing, if some direction lies along its vertex normal. For a
** pinned vertex the direction becomes its frozen direction too.
*/
static int sim_set_directors(lua_State *L) {
  ltt_sim *u = check_sim(L, 1);
  tt_sim *s = u->s;
  int nv = s->m->nv;
  ltt_sel *sel = ltt_sel_check(L, 2, nv);
  if (!s->dir) return luaL_error(L, "set_directors needs directors (a nematic term on)");
  int kind = lua_type(L, 3);
  double c[3] = {0, 0, 0};
  if (kind == LUA_TSTRING) luaL_checkoption(L, 3, NULL, dir_modes);
  else if (kind == LUA_TTABLE) check_vec3(L, 3, c);
  else if (kind != LUA_TFUNCTION)
    return luaL_typeerror(L, 3, "direction table, function or 'random'");
  double *d = lua_newuserdatauv(L, sizeof(double) * 3 * (size_t)nv, 0);
  for (int v = 0; v < nv; v++) {
    if (!sel->in[v]) continue;
    double *o = d + 3 * v, w[3];
    if (kind == LUA_TSTRING) { random_tangent(s, v, o); continue; }
    if (kind == LUA_TTABLE) {
      memcpy(w, c, sizeof w);
    } else {
      const double *x = s->m->x + 3 * v, *n = s->g.vn + TT_VN * v;
      lua_pushvalue(L, 3);
      lua_pushinteger(L, v + 1);
      for (int k = 0; k < 3; k++) lua_pushnumber(L, x[k]);
      for (int k = 0; k < 3; k++) lua_pushnumber(L, n[k]);
      ltt_sim_callback(L, u, 7, 3);
      for (int k = 0; k < 3; k++) {
        if (lua_type(L, k - 3) != LUA_TNUMBER)
          return luaL_error(L, "set_directors: the function must return 3 numbers "
                               "(vertex %d)", v + 1);
        w[k] = lua_tonumber(L, k - 3);
      }
      lua_pop(L, 3);
    }
    if (!tangent(s, v, w, o))
      return luaL_argerror(L, 3, lua_pushfstring(L,
          "direction of vertex %d lies along its normal", v + 1));
  }
  for (int v = 0; v < nv; v++)
    if (sel->in[v]) tt_sim_set_director(s, v, d + 3 * v);
  tt_sim_refresh(s);
  return 0;
}

static const char *const head_patterns[] = {"aster", "ring", "none", NULL};

/*
** sim:head{apex = i, pattern = 'aster', rings = 2, pin = true} -> the head
** selection (apex and every vertex within `rings` links). Pattern
** 'aster': each ring director along the link to the apex projected on its
** tangent plane; 'ring': along the link to its neighbour on the same ring
** (the counter-clockwise one, azimuthal); 'none': directors untouched and
** nothing pinned. With aster or ring (and pin) the head is pinned; the
** apex director (a singularity) is the tangent projection of x (or y).
** apex defaults to the hydra builder's apex.
*/
static int sim_head(lua_State *L) {
  static const char *const keys[] = {"apex", "pattern", "rings", "pin", NULL};
  ltt_sim *u = check_sim(L, 1);
  tt_sim *s = u->s;
  int nv = s->m->nv;
  ltt_opt_keys(L, 2, keys);
  lua_Integer apex_def = 0;
  lua_getiuservalue(L, 1, 1);
  if (lua_getfield(L, -1, "apex") == LUA_TNUMBER) apex_def = lua_tointeger(L, -1);
  lua_pop(L, 2);
  if (!ltt_opt_has(L, 2, "apex") && apex_def == 0)
    return luaL_argerror(L, 2, "option 'apex' is required (this sim has no built apex)");
  int apex = (int)ltt_opt_integer(L, 2, "apex", apex_def, 1, nv) - 1;
  lua_getfield(L, 2, "pattern");
  int pattern = lua_isnil(L, -1) ? 0 : -1;
  if (pattern < 0) {
    const char *p = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : NULL;
    for (int i = 0; p && head_patterns[i]; i++)
      if (strcmp(p, head_patterns[i]) == 0) pattern = i;
    if (pattern < 0)
      return luaL_argerror(L, 2, lua_pushfstring(L, "invalid pattern '%s' (aster, ring, none)",
                                                 p ? p : luaL_typename(L, -1)));
  }
  lua_pop(L, 1);
  int rings = (int)ltt_opt_integer(L, 2, "rings", 2, 0, 100);
  int pin = ltt_opt_boolean(L, 2, "pin", 1);
  if (pattern != 2 && !s->dir)
    return luaL_argerror(L, 2, "patterns aster and ring need directors (a nematic term on)");
  int *dist = scratch_ints(L, nv), *queue = scratch_ints(L, nv);
  int nh = bfs(s->m, apex, rings, dist, queue);
  if (pattern != 2) {
    const double *xc = s->m->x + 3 * apex;
    double *d = lua_newuserdatauv(L, sizeof(double) * 3 * (size_t)nh, 0);
    for (int i = 1; i < nh; i++) {  /* queue[0] is the apex */
      int v = queue[i];
      const double *xv = s->m->x + 3 * v, *n = s->g.vn + TT_VN * v;
      double r[3] = {xc[0] - xv[0], xc[1] - xv[1], xc[2] - xv[2]}, w[3];
      memcpy(w, r, sizeof w);
      if (pattern == 1) {  /* azimuthal: the same-ring neighbour most along N x r */
        double az[3] = {n[1] * r[2] - n[2] * r[1], n[2] * r[0] - n[0] * r[2],
                        n[0] * r[1] - n[1] * r[0]};
        double best = 0;
        w[0] = az[0]; w[1] = az[1]; w[2] = az[2];
        int nb[TT_DEG_MAX], dg = tt_mesh_ring(s->m, v, nb);
        for (int k = 0; k < dg; k++) {
          if (dist[nb[k]] != dist[v]) continue;
          const double *xj = s->m->x + 3 * nb[k];
          double e[3] = {xj[0] - xv[0], xj[1] - xv[1], xj[2] - xv[2]};
          double le = sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
          double q = (e[0] * az[0] + e[1] * az[1] + e[2] * az[2]) / le;
          if (q > best) { best = q; memcpy(w, e, sizeof w); }
        }
      }
      if (!tangent(s, v, w, d + 3 * i))
        return luaL_error(L, "head: director of vertex %d lies along its normal", v + 1);
    }
    /* the apex, a singularity, gets a fixed arbitrary direction: x (or y) */
    const double ex[3] = {1, 0, 0}, ey[3] = {0, 1, 0};
    if (!tangent(s, apex, ex, d) && !tangent(s, apex, ey, d))
      return luaL_error(L, "head: no tangent direction at the apex");
    for (int i = 0; i < nh; i++) tt_sim_set_director(s, queue[i], d + 3 * i);
    tt_sim_refresh(s);
    if (pin)
      for (int i = 0; i < nh; i++) tt_sim_pin(s, queue[i], 1);
  }
  ltt_sel *sel = ltt_sel_push(L, nv);
  for (int i = 0; i < nh; i++) sel->in[queue[i]] = 1;
  sel->count = nh;
  return 1;
}

/* ====================================================================== */
/* activity                                                                */

/* N0+ from 'fraction' or 'n0plus' in the options at arg (def if neither) */
static double opt_n0plus(lua_State *L, int arg, int n, double def) {
  int hf = ltt_opt_has(L, arg, "fraction"), hn = ltt_opt_has(L, arg, "n0plus");
  if (hf && hn) luaL_argerror(L, arg, "give 'fraction' or 'n0plus', not both");
  if (hf) return n * ltt_opt_number(L, arg, "fraction", 0, 0, 1);
  if (hn) return ltt_opt_number(L, arg, "n0plus", 0, 0, n);
  return def;
}

/*
** sim:activity{zone = sel, fraction = f | n0plus = k, c_on = 1, mu = 10/N,
** f_switch = 0.1, local = true, initial = round(N0+) | initial_fraction,
** exclude = sel}: set up the activity of docs/model.md section 5 on the zone
** (N = its size), replacing any previous one. N0+/N in [0, 1]; c_on
** (1/a0) is cperp of an active vertex; mu >= 0; f_switch in [0, 1] of the
** zone tried after each sweep; local = false drops n+/n (mean field). The
** initial active vertices are drawn uniformly from zone minus exclude.
*/
static int sim_activity(lua_State *L) {
  static const char *const keys[] = {"zone", "fraction", "n0plus", "c_on", "mu", "f_switch",
                                     "local", "initial", "initial_fraction", "exclude", NULL};
  ltt_sim *u = check_sim(L, 1);
  tt_sim *s = u->s;
  int nv = s->m->nv;
  ltt_opt_keys(L, 2, keys);
  if (!(s->terms & TT_TERM_ANISO))
    return luaL_argerror(L, 2, "the activity needs the 'aniso' term (sim:set_terms)");
  ltt_sel *zone = opt_sel(L, 2, "zone", nv, 1);
  if (zone->count == 0)
    return luaL_argerror(L, 2, "option 'zone' selects no vertex (at least 1 needed)");
  int n = zone->count;
  double n0 = opt_n0plus(L, 2, n, -1);
  if (n0 < 0) return luaL_argerror(L, 2, "option 'fraction' or 'n0plus' is required");
  double c_perp = ltt_opt_number(L, 2, "c_on", 1.0, -HUGE_VAL, HUGE_VAL);
  double mu = ltt_opt_number(L, 2, "mu", 10.0 / n, 0, HUGE_VAL);
  double fsw = ltt_opt_number(L, 2, "f_switch", 0.1, 0, 1);
  int local = ltt_opt_boolean(L, 2, "local", 1);
  ltt_sel *ex = opt_sel(L, 2, "exclude", nv, 0);
  int eligible = 0;
  for (int v = 0; v < nv; v++) eligible += zone->in[v] && !(ex && ex->in[v]);
  if (ltt_opt_has(L, 2, "initial") && ltt_opt_has(L, 2, "initial_fraction"))
    return luaL_argerror(L, 2, "give 'initial' or 'initial_fraction', not both");
  lua_Integer k0 = (lua_Integer)floor(n0 + 0.5);
  if (ltt_opt_has(L, 2, "initial_fraction"))
    k0 = (lua_Integer)floor(n * ltt_opt_number(L, 2, "initial_fraction", 0, 0, 1) + 0.5);
  k0 = ltt_opt_integer(L, 2, "initial", k0, 0, n);
  if (k0 > eligible)
    return luaL_argerror(L, 2, lua_pushfstring(L,
        "%I initial active vertices but only %d zone vertices outside 'exclude' "
        "(initial must be in [0, %d])", k0, eligible, eligible));
  int *z = scratch_ints(L, n), *pick = scratch_ints(L, eligible);
  for (int v = 0, i = 0, j = 0; v < nv; v++) {
    if (!zone->in[v]) continue;
    z[i++] = v;
    if (!(ex && ex->in[v])) pick[j++] = v;
  }
  tt_activity *a;
  int st = tt_activity_new(s, z, n, &a);
  if (st != TT_OK) return kernel_error(L, "activity", st);
  if (u->act) {  /* the old zone's vertices go back to cperp 0 */
    for (int i = 0; i < u->act->n; i++) {
      int v = u->act->zone[i];
      if (!a->member[v]) tt_activity_set(u->act, s, v, 0);
    }
    tt_activity_free(u->act);
  }
  u->act = a;
  for (int v = 0; v < nv; v++) a->c_perp[v] = c_perp;
  a->n0plus = n0;
  a->mu = mu;
  a->f_switch = fsw;
  a->local = local;
  for (int i = 0; i < k0; i++) {  /* uniform k0-subset of the eligible */
    int j = i + (int)gsl_rng_uniform_int(s->rng, (unsigned long)(eligible - i));
    int t = pick[i]; pick[i] = pick[j]; pick[j] = t;
    tt_activity_set(a, s, pick[i], 1);
  }
  return 0;
}

static tt_activity *check_act(lua_State *L, ltt_sim *u) {
  if (!u->act) luaL_error(L, "no activity (set one up with sim:activity)");
  return u->act;
}

/*
** sim:activity_set{fraction | n0plus, c_on, mu, f_switch, local}: change
** the activity's parameters (c_on on every vertex; active vertices take
** the new cperp at once)
*/
static int sim_activity_set(lua_State *L) {
  static const char *const keys[] = {"fraction", "n0plus", "c_on", "mu", "f_switch", "local",
                                     NULL};
  ltt_sim *u = check_sim(L, 1);
  tt_activity *a = check_act(L, u);
  ltt_opt_keys(L, 2, keys);
  double n0 = opt_n0plus(L, 2, a->n, a->n0plus);
  int has_c = ltt_opt_has(L, 2, "c_on");
  double c_perp = ltt_opt_number(L, 2, "c_on", 0, -HUGE_VAL, HUGE_VAL);
  double mu = ltt_opt_number(L, 2, "mu", a->mu, 0, HUGE_VAL);
  double fsw = ltt_opt_number(L, 2, "f_switch", a->f_switch, 0, 1);
  int local = ltt_opt_boolean(L, 2, "local", a->local);
  a->n0plus = n0; a->mu = mu; a->f_switch = fsw; a->local = local;
  if (has_c)
    for (int v = 0; v < a->nv; v++) {
      a->c_perp[v] = c_perp;
      if (a->state[v]) tt_activity_set(a, u->s, v, 1);
    }
  return 0;
}

/*
** sim:activity_zone(sel): replace the zone (a geometric rule re-applied):
** vertices that leave become inactive, those that join start inactive.
** N0+ is kept as a count; sel must select at least one vertex.
*/
static int sim_activity_zone(lua_State *L) {
  ltt_sim *u = check_sim(L, 1);
  tt_activity *a = check_act(L, u);
  int nv = u->s->m->nv;
  ltt_sel *sel = ltt_sel_check(L, 2, nv);
  if (sel->count == 0) return luaL_argerror(L, 2, "selects no vertex (at least 1 needed)");
  int *z = scratch_ints(L, sel->count);
  for (int v = 0, i = 0; v < nv; v++)
    if (sel->in[v]) z[i++] = v;
  int st = tt_activity_set_zone(a, u->s, z, sel->count);
  if (st != TT_OK) return kernel_error(L, "activity_zone", st);
  if (a->n0plus > a->n) a->n0plus = a->n;
  return 0;
}

/*
** sim:activity_info() -> {n, nplus, nminus, A, A0, n0plus, fraction
** (N+/N), target (N0+/N), mu, f_switch, local, tries, on, off}, or nil
** without activity
*/
static int sim_activity_info(lua_State *L) {
  ltt_sim *u = check_sim(L, 1);
  tt_activity *a = u->act;
  if (!a) { lua_pushnil(L); return 1; }
  lua_createtable(L, 0, 14);
  lua_pushinteger(L, a->n); lua_setfield(L, -2, "n");
  lua_pushinteger(L, a->nplus); lua_setfield(L, -2, "nplus");
  lua_pushinteger(L, a->n - a->nplus); lua_setfield(L, -2, "nminus");
  lua_pushinteger(L, 2 * a->nplus - a->n); lua_setfield(L, -2, "A");
  lua_pushnumber(L, 2 * a->n0plus - a->n); lua_setfield(L, -2, "A0");
  lua_pushnumber(L, a->n0plus); lua_setfield(L, -2, "n0plus");
  lua_pushnumber(L, (double)a->nplus / a->n); lua_setfield(L, -2, "fraction");
  lua_pushnumber(L, a->n0plus / a->n); lua_setfield(L, -2, "target");
  lua_pushnumber(L, a->mu); lua_setfield(L, -2, "mu");
  lua_pushnumber(L, a->f_switch); lua_setfield(L, -2, "f_switch");
  lua_pushboolean(L, a->local); lua_setfield(L, -2, "local");
  lua_pushinteger(L, (lua_Integer)a->tries); lua_setfield(L, -2, "tries");
  lua_pushinteger(L, (lua_Integer)a->on); lua_setfield(L, -2, "on");
  lua_pushinteger(L, (lua_Integer)a->off); lua_setfield(L, -2, "off");
  return 1;
}

/*
** sim:activity_rates(i) -> P(-+), P(+-) of vertex i now (0, 0 outside
** the zone)
*/
static int sim_activity_rates(lua_State *L) {
  ltt_sim *u = check_sim(L, 1);
  tt_activity *a = check_act(L, u);
  int v = check_vertex(L, 2, u->s);
  lua_pushnumber(L, tt_activity_p_on(a, u->s, v));
  lua_pushnumber(L, tt_activity_p_off(a, u->s, v));
  return 2;
}

/*
** sim:set_active(sel, on): set the state of the selected vertices (every
** one must be in the zone)
*/
static int sim_set_active(lua_State *L) {
  ltt_sim *u = check_sim(L, 1);
  tt_activity *a = check_act(L, u);
  ltt_sel *sel = ltt_sel_check(L, 2, u->s->m->nv);
  luaL_checktype(L, 3, LUA_TBOOLEAN);
  int on = lua_toboolean(L, 3);
  for (int v = 0; v < sel->nv; v++)
    if (sel->in[v] && !a->member[v])
      return luaL_argerror(L, 2, lua_pushfstring(L, "vertex %d is not in the activity zone",
                                                 v + 1));
  for (int v = 0; v < sel->nv; v++)
    if (sel->in[v]) tt_activity_set(a, u->s, v, on);
  return 0;
}

/*
** sim:activity_step([n = 1]): n rounds of switching without sweeps
*/
static int sim_activity_step(lua_State *L) {
  ltt_sim *u = check_sim(L, 1);
  tt_activity *a = check_act(L, u);
  lua_Integer n = luaL_optinteger(L, 2, 1);
  luaL_argcheck(L, n >= 0, 2, "round count must be in [0, inf)");
  for (lua_Integer i = 0; i < n; i++) tt_activity_step(a, u->s);
  return 0;
}

/* ====================================================================== */
/* queries                                                                 */

static const char *const energy_names[TT_NENERGY] = {"bend", "par", "perp", "ll", "volume",
                                                     "pressure"};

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
  push_energy(L, check_sim(L, 1)->s->e);
  return 1;
}

static int sim_energy_full(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  double e[TT_NENERGY];
  int st = tt_energy_full(s, e);
  if (st != TT_OK) return kernel_error(L, "energy_full", st);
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
  lua_pushnumber(L, tt_geom_area(&s->g, s->m));
  return 1;
}

static int sim_volume(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  lua_pushnumber(L, tt_geom_volume(s->m));
  return 1;
}

static int sim_sweeps(lua_State *L) {
  lua_pushinteger(L, (lua_Integer)check_sim(L, 1)->s->sweeps);
  return 1;
}

/*
** sim:acceptance() -> {shift, rotate, flip} acceptance ratios (0 where
** nothing was tried) with .attempts and .accepted tables of counts
*/
static int sim_acceptance(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  lua_createtable(L, 0, TT_NMOVE + 2);
  for (int k = 0; k < TT_NMOVE; k++) {
    lua_pushnumber(L, s->att[k] ? (double)s->acc[k] / (double)s->att[k] : 0.0);
    lua_setfield(L, -2, move_names[k]);
  }
  for (int w = 0; w < 2; w++) {
    lua_createtable(L, 0, TT_NMOVE);
    for (int k = 0; k < TT_NMOVE; k++) {
      lua_pushinteger(L, (lua_Integer)(w ? s->acc[k] : s->att[k]));
      lua_setfield(L, -2, move_names[k]);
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
  for (int k = 0; k < TT_NMOVE; k++) u->s->att[k] = u->s->acc[k] = 0;
  if (u->act) u->act->tries = u->act->on = u->act->off = 0;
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
  push_flat(L, s->m->x, 3 * s->m->nv);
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
  if (!s->dir) { lua_pushnil(L); return 1; }
  push_flat(L, w ? s->pin_dir : s->dir, 3 * s->m->nv);
  return 1;
}

/*
** sim:normals() -> flat copy of the unit vertex normals
*/
static int sim_normals(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  int nv = s->m->nv;
  lua_createtable(L, 3 * nv, 0);
  for (int v = 0; v < nv; v++)
    for (int k = 0; k < 3; k++) {
      lua_pushnumber(L, s->g.vn[TT_VN * v + k]);
      lua_rawseti(L, -2, 3 * v + k + 1);
    }
  return 1;
}

/*
** sim:position(i) -> x, y, z; sim:director(i) -> dx, dy, dz (nil without
** directors)
*/
static int sim_position(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  int v = check_vertex(L, 2, s);
  for (int k = 0; k < 3; k++) lua_pushnumber(L, s->m->x[3 * v + k]);
  return 3;
}

static int sim_director(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  int v = check_vertex(L, 2, s);
  if (!s->dir) { lua_pushnil(L); return 1; }
  for (int k = 0; k < 3; k++) lua_pushnumber(L, s->dir[3 * v + k]);
  return 3;
}

/*
** sim:faces() -> {a1, b1, c1, a2, ...}: 1-based vertex indices, counter-
** clockwise seen from outside
*/
static int sim_faces(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  int nf = s->m->nf;
  int *f = scratch_ints(L, 3 * nf);
  tt_mesh_faces(s->m, f);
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
  int st = tt_mesh_check(s->m, 1, msg, sizeof msg);
  if (st == TT_OK) { lua_pushboolean(L, 1); return 1; }
  lua_pushnil(L);
  lua_pushfstring(L, "%s: %s", tt_strerror(st), msg);
  return 2;
}

/* ====================================================================== */
/* stages                                                                  */

#define MAX_HOOKS 16

static void on_signal(int sig) {
  if (ltt_interrupt) {  /* second signal: give up at once */
    signal(sig, SIG_DFL);
    raise(sig);
    return;
  }
  ltt_interrupt = 1;
}

/* message handler: append a traceback (once) */
static int traceback(lua_State *L) {
  const char *msg = lua_tostring(L, 1);
  if (!msg) {
    if (luaL_callmeta(L, 1, "__tostring") && lua_type(L, -1) == LUA_TSTRING) return 1;
    msg = lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
  }
  luaL_traceback(L, L, msg, 1);
  return 1;
}

typedef struct stage {
  long sweeps;
  long start;           /* sweeps of the stage already done (resume) */
  double w[TT_NMOVE];
  int activity;
  int nhooks;
  long every[MAX_HOOKS];   /* 0 for a hook on the clock */
  double seconds[MAX_HOOKS];
  double due[MAX_HOOKS];   /* clock hooks: next call at this time */
  int fn[MAX_HOOKS];    /* stack slots of the callbacks */
} stage;

typedef struct saved {
  double w[TT_NMOVE];
  struct sigaction sint, sterm;
} saved;

/* wall-clock seconds (monotonic) */
static double now_seconds(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void stage_end(ltt_sim *u, saved *sv) {
  memcpy(u->s->weight, sv->w, sizeof sv->w);
  sigaction(SIGINT, &sv->sint, NULL);
  sigaction(SIGTERM, &sv->sterm, NULL);
  u->running = 0;
}

/* hook i of the "hooks" list (table at h) into st */
static void parse_hook(lua_State *L, int h, lua_Integer i, stage *st) {
  static const char *const hook_keys[] = {"every", "seconds", "fn", NULL};
  if (!lua_istable(L, h))
    luaL_argerror(L, 2, lua_pushfstring(L, "hook %I: table {every= | seconds=, fn=} expected", i));
  lua_pushnil(L);
  while (lua_next(L, h)) {
    lua_pop(L, 1);
    const char *k = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : NULL;
    int ok = 0;
    for (int j = 0; k && hook_keys[j]; j++) ok |= strcmp(k, hook_keys[j]) == 0;
    if (!ok)
      luaL_argerror(L, 2, lua_pushfstring(L, "hook %I: unknown option '%s'", i,
                                          k ? k : luaL_typename(L, -1)));
  }
  int has_every = lua_getfield(L, h, "every") != LUA_TNIL;
  int has_seconds = lua_getfield(L, h, "seconds") != LUA_TNIL;
  if (has_every == has_seconds)
    luaL_argerror(L, 2, lua_pushfstring(L, "hook %I: give 'every' or 'seconds' (one of them)", i));
  long ev = 0;
  double sec = 0;
  if (has_every) {
    int isint;
    lua_Integer x = lua_tointegerx(L, -2, &isint);
    if (!isint || x < 1)
      luaL_argerror(L, 2, lua_pushfstring(L, "hook %I: 'every' must be an integer in [1, inf)", i));
    ev = (long)x;
  } else {
    sec = lua_tonumber(L, -1);
    if (lua_type(L, -1) != LUA_TNUMBER || !(sec > 0) || !isfinite(sec))
      luaL_argerror(L, 2, lua_pushfstring(L, "hook %I: 'seconds' must be a number in (0, inf)", i));
  }
  lua_pop(L, 2);
  if (lua_getfield(L, h, "fn") != LUA_TFUNCTION)
    luaL_argerror(L, 2, lua_pushfstring(L, "hook %I: 'fn' must be a function", i));
  lua_replace(L, h);  /* the function takes the hook table's slot */
  st->every[st->nhooks] = ev;
  st->seconds[st->nhooks] = sec;
  st->fn[st->nhooks++] = h;
}

/*
** sim:run{sweeps = K, start = 0, moves = {shift, rotate, flip}, activity
** = bool, every = M, sample = fn, hooks = {{every = M2 | seconds = T, fn
** = fn2}, ...}} -> k, interrupted. Sweeps start+1 .. K of a stage of K
** sweeps (start > 0 continues a stage from a checkpoint) with the move
** mix (weights as in sim:set, for this stage only), an activity round
** after each sweep (default: on when the sim has an activity), fn(sim,
** k) after every sweep k of the stage with k % M == 0, each hook
** likewise, or after the first sweep ending T wall-clock seconds after
** the stage began or the hook was last called. Each call is one
** protected call with a traceback; an error in it ends the stage and is
** raised again. A callback returning false ends the stage early. k is
** the stage's position reached (sweeps of the stage done, start
** included). SIGINT / SIGTERM end the stage between sweeps (interrupted
** = true); the flag stays set, so later stages return at once.
*/
static int sim_run(lua_State *L) {
  static const char *const keys[] = {"sweeps", "start", "moves", "activity", "every", "sample",
                                     "hooks", NULL};
  ltt_sim *u = check_sim(L, 1);
  tt_sim *s = u->s;
  if (u->running) return luaL_error(L, "run: this sim is already running a stage");
  ltt_sim_unlocked(L, u, "run");
  ltt_opt_keys(L, 2, keys);
  lua_settop(L, 2);
  stage st;
  if (!ltt_opt_has(L, 2, "sweeps")) return luaL_argerror(L, 2, "option 'sweeps' is required");
  st.sweeps = (long)ltt_opt_integer(L, 2, "sweeps", 0, 0, LUA_MAXINTEGER);
  st.start = (long)ltt_opt_integer(L, 2, "start", 0, 0, st.sweeps);
  memcpy(st.w, s->weight, sizeof st.w);
  parse_moves(L, 2, st.w);
  st.activity = ltt_opt_boolean(L, 2, "activity", u->act != NULL);
  if (st.activity && !u->act)
    return luaL_argerror(L, 2, "option 'activity': no activity (set one up with sim:activity)");
  st.nhooks = 0;
  lua_pushcfunction(L, traceback);  /* slot 3 */
  int has_every = ltt_opt_has(L, 2, "every");
  if (lua_getfield(L, 2, "sample") != LUA_TNIL) {
    if (!lua_isfunction(L, -1))
      return luaL_argerror(L, 2, lua_pushfstring(L, "option 'sample': function expected, got %s",
                                                 luaL_typename(L, -1)));
    if (!has_every) return luaL_argerror(L, 2, "option 'sample' needs 'every'");
    st.every[0] = (long)ltt_opt_integer(L, 2, "every", 1, 1, LUA_MAXINTEGER);
    st.seconds[0] = 0;
    st.fn[0] = lua_gettop(L);
    st.nhooks = 1;
  } else {
    lua_pop(L, 1);
    if (has_every) return luaL_argerror(L, 2, "option 'every' needs 'sample'");
  }
  if (lua_getfield(L, 2, "hooks") != LUA_TNIL) {
    int ht = lua_gettop(L);
    if (!lua_istable(L, ht))
      return luaL_argerror(L, 2, lua_pushfstring(L, "option 'hooks': table expected, got %s",
                                                 luaL_typename(L, ht)));
    lua_Integer nh = (lua_Integer)lua_rawlen(L, ht);
    if (nh > MAX_HOOKS - 1)
      return luaL_argerror(L, 2, lua_pushfstring(L, "at most %d hooks", MAX_HOOKS - 1));
    for (lua_Integer i = 1; i <= nh; i++) {
      lua_rawgeti(L, ht, i);
      parse_hook(L, lua_gettop(L), i, &st);
    }
  } else {
    lua_pop(L, 1);
  }

  saved sv;
  memcpy(sv.w, s->weight, sizeof sv.w);
  memcpy(u->wout, s->weight, sizeof sv.w);
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &sv.sint);
  sigaction(SIGTERM, &sa, &sv.sterm);
  memcpy(s->weight, st.w, sizeof st.w);
  u->running = 1;

  double t0 = now_seconds();
  for (int h = 0; h < st.nhooks; h++) st.due[h] = t0 + st.seconds[h];
  long done = st.start;
  int stop = 0;
  while (done < st.sweeps && !stop) {
    if (tt_sweeps(s, 1, &ltt_interrupt) == 0) break;
    if (st.activity) tt_activity_step(u->act, s);
    done++;
    double t = -1;
    for (int h = 0; h < st.nhooks && !stop; h++) {
      if (st.every[h]) {
        if (done % st.every[h]) continue;
      } else {
        if (t < 0) t = now_seconds();
        if (t < st.due[h]) continue;
        st.due[h] = t + st.seconds[h];
      }
      lua_pushvalue(L, st.fn[h]);
      lua_pushvalue(L, 1);
      lua_pushinteger(L, done);
      if (lua_pcall(L, 2, 1, 3) != LUA_OK) {
        stage_end(u, &sv);
        return lua_error(L);
      }
      stop = lua_isboolean(L, -1) && !lua_toboolean(L, -1);
      lua_pop(L, 1);
    }
  }
  stage_end(u, &sv);
  lua_pushinteger(L, done);
  lua_pushboolean(L, ltt_interrupt != 0);
  return 2;
}

/*
** tentacle.interrupted() -> whether SIGINT / SIGTERM arrived during a stage
*/
static int l_interrupted(lua_State *L) {
  lua_pushboolean(L, ltt_interrupt != 0);
  return 1;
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
    lua_pushstring(L, t[i].name); lua_setfield(L, -2, "name");
    lua_pushboolean(L, t[i].nematic); lua_setfield(L, -2, "nematic");
    lua_pushstring(L, t[i].what); lua_setfield(L, -2, "what");
    lua_rawseti(L, -2, i + 1);
  }
  return 1;
}

/* ====================================================================== */
/* module                                                                  */

static const luaL_Reg sim_methods[] = {
  {"close", sim_close},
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
  {"all", sim_all},
  {"none", sim_none},
  {"tag", sim_tag},
  {"label", sim_label},
  {"halfspace", sim_halfspace},
  {"ball", sim_ball},
  {"rings", sim_rings},
  {"select", sim_select},
  {"where", sim_where},
  {"pinned", sim_pinned},
  {"active", sim_active},
  {"pin", sim_pin},
  {"set_directors", sim_set_directors},
  {"head", sim_head},
  {"activity", sim_activity},
  {"activity_set", sim_activity_set},
  {"activity_zone", sim_activity_zone},
  {"activity_info", sim_activity_info},
  {"activity_rates", sim_activity_rates},
  {"activity_step", sim_activity_step},
  {"set_active", sim_set_active},
  {"energy", sim_energy},
  {"energy_full", sim_energy_full},
  {"area", sim_area},
  {"volume", sim_volume},
  {"sweeps", sim_sweeps},
  {"acceptance", sim_acceptance},
  {"reset_counters", sim_reset_counters},
  {"positions", sim_positions},
  {"directors", sim_directors},
  {"normals", sim_normals},
  {"position", sim_position},
  {"director", sim_director},
  {"faces", sim_faces},
  {"check", sim_check},
  {"run", sim_run},
  {NULL, NULL}
};

static const luaL_Reg sim_meta[] = {
  {"__gc", sim_close},
  {"__close", sim_close},
  {"__tostring", sim_tostring},
  {"__index", NULL},  /* placeholder */
  {NULL, NULL}
};

static const luaL_Reg funcs[] = {
  {"icosphere", l_icosphere},
  {"hydra", l_hydra},
  {"interrupted", l_interrupted},
  {"logistic", l_logistic},
  {"terms", l_terms},
  {NULL, NULL}
};

LTT_EXPORT int luaopen_tentacle(lua_State *L) {
  luaL_newmetatable(L, LTT_SIM);
  luaL_setfuncs(L, sim_meta, 0);
  luaL_newlibtable(L, sim_methods);
  luaL_setfuncs(L, sim_methods, 0);
  luaL_setfuncs(L, ltt_io_methods, 0);
  luaL_setfuncs(L, ltt_analysis_methods, 0);
  luaL_setfuncs(L, ltt_observe_methods, 0);
  luaL_setfuncs(L, ltt_shape_methods, 0);
  lua_setfield(L, -2, "__index");
  lua_pop(L, 1);
  ltt_sel_open(L);
  luaL_newlib(L, funcs);
  lua_pushliteral(L, TT_VERSION);
  lua_setfield(L, -2, "version");
  ltt_params_open(L);
  ltt_io_open(L);
  return 1;
}
