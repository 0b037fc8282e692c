/*
** lanalysis.c: the measurements of kernel/analysis.h bound for Lua:
** face charges of the director field, defects (clusters of charged
** faces) and tubes with their tip and base charges. Every call computes
** afresh from the current state and returns copies (tables); charges are
** given in units (the kernel's half-units / 2). Scratch arrays live in
** GC-owned userdata. Also the per-vertex curvatures the frames hold.
*/
#include "lanalysis.h"

#include "lopt.h"
#include "lsel.h"
#include "lsim.h"

#include <limits.h>
#include <math.h>
#include <string.h>

#define MAXDEF 4096
#define MAXTUBE 256

static void *scratch(lua_State *L, size_t n) { return lua_newuserdatauv(L, n ? n : 1, 0); }

/* face charges into q (nf, scratch pushed); 1 if computed, 0 without
** directors; *total the sum (half-units), *warn the kernel's complaint */
static int charges(lua_State *L, const tt_sim *s, signed char **q, int *total, const char **warn) {
  *q = scratch(L, (size_t)tt_sim_nf(s));
  *total = 0;
  *warn = NULL;
  if (!tt_sim_directors(s)) return 0;
  int st = tt_face_charges(s, *q, total);
  if (st == TT_ENOMEM) luaL_error(L, "charges: out of memory");
  if (st == TT_EGEOM)
    luaL_error(L, "charges: a degenerate corner or an edge along its vertex normal");
  else if (st != TT_OK) luaL_error(L, "charges: %s", tt_strerror(st));
  for (int f = 0, nf = tt_sim_nf(s); f < nf; f++)
    if ((*q)[f] < -1 || (*q)[f] > 1) {
      *warn = lua_pushfstring(L,
                              "face %d carries charge %f: its share of the curvature "
                              "exceeds pi/2 (the mesh is too coarse there)",
                              f + 1, 0.5 * (*q)[f]);
      break;
    }
  return 1;
}

/* defects of q into a scratch array (pushed); returns their number */
static int defects(lua_State *L, const tt_sim *s, const signed char *q, double link,
                   tt_defect **d) {
  int n = 0;
  *d = scratch(L, sizeof(tt_defect) * MAXDEF);
  int st = tt_defects(s, q, link, *d, MAXDEF, &n);
  if (st != TT_OK) luaL_error(L, "defects: %s", tt_strerror(st));
  return n < MAXDEF ? n : MAXDEF;
}

/*
** sim:charges() -> list of nf face charges (0, +-0.5; in units), their
** total (+2 exactly: kernel/analysis.h), and nil or a warning (a face
** carrying more than +-1/2, its share of the curvature being above pi /
** 2). nil without directors.
*/
static int sim_charges(lua_State *L) {
  tt_sim *s = ltt_sim_check(L, 1)->s;
  signed char *q;
  int total;
  const char *warn;
  if (!charges(L, s, &q, &total, &warn)) {
    lua_pushnil(L);
    return 1;
  }
  int nf = tt_sim_nf(s);
  lua_createtable(L, nf, 0);
  for (int f = 0; f < nf; f++) {
    lua_pushnumber(L, 0.5 * q[f]);
    lua_rawseti(L, -2, f + 1);
  }
  lua_pushnumber(L, 0.5 * total);
  if (warn) lua_pushstring(L, warn);
  else lua_pushnil(L);
  return 3;
}

/*
** sim:defects{link = 2.5} -> list of {charge, nfaces, x = {x, y, z}}
** (every cluster of charged faces whose centroids are within link a0 of
** each other, neutral ones included, in the order of their first face),
** the total charge, and nil or the kernel's warning. nil without
** directors.
*/
static int sim_defects(lua_State *L) {
  static const char *const keys[] = {"link", NULL};
  tt_sim *s = ltt_sim_check(L, 1)->s;
  double link = TT_DEFECT_LINK;
  if (!lua_isnoneornil(L, 2)) {
    ltt_opt_keys(L, 2, keys);
    link = ltt_opt_number(L, 2, "link", link, 1e-9, HUGE_VAL);
  }
  lua_settop(L, 1);
  signed char *q;
  int total;
  const char *warn;
  if (!charges(L, s, &q, &total, &warn)) {
    lua_pushnil(L);
    return 1;
  }
  int w = warn ? lua_gettop(L) : 0;
  tt_defect *d;
  int n = defects(L, s, q, link, &d);
  lua_createtable(L, n, 0);
  for (int i = 0; i < n; i++) {
    lua_createtable(L, 0, 3);
    lua_pushnumber(L, 0.5 * d[i].charge2);
    lua_setfield(L, -2, "charge");
    lua_pushinteger(L, d[i].nfaces);
    lua_setfield(L, -2, "nfaces");
    ltt_set_vec(L, "x", d[i].x);
    lua_rawseti(L, -2, i + 1);
  }
  lua_pushnumber(L, 0.5 * total);
  if (w) lua_pushvalue(L, w);
  else lua_pushnil(L);
  return 3;
}

/* the tube detector's options (tt_tube_opts) and the defects' linking
** distance from the options table at arg (its keys already checked),
** over the defaults in *o and *link */
void ltt_tube_opts(lua_State *L, int arg, tt_tube_opts *o, double *link) {
  o->c_ref = ltt_opt_number(L, arg, "c_ref", o->c_ref, -HUGE_VAL, HUGE_VAL);
  o->seed = ltt_opt_number(L, arg, "seed", o->seed, -HUGE_VAL, HUGE_VAL);
  o->aniso = ltt_opt_number(L, arg, "aniso", o->aniso, -HUGE_VAL, HUGE_VAL);
  o->grow = ltt_opt_number(L, arg, "grow", o->grow, -HUGE_VAL, HUGE_VAL);
  o->smooth = (int)ltt_opt_integer(L, arg, "smooth", o->smooth, INT_MIN, INT_MAX);
  o->min_nv = (int)ltt_opt_integer(L, arg, "min_nv", o->min_nv, 1, 1 << 30);
  o->min_aspect = ltt_opt_number(L, arg, "min_aspect", o->min_aspect, -HUGE_VAL, HUGE_VAL);
  o->reach = ltt_opt_number(L, arg, "reach", o->reach, -HUGE_VAL, HUGE_VAL);
  o->branch = ltt_opt_number(L, arg, "branch", o->branch, -HUGE_VAL, HUGE_VAL);
  *link = ltt_opt_number(L, arg, "link", *link, 1e-9, HUGE_VAL);
  char msg[160]; /* the kernel checks the detector's options */
  if (tt_tube_opts_check(o, msg, sizeof msg) != TT_OK) luaL_argerror(L, arg, msg);
}

/*
** sim:tubes{c_ref = 1, seed = 0.6, aniso = 0.5, grow = 0.4, smooth = 1,
** min_nv = 20, min_aspect = 1, reach = 2, branch = 2, link = 2.5,
** vertices = false} -> list of tubes, longest first: {nv, nbase, length,
** radius, radius_c1, tip = {x, y, z}, base = {x, y, z}, tip_vertex,
** parent, tip_charge, base_charge, and with vertices = true the tube's
** vertices as a selection} (lengths in a0; parent the index in this list
** of the tube it branches off, nil when it stands on the body; charges in
** units, nil without directors). The options are those of tt_tube_opts
** (kernel/analysis.h); link is the defects' linking distance.
*/
static int sim_tubes(lua_State *L) {
  static const char *const keys[] = {"c_ref",      "seed",  "aniso",  "grow", "smooth",   "min_nv",
                                     "min_aspect", "reach", "branch", "link", "vertices", NULL};
  tt_sim *s = ltt_sim_check(L, 1)->s;
  tt_tube_opts o;
  tt_tube_defaults(&o);
  double link = TT_DEFECT_LINK;
  int with_vertices = 0;
  if (!lua_isnoneornil(L, 2)) {
    ltt_opt_keys(L, 2, keys);
    ltt_tube_opts(L, 2, &o, &link);
    with_vertices = ltt_opt_boolean(L, 2, "vertices", 0);
  }
  lua_settop(L, 1);
  signed char *q;
  int total;
  const char *warn;
  int have = charges(L, s, &q, &total, &warn);
  tt_defect *d = NULL;
  int nd = have ? defects(L, s, q, link, &d) : 0;
  tt_tube *t = scratch(L, sizeof(tt_tube) * MAXTUBE);
  int n = 0, nv = tt_sim_nv(s);
  int *vt = with_vertices ? scratch(L, sizeof(int) * (size_t)nv) : NULL;
  int st = tt_tubes(s, &o, d, nd, t, MAXTUBE, &n, vt);
  if (st != TT_OK) return luaL_error(L, "tubes: %s", tt_strerror(st));
  if (n > MAXTUBE) n = MAXTUBE;
  lua_createtable(L, n, 0);
  for (int i = 0; i < n; i++) {
    lua_createtable(L, 0, 11);
    lua_pushinteger(L, t[i].nv);
    lua_setfield(L, -2, "nv");
    lua_pushinteger(L, t[i].nbase);
    lua_setfield(L, -2, "nbase");
    lua_pushnumber(L, t[i].length);
    lua_setfield(L, -2, "length");
    lua_pushnumber(L, t[i].radius);
    lua_setfield(L, -2, "radius");
    lua_pushnumber(L, t[i].radius_c1);
    lua_setfield(L, -2, "radius_c1");
    ltt_set_vec(L, "tip", t[i].tip);
    ltt_set_vec(L, "base", t[i].base);
    lua_pushinteger(L, t[i].tip_vertex + 1);
    lua_setfield(L, -2, "tip_vertex");
    if (t[i].parent >= 0) {
      lua_pushinteger(L, t[i].parent + 1);
      lua_setfield(L, -2, "parent");
    }
    if (have) {
      lua_pushnumber(L, 0.5 * t[i].tip_charge2);
      lua_setfield(L, -2, "tip_charge");
      lua_pushnumber(L, 0.5 * t[i].base_charge2);
      lua_setfield(L, -2, "base_charge");
    }
    if (vt) {
      ltt_sel *sel = ltt_sel_push(L, nv);
      for (int v = 0; v < nv; v++) sel->in[v] = vt[v] == i;
      ltt_sel_recount(sel);
      lua_setfield(L, -2, "vertices");
    }
    lua_rawseti(L, -2, i + 1);
  }
  return 1;
}

/*
** sim:curvatures() -> {H, K, c1, c2}: four lists of N values, vertex by
** vertex (mean and Gaussian curvature, principal curvatures c1 >= c2, of
** the vertex shape operator; what the frames' arrays of those names hold)
*/
static int sim_curvatures(lua_State *L) {
  tt_sim *s = ltt_sim_check(L, 1)->s;
  static const char *const names[4] = {"H", "K", "c1", "c2"};
  if (!lua_isnone(L, 2))
    return luaL_argerror(L, 2,
                         lua_pushfstring(L, "no argument expected, got %s", luaL_typename(L, 2)));
  int nv = tt_sim_nv(s);
  lua_createtable(L, 0, 4); /* 2 */
  for (int k = 0; k < 4; k++) {
    lua_createtable(L, nv, 0);
    lua_setfield(L, -2, names[k]);
  }
  for (int k = 0; k < 4; k++) lua_getfield(L, 2, names[k]); /* 3..6 */
  for (int v = 0; v < nv; v++) {
    double x[4];
    tt_sim_curvatures(s, v, x + 2, x + 3, x, x + 1);
    for (int k = 0; k < 4; k++) {
      lua_pushnumber(L, x[k]);
      lua_rawseti(L, 3 + k, v + 1);
    }
  }
  lua_settop(L, 2);
  return 1;
}

const luaL_Reg ltt_analysis_methods[] = {{"curvatures", sim_curvatures},
                                         {"charges", sim_charges},
                                         {"defects", sim_defects},
                                         {"tubes", sim_tubes},
                                         {NULL, NULL}};
