/*
** lselect.h: selection-making methods of the Sim (sim:all, tag, ball,
** rings, where ...), for the method table (lselect.c).
*/
#ifndef LSELECT_H
#define LSELECT_H

#include <lauxlib.h>

extern const luaL_Reg ltt_select_methods[];

#endif
