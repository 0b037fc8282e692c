/*
** lsel.c: the "tentacle.Selection" type: a set of vertices of one mesh
** (a byte per vertex inside the userdata, so Lua's collector owns it).
** Selections are values: the set operations return new selections and
** never change their operands. Vertex indices are 1-based in Lua.
*/
#include "lsel.h"

#include <string.h>

ltt_sel *ltt_sel_push(lua_State *L, int nv) {
  ltt_sel *sel = lua_newuserdatauv(L, sizeof(ltt_sel) + (size_t)nv, 0);
  sel->nv = nv;
  sel->count = 0;
  memset(sel->in, 0, (size_t)nv);
  luaL_setmetatable(L, LTT_SEL);
  return sel;
}

/* field k of the table at arg must be a selection of nv vertices (or nil
** when optional); returns NULL when absent */
ltt_sel *ltt_opt_sel(lua_State *L, int arg, const char *k, int nv, int required) {
  int t = lua_getfield(L, arg, k);
  if (t == LUA_TNIL) {
    lua_pop(L, 1);
    if (required)
      luaL_argerror(L, arg, lua_pushfstring(L, "option '%s' (a selection) is required", k));
    return NULL;
  }
  ltt_sel *sel = luaL_testudata(L, -1, LTT_SEL);
  if (!sel)
    luaL_argerror(
        L, arg,
        lua_pushfstring(L, "option '%s': selection expected, got %s", k, luaL_typename(L, -1)));
  if (sel->nv != nv)
    luaL_argerror(
        L, arg,
        lua_pushfstring(L, "option '%s': selection of a %d-vertex mesh used with a %d-vertex mesh",
                        k, sel->nv, nv));
  lua_pop(L, 1); /* the options table keeps it alive */
  return sel;
}

void ltt_sel_recount(ltt_sel *sel) {
  int c = 0;
  for (int v = 0; v < sel->nv; v++) c += sel->in[v] != 0;
  sel->count = c;
}

ltt_sel *ltt_sel_check(lua_State *L, int arg, int nv) {
  ltt_sel *sel = luaL_checkudata(L, arg, LTT_SEL);
  if (nv >= 0 && sel->nv != nv)
    luaL_argerror(L, arg,
                  lua_pushfstring(L, "selection of a %d-vertex mesh used with a %d-vertex mesh",
                                  sel->nv, nv));
  return sel;
}

/* ---------------------------------------------------------------- */
/* methods                                                           */

/*
** sel:count() -> number of vertices selected (also #sel)
*/
static int sel_count(lua_State *L) {
  ltt_sel *sel = ltt_sel_check(L, 1, -1);
  lua_pushinteger(L, sel->count);
  return 1;
}

/*
** sel:indices() -> a new table of the selected 1-based indices, ascending
*/
static int sel_indices(lua_State *L) {
  ltt_sel *sel = ltt_sel_check(L, 1, -1);
  lua_createtable(L, sel->count, 0);
  lua_Integer k = 0;
  for (int v = 0; v < sel->nv; v++)
    if (sel->in[v]) {
      lua_pushinteger(L, v + 1);
      lua_rawseti(L, -2, ++k);
    }
  return 1;
}

/*
** sel:has(i) -> whether vertex i (1-based) is selected
*/
static int sel_has(lua_State *L) {
  ltt_sel *sel = ltt_sel_check(L, 1, -1);
  lua_Integer i = luaL_checkinteger(L, 2);
  luaL_argcheck(L, i >= 1 && i <= sel->nv, 2,
                lua_pushfstring(L, "vertex index must be in [1, %d]", sel->nv));
  lua_pushboolean(L, sel->in[i - 1]);
  return 1;
}

/* the binary set operations: 0 union, 1 intersection, 2 difference */
static int sel_binop(lua_State *L, int op) {
  ltt_sel *a = ltt_sel_check(L, 1, -1);
  ltt_sel *b = ltt_sel_check(L, 2, a->nv);
  ltt_sel *r = ltt_sel_push(L, a->nv);
  for (int v = 0; v < a->nv; v++)
    r->in[v] = op == 0   ? (a->in[v] | b->in[v])
               : op == 1 ? (a->in[v] & b->in[v])
                         : (a->in[v] & !b->in[v]);
  ltt_sel_recount(r);
  return 1;
}

/*
** sel:union(other), sel:inter(other), sel:minus(other) -> new selection;
** also sel + other, sel * other, sel - other
*/
static int sel_union(lua_State *L) { return sel_binop(L, 0); }
static int sel_inter(lua_State *L) { return sel_binop(L, 1); }
static int sel_minus(lua_State *L) { return sel_binop(L, 2); }

/*
** sel:complement() -> the vertices not in sel (also -sel)
*/
static int sel_complement(lua_State *L) {
  ltt_sel *a = ltt_sel_check(L, 1, -1);
  ltt_sel *r = ltt_sel_push(L, a->nv);
  for (int v = 0; v < a->nv; v++) r->in[v] = !a->in[v];
  r->count = a->nv - a->count;
  return 1;
}

static int sel_eq(lua_State *L) {
  ltt_sel *a = ltt_sel_check(L, 1, -1), *b = ltt_sel_check(L, 2, -1);
  lua_pushboolean(L, a->nv == b->nv && memcmp(a->in, b->in, (size_t)a->nv) == 0);
  return 1;
}

static int sel_tostring(lua_State *L) {
  ltt_sel *sel = ltt_sel_check(L, 1, -1);
  lua_pushfstring(L, "tentacle.Selection (%d of %d vertices)", sel->count, sel->nv);
  return 1;
}

static const luaL_Reg sel_methods[] = {{"count", sel_count},
                                       {"indices", sel_indices},
                                       {"has", sel_has},
                                       {"union", sel_union},
                                       {"inter", sel_inter},
                                       {"minus", sel_minus},
                                       {"complement", sel_complement},
                                       {NULL, NULL}};

static const luaL_Reg sel_meta[] = {{"__len", sel_count},
                                    {"__add", sel_union},
                                    {"__mul", sel_inter},
                                    {"__sub", sel_minus},
                                    {"__unm", sel_complement},
                                    {"__eq", sel_eq},
                                    {"__tostring", sel_tostring},
                                    {"__index", NULL}, /* placeholder */
                                    {NULL, NULL}};

void ltt_sel_open(lua_State *L) {
  luaL_newmetatable(L, LTT_SEL);
  luaL_setfuncs(L, sel_meta, 0);
  luaL_newlibtable(L, sel_methods);
  luaL_setfuncs(L, sel_methods, 0);
  lua_setfield(L, -2, "__index");
  lua_pop(L, 1);
}
