/*
** lselect.c: the Sim methods that make selections (lsel.c): every vertex,
** none, by tag or label, half-spaces and balls, graph rings, index lists,
** a Lua predicate, the pinned and the active vertices.
*/
#include "lselect.h"

#include "lopt.h"
#include "lsel.h"
#include "lsim.h"

#include <math.h>
#include <string.h>

#define check_sim ltt_sim_check


/*
** sim:all(), sim:none() -> every vertex, no vertex
*/
static int sim_all(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  ltt_sel *sel = ltt_sel_push(L, tt_sim_nv(s));
  memset(sel->in, 1, (size_t)sel->nv);
  sel->count = sel->nv;
  return 1;
}

static int sim_none(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  ltt_sel_push(L, tt_sim_nv(s));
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
  luaL_checkoption(L, 2, NULL, ltt_tag_names);
  for (int i = 2; i <= n; i++) want |= 1u << luaL_checkoption(L, i, NULL, ltt_tag_names);
  ltt_sel *sel = ltt_sel_push(L, tt_sim_nv(s));
  for (int v = 0; v < sel->nv; v++) sel->in[v] = (want >> tt_sim_tag(s, v)) & 1u;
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
  ltt_sel *sel = ltt_sel_push(L, tt_sim_nv(s));
  for (int v = 0; v < sel->nv; v++)
    for (int i = 2; i <= n; i++)
      if (tt_sim_label(s, v) == lua_tointeger(L, i)) {
        sel->in[v] = 1;
        break;
      }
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
  ltt_check_vec3(L, 2, n);
  double c = luaL_optnumber(L, 3, 0);
  double l = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  luaL_argcheck(L, l > 0, 2, "normal must be nonzero");
  ltt_sel *sel = ltt_sel_push(L, tt_sim_nv(s));
  for (int v = 0; v < sel->nv; v++) {
    const double *x = tt_sim_positions(s) + 3 * v;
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
    int w = ltt_check_vertex(L, 2, tt_sim_nv(s));
    memcpy(c, tt_sim_positions(s) + 3 * w, sizeof c);
  } else {
    ltt_check_vec3(L, 2, c);
  }
  double r = luaL_checknumber(L, 3);
  luaL_argcheck(L, r >= 0 && isfinite(r), 3, "radius must be in [0, inf)");
  ltt_sel *sel = ltt_sel_push(L, tt_sim_nv(s));
  for (int v = 0; v < sel->nv; v++) {
    const double *x = tt_sim_positions(s) + 3 * v;
    double d0 = x[0] - c[0], d1 = x[1] - c[1], d2 = x[2] - c[2];
    sel->in[v] = d0 * d0 + d1 * d1 + d2 * d2 <= r * r;
  }
  ltt_sel_recount(sel);
  return 1;
}

/* graph distances from v up to k into dist (nv ints, -1 beyond) using
** queue (nv ints); returns how many vertices were reached */
/*
** sim:rings(i, k) -> vertex i and every vertex within k (>= 0) links of it
*/
static int sim_rings(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  int v = ltt_check_vertex(L, 2, tt_sim_nv(s));
  lua_Integer k = luaL_checkinteger(L, 3);
  luaL_argcheck(L, k >= 0, 3, "ring count must be in [0, inf)");
  int nv = tt_sim_nv(s);
  int *dist = ltt_scratch_ints(L, nv), *queue = ltt_scratch_ints(L, nv);
  tt_mesh_rings(tt_sim_mesh(s), v, k > nv ? nv : (int)k, dist, queue);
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
  int nv = tt_sim_nv(s);
  ltt_sel *sel = ltt_sel_push(L, nv);
  lua_Integer n = (lua_Integer)lua_rawlen(L, 2);
  for (lua_Integer i = 1; i <= n; i++) {
    lua_rawgeti(L, 2, i);
    int isint;
    lua_Integer x = lua_tointegerx(L, -1, &isint);
    if (!isint || x < 1 || x > nv)
      return luaL_argerror(L, 2,
                           lua_pushfstring(L, "entry %I must be a vertex index in [1, %d]", i, nv));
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
  int nv = tt_sim_nv(s);
  ltt_sel *sel = ltt_sel_push(L, nv);
  for (int v = 0; v < nv; v++) {
    const double *x = tt_sim_positions(s) + 3 * v;
    lua_pushvalue(L, 2);
    lua_pushinteger(L, v + 1);
    lua_pushnumber(L, x[0]);
    lua_pushnumber(L, x[1]);
    lua_pushnumber(L, x[2]);
    lua_pushstring(L, ltt_tag_name(s, v));
    lua_pushinteger(L, tt_sim_label(s, v));
    ltt_sim_callback(L, u, 6, 1);
    sel->in[v] = lua_toboolean(L, -1);
    lua_pop(L, 1);
  }
  ltt_sel_recount(sel);
  return 1;
}

/*
** sim:pinned() -> the pinned vertices; sim:held() -> those with held
** directors; sim:active() -> the active ones
*/
static int sim_pinned(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  ltt_sel *sel = ltt_sel_push(L, tt_sim_nv(s));
  for (int v = 0; v < sel->nv; v++) sel->in[v] = (unsigned char)tt_sim_pinned(s, v);
  ltt_sel_recount(sel);
  return 1;
}

static int sim_held(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  ltt_sel *sel = ltt_sel_push(L, tt_sim_nv(s));
  for (int v = 0; v < sel->nv; v++) sel->in[v] = (unsigned char)tt_sim_held(s, v);
  ltt_sel_recount(sel);
  return 1;
}

static int sim_active(lua_State *L) {
  ltt_sim *u = check_sim(L, 1);
  ltt_sel *sel = ltt_sel_push(L, tt_sim_nv(u->s));
  for (int v = 0; v < sel->nv; v++) sel->in[v] = (unsigned char)tt_activity_active(u->s, v);
  ltt_sel_recount(sel);
  return 1;
}


const luaL_Reg ltt_select_methods[] = {{"all", sim_all},
                                       {"none", sim_none},
                                       {"tag", sim_tag},
                                       {"label", sim_label},
                                       {"halfspace", sim_halfspace},
                                       {"ball", sim_ball},
                                       {"rings", sim_rings},
                                       {"select", sim_select},
                                       {"where", sim_where},
                                       {"pinned", sim_pinned},
                                       {"held", sim_held},
                                       {"active", sim_active},
                                       {NULL, NULL}};
