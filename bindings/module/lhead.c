/*
** lhead.c: pins, directors and the head patterns, bound for Lua: sim:pin,
** sim:hold (held directors), sim:set_directors (a direction, a function or random tangent
** directions) and sim:head (the kernel's aster and ring patterns,
** tt_sim_head).
*/
#include "lhead.h"

#include "lopt.h"
#include "lsel.h"
#include "lsim.h"

#include <string.h>

#define check_sim ltt_sim_check

/*
** sim:pin(sel [, on = true]): pin (or free) the selected vertices. A
** pinned vertex takes no shift, no rotation and no flip of an edge
** touching it; its current director becomes its frozen direction.
*/
static int sim_pin(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  ltt_sel *sel = ltt_sel_check(L, 2, tt_sim_nv(s));
  int on = lua_isnoneornil(L, 3) ? 1 : (luaL_checktype(L, 3, LUA_TBOOLEAN), lua_toboolean(L, 3));
  for (int v = 0; v < sel->nv; v++)
    if (sel->in[v]) tt_sim_pin(s, v, on);
  return 0;
}

static const char *const hold_modes[] = {"current", NULL};

/*
** sim:hold(sel, dir) -> left: hold the directors of the selected vertices
** along the tangent projection of dir, a direction {dx, dy, dz} or
** 'current' (each its own director); false releases them. A held vertex
** shifts and flips, its director follows the projection and takes no
** rotation (tt_sim_hold). left: the selected vertices whose normal lies
** along dir, left as they were (empty when every one is held).
*/
static int sim_hold(lua_State *L) {
  tt_sim *s = check_sim(L, 1)->s;
  int nv = tt_sim_nv(s);
  ltt_sel *sel = ltt_sel_check(L, 2, nv);
  if (!tt_sim_directors(s)) return luaL_error(L, "hold needs directors (a nematic term on)");
  int kind = lua_type(L, 3), off = kind == LUA_TBOOLEAN && !lua_toboolean(L, 3);
  double c[3];
  if (kind == LUA_TSTRING) luaL_checkoption(L, 3, NULL, hold_modes);
  else if (kind == LUA_TTABLE) ltt_check_vec3(L, 3, c);
  else if (!off) return luaL_typeerror(L, 3, "direction table, 'current' or false");
  const double *d = tt_sim_directors(s);
  ltt_sel *left = ltt_sel_push(L, nv);
  for (int v = 0; v < nv; v++) {
    if (!sel->in[v]) continue;
    if (kind == LUA_TSTRING) memcpy(c, d + 3 * v, sizeof c);
    if (tt_sim_hold(s, v, off ? NULL : c) != TT_OK) left->in[v] = 1;
  }
  ltt_sel_recount(left);
  return 1;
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
  int nv = tt_sim_nv(s);
  ltt_sel *sel = ltt_sel_check(L, 2, nv);
  if (!tt_sim_directors(s))
    return luaL_error(L, "set_directors needs directors (a nematic term on)");
  int kind = lua_type(L, 3);
  double c[3] = {0, 0, 0};
  if (kind == LUA_TSTRING) luaL_checkoption(L, 3, NULL, dir_modes);
  else if (kind == LUA_TTABLE) ltt_check_vec3(L, 3, c);
  else if (kind != LUA_TFUNCTION)
    return luaL_typeerror(L, 3, "direction table, function or 'random'");
  double *d = lua_newuserdatauv(L, sizeof(double) * 3 * (size_t)nv, 0);
  for (int v = 0; v < nv; v++) {
    if (!sel->in[v]) continue;
    double *o = d + 3 * v, w[3];
    if (kind == LUA_TSTRING) {
      tt_sim_random_tangent(s, v, o);
      continue;
    }
    if (kind == LUA_TTABLE) {
      memcpy(w, c, sizeof w);
    } else {
      const double *x = tt_sim_positions(s) + 3 * v;
      double n[3];
      tt_sim_normal(s, v, n);
      lua_pushvalue(L, 3);
      lua_pushinteger(L, v + 1);
      for (int k = 0; k < 3; k++) lua_pushnumber(L, x[k]);
      for (int k = 0; k < 3; k++) lua_pushnumber(L, n[k]);
      ltt_sim_callback(L, u, 7, 3);
      for (int k = 0; k < 3; k++) {
        if (lua_type(L, k - 3) != LUA_TNUMBER)
          return luaL_error(L,
                            "set_directors: the function must return 3 numbers "
                            "(vertex %d)",
                            v + 1);
        w[k] = lua_tonumber(L, k - 3);
      }
      lua_pop(L, 3);
    }
    if (tt_sim_tangent(s, v, w, o) != TT_OK)
      return luaL_argerror(
          L, 3, lua_pushfstring(L, "direction of vertex %d lies along its normal", v + 1));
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
  static const int kinds[] = {TT_HEAD_ASTER, TT_HEAD_RING, TT_HEAD_NONE};
  ltt_sim *u = check_sim(L, 1);
  tt_sim *s = u->s;
  int nv = tt_sim_nv(s);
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
      return luaL_argerror(L, 2,
                           lua_pushfstring(L, "invalid pattern '%s' (aster, ring, none)",
                                           p ? p : luaL_typename(L, -1)));
  }
  lua_pop(L, 1);
  int rings = (int)ltt_opt_integer(L, 2, "rings", 2, 0, 100);
  int pin = ltt_opt_boolean(L, 2, "pin", 1);
  int *head = ltt_scratch_ints(L, nv), nh = 0, bad = -1;
  int st = tt_sim_head(s, apex, rings, kinds[pattern], pin, head, &nh, &bad);
  if (st != TT_OK) return ltt_kernel_error(L, "head", s, st);
  ltt_sel *sel = ltt_sel_push(L, nv);
  for (int i = 0; i < nh; i++) sel->in[head[i]] = 1;
  sel->count = nh;
  return 1;
}

const luaL_Reg ltt_head_methods[] = {{"pin", sim_pin},
                                     {"hold", sim_hold},
                                     {"set_directors", sim_set_directors},
                                     {"head", sim_head},
                                     {NULL, NULL}};
