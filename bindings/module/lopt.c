/*
** lopt.c: options tables and argument checks shared by the files of the
** module `tentacle` (lopt.h). Every options table is checked and parsed
** into C values before anything is allocated or changed; unknown keys
** are rejected by name.
*/
#include "lopt.h"

#include <math.h>
#include <string.h>


void ltt_opt_keys(lua_State *L, int arg, const char *const names[]) {
  luaL_checktype(L, arg, LUA_TTABLE);
  lua_pushnil(L);
  while (lua_next(L, arg)) {
    lua_pop(L, 1);
    if (lua_type(L, -1) != LUA_TSTRING)
      luaL_argerror(
          L, arg, lua_pushfstring(L, "option names must be strings, got %s", luaL_typename(L, -1)));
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

const char *ltt_opt_alias(lua_State *L, int arg, const char *name, const char *old) {
  int hn = ltt_opt_has(L, arg, name), ho = old && ltt_opt_has(L, arg, old);
  if (hn && ho)
    luaL_argerror(
        L, arg,
        lua_pushfstring(L, "options '%s' and '%s' name the same value: give one", name, old));
  return hn ? name : ho ? old : NULL;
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

static double opt_num(lua_State *L, int arg, const char *k, double def, double lo, double hi,
                      int lo_open) {
  int t = lua_getfield(L, arg, k);
  if (t == LUA_TNIL) {
    lua_pop(L, 1);
    return def;
  }
  if (t != LUA_TNUMBER)
    luaL_argerror(
        L, arg,
        lua_pushfstring(L, "option '%s': number expected, got %s", k, luaL_typename(L, -1)));
  double x = lua_tonumber(L, -1);
  lua_pop(L, 1);
  if (!(lo_open ? x > lo : x >= lo) || !(x <= hi) || !isfinite(x))
    luaL_argerror(L, arg,
                  lua_pushfstring(L, "option '%s' must be in %s, got %s", k,
                                  range_text(L, lo, hi, lo_open), ltt_push_num(L, x)));
  return x;
}

double ltt_opt_number(lua_State *L, int arg, const char *k, double def, double lo, double hi) {
  return opt_num(L, arg, k, def, lo, hi, 0);
}

double ltt_opt_pos(lua_State *L, int arg, const char *k, double def, double hi) {
  return opt_num(L, arg, k, def, 0, hi, 1);
}

lua_Integer ltt_opt_integer(lua_State *L, int arg, const char *k, lua_Integer def, lua_Integer lo,
                            lua_Integer hi) {
  int t = lua_getfield(L, arg, k);
  if (t == LUA_TNIL) {
    lua_pop(L, 1);
    return def;
  }
  int isint;
  lua_Integer x = lua_tointegerx(L, -1, &isint);
  if (t != LUA_TNUMBER || !isint)
    luaL_argerror(L, arg,
                  lua_pushfstring(L, "option '%s': integer expected, got %s", k,
                                  t == LUA_TNUMBER ? "non-integer number" : luaL_typename(L, -1)));
  lua_pop(L, 1);
  if (x < lo || x > hi)
    luaL_argerror(L, arg,
                  lua_pushfstring(L, "option '%s' must be in [%I, %I], got %I", k, lo, hi, x));
  return x;
}

int ltt_opt_boolean(lua_State *L, int arg, const char *k, int def) {
  int t = lua_getfield(L, arg, k);
  if (t == LUA_TNIL) {
    lua_pop(L, 1);
    return def;
  }
  if (t != LUA_TBOOLEAN)
    luaL_argerror(
        L, arg,
        lua_pushfstring(L, "option '%s': boolean expected, got %s", k, luaL_typename(L, -1)));
  int b = lua_toboolean(L, -1);
  lua_pop(L, 1);
  return b;
}

/* argument arg: a table of 3 numbers */
void ltt_check_vec3(lua_State *L, int arg, double v[3]) {
  luaL_checktype(L, arg, LUA_TTABLE);
  for (int k = 0; k < 3; k++) {
    int t = lua_rawgeti(L, arg, k + 1);
    if (t != LUA_TNUMBER) luaL_argerror(L, arg, "table of 3 numbers expected");
    v[k] = lua_tonumber(L, -1);
    lua_pop(L, 1);
    if (!isfinite(v[k])) luaL_argerror(L, arg, "coordinates must be finite");
  }
}

int ltt_check_vertex(lua_State *L, int arg, int nv) {
  lua_Integer i = luaL_checkinteger(L, arg);
  luaL_argcheck(L, i >= 1 && i <= nv, arg,
                lua_pushfstring(L, "vertex index must be in [1, %d], got %I", nv, i));
  return (int)(i - 1);
}

int ltt_kernel_error(lua_State *L, const char *what, const tt_sim *s, int st) {
  const char *m = s ? tt_sim_errmsg(s) : "";
  return luaL_error(L, "%s: %s", what, m[0] ? m : tt_strerror(st));
}

int *ltt_scratch_ints(lua_State *L, int n) {
  return lua_newuserdatauv(L, sizeof(int) * (size_t)(n > 0 ? n : 1), 0);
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

const char *const ltt_move_names[] = {"shift", "rotate", "flip", NULL};

/* field "moves" of the options table at arg into w (kept where absent):
** each kind a weight in [0, 100] or a boolean (false = off, true = on
** with weight 1 unless it already has one) */
void ltt_opt_moves(lua_State *L, int arg, double w[TT_NMOVE]) {
  if (lua_getfield(L, arg, "moves") == LUA_TNIL) {
    lua_pop(L, 1);
    return;
  }
  int t = lua_gettop(L);
  if (!lua_istable(L, t))
    luaL_argerror(
        L, arg, lua_pushfstring(L, "option 'moves': table expected, got %s", luaL_typename(L, t)));
  lua_pushnil(L);
  while (lua_next(L, t)) {
    lua_pop(L, 1);
    const char *k = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : NULL;
    int ok = 0;
    for (int i = 0; k && ltt_move_names[i]; i++) ok |= strcmp(k, ltt_move_names[i]) == 0;
    if (!ok)
      luaL_argerror(L, arg,
                    lua_pushfstring(L, "invalid move '%s' (moves are shift, rotate, flip)",
                                    k ? k : luaL_typename(L, -1)));
  }
  for (int i = 0; i < TT_NMOVE; i++) {
    int ty = lua_getfield(L, t, ltt_move_names[i]);
    if (ty == LUA_TBOOLEAN) {
      if (!lua_toboolean(L, -1)) w[i] = 0;
      else if (!(w[i] > 0)) w[i] = 1;
    } else if (ty == LUA_TNUMBER) {
      double x = lua_tonumber(L, -1);
      if (!(x >= 0 && x <= TT_WEIGHT_MAX)) /* a stage needs its weights before it starts */
        luaL_argerror(L, arg,
                      lua_pushfstring(L, "move weight '%s' must be in [0, %d], got %f",
                                      ltt_move_names[i], TT_WEIGHT_MAX, (lua_Number)x));
      w[i] = x;
    } else if (ty != LUA_TNIL) {
      luaL_argerror(L, arg,
                    lua_pushfstring(L, "move '%s': number or boolean expected, got %s",
                                    ltt_move_names[i], luaL_typename(L, -1)));
    }
    lua_pop(L, 1);
  }
  lua_pop(L, 1);
}
