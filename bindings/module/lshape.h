/*
** lshape.h: shape modes and vertex curvatures (sim:shape_modes,
** vertex_curvatures), for the method table (lshape.c).
*/
#ifndef LSHAPE_H
#define LSHAPE_H

#include <lauxlib.h>

extern const luaL_Reg ltt_shape_methods[];

#endif
