/*
** lhead.h: pins, directors and the head patterns (sim:pin, set_directors,
** head), for the method table (lhead.c).
*/
#ifndef LHEAD_H
#define LHEAD_H

#include <lauxlib.h>

extern const luaL_Reg ltt_head_methods[];

#endif
