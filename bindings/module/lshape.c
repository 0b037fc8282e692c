/*
** lshape.c: shape measurements bound for Lua: the spherical-harmonic
** modes of the radius (kernel/shape.h) and each vertex's area and
** curvatures (with directors also along and across its director: H_par,
** H_perp). Every call computes afresh and returns copies (tables).
*/
#include "lshape.h"

#include "lopt.h"
#include "lsim.h"

#include <stdlib.h>

/*
** sim:shape_modes{lmax = 12} -> {a = {...}, power = {...}, radius,
** volume, centre = {x, y, z}, solid, nback, lmax}: a[l^2 + l + m + 1] the
** coefficient (l, m) of u = r / R - 1 in real orthonormal harmonics
** (kernel/shape.h), power[l + 1] = sum_m a_lm^2 / (2l + 1) for l = 0 ..
** lmax; nback the faces seen from inside (folds, counted with negative
** solid angle). nil and a message when the surface does not wind once
** around its centre.
*/
static int sim_shape_modes(lua_State *L) {
  static const char *const keys[] = {"lmax", NULL};
  tt_sim *s = ltt_sim_check(L, 1)->s;
  int lmax = 12;
  if (!lua_isnoneornil(L, 2)) {
    ltt_opt_keys(L, 2, keys);
    lmax = (int)ltt_opt_integer(L, 2, "lmax", lmax, 0, TT_SHAPE_LMAX);
  }
  lua_settop(L, 1);
  int nc = (lmax + 1) * (lmax + 1);
  double *a = lua_newuserdatauv(L, sizeof(double) * (size_t)(nc + lmax + 1), 0);
  double *p = a + nc;
  tt_shape_info in;
  int st = tt_shape_modes(tt_sim_mesh(s), lmax, a, &in);
  if (st == TT_EGEOM) {
    lua_pushnil(L);
    lua_pushfstring(L,
                    "shape_modes: the surface does not wind once around its centre "
                    "(signed solid angles sum to %f, not 4 pi)",
                    in.solid);
    return 2;
  }
  if (st == TT_ENOMEM) return luaL_error(L, "shape_modes: out of memory");
  if (st != TT_OK) return luaL_error(L, "shape_modes: %s", tt_strerror(st));
  tt_shape_power(a, lmax, p);
  lua_createtable(L, 0, 7);
  lua_createtable(L, nc, 0);
  for (int k = 0; k < nc; k++) {
    lua_pushnumber(L, a[k]);
    lua_rawseti(L, -2, k + 1);
  }
  lua_setfield(L, -2, "a");
  lua_createtable(L, lmax + 1, 0);
  for (int l = 0; l <= lmax; l++) {
    lua_pushnumber(L, p[l]);
    lua_rawseti(L, -2, l + 1);
  }
  lua_setfield(L, -2, "power");
  lua_pushnumber(L, in.radius);
  lua_setfield(L, -2, "radius");
  lua_pushnumber(L, in.volume);
  lua_setfield(L, -2, "volume");
  lua_pushnumber(L, in.solid);
  lua_setfield(L, -2, "solid");
  lua_pushinteger(L, lmax);
  lua_setfield(L, -2, "lmax");
  lua_pushinteger(L, in.nback);
  lua_setfield(L, -2, "nback");
  ltt_set_vec(L, "centre", in.centre);
  return 1;
}

/*
** sim:vertex_curvatures() -> {area, H, c1, c2 [, H_par, H_perp]}: per
** vertex lists of the vertex area (a0^2), the mean curvature and the
** principal curvatures c1 >= c2 of the shape operator (1/a0), and with
** directors n^T S n and m^T S m (m = N x n; H_par + H_perp = 2H), the
** curvatures the anisotropic terms see.
*/
static int sim_vertex_curvatures(lua_State *L) {
  tt_sim *s = ltt_sim_check(L, 1)->s;
  static const char *const names[6] = {"area", "H", "c1", "c2", "H_par", "H_perp"};
  const double *dir = tt_sim_directors(s);
  int nv = tt_sim_nv(s), nk = dir ? 6 : 4;
  lua_settop(L, 1);
  lua_createtable(L, 0, nk);
  for (int k = 0; k < nk; k++) {
    lua_createtable(L, nv, 0);
    lua_pushvalue(L, -1);
    lua_setfield(L, 2, names[k]); /* the lists at 3 .. 2 + nk */
  }
  for (int v = 0; v < nv; v++) {
    double x[6];
    double n[3];
    x[0] = tt_sim_normal(s, v, n);
    tt_sim_curvatures(s, v, x + 2, x + 3, x + 1, NULL);
    if (dir) {
      double h2, hpar;
      tt_sim_curvature_along(s, v, dir + 3 * (size_t)v, &h2, &hpar);
      x[4] = hpar;
      x[5] = h2 - hpar;
    }
    for (int j = 0; j < nk; j++) {
      lua_pushnumber(L, x[j]);
      lua_rawseti(L, 3 + j, v + 1);
    }
  }
  lua_settop(L, 2);
  return 1;
}

const luaL_Reg ltt_shape_methods[] = {
    {"shape_modes", sim_shape_modes}, {"vertex_curvatures", sim_vertex_curvatures}, {NULL, NULL}};
