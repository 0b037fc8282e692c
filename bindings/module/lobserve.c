/*
** lobserve.c: the tentacle observables of kernel/observe.h bound for
** Lua: the body axis of a vertex set, active (or any) vertex clusters,
** and sim:observe, which computes the face charges, the charged
** defects, the tubes with their base angles, region charges and
** director angles, the charge near the apex and the active clusters in
** one pass over the current state. Returns copies (tables); charges in
** units, angles in radians, lengths in a0. Scratch lives in GC-owned
** userdata.
*/
#include "lobserve.h"

#include "lanalysis.h"
#include "lopt.h"
#include "lsel.h"
#include "lsim.h"

#include <math.h>
#include <string.h>

#define MAXDEF 4096
#define MAXTUBE 256

static void *scratch(lua_State *L, size_t n) { return lua_newuserdatauv(L, n ? n : 1, 0); }

/* field k of the options table at arg as a finite 3-vector; 0 if absent */
static int opt_vec3(lua_State *L, int arg, const char *k, double v[3]) {
  int t = lua_getfield(L, arg, k);
  if (t == LUA_TNIL) {
    lua_pop(L, 1);
    return 0;
  }
  int ok = t == LUA_TTABLE;
  for (int i = 0; ok && i < 3; i++) {
    ok = lua_rawgeti(L, -1, i + 1) == LUA_TNUMBER;
    if (ok) v[i] = lua_tonumber(L, -1);
    ok = ok && isfinite(v[i]);
    lua_pop(L, 1);
  }
  if (!ok)
    luaL_argerror(L, arg, lua_pushfstring(L, "option '%s' must be a table of 3 finite numbers", k));
  lua_pop(L, 1);
  return 1;
}

/* the clusters of on[] as a list of sizes, largest first (pushed) */
static void push_clusters(lua_State *L, const tt_sim *s, const unsigned char *on) {
  const tt_mesh *m = tt_sim_mesh(s);
  int nv = tt_sim_nv(s);
  int *size = scratch(L, sizeof(int) * (size_t)nv);
  int n = 0;
  int st = tt_obs_clusters(m, on, size, nv, &n, NULL);
  if (st != TT_OK) luaL_error(L, "clusters: %s", tt_strerror(st));
  lua_createtable(L, n, 0);
  for (int i = 0; i < n; i++) {
    lua_pushinteger(L, size[i]);
    lua_rawseti(L, -2, i + 1);
  }
  lua_remove(L, -2); /* the scratch */
}

/*
** sim:body_axis(selection) -> origin {x, y, z}, axis {x, y, z}: the
** centroid of the selected vertices and the unit vector along minus the
** sum of the area vectors of the faces inside the selection (for the
** body plan's foot, sim:tag("foot"): +z, from the foot into the body);
** nil and a message when the selection holds no face or its area
** vectors cancel.
*/
static int sim_body_axis(lua_State *L) {
  tt_sim *s = ltt_sim_check(L, 1)->s;
  ltt_sel *sel = ltt_sel_check(L, 2, tt_sim_nv(s));
  double o[3], a[3];
  if (tt_obs_axis(s, sel->in, o, a) != TT_OK) {
    lua_pushnil(L);
    lua_pushstring(L, "body_axis: the selection holds no face, or its area vectors cancel");
    return 2;
  }
  lua_createtable(L, 0, 2);
  ltt_set_vec(L, "origin", o);
  ltt_set_vec(L, "axis", a);
  lua_getfield(L, -1, "origin");
  lua_getfield(L, -2, "axis");
  return 2;
}

/*
** sim:clusters([selection]) -> list of cluster sizes, largest first: the
** connected components (over edges) of the selection, or of the active
** vertices (nil without an activity)
*/
static int sim_clusters(lua_State *L) {
  ltt_sim *ls = ltt_sim_check(L, 1);
  tt_sim *s = ls->s;
  if (!lua_isnoneornil(L, 2)) {
    ltt_sel *sel = ltt_sel_check(L, 2, tt_sim_nv(s));
    push_clusters(L, s, sel->in);
    return 1;
  }
  if (!tt_activity_size(s)) {
    lua_pushnil(L);
    return 1;
  }
  push_clusters(L, s, tt_activity_states(s));
  return 1;
}

static void set_num(lua_State *L, const char *k, double x) {
  lua_pushnumber(L, x);
  lua_setfield(L, -2, k);
}

static void set_int(lua_State *L, const char *k, lua_Integer x) {
  lua_pushinteger(L, x);
  lua_setfield(L, -2, k);
}

/*
** sim:observe{c_ref, seed, aniso, grow, smooth, min_nv, min_aspect,
** reach, link (as sim:tubes), centre = {x, y, z}, axis = {x, y, z},
** apex = vertex, apex_reach = 3.5} -> {
**   tubes = list, longest first, each as in sim:tubes plus region_charge,
**     region_faces, director_angle (rad; nil without directors or band),
**     nband, and with axis given polar and azimuth (rad) of the base,
**   defects = the charged defects {charge, nfaces, x}, total_charge,
**   warning (the charges' complaint, or nil),
**   apex_charge, apex_faces (with apex: the charge of the faces whose
**     centroid is within apex_reach a0 of the apex vertex),
**   clusters = sizes of the active clusters, largest first (with an
**     activity) }
** charges are nil without directors. centre defaults to the origin.
*/
static int sim_observe(lua_State *L) {
  static const char *const keys[] = {"c_ref",  "seed",       "aniso", "grow",       "smooth",
                                     "min_nv", "min_aspect", "reach", "branch",     "link",
                                     "centre", "axis",       "apex",  "apex_reach", NULL};
  ltt_sim *ls = ltt_sim_check(L, 1);
  tt_sim *s = ls->s;
  const int nv = tt_sim_nv(s);
  tt_tube_opts o;
  tt_tube_defaults(&o);
  double link = TT_DEFECT_LINK, centre[3] = {0, 0, 0}, axis[3] = {0, 0, 1};
  double apex_reach = 3.5;
  int have_axis = 0, apex = -1;
  if (!lua_isnoneornil(L, 2)) {
    ltt_opt_keys(L, 2, keys);
    ltt_tube_opts(L, 2, &o, &link);
    opt_vec3(L, 2, "centre", centre);
    have_axis = opt_vec3(L, 2, "axis", axis);
    if (have_axis && !(axis[0] != 0 || axis[1] != 0 || axis[2] != 0))
      luaL_argerror(L, 2, "option 'axis' must be nonzero");
    if (ltt_opt_has(L, 2, "apex")) apex = (int)ltt_opt_integer(L, 2, "apex", 1, 1, nv) - 1;
    apex_reach = ltt_opt_number(L, 2, "apex_reach", apex_reach, 0, HUGE_VAL);
    if (o.seed < o.grow) luaL_argerror(L, 2, "option 'seed' must not be below 'grow'");
  }
  lua_settop(L, 1);
  tt_obs_frame f;
  if (tt_obs_frame_set(&f, centre, axis) != TT_OK) luaL_argerror(L, 2, "bad frame");
  /* charges and defects */
  signed char *q = NULL;
  int total = 0, have = tt_sim_directors(s) != NULL, nd = 0;
  tt_defect *d = NULL;
  int w = 0; /* stack slot of the charges' warning */
  if (have) {
    q = scratch(L, (size_t)tt_sim_nf(s));
    int st = tt_face_charges(s, q, &total);
    if (st == TT_EGEOM)
      return luaL_error(L, "observe: a degenerate corner or an edge along its vertex normal");
    if (st != TT_OK) return luaL_error(L, "observe: %s", tt_strerror(st));
    for (int k = 0, nf = tt_sim_nf(s); k < nf; k++)
      if (q[k] < -1 || q[k] > 1) {
        lua_pushfstring(L,
                        "face %d carries charge %f: its share of the curvature exceeds "
                        "pi/2 (the mesh is too coarse there)",
                        k + 1, 0.5 * q[k]);
        w = lua_gettop(L);
        break;
      }
    d = scratch(L, sizeof(tt_defect) * MAXDEF);
    st = tt_defects(s, q, link, d, MAXDEF, &nd);
    if (st != TT_OK) return luaL_error(L, "observe: %s", tt_strerror(st));
    if (nd > MAXDEF) nd = MAXDEF;
  }
  /* tubes and their observables */
  tt_tube *t = scratch(L, sizeof(tt_tube) * MAXTUBE);
  tt_obs_tube *ob = scratch(L, sizeof(tt_obs_tube) * MAXTUBE);
  int *vt = scratch(L, sizeof(int) * (size_t)nv);
  int n = 0;
  int st = tt_tubes(s, &o, d, nd, t, MAXTUBE, &n, vt);
  if (st != TT_OK) return luaL_error(L, "observe: %s", tt_strerror(st));
  if (n > MAXTUBE) n = MAXTUBE;
  st = tt_obs_tubes(s, q, t, n, vt, &f, o.reach, ob);
  if (st != TT_OK) return luaL_error(L, "observe: %s", tt_strerror(st));
  int apex_c = 0, apex_nf = 0;
  if (have && apex >= 0) {
    st = tt_obs_charge_near(tt_sim_mesh(s), q, tt_sim_positions(s) + 3 * apex, apex_reach, &apex_c,
                            &apex_nf);
    if (st != TT_OK) return luaL_error(L, "observe: %s", tt_strerror(st));
  }
  /* the result */
  lua_createtable(L, 0, 8);
  int res = lua_gettop(L);
  lua_createtable(L, n, 0);
  for (int i = 0; i < n; i++) {
    lua_createtable(L, 0, 18);
    set_int(L, "nv", t[i].nv);
    set_int(L, "nbase", t[i].nbase);
    set_num(L, "length", t[i].length);
    set_num(L, "radius", t[i].radius);
    set_num(L, "radius_c1", t[i].radius_c1);
    ltt_set_vec(L, "tip", t[i].tip);
    ltt_set_vec(L, "base", t[i].base);
    set_int(L, "tip_vertex", t[i].tip_vertex + 1);
    set_int(L, "region_faces", ob[i].region_faces);
    set_int(L, "nband", ob[i].nband);
    if (have) {
      set_num(L, "tip_charge", 0.5 * t[i].tip_charge2);
      set_num(L, "base_charge", 0.5 * t[i].base_charge2);
      set_num(L, "region_charge", 0.5 * ob[i].region_charge2);
      if (!isnan(ob[i].dir_angle)) set_num(L, "director_angle", ob[i].dir_angle);
    }
    if (have_axis) {
      set_num(L, "polar", ob[i].polar);
      set_num(L, "azimuth", ob[i].azimuth);
    }
    lua_rawseti(L, -2, i + 1);
  }
  lua_setfield(L, res, "tubes");
  if (have) {
    lua_createtable(L, nd, 0);
    int k = 0;
    for (int i = 0; i < nd; i++) {
      if (d[i].charge2 == 0) continue;
      lua_createtable(L, 0, 3);
      set_num(L, "charge", 0.5 * d[i].charge2);
      set_int(L, "nfaces", d[i].nfaces);
      ltt_set_vec(L, "x", d[i].x);
      lua_rawseti(L, -2, ++k);
    }
    lua_setfield(L, res, "defects");
    set_num(L, "total_charge", 0.5 * total);
    if (w) {
      lua_pushvalue(L, w);
      lua_setfield(L, res, "warning");
    }
    if (apex >= 0) {
      set_num(L, "apex_charge", 0.5 * apex_c);
      set_int(L, "apex_faces", apex_nf);
    }
  }
  if (tt_activity_size(s)) {
    push_clusters(L, s, tt_activity_states(s));
    lua_setfield(L, res, "clusters");
  }
  return 1;
}

const luaL_Reg ltt_observe_methods[] = {{"body_axis", sim_body_axis},
                                        {"clusters", sim_clusters},
                                        {"observe", sim_observe},
                                        {NULL, NULL}};
